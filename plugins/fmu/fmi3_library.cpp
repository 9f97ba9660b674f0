/**
 * @file fmi3_library.cpp
 * Loading an FMI 3.0 binary, its log callback and the life cycle of an
 * instance.
 */
#include "fmi3_library.hpp"

#include <aidrl/sdk/error.hpp>

#include <cstring>

using aidrl::sdk::Error;

namespace aidrl::fmu {
namespace {

int level_of(fmi3Status status) {
  switch (status) {
    case fmi3OK: return AIDRL_LOG_DEBUG;
    case fmi3Warning: return AIDRL_LOG_WARNING;
    default: return AIDRL_LOG_ERROR;
  }
}

void fmi3_log(fmi3InstanceEnvironment environment, fmi3Status status, fmi3String category,
              fmi3String message) {
  if (environment != nullptr)
    static_cast<FmuLog *>(environment)->from_fmu(level_of(status), category, "", message);
}

}  // namespace

Fmi3Instance::Fmi3Instance(const SimulationSetup &setup)
    : md_(*setup.md), resource_path_(setup.folder + "/resources/"), log_(*setup.log) {
  binary_ = std::make_unique<FmuBinary>(platform_binary(setup.folder, 3, md_.co_simulation.model_identifier),
                                        3, log_);
  load_api();
  const char *version = nullptr;
  binary_->call_unchecked("fmi3GetVersion", [&] { version = api_.get_version(); });
  if (version == nullptr || std::strncmp(version, "3.", 2) != 0)
    throw Error(AIDRL_E_VERSION, "the FMU's binary '" + binary_->path() + "' reports FMI version '" +
                                     (version != nullptr ? version : "(null)") +
                                     "', but modelDescription.xml says 3.0: the archive mixes FMI versions");
  instantiate();
}

Fmi3Instance::~Fmi3Instance() { free_instance(); }

void Fmi3Instance::load_api() {
  const FmuBinary &b = *binary_;
  const char *needs = "FMI 3.0 co-simulation";
  api_.get_version = b.require<fmi3GetVersionTYPE>("fmi3GetVersion", needs);
  api_.instantiate = b.require<fmi3InstantiateCoSimulationTYPE>("fmi3InstantiateCoSimulation", needs);
  api_.free_instance = b.require<fmi3FreeInstanceTYPE>("fmi3FreeInstance", needs);
  api_.enter_initialization_mode =
      b.require<fmi3EnterInitializationModeTYPE>("fmi3EnterInitializationMode", needs);
  api_.exit_initialization_mode =
      b.require<fmi3ExitInitializationModeTYPE>("fmi3ExitInitializationMode", needs);
  api_.reset = b.require<fmi3ResetTYPE>("fmi3Reset", needs);
  api_.get_float64 = b.require<fmi3GetFloat64TYPE>("fmi3GetFloat64", needs);
  api_.set_float64 = b.require<fmi3SetFloat64TYPE>("fmi3SetFloat64", needs);
  api_.do_step = b.require<fmi3DoStepTYPE>("fmi3DoStep", needs);
}

void Fmi3Instance::instantiate() {
  fmi3Instance i = nullptr;
  binary_->at_time(0.0);
  binary_->call_unchecked("fmi3InstantiateCoSimulation", [&] {
    i = api_.instantiate(md_.model_name.c_str(), md_.token.c_str(), resource_path_.c_str(), false, false,
                         false, false, nullptr, 0, &log_, &fmi3_log, nullptr);
  });
  if (i == nullptr)
    throw Error(AIDRL_E_INTERNAL,
                "fmi3InstantiateCoSimulation of '" + md_.model_name + "' returned NULL" +
                    quoted_fmu_log(log_) +
                    "; the FMU refused to start: its message says why (a wrong "
                    "instantiationToken means modelDescription.xml and the binary do not belong "
                    "together)");
  instance_ = i;
  pristine_ = true;
  binary_->instance_renewed();
}

void Fmi3Instance::free_instance() noexcept {
  if (instance_ == nullptr || binary_->dead()) return;
  try {
    binary_->call_unchecked("fmi3FreeInstance", [&] { api_.free_instance(instance_); });
  } catch (...) {  // a crash while freeing leaves the binary dead: nothing more to do
  }
  instance_ = nullptr;
}

void Fmi3Instance::back_to_instantiated() {
  if (pristine_) return;
  if (!binary_->needs_new_instance()) {
    try {
      binary_->call("fmi3Reset", [&] { return api_.reset(instance_); });
      return;
    } catch (const Error &e) {
      if (binary_->dead()) throw;
      log_.write(AIDRL_LOG_WARNING, std::string(e.what()) + "; instantiating the FMU again instead");
    }
  }
  free_instance();
  instantiate();
}

void Fmi3Instance::start_episode(const std::vector<StartValue> &starts) {
  binary_->require_alive();
  arm_crash_guard();
  back_to_instantiated();
  pristine_ = false;
  binary_->at_time(0.0);
  std::vector<uint32_t> vrs;
  std::vector<double> values;
  for (const StartValue &s : starts) {
    vrs.push_back(s.value_reference);
    values.push_back(s.value);
  }
  if (!vrs.empty()) set_float64(vrs, values.data());
  binary_->call("fmi3EnterInitializationMode",
                [&] { return api_.enter_initialization_mode(instance_, false, 0.0, 0.0, false, 0.0); });
  binary_->call("fmi3ExitInitializationMode", [&] { return api_.exit_initialization_mode(instance_); });
}

void Fmi3Instance::set_float64(const std::vector<uint32_t> &vrs, const double *values) {
  binary_->call("fmi3SetFloat64",
                [&] { return api_.set_float64(instance_, vrs.data(), vrs.size(), values, vrs.size()); });
}

void Fmi3Instance::get_float64(const std::vector<uint32_t> &vrs, double *out) {
  binary_->call("fmi3GetFloat64",
                [&] { return api_.get_float64(instance_, vrs.data(), vrs.size(), out, vrs.size()); });
}

}  // namespace aidrl::fmu
