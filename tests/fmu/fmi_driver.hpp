/**
 * @file fmi_driver.hpp
 * What the self-test of the test FMUs needs to call them by hand: a loaded
 * FMU binary from its staging folder (not the archive: the models are
 * tested apart from any unpacking) and the environment's callbacks, which
 * record every message the FMU logs.
 */
#ifndef AIDRL_TESTS_FMU_FMI_DRIVER_HPP
#define AIDRL_TESTS_FMU_FMI_DRIVER_HPP

#include "aidrl_fmi2.h"
#include "aidrl_fmi3.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace aidrl::test_fmus {

/** The staged binary of FMU `name`: binaries/<platform>/<id>.so. */
std::string staged_binary(const std::string &name, const std::string &platform);

/** A dlopen'ed FMU binary; closed on destruction. */
class Binary {
 public:
  /** Loads `path`; throws std::runtime_error with dlerror() if it cannot. */
  explicit Binary(const std::string &path);
  ~Binary();
  Binary(const Binary &) = delete;
  Binary &operator=(const Binary &) = delete;

  /** The address of `name`, or nullptr if the binary does not export it. */
  void *find(const char *name) const;

  /** `name` as a function of type F; throws std::runtime_error if absent. */
  template <typename F>
  F *get(const char *name) const {
    void *p = find(name);
    if (p == nullptr) throw std::runtime_error(std::string("the FMU does not export ") + name);
    return reinterpret_cast<F *>(p);
  }

 private:
  void *handle_ = nullptr;
};

/** One message an FMU logged. */
struct LogEntry {
  int status;
  std::string category;
  std::string message;
};

/** The environment of the FMU calls: callbacks writing into `log`. */
struct Environment {
  std::vector<LogEntry> log;
  /** FMI 2.0 callbacks, componentEnvironment = this. */
  fmi2CallbackFunctions fmi2_callbacks();
  /** The messages, one a line, for failure output. */
  std::string text() const;
};

/** The GUID (FMI 2.0) or instantiation token (FMI 3.0) aidrl_add_test_fmu compiles into FMU `name`. */
inline std::string guid_of(const std::string &name) { return "{aidrl-test-fmu-" + name + "}"; }

/** The FMI 2.0 functions of a binary (do_step is nullptr if it is not exported). */
struct Fmi2Api {
  explicit Fmi2Api(const Binary &b);
  fmi2GetVersionTYPE *get_version;
  fmi2GetTypesPlatformTYPE *get_types_platform;
  fmi2InstantiateTYPE *instantiate;
  fmi2FreeInstanceTYPE *free_instance;
  fmi2SetupExperimentTYPE *setup_experiment;
  fmi2EnterInitializationModeTYPE *enter_initialization_mode;
  fmi2ExitInitializationModeTYPE *exit_initialization_mode;
  fmi2TerminateTYPE *terminate;
  fmi2ResetTYPE *reset;
  fmi2GetRealTYPE *get_real;
  fmi2SetRealTYPE *set_real;
  fmi2EnterEventModeTYPE *enter_event_mode;
  fmi2NewDiscreteStatesTYPE *new_discrete_states;
  fmi2EnterContinuousTimeModeTYPE *enter_continuous_time_mode;
  fmi2CompletedIntegratorStepTYPE *completed_integrator_step;
  fmi2SetTimeTYPE *set_time;
  fmi2SetContinuousStatesTYPE *set_continuous_states;
  fmi2GetDerivativesTYPE *get_derivatives;
  fmi2GetEventIndicatorsTYPE *get_event_indicators;
  fmi2GetContinuousStatesTYPE *get_continuous_states;
  fmi2GetNominalsOfContinuousStatesTYPE *get_nominals;
  fmi2DoStepTYPE *do_step;

  /** Sets one Real; returns the status. */
  fmi2Status set(fmi2Component c, fmi2ValueReference vr, double value) const {
    return set_real(c, &vr, 1, &value);
  }
  /** One Real; throws std::runtime_error if GetReal fails. */
  double get(fmi2Component c, fmi2ValueReference vr) const;
};

/** FMI 3.0's log callback (instance environment: an Environment *). */
void fmi3_log(fmi3InstanceEnvironment environment, fmi3Status status, fmi3String category,
              fmi3String message);

}  // namespace aidrl::test_fmus

#endif  // AIDRL_TESTS_FMU_FMI_DRIVER_HPP
