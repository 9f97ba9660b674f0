/**
 * @file fmu_binary.cpp
 * Loading an FMU's binary and the status checks of calls into it.
 */
#include "fmu_binary.hpp"

#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/format.hpp>

#include <dlfcn.h>

#include <filesystem>

namespace fs = std::filesystem;
using aidrl::sdk::Error;
using aidrl::sdk::format_number;

namespace aidrl::fmu {
namespace {

const char *status_name(int fmi_major, int status) {
  static const char *const kNames2[] = {"fmi2OK",    "fmi2Warning", "fmi2Discard",
                                        "fmi2Error", "fmi2Fatal",   "fmi2Pending"};
  static const char *const kNames3[] = {"fmi3OK", "fmi3Warning", "fmi3Discard", "fmi3Error", "fmi3Fatal"};
  if (fmi_major == 2 && status >= 0 && status <= 5) return kNames2[status];
  if (fmi_major == 3 && status >= 0 && status <= 4) return kNames3[status];
  return "an unknown status";
}

std::string platforms_of(const std::string &folder) {
  std::string list;
  std::error_code ec;
  for (const auto &e : fs::directory_iterator(fs::path(folder) / "binaries", ec))
    if (e.is_directory(ec)) list += (list.empty() ? "" : ", ") + e.path().filename().string();
  return list.empty() ? "none" : list;
}

}  // namespace

std::string platform_binary(const std::string &folder, int fmi_major, const std::string &model_identifier) {
  const char *platform = fmi_major == 2 ? "linux64" : "x86_64-linux";
  const std::string relative = std::string("binaries/") + platform + "/" + model_identifier + ".so";
  const fs::path path = fs::path(folder) / relative;
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return path.string();
  const char *other = fmi_major == 2 ? "x86_64-linux" : "linux64";
  const bool has_other = fs::is_directory(fs::path(folder) / "binaries" / other, ec);
  throw Error(
      AIDRL_E_UNSUPPORTED,
      "the FMU has no Linux x86-64 binary: " + relative +
          " is missing (binaries for: " + platforms_of(folder) + ")" +
          (has_other ? std::string("; binaries/") + other + " is the folder of FMI " +
                           (fmi_major == 2 ? "3.0" : "2.0") + ", but modelDescription.xml says fmiVersion " +
                           (fmi_major == 2 ? "2.0" : "3.0") + ": the archive mixes FMI versions"
                     : std::string()) +
          "; export the FMU again with Linux 64-bit binaries (see docs/fmu-plants.md)");
}

FmuBinary::FmuBinary(const std::string &path, int fmi_major, FmuLog &log)
    : path_(path), fmi_major_(fmi_major), log_(log) {
  arm_crash_guard();
  void *handle = nullptr;
  auto open = [&]() noexcept { handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL); };
  if (const int sig = guarded_call(open); sig != 0) {
    death_ = "loading the FMU's binary crashed with " + std::string(signal_description(sig));
    throw Error(AIDRL_E_FATAL, death_ + " ('" + path + "'); the FMU is broken: fix or replace it");
  }
  if (handle == nullptr) {
    const char *why = dlerror();
    throw Error(AIDRL_E_IO, "cannot load the FMU's binary '" + path + "': " + (why != nullptr ? why : "?") +
                                "; it may be built for another platform or need libraries this machine lacks "
                                "(ldd shows which)");
  }
  handle_ = handle;
}

FmuBinary::~FmuBinary() {
  // After a crash the library's own state is suspect; unloading it would
  // run its destructors, so it stays loaded (the process owns it anyway).
  if (handle_ != nullptr && !dead()) dlclose(handle_);
}

void *FmuBinary::find(const char *name) const { return handle_ == nullptr ? nullptr : dlsym(handle_, name); }

void *FmuBinary::require_symbol(const char *name, const char *needed_by) const {
  if (void *p = find(name)) return p;
  std::string hint;
  if (fmi_major_ == 3 && find("fmi2Instantiate") != nullptr)
    hint =
        "; it exports fmi2Instantiate: the binary is an FMI 2.0 one, but modelDescription.xml says "
        "fmiVersion 3.0 (the archive mixes FMI versions)";
  if (fmi_major_ == 2 && find("fmi3InstantiateCoSimulation") != nullptr)
    hint = "; it exports FMI 3.0 functions, but modelDescription.xml says fmiVersion 2.0";
  throw Error(AIDRL_E_UNSUPPORTED, "the FMU's binary '" + path_ + "' does not export " + name + ", which " +
                                       needed_by + " needs" + hint + "; export the FMU again");
}

void FmuBinary::require_alive() const {
  if (dead())
    throw Error(AIDRL_E_FATAL,
                death_ + "; the FMU instance is dead: destroy the plant (fix or replace the FMU)");
}

void FmuBinary::crashed(const char *function, int sig) {
  death_ = std::string(function) + " crashed inside the FMU with " + signal_description(sig) +
           " at t = " + format_number(time_) + " s";
  const std::string said = quoted_fmu_log(log_);
  log_.write(AIDRL_LOG_ERROR, death_ + said);
  throw Error(AIDRL_E_FATAL,
              death_ + said + "; the host caught it, but the FMU instance is dead: fix or replace the FMU");
}

void FmuBinary::on_status(const char *function, int status) {
  const std::string what = std::string(function) + " returned " + status_name(fmi_major_, status) +
                           " at t = " + format_number(time_) + " s";
  const std::string said = quoted_fmu_log(log_);
  if (status == 1) {  // Warning: the call did its work
    log_.write(AIDRL_LOG_WARNING, what + said);
    return;
  }
  if (status == 4 || status > 4) {
    death_ = what + said;
    throw Error(AIDRL_E_FATAL, death_ + "; the FMU cannot go on: fix the model or its inputs");
  }
  needs_new_instance_ = true;
  throw Error(AIDRL_E_INTERNAL,
              what + said + "; the episode cannot go on (a reset instantiates the FMU again)");
}

}  // namespace aidrl::fmu
