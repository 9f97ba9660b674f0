/**
 * @file fmi2_library.hpp
 * An FMI 2.0 FMU's binary with the functions aidrl calls looked up, and
 * one instance of it: instantiation with the logger callback, the way back
 * to the instantiated state between episodes (fmi2Reset, or free and
 * instantiate again when that fails), initialisation with start values,
 * and fmi2SetReal / fmi2GetReal.
 */
#ifndef AIDRL_FMU_FMI2_LIBRARY_HPP
#define AIDRL_FMU_FMI2_LIBRARY_HPP

#include "fmi/aidrl_fmi2.h"
#include "fmu_binary.hpp"
#include "fmu_simulation.hpp"

#include <memory>
#include <string>
#include <vector>

namespace aidrl::fmu {

/** The FMI 2.0 functions aidrl calls (model exchange ones only for ME). */
struct Fmi2Api {
  fmi2GetVersionTYPE *get_version = nullptr;
  fmi2InstantiateTYPE *instantiate = nullptr;
  fmi2FreeInstanceTYPE *free_instance = nullptr;
  fmi2SetupExperimentTYPE *setup_experiment = nullptr;
  fmi2EnterInitializationModeTYPE *enter_initialization_mode = nullptr;
  fmi2ExitInitializationModeTYPE *exit_initialization_mode = nullptr;
  fmi2ResetTYPE *reset = nullptr;
  fmi2GetRealTYPE *get_real = nullptr;
  fmi2SetRealTYPE *set_real = nullptr;
  fmi2DoStepTYPE *do_step = nullptr;
  fmi2EnterEventModeTYPE *enter_event_mode = nullptr;
  fmi2NewDiscreteStatesTYPE *new_discrete_states = nullptr;
  fmi2EnterContinuousTimeModeTYPE *enter_continuous_time_mode = nullptr;
  fmi2CompletedIntegratorStepTYPE *completed_integrator_step = nullptr;
  fmi2SetTimeTYPE *set_time = nullptr;
  fmi2SetContinuousStatesTYPE *set_continuous_states = nullptr;
  fmi2GetDerivativesTYPE *get_derivatives = nullptr;
  fmi2GetEventIndicatorsTYPE *get_event_indicators = nullptr;
  fmi2GetContinuousStatesTYPE *get_continuous_states = nullptr;
};

/** One FMI 2.0 instance and the binary it lives in. */
class Fmi2Instance {
 public:
  /** Loads the binary for the interface (fmi2CoSimulation or
   *  fmi2ModelExchange) and instantiates it. */
  Fmi2Instance(const SimulationSetup &setup, fmi2Type type);
  ~Fmi2Instance();
  Fmi2Instance(const Fmi2Instance &) = delete;
  Fmi2Instance &operator=(const Fmi2Instance &) = delete;

  const Fmi2Api &api() const { return api_; }
  fmi2Component component() const { return component_; }
  FmuBinary &binary() { return *binary_; }

  /** Back to the instantiated state, then setup, start values and
   *  initialisation mode entered and left (t = 0). */
  void start_episode(const std::vector<StartValue> &starts);
  void set_real(const std::vector<uint32_t> &vrs, const double *values);
  void get_real(const std::vector<uint32_t> &vrs, double *out);

 private:
  void load_api(fmi2Type type);
  void instantiate();
  void free_component() noexcept;
  void back_to_instantiated();

  const ModelDescription &md_;
  fmi2Type type_;
  std::string resource_uri_;
  FmuLog &log_;
  std::unique_ptr<FmuBinary> binary_;
  Fmi2Api api_;
  fmi2CallbackFunctions callbacks_{};
  fmi2Component component_ = nullptr;
  /** Freshly instantiated: no episode has touched it yet. */
  bool pristine_ = false;
};

/** file:// URI of a folder (percent-encoding what a URI cannot hold). */
std::string file_uri(const std::string &path);

}  // namespace aidrl::fmu

#endif  // AIDRL_FMU_FMI2_LIBRARY_HPP
