/// @file plugin_host.hpp
/// The one host for driving a plugin through its bare C table: what the
/// plugin tests and `aidrl check` use instead of the core's Session. It is
/// made of the core's own pieces (PluginLibrary's trust checks and
/// descriptor validation, the manifest's schema validation, HostServices)
/// and adds only what a caller inspecting a plugin needs: the statuses and
/// messages of every call as the plugin returned them, the log the plugin
/// wrote, a stop flag the caller raises, and instances destroyed on scope
/// exit.
///
///   aidrl::PluginHost host(path_of_the_so);         // throws PluginError
///   host.set("port", "/dev/pts/3");                  // validated now
///   aidrl::PlantInstance plant = host.create_plant();
///   if (!plant.ok()) FAIL(plant.error());            // create's own message
///   plant.api().reset(plant.get(), seed, nullptr, 0, x, y);
#pragma once

#include <aidrl/core/logging.hpp>
#include <aidrl/core/params.hpp>
#include <aidrl/core/plugin_library.hpp>
#include <aidrl/plugin.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace aidrl {

/// One message a plugin logged.
struct LogLine {
  int32_t level = AIDRL_LOG_INFO;  ///< AIDRL_LOG_*
  std::string text;                ///< as the plugin wrote it
};

/// A Logger that keeps every message (thread-safe), for a caller to read.
class LogRecorder : public Logger {
 public:
  void log(int level, const std::string &source, const std::string &message) override;
  /// Every message so far, in order (a copy: instances may log meanwhile).
  std::vector<LogLine> lines() const;
  /// Every text joined with newlines (for a test's failure output).
  std::string text() const;
  /// Whether some message contains needle.
  bool contains(const std::string &needle) const;
  /// Forgets every message.
  void clear();

 private:
  mutable std::mutex mutex_;
  std::vector<LogLine> lines_;
};

namespace detail {
class InstanceServices;
/// Deletes an InstanceServices (a complete type only in plugin_host.cpp).
struct InstanceServicesDeleter {
  void operator()(InstanceServices *services) const noexcept;
};
using InstanceServicesPtr = std::unique_ptr<InstanceServices, InstanceServicesDeleter>;
/// The aidrl_host an instance was created with.
const aidrl_host *host_of(const InstanceServices &services) noexcept;
}  // namespace detail

/// One plugin instance created by a PluginHost: the outcome of create()
/// (status and message, never thrown) and, on success, the instance, which
/// the destructor destroys with the table's destroy() (only that: a test of
/// a device sees exactly the calls it makes). The PluginHost must outlive it.
template <class Api, class Handle>
class PluginInstance {
 public:
  PluginInstance(const Api &api, detail::InstanceServicesPtr services, aidrl_status status, Handle *handle,
                 std::string error) noexcept
      : api_(&api),
        services_(std::move(services)),
        status_(status),
        handle_(handle),
        error_(std::move(error)) {}
  PluginInstance(PluginInstance &&other) noexcept
      : api_(other.api_),
        services_(std::move(other.services_)),
        status_(other.status_),
        handle_(std::exchange(other.handle_, nullptr)),
        error_(std::move(other.error_)) {}
  PluginInstance &operator=(PluginInstance &&other) noexcept {
    if (this != &other) {
      destroy();
      api_ = other.api_;
      services_ = std::move(other.services_);
      status_ = other.status_;
      handle_ = std::exchange(other.handle_, nullptr);
      error_ = std::move(other.error_);
    }
    return *this;
  }
  PluginInstance(const PluginInstance &) = delete;
  PluginInstance &operator=(const PluginInstance &) = delete;
  ~PluginInstance() { destroy(); }

  /// Whether create() succeeded (and the instance is not destroyed yet).
  bool ok() const noexcept { return handle_ != nullptr; }
  /// What create() returned (AIDRL_E_INTERNAL when it returned success
  /// without an instance).
  aidrl_status status() const noexcept { return status_; }
  /// create()'s message after a failure; "" after success.
  const std::string &error() const noexcept { return error_; }
  /// The instance (nullptr after a failed create or destroy()).
  Handle *get() const noexcept { return handle_; }
  /// The plugin's function table.
  const Api &api() const noexcept { return *api_; }
  /// The host services the instance was created with.
  const aidrl_host *host() const noexcept { return services_ ? detail::host_of(*services_) : nullptr; }
  /// The plugin's last_error() as a string ("" when it returns NULL or no
  /// instance exists).
  std::string last_error() const {
    const char *text = handle_ != nullptr ? api_->last_error(handle_) : nullptr;
    return text != nullptr ? text : "";
  }
  /// Destroys the instance now; later calls do nothing.
  void destroy() noexcept {
    if (Handle *h = std::exchange(handle_, nullptr)) api_->destroy(h);
  }

