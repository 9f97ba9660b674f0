/// @file components.hpp
/// RAII C++ wrappers over the plugin tables: one class per kind. They own
/// the instance and the host services it was created with, turn error
/// statuses into PluginCallError with the plugin's message, and enforce the
/// legal call order so that plugins never see a wrong one.
#pragma once

#include <aidrl/core/logging.hpp>
#include <aidrl/core/params.hpp>
#include <aidrl/core/plugin_library.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace aidrl {

/// The host services of one instance: its resolved parameters, the logger
/// and the stop flag, behind an aidrl_host the plugin keeps a pointer to.
class HostServices {
 public:
  /// Services for an instance called source (for log lines).
  HostServices(std::string source, ParamSet params, Logger *logger, const StopFlag *stop);
  HostServices(const HostServices &) = delete;
  HostServices &operator=(const HostServices &) = delete;
  /// The struct handed to the plugin (stable address).
  const aidrl_host *host() const { return &host_; }
  /// The parameter values.
  const ParamSet &params() const { return params_; }
  /// The logger.
  Logger *logger() const { return logger_; }
  /// The instance name used in log lines.
  const std::string &source() const { return source_; }

 private:
  static void log_cb(void *ctx, int32_t level, const char *message);
  static aidrl_status real_cb(void *ctx, const char *name, double *value);
  static aidrl_status text_cb(void *ctx, const char *name, char *buf, uint32_t cap, uint32_t *needed);
  static aidrl_status list_cb(void *ctx, const char *name, double *values, uint32_t cap, uint32_t *count);
  static int64_t clock_cb(void *ctx);
  static int32_t stop_cb(void *ctx);

  std::string source_;
  ParamSet params_;
  Logger *logger_;
  const StopFlag *stop_;
  aidrl_host host_{};
};

namespace detail {

/// Closes an instance of each kind: a plant is put into its safe state
/// (safe_stop, when it has one; a failure is logged) and then destroyed;
/// a prior or a learner is destroyed. Never throws.
void close_instance(const aidrl_plant_api &api, const HostServices &services, aidrl_plant *instance) noexcept;
void close_instance(const aidrl_prior_api &api, const HostServices &services, aidrl_prior *instance) noexcept;
void close_instance(const aidrl_learner_api &api, const HostServices &services,
                    aidrl_learner *instance) noexcept;

/// Owns one plugin instance from the moment create() returns, so that a
/// constructor that throws afterwards (a bad info(), an allocation) neither
/// leaks the instance nor leaves a device driven: close_instance() runs
/// exactly once, on every path. Declared after the HostServices it uses,
/// so it is destroyed before them.
template <class Api, class Instance>
class InstanceOwner {
 public:
  InstanceOwner(const Api *api, const HostServices *services) noexcept : api_(api), services_(services) {}
  ~InstanceOwner() { close(); }
  InstanceOwner(const InstanceOwner &) = delete;
  InstanceOwner &operator=(const InstanceOwner &) = delete;

  /// Takes ownership of what create() returned (adopting cannot fail).
  void adopt(Instance *instance) noexcept {
    close();
    instance_ = instance;
  }
  /// The instance (nullptr before adopt()).
  Instance *get() const noexcept { return instance_; }
  /// Closes the instance now; later calls do nothing.
  void close() noexcept {
    if (Instance *p = std::exchange(instance_, nullptr)) close_instance(*api_, *services_, p);
  }

 private:
  const Api *api_;
  const HostServices *services_;
  Instance *instance_ = nullptr;
};

}  // namespace detail

/// A copy of aidrl_plant_info in C++ containers.
struct PlantInfo {
  bool simulator = false;  ///< can be reset to a given state
  bool realtime = false;   ///< a wall-clock device
  uint32_t n_state = 0, n_output = 0, n_input = 0;
  double sample_time_s = 0.0;
  std::vector<double> input_min, input_max, input_safe;
  std::vector<double> state_min, state_max, output_min, output_max;
  /// The nominal start state of a simulator (n_state): the plant's declared
  /// info.state_start (ABI 1.1), else the middle of each nominal state range.
  std::vector<double> state_start;
  bool state_start_declared = false;  ///< the plant declared state_start (else: the middle)
  std::vector<std::string> state_names, state_units, output_names, output_units, input_names, input_units;
  const aidrl_plant_info *raw = nullptr;  ///< the plugin's own struct
};

/// A plant instance.
class Plant {
 public:
  /// Creates the instance; throws PluginCallError with the plugin's message.
  Plant(std::shared_ptr<PluginLibrary> lib, ParamSet params, Logger *logger, const StopFlag *stop);
  /// Calls the plugin's safe_stop() once, then destroys the instance.
  ~Plant() = default;
  Plant(const Plant &) = delete;
  Plant &operator=(const Plant &) = delete;

