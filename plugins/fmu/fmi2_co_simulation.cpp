/**
 * @file fmi2_co_simulation.cpp
 * FMI 2.0 co-simulation: the FMU integrates itself; one fmi2DoStep per
 * communication step.
 */
#include "fmi2_library.hpp"
#include "fmu_simulation.hpp"

namespace aidrl::fmu {
namespace {

class Fmi2CoSimulation final : public FmuSimulation {
 public:
  explicit Fmi2CoSimulation(const SimulationSetup &setup)
      : instance_(setup, fmi2CoSimulation), input_vrs_(setup.input_vrs) {}

  void reset(const std::vector<StartValue> &starts) override {
    clock_.restart();
    instance_.start_episode(starts);
  }

  void step(const double *u, double h) override {
    FmuBinary &b = instance_.binary();
    b.at_time(clock_.now());
    if (!input_vrs_.empty()) instance_.set_real(input_vrs_, u);
    const fmi2Component c = instance_.component();
    const fmi2DoStepTYPE *do_step = instance_.api().do_step;
    b.call("fmi2DoStep", [&] { return do_step(c, clock_.now(), h, fmi2True); });
    clock_.advance(h);
    b.at_time(clock_.now());
  }

  void read(const std::vector<uint32_t> &vrs, double *out) override { instance_.get_real(vrs, out); }

  double time() const override { return clock_.now(); }

 private:
  Fmi2Instance instance_;
  std::vector<uint32_t> input_vrs_;
  CommunicationClock clock_;
};

}  // namespace

std::unique_ptr<FmuSimulation> open_fmi2_co_simulation(const SimulationSetup &setup) {
  return std::make_unique<Fmi2CoSimulation>(setup);
}

}  // namespace aidrl::fmu