 private:
  const Api *api_;
  detail::InstanceServicesPtr services_;
  aidrl_status status_;
  Handle *handle_;
  std::string error_;
};

using PlantInstance = PluginInstance<aidrl_plant_api, aidrl_plant>;
using PriorInstance = PluginInstance<aidrl_prior_api, aidrl_prior>;
using LearnerInstance = PluginInstance<aidrl_learner_api, aidrl_learner>;

/// A loaded plugin and the parameter values, log and stop flag its
/// instances get.
///
/// Parameters start at the schema's defaults. set() overrides one with a
/// value as manifest text and validates it as the manifest's section would
/// be (unknown key, type, range, choices), throwing ManifestError at once.
/// Each instance gets a snapshot of the values at its create().
class PluginHost {
 public:
  /// Loads the plugin file at path (trust checks, descriptor validation).
  /// Throws PluginError saying what is wrong.
  explicit PluginHost(const std::string &path);
  /// Loads plugin name from the first of folders holding aidrl_<name>.so;
  /// no other folder (no AIDRL_PLUGIN_PATH, no build tree or install
  /// folder) is searched.
  PluginHost(const std::string &name, const std::vector<std::string> &folders);
  PluginHost(const PluginHost &) = delete;
  PluginHost &operator=(const PluginHost &) = delete;
  ~PluginHost();

  /// The loaded library (path, schema, kind).
  const PluginLibrary &library() const { return *lib_; }
  /// The library, for the core's own wrappers (aidrl::Plant, ...).
  const std::shared_ptr<PluginLibrary> &shared_library() const { return lib_; }
  /// The validated descriptor.
  const aidrl_plugin_descriptor &descriptor() const { return lib_->descriptor(); }
  /// The typed function table; throws PluginError when the plugin is of
  /// another kind.
  const aidrl_plant_api &plant_api() const;
  const aidrl_prior_api &prior_api() const;
  const aidrl_learner_api &learner_api() const;

  /// Overrides parameter name with text as a manifest gives it ("0.5",
  /// "true", "[64, 64]"); a STRING may be given without quotes and a list
  /// without brackets ("64,64"). Throws ManifestError as a manifest would.
  void set(const std::string &name, const std::string &text);
  void set(const std::string &name, const char *text) { set(name, std::string(text)); }
  /// Overrides a REAL, INT or BOOL parameter with a number (validated).
  void set(const std::string &name, double value);
  /// Removes name's value, so that reading it answers AIDRL_E_DISCARD as for
  /// an unset optional parameter (to test a plugin's handling of it).
  void erase(const std::string &name);
  /// The values the next instance gets.
  const ParamSet &params() const { return params_; }

  /// Raises (or clears) the stop flag every instance polls.
  void request_stop(bool on = true) { stop_ = on; }
  /// stop_requested() answers 1 from its n-th call on (n >= 1; 0: never,
  /// unless request_stop()), to stop a long operation part-way.
  void stop_after_polls(int64_t n) { stop_after_polls_ = n; }
  /// How often the plugin called stop_requested(), over all instances.
  int64_t stop_polls() const { return stop_polls_.load(); }

  /// Everything the instances logged.
  LogRecorder &log() { return log_; }
  const LogRecorder &log() const { return log_; }

  /// Creates an instance with the current parameters; never throws for a
  /// failure of create() itself (see PluginInstance::ok()).
  PlantInstance create_plant();
  /// Creates a prior for a plant with info plant (which must outlive it).
  PriorInstance create_prior(const aidrl_plant_info &plant);
  /// Creates a learner with config.
  LearnerInstance create_learner(const aidrl_learner_config &config);

 private:
  friend class detail::InstanceServices;
  detail::InstanceServicesPtr make_services();
  void resolve_overrides();

  std::shared_ptr<PluginLibrary> lib_;
  std::vector<std::pair<std::string, std::string>> overrides_;  // name, TOML value text
  std::vector<std::string> erased_;
  ParamSet params_;
  LogRecorder log_;
  StopFlag stop_{false};
  std::atomic<int64_t> stop_after_polls_{0};
  std::atomic<int64_t> stop_polls_{0};
};

}  // namespace aidrl