  /// Sizes and ranges.
  const PlantInfo &info() const { return info_; }
  /// The plugin.
  const PluginLibrary &library() const { return *lib_; }
  /// Starts an episode from x0 (nullptr: random for a simulator, measured
  /// for a device); writes the state and output started from.
  void reset(uint64_t seed, const double *x0, double *x, double *y);
  /// One sample period with input u; writes x, y and the applied input.
  void step(const double *u, double *x, double *y, double *u_applied);
  /// Leaves a device at its safe input; never throws.
  void safe_stop() noexcept;
  /// Changes a parameter flagged VARIES (model ensembles); throws if the
  /// plugin does not support it.
  void set_param(const std::string &name, double value);
  /// Whether the plugin lets the host vary name between episodes.
  bool can_vary(const std::string &name) const;

 private:
  [[noreturn]] void fail(const char *call, aidrl_status s) const;
  std::shared_ptr<PluginLibrary> lib_;
  const aidrl_plant_api *api_;
  std::unique_ptr<HostServices> services_;
  detail::InstanceOwner<aidrl_plant_api, aidrl_plant> inst_;  // after services_: closed before them
  PlantInfo info_;
  bool started_ = false;
};

/// A prior controller instance.
class Prior {
 public:
  /// Creates the instance for a plant; throws PluginCallError.
  Prior(std::shared_ptr<PluginLibrary> lib, ParamSet params, const PlantInfo &plant, Logger *logger,
        const StopFlag *stop);
  ~Prior() = default;
  Prior(const Prior &) = delete;
  Prior &operator=(const Prior &) = delete;

  /// The plugin.
  const PluginLibrary &library() const { return *lib_; }
  /// Clears the controller's state for a new episode.
  void reset();
  /// u (n_input) from x (n_state), y (n_output), r (n_output).
  void compute(const double *x, const double *y, const double *r, double *u);
  /// Whether the plugin implements tune().
  bool can_tune() const { return api_->tune != nullptr; }
  /// Tunes on the lent simulation plant.
  void tune(const aidrl_tuning_plant &plant);
  /// Reads a REAL parameter's current value; throws if unsupported.
  double get_param(const std::string &name);
  /// Whether the plugin can describe its law for export: its table has
  /// ABI 1.2's describe_law and it is set.
  bool can_describe_law() const;
  /// Fills law (the host's struct; struct_size is set here) with the law
  /// in use; throws PluginCallError (AIDRL_E_UNSUPPORTED when the plugin
  /// cannot describe it).
  void describe_law(aidrl_prior_law &law);

 private:
  [[noreturn]] void fail(const char *call, aidrl_status s) const;
  std::shared_ptr<PluginLibrary> lib_;
  const aidrl_prior_api *api_;
  std::unique_ptr<HostServices> services_;
  detail::InstanceOwner<aidrl_prior_api, aidrl_prior> inst_;
  uint32_t nx_, ny_, nu_;
};

/// Statistics of one learner update, by name.
struct LearnerStats {
  std::vector<std::string> names;  ///< the same after every update
  std::vector<double> values;      ///< one per name
};

/// A learner instance.
class Learner {
 public:
  /// Creates the instance; throws PluginCallError.
  Learner(std::shared_ptr<PluginLibrary> lib, ParamSet params, const aidrl_learner_config &config,
          Logger *logger, const StopFlag *stop);
  ~Learner() = default;
  Learner(const Learner &) = delete;
  Learner &operator=(const Learner &) = delete;

  /// The plugin.
  const PluginLibrary &library() const { return *lib_; }
  /// Action (n_action) for obs (n_obs); explore samples and records.
  void act(const double *obs, bool explore, double *action);
  /// Completes the recorded transition.
  void observe(double reward, const double *next_obs, bool terminated, bool truncated);
  /// Learns from the transitions since the last update.
  LearnerStats update();
  /// The complete state as a blob.
  std::vector<uint8_t> save() const;
  /// Replaces the state with a blob from save().
  void load(const std::vector<uint8_t> &blob);
  /// Whether the plugin can describe its deterministic policy for export:
  /// its table has ABI 1.2's describe_policy and it is set.
  bool can_describe_policy() const;
  /// Fills policy (the host's struct; struct_size is set here) with the
  /// current deterministic policy; throws PluginCallError. The arrays it
  /// points to stay valid until the next call on the learner.
  void describe_policy(aidrl_policy_network &policy);
  /// Observation and action lengths.
  uint32_t n_obs() const { return n_obs_; }
  uint32_t n_action() const { return n_action_; }

 private:
  [[noreturn]] void fail(const char *call, aidrl_status s) const;
  std::shared_ptr<PluginLibrary> lib_;
  const aidrl_learner_api *api_;
  std::unique_ptr<HostServices> services_;
  detail::InstanceOwner<aidrl_learner_api, aidrl_learner> inst_;
  uint32_t n_obs_, n_action_;
  bool pending_ = false;  // an exploring act() waits for its observe()
};

}  // namespace aidrl
