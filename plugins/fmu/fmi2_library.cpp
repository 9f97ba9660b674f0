/**
 * @file fmi2_library.cpp
 * Loading an FMI 2.0 binary, its logger callback and the life cycle of an
 * instance.
 */
#include "fmi2_library.hpp"

#include <aidrl/sdk/error.hpp>

#include <cctype>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>

using aidrl::sdk::Error;

namespace aidrl::fmu {
namespace {

int level_of(fmi2Status status) {
  switch (status) {
    case fmi2OK: return AIDRL_LOG_DEBUG;
    case fmi2Warning: return AIDRL_LOG_WARNING;
    case fmi2Pending: return AIDRL_LOG_INFO;
    default: return AIDRL_LOG_ERROR;
  }
}

/** The FMU's logger: formats the printf-style message (FMI 2.0 passes the
 *  arguments variadically) and hands it to the instance's FmuLog. */
void fmi2_logger(fmi2ComponentEnvironment environment, fmi2String instance_name, fmi2Status status,
                 fmi2String category, fmi2String message, ...) {
  char text[4096];
  va_list args;
  va_start(args, message);
  std::vsnprintf(text, sizeof text, message != nullptr ? message : "", args);
  va_end(args);
  if (environment != nullptr)
    static_cast<FmuLog *>(environment)->from_fmu(level_of(status), category, instance_name, text);
}

void *fmi2_allocate(size_t count, size_t size) { return std::calloc(count, size); }
void fmi2_free(void *object) { std::free(object); }

}  // namespace

std::string file_uri(const std::string &path) {
  std::string uri = "file://";
  for (unsigned char c : path) {
    if (std::isalnum(c) || std::strchr("/-._~", c) != nullptr) {
      uri += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      uri += hex;
    }
  }
  return uri;
}

Fmi2Instance::Fmi2Instance(const SimulationSetup &setup, fmi2Type type)
    : md_(*setup.md), type_(type), resource_uri_(file_uri(setup.folder + "/resources")), log_(*setup.log) {
  const InterfaceInfo &iface = type == fmi2CoSimulation ? md_.co_simulation : md_.model_exchange;
  binary_ = std::make_unique<FmuBinary>(platform_binary(setup.folder, 2, iface.model_identifier), 2, log_);
  load_api(type);
  const char *version = nullptr;
  binary_->call_unchecked("fmi2GetVersion", [&] { version = api_.get_version(); });
  if (version == nullptr || std::strcmp(version, "2.0") != 0)
    throw Error(AIDRL_E_VERSION, "the FMU's binary '" + binary_->path() + "' reports FMI version '" +
                                     (version != nullptr ? version : "(null)") +
                                     "', but modelDescription.xml says 2.0: the archive mixes FMI versions");
  callbacks_.logger = &fmi2_logger;
  callbacks_.allocateMemory = &fmi2_allocate;
  callbacks_.freeMemory = &fmi2_free;
  callbacks_.componentEnvironment = &log_;
  instantiate();
}

Fmi2Instance::~Fmi2Instance() { free_component(); }

void Fmi2Instance::load_api(fmi2Type type) {
  const FmuBinary &b = *binary_;
  const char *common = type == fmi2CoSimulation ? "FMI 2.0 co-simulation" : "FMI 2.0 model exchange";
  api_.get_version = b.require<fmi2GetVersionTYPE>("fmi2GetVersion", common);
  api_.instantiate = b.require<fmi2InstantiateTYPE>("fmi2Instantiate", common);
  api_.free_instance = b.require<fmi2FreeInstanceTYPE>("fmi2FreeInstance", common);
  api_.setup_experiment = b.require<fmi2SetupExperimentTYPE>("fmi2SetupExperiment", common);
  api_.enter_initialization_mode =
      b.require<fmi2EnterInitializationModeTYPE>("fmi2EnterInitializationMode", common);
  api_.exit_initialization_mode =
      b.require<fmi2ExitInitializationModeTYPE>("fmi2ExitInitializationMode", common);
  api_.reset = b.require<fmi2ResetTYPE>("fmi2Reset", common);
  api_.get_real = b.require<fmi2GetRealTYPE>("fmi2GetReal", common);
  api_.set_real = b.require<fmi2SetRealTYPE>("fmi2SetReal", common);
  if (type == fmi2CoSimulation) {
    api_.do_step = b.require<fmi2DoStepTYPE>("fmi2DoStep", common);
    return;
  }
  api_.enter_event_mode = b.require<fmi2EnterEventModeTYPE>("fmi2EnterEventMode", common);
  api_.new_discrete_states = b.require<fmi2NewDiscreteStatesTYPE>("fmi2NewDiscreteStates", common);
  api_.enter_continuous_time_mode =
      b.require<fmi2EnterContinuousTimeModeTYPE>("fmi2EnterContinuousTimeMode", common);
  api_.completed_integrator_step =
      b.require<fmi2CompletedIntegratorStepTYPE>("fmi2CompletedIntegratorStep", common);
  api_.set_time = b.require<fmi2SetTimeTYPE>("fmi2SetTime", common);
  api_.set_continuous_states = b.require<fmi2SetContinuousStatesTYPE>("fmi2SetContinuousStates", common);
  api_.get_derivatives = b.require<fmi2GetDerivativesTYPE>("fmi2GetDerivatives", common);
  api_.get_event_indicators = b.require<fmi2GetEventIndicatorsTYPE>("fmi2GetEventIndicators", common);
  api_.get_continuous_states = b.require<fmi2GetContinuousStatesTYPE>("fmi2GetContinuousStates", common);
}

void Fmi2Instance::instantiate() {
  fmi2Component c = nullptr;
  binary_->at_time(0.0);
  binary_->call_unchecked("fmi2Instantiate", [&] {
    c = api_.instantiate(md_.model_name.c_str(), type_, md_.token.c_str(), resource_uri_.c_str(), &callbacks_,
                         fmi2False, fmi2False);
  });
  if (c == nullptr)
    throw Error(AIDRL_E_INTERNAL, "fmi2Instantiate of '" + md_.model_name + "' returned NULL" +
                                      quoted_fmu_log(log_) +
                                      "; the FMU refused to start: its message says why (a wrong guid means "
                                      "modelDescription.xml and the binary do not belong together)");
  component_ = c;
  pristine_ = true;
  binary_->instance_renewed();
}

void Fmi2Instance::free_component() noexcept {
  if (component_ == nullptr || binary_->dead()) return;
  try {
    binary_->call_unchecked("fmi2FreeInstance", [&] { api_.free_instance(component_); });
  } catch (...) {  // a crash while freeing leaves the binary dead: nothing more to do
  }
  component_ = nullptr;
}

void Fmi2Instance::back_to_instantiated() {
  if (pristine_) return;
  if (!binary_->needs_new_instance()) {
    try {
      binary_->call("fmi2Reset", [&] { return api_.reset(component_); });
      return;
    } catch (const Error &e) {
      if (binary_->dead()) throw;
      log_.write(AIDRL_LOG_WARNING, std::string(e.what()) + "; instantiating the FMU again instead");
    }
  }
  free_component();
  instantiate();
}

void Fmi2Instance::start_episode(const std::vector<StartValue> &starts) {
  binary_->require_alive();
  arm_crash_guard();
  back_to_instantiated();
  pristine_ = false;
  binary_->at_time(0.0);
  binary_->call("fmi2SetupExperiment",
                [&] { return api_.setup_experiment(component_, fmi2False, 0.0, 0.0, fmi2False, 0.0); });
  std::vector<uint32_t> vrs;
  std::vector<double> values;
  for (const StartValue &s : starts) {
    vrs.push_back(s.value_reference);
    values.push_back(s.value);
  }
  if (!vrs.empty()) set_real(vrs, values.data());
  binary_->call("fmi2EnterInitializationMode", [&] { return api_.enter_initialization_mode(component_); });
  binary_->call("fmi2ExitInitializationMode", [&] { return api_.exit_initialization_mode(component_); });
}

void Fmi2Instance::set_real(const std::vector<uint32_t> &vrs, const double *values) {
  binary_->call("fmi2SetReal", [&] { return api_.set_real(component_, vrs.data(), vrs.size(), values); });
}

void Fmi2Instance::get_real(const std::vector<uint32_t> &vrs, double *out) {
  binary_->call("fmi2GetReal", [&] { return api_.get_real(component_, vrs.data(), vrs.size(), out); });
}

}  // namespace aidrl::fmu
