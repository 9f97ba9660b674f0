/**
 * @file fmu_binary.hpp
 * An FMU's shared library, loaded from the cache: the platform folder's
 * binary found (or a message that says which platforms the FMU has), its
 * symbols looked up by name, and every call into it made under the crash
 * guard with its status checked (FMI 2 and 3 share the numbering OK,
 * Warning, Discard, Error, Fatal).
 */
#ifndef AIDRL_FMU_FMU_BINARY_HPP
#define AIDRL_FMU_FMU_BINARY_HPP

#include "crash_guard.hpp"
#include "fmu_log.hpp"

#include <string>

namespace aidrl::fmu {

/** The path of the FMU's binary for this platform: folder/binaries/
 *  <platform>/<model_identifier>.so, platform "linux64" for FMI 2 and
 *  "x86_64-linux" for FMI 3. Throws aidrl::sdk::Error naming the
 *  platforms the FMU does have when it is missing. */
std::string platform_binary(const std::string &folder, int fmi_major, const std::string &model_identifier);

/** A loaded FMU binary. Not copyable. */
class FmuBinary {
 public:
  /** dlopen()s path (absolute, in the cache) with RTLD_NOW | RTLD_LOCAL;
   *  fmi_major (2 or 3) only words the messages. */
  FmuBinary(const std::string &path, int fmi_major, FmuLog &log);
  /** dlclose()s the library unless a call into it crashed. */
  ~FmuBinary();
  FmuBinary(const FmuBinary &) = delete;
  FmuBinary &operator=(const FmuBinary &) = delete;

  /** The function called name, or NULL. */
  void *find(const char *name) const;
  /** The function called name, cast to T*; throws when missing, naming it
   *  and what needs it (e.g. "FMI 2.0 co-simulation"). */
  template <class T>
  T *require(const char *name, const char *needed_by) const {
    return reinterpret_cast<T *>(require_symbol(name, needed_by));
  }

  /** Sets the simulation time the messages report. */
  void at_time(double t) { time_ = t; }

  /** Calls f() (a thin call into the FMU returning its status as an enum
   *  of FMI 2 or 3) under the crash guard. A warning is logged; Discard,
   *  Error and Fatal throw aidrl::sdk::Error with function's name, the time
   *  and the FMU's last message; a crash throws AIDRL_E_FATAL and leaves
   *  the binary dead. */
  template <class F>
  void call(const char *function, F &&f) {
    require_alive();
    int status = 0;
    auto body = [&]() noexcept { status = static_cast<int>(f()); };
    const int sig = guarded_call(body);
    if (sig != 0) crashed(function, sig);
    if (status != 0) on_status(function, status);
  }

  /** Calls f() (returning nothing, or a value the caller checks itself)
   *  under the crash guard; a crash throws as for call(). */
  template <class F>
  void call_unchecked(const char *function, F &&f) {
    require_alive();
    auto body = [&]() noexcept { f(); };
    const int sig = guarded_call(body);
    if (sig != 0) crashed(function, sig);
  }

  /** Whether a call crashed or returned Fatal: nothing may be called again. */
  bool dead() const { return !death_.empty(); }
  /** Whether a call returned Error or Discard: the instance should be
   *  freed and instantiated again before the next episode. */
  bool needs_new_instance() const { return needs_new_instance_; }
  void instance_renewed() { needs_new_instance_ = false; }
  /** The log the FMU's messages go to. */
  FmuLog &log() { return log_; }
  const std::string &path() const { return path_; }
  /** Throws the error of a dead binary (AIDRL_E_FATAL). */
  void require_alive() const;

 private:
  void *require_symbol(const char *name, const char *needed_by) const;
  [[noreturn]] void crashed(const char *function, int sig);
  void on_status(const char *function, int status);

  std::string path_;
  int fmi_major_;
  FmuLog &log_;
  void *handle_ = nullptr;
  double time_ = 0.0;
  std::string death_;
  bool needs_new_instance_ = false;
};

}  // namespace aidrl::fmu

#endif  // AIDRL_FMU_FMU_BINARY_HPP
