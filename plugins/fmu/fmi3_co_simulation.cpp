/**
 * @file fmi3_co_simulation.cpp
 * FMI 3.0 co-simulation: the FMU integrates itself; one fmi3DoStep per
 * communication step, without event mode or early return.
 */
#include "fmi3_library.hpp"
#include "fmu_simulation.hpp"

#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/format.hpp>

namespace aidrl::fmu {
namespace {

class Fmi3CoSimulation final : public FmuSimulation {
 public:
  explicit Fmi3CoSimulation(const SimulationSetup &setup) : instance_(setup), input_vrs_(setup.input_vrs) {}

  void reset(const std::vector<StartValue> &starts) override {
    clock_.restart();
    instance_.start_episode(starts);
  }

  void step(const double *u, double h) override {
    FmuBinary &b = instance_.binary();
    b.at_time(clock_.now());
    if (!input_vrs_.empty()) instance_.set_float64(input_vrs_, u);
    const fmi3Instance i = instance_.instance();
    fmi3Boolean event_needed = false, terminate = false, early_return = false;
    fmi3Float64 last_time = 0.0;
    b.call("fmi3DoStep", [&] {
      return instance_.api().do_step(i, clock_.now(), h, true, &event_needed, &terminate, &early_return,
                                     &last_time);
    });
    if (terminate)
      throw sdk::Error(AIDRL_E_INTERNAL, "the FMU asked to terminate the simulation at t = " +
                                             sdk::format_number(last_time) + " s" + quoted_fmu_log(b.log()) +
                                             "; the model left its valid range: see its message");
    clock_.advance(h);
    b.at_time(clock_.now());
  }

  void read(const std::vector<uint32_t> &vrs, double *out) override { instance_.get_float64(vrs, out); }

  double time() const override { return clock_.now(); }

 private:
  Fmi3Instance instance_;
  std::vector<uint32_t> input_vrs_;
  CommunicationClock clock_;
};

}  // namespace

std::unique_ptr<FmuSimulation> open_fmi3_co_simulation(const SimulationSetup &setup) {
  return std::make_unique<Fmi3CoSimulation>(setup);
}

}  // namespace aidrl::fmu
