/**
 * @file fmi_driver.cpp
 * The loaded binary and the recording callbacks of fmi_driver.hpp.
 */
#include "fmi_driver.hpp"

#include <cstdarg>
#include <cstdio>
#include <cstdlib>

#include <dlfcn.h>

namespace aidrl::test_fmus {
namespace {

/* The FMI 2.0 logger formats `message` with the arguments that follow, as the standard says. */
void fmi2_log(fmi2ComponentEnvironment environment, fmi2String, fmi2Status status, fmi2String category,
              fmi2String message, ...) {
  char text[2048];
  va_list args;
  va_start(args, message);
  std::vsnprintf(text, sizeof text, message, args);
  va_end(args);
  static_cast<Environment *>(environment)->log.push_back({status, category ? category : "", text});
}

void *allocate(size_t count, size_t size) { return std::calloc(count, size); }

}  // namespace

std::string staged_binary(const std::string &name, const std::string &platform) {
  return std::string(AIDRL_TEST_FMU_STAGING_DIR) + "/" + name + "/binaries/" + platform + "/" + name + ".so";
}

Binary::Binary(const std::string &path) : handle_(dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) {
  if (handle_ == nullptr) throw std::runtime_error("cannot load " + path + ": " + dlerror());
}

Binary::~Binary() {
  if (handle_ != nullptr) dlclose(handle_);
}

void *Binary::find(const char *name) const { return dlsym(handle_, name); }

fmi2CallbackFunctions Environment::fmi2_callbacks() { return {fmi2_log, allocate, std::free, nullptr, this}; }

std::string Environment::text() const {
  std::string all;
  for (const LogEntry &e : log) all += "[" + e.category + "] " + e.message + "\n";
  return all;
}

Fmi2Api::Fmi2Api(const Binary &b)
    : get_version(b.get<fmi2GetVersionTYPE>("fmi2GetVersion")),
      get_types_platform(b.get<fmi2GetTypesPlatformTYPE>("fmi2GetTypesPlatform")),
      instantiate(b.get<fmi2InstantiateTYPE>("fmi2Instantiate")),
      free_instance(b.get<fmi2FreeInstanceTYPE>("fmi2FreeInstance")),
      setup_experiment(b.get<fmi2SetupExperimentTYPE>("fmi2SetupExperiment")),
      enter_initialization_mode(b.get<fmi2EnterInitializationModeTYPE>("fmi2EnterInitializationMode")),
      exit_initialization_mode(b.get<fmi2ExitInitializationModeTYPE>("fmi2ExitInitializationMode")),
      terminate(b.get<fmi2TerminateTYPE>("fmi2Terminate")),
      reset(b.get<fmi2ResetTYPE>("fmi2Reset")),
      get_real(b.get<fmi2GetRealTYPE>("fmi2GetReal")),
      set_real(b.get<fmi2SetRealTYPE>("fmi2SetReal")),
      enter_event_mode(b.get<fmi2EnterEventModeTYPE>("fmi2EnterEventMode")),
      new_discrete_states(b.get<fmi2NewDiscreteStatesTYPE>("fmi2NewDiscreteStates")),
      enter_continuous_time_mode(b.get<fmi2EnterContinuousTimeModeTYPE>("fmi2EnterContinuousTimeMode")),
      completed_integrator_step(b.get<fmi2CompletedIntegratorStepTYPE>("fmi2CompletedIntegratorStep")),
      set_time(b.get<fmi2SetTimeTYPE>("fmi2SetTime")),
      set_continuous_states(b.get<fmi2SetContinuousStatesTYPE>("fmi2SetContinuousStates")),
      get_derivatives(b.get<fmi2GetDerivativesTYPE>("fmi2GetDerivatives")),
      get_event_indicators(b.get<fmi2GetEventIndicatorsTYPE>("fmi2GetEventIndicators")),
      get_continuous_states(b.get<fmi2GetContinuousStatesTYPE>("fmi2GetContinuousStates")),
      get_nominals(b.get<fmi2GetNominalsOfContinuousStatesTYPE>("fmi2GetNominalsOfContinuousStates")),
      do_step(reinterpret_cast<fmi2DoStepTYPE *>(b.find("fmi2DoStep"))) {}

double Fmi2Api::get(fmi2Component c, fmi2ValueReference vr) const {
  double value = 0.0;
  if (get_real(c, &vr, 1, &value) != fmi2OK)
    throw std::runtime_error("fmi2GetReal of vr " + std::to_string(vr) + " failed");
  return value;
}

void fmi3_log(fmi3InstanceEnvironment environment, fmi3Status status, fmi3String category,
              fmi3String message) {
  static_cast<Environment *>(environment)
      ->log.push_back({status, category ? category : "", message ? message : ""});
}

}  // namespace aidrl::test_fmus
