/// @file session.hpp
/// A session is what a manifest describes, built: the plugins loaded and
/// checked, every section validated, the instances created and connected in
/// a closed loop. The CLI commands and the C API all start from one.
#pragma once

#include <aidrl/core/closed_loop.hpp>
#include <aidrl/core/evaluation.hpp>
#include <aidrl/core/logging.hpp>
#include <aidrl/core/manifest.hpp>
#include <aidrl/core/plugin_library.hpp>
#include <aidrl/core/safety.hpp>
#include <aidrl/core/task.hpp>
#include <aidrl/core/tracking.hpp>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace aidrl {

/// The schema of the [training] section.
const Schema &training_schema();
/// The schema of the [tuning] section.
const Schema &tuning_schema();

/// How a session is opened.
struct SessionOptions {
  Logger *logger = nullptr;        ///< nullptr: default_logger()
  const StopFlag *stop = nullptr;  ///< polled by long operations
  /// Extra plugin folders searched before the standard path (--plugin-path).
  std::vector<std::string> plugin_dirs;
  /// Whether the manifest's [plugins] path is searched (after plugin_dirs).
  /// `aidrl report` sets false: a run folder's manifest.toml is not trusted
  /// to choose the code the report runs.
  bool use_manifest_plugin_path = true;
};

/// A manifest, built.
class Session {
 public:
  /// Validates every section, loads the plugins and creates the instances.
  /// Throws ManifestError, PluginError or PluginCallError.
  explicit Session(Manifest manifest, SessionOptions options = {});
  ~Session();

  /// The manifest it was built from.
  const Manifest &manifest() const { return manifest_; }
  /// The plant.
  Plant &plant() { return *plant_; }
  /// The prior, or nullptr.
  Prior *prior() { return prior_.get(); }
  /// The learner, or nullptr.
  Learner *learner() { return learner_.get(); }
  /// The task.
  const Task &task() const { return task_; }
  /// The closed loop of plant, prior and learner.
  ClosedLoop &loop() { return *loop_; }
  /// The tracking run of [tracking] (defaults from the plant and the task).
  const TrackingPlan &tracking() const { return tracking_; }
  /// Replaces the tracking run (an experiment's older [experiment] keys);
  /// the resolved manifest records the new one.
  void set_tracking(TrackingPlan plan);
  /// Resolved [training] values.
  const ParamSet &training() const { return training_; }
  /// Resolved [evaluation] values.
  const ParamSet &evaluation() const { return evaluation_; }
  /// Resolved [tuning] values.
  const ParamSet &tuning() const { return tuning_; }
  /// The safety supervisor (enabled or not).
  SafetySupervisor &safety() { return *safety_; }
  /// A separate simulation plant for tuning the prior ([prior.tuning_plant]),
  /// or nullptr when the manifest names none.
  Plant *tuning_plant() { return tuning_plant_.get(); }
  /// Sets every ensemble parameter of the plant back to its manifest value.
  void restore_nominal_plant();
  /// The resolved values of the prior's section (for writing tuned gains).
  const ParamSet *prior_params() const;
  /// The resolved values of the learner's section (for checkpoint records).
  const ParamSet *learner_params() const;
  /// The training seed.
  uint64_t seed() const { return static_cast<uint64_t>(training_.integer("seed")); }
  /// The logger.
  Logger *logger() const { return logger_; }
  /// The stop flag (may be null).
  const StopFlag *stop_flag() const { return stop_; }

  /// The evaluation episodes: read from [evaluation] episodes, or drawn
  /// from the task when it is empty (on first use). Throws DataError.
  const std::vector<EvalEpisode> &eval_episodes();
  /// Runs the fixed evaluation set with the deterministic policy. On a
  /// real-time plant a stop request ends it before the next sample with
  /// StopRequested; a simulator's evaluation runs to its end.
  EvalResult evaluate();

  /// The manifest with every default made explicit, as TOML text.
  std::string resolved_manifest() const;
  /// The same with some of the prior's values replaced (tuned gains): one
  /// value for a REAL parameter, the whole list for a list parameter.
  std::string resolved_manifest_with_prior(const std::map<std::string, std::vector<double>> &values) const;

 private:
  struct Sections;  // every section validated, nothing created yet (session.cpp)
  Sections validate_sections(const SessionOptions &options);
  void create_instances(const Sections &sections);

  Manifest manifest_;
  Logger *logger_;
  const StopFlag *stop_;
  std::vector<ResolvedSection> resolved_;
  ParamSet training_, evaluation_, tuning_;
  std::unique_ptr<SafetySupervisor> safety_;
  std::unique_ptr<Plant> plant_, tuning_plant_;
  std::unique_ptr<Prior> prior_;
  std::unique_ptr<Learner> learner_;
  Task task_;
  TrackingPlan tracking_;
  std::unique_ptr<ClosedLoop> loop_;
  std::optional<std::vector<EvalEpisode>> eval_episodes_;
};

/// The seed a learner gets from the training seed (independent stream).
uint64_t learner_seed(uint64_t training_seed);

}  // namespace aidrl
