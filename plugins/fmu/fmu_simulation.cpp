/**
 * @file fmu_simulation.cpp
 * The choice of simulation by FMI version and interface.
 */
#include "fmu_simulation.hpp"

#include <aidrl/sdk/error.hpp>

namespace aidrl::fmu {

std::unique_ptr<FmuSimulation> open_simulation(const SimulationSetup &setup) {
  if (setup.md->fmi_major == 2)
    return setup.model_exchange ? open_fmi2_model_exchange(setup) : open_fmi2_co_simulation(setup);
  if (setup.model_exchange)
    throw sdk::Error(AIDRL_E_UNSUPPORTED, "FMI 3.0 model exchange is not supported (" + setup.md->file +
                                              "); export the FMU for co-simulation, or as FMI 2.0");
  return open_fmi3_co_simulation(setup);
}

}  // namespace aidrl::fmu
