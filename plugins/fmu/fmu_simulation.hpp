/**
 * @file fmu_simulation.hpp
 * One interface over the ways an FMU is run: FMI 2.0 co-simulation, FMI
 * 2.0 model exchange (integrated here) and FMI 3.0 co-simulation. The
 * plant sees only episodes (reset with start values), communication steps
 * and reads of variables by value reference.
 */
#ifndef AIDRL_FMU_FMU_SIMULATION_HPP
#define AIDRL_FMU_FMU_SIMULATION_HPP

#include "fmu_log.hpp"
#include "model_description.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace aidrl::fmu {

/** A value set before initialisation (a parameter or a state's start). */
struct StartValue {
  uint32_t value_reference;
  double value;
};

/** What a simulation needs besides the FMU. */
struct SimulationSetup {
  const ModelDescription *md = nullptr;
  std::string folder;               ///< the unpacked FMU
  bool model_exchange = false;      ///< the interface chosen
  int substeps = 10;                ///< RK4 substeps per communication step (model exchange)
  double event_tolerance = 1e-9;    ///< width state events are located to (s)
  std::vector<uint32_t> input_vrs;  ///< the inputs step() sets, in order
  FmuLog *log = nullptr;
};

/** The communication points of an episode, t_k = k h from the step count
 *  rather than summed, so that a long episode does not drift from them by
 *  rounding (and periodic time events of the FMU fall on them). */
class CommunicationClock {
 public:
  /** Back to t_0 = 0. */
  void restart() {
    steps_ = 0;
    now_ = 0.0;
  }
  /** t_k, the communication point the episode is at. */
  double now() const { return now_; }
  /** t_{k+1}, where a step of h from now() ends. */
  double next(double h) const { return static_cast<double>(steps_ + 1) * h; }
  /** Moves on to next(h). */
  void advance(double h) {
    now_ = next(h);
    ++steps_;
  }

 private:
  uint64_t steps_ = 0;
  double now_ = 0.0;
};

/** A running FMU. Every call throws aidrl::sdk::Error on failure. */
class FmuSimulation {
 public:
  virtual ~FmuSimulation() = default;
  /** Starts an episode at t = 0: back to the instantiated state (reset,
   *  or a new instance), the start values set, initialised. */
  virtual void reset(const std::vector<StartValue> &starts) = 0;
  /** Holds the inputs at u (one per input_vrs) for h seconds. */
  virtual void step(const double *u, double h) = 0;
  /** Reads the Real / Float64 variables vrs into out. */
  virtual void read(const std::vector<uint32_t> &vrs, double *out) = 0;
  /** The simulation time (s). */
  virtual double time() const = 0;
};

/** The simulation setup asks for: the FMU's binary loaded and
 *  instantiated (so a failing fmi*Instantiate shows at create). */
std::unique_ptr<FmuSimulation> open_simulation(const SimulationSetup &setup);

/** The FMI 2.0 and FMI 3.0 simulations open_simulation() chooses from. */
std::unique_ptr<FmuSimulation> open_fmi2_co_simulation(const SimulationSetup &setup);
std::unique_ptr<FmuSimulation> open_fmi2_model_exchange(const SimulationSetup &setup);
std::unique_ptr<FmuSimulation> open_fmi3_co_simulation(const SimulationSetup &setup);

}  // namespace aidrl::fmu

#endif  // AIDRL_FMU_FMU_SIMULATION_HPP
