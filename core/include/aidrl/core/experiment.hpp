/// @file experiment.hpp
/// An experiment: several methods (manifests, or grids over manifest keys)
/// times several seeds, each (method, seed) an independent, deterministic
/// unit trained into its own run folder. Units run in parallel on a pool of
/// threads (each run single-threaded), skip when finished, resume when
/// interrupted, and can be split into shards for a cluster job array.
#pragma once

#include <aidrl/core/logging.hpp>
#include <aidrl/core/tracking.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace aidrl {

/// One method of an experiment: a manifest with overrides.
struct ExperimentMethod {
  std::string id;        ///< folder-safe, unique: "ResidualPPO" or "ResidualPPO__log_std_init=-1"
  std::string label;     ///< for plots and tables: "ResidualPPO (log_std_init=-1)"
  std::string manifest;  ///< absolute path of the method's manifest
  std::vector<std::pair<std::string, std::string>> overrides;  ///< "section.key" -> TOML value text
};

/// A prior (or any controller without a learner) shown as a reference level.
struct ExperimentBaseline {
  std::string id;        ///< folder-safe name
  std::string label;     ///< for plots
  std::string manifest;  ///< absolute path
};

/// A parsed experiment file.
struct ExperimentSpec {
  std::string path;                           ///< the file
  std::string name;                           ///< [experiment] name
  std::vector<uint64_t> seeds;                ///< default 1..10
  uint64_t total_steps = 50000;               ///< per run
  uint64_t eval_every = 5000;                 ///< evaluation schedule
  std::vector<ExperimentMethod> methods;      ///< grids expanded
  std::vector<ExperimentBaseline> baselines;  ///< reference levels
  /// The older form of the tracking run, for plants with one output:
  /// [experiment] tracking_setpoints and tracking_steps_each replace the set
  /// points and the samples each of every method's and baseline's
  /// [tracking] (experiment_tracking_plan). Empty and 0: not given; the
  /// manifests' [tracking] decide.
  std::vector<double> tracking_setpoints;
  int tracking_steps_each = 0;
  int tracking_setpoints_line = 0, tracking_steps_each_line = 0;  ///< in the file, for messages

  /// Parses and validates the file (methods' manifests must exist). Throws
  /// ManifestError naming file, line and key.
  static ExperimentSpec load(const std::string &path);
};

/// The tracking run of a method or baseline of spec: manifest_plan (its
/// manifest's [tracking], Session::tracking()) with the older [experiment]
/// keys applied when given. Throws ManifestError naming the experiment
/// file, line and key when they do not fit the plant (several outputs, a
/// set point outside the admissible range).
TrackingPlan experiment_tracking_plan(const ExperimentSpec &spec, const TrackingPlan &manifest_plan,
                                      const PlantInfo &plant);

/// One (method, seed) unit.
struct ExperimentUnit {
  const ExperimentMethod *method = nullptr;
  uint64_t seed = 0;
  std::string dir;  ///< run folder
};

/// The units of spec in a fixed order (methods in file order, then seeds),
/// restricted to shard `index` of `count` (unit k belongs to shard k % count).
std::vector<ExperimentUnit> experiment_units(const ExperimentSpec &spec, const std::string &out_dir,
                                             unsigned shard_index = 0, unsigned shard_count = 1);

/// Progress of the whole experiment, for one display.
struct ExperimentProgress {
  std::size_t units = 0, finished = 0, skipped = 0, failed = 0, running = 0;
  uint64_t steps = 0, total_steps = 0;
  double elapsed_s = 0;
};

/// How to run an experiment.
struct ExperimentOptions {
  std::string out_dir;       ///< where run folders go
  unsigned jobs = 0;         ///< threads (0: the machine's cores)
  unsigned shard_index = 0;  ///< this shard
  unsigned shard_count = 1;  ///< of this many
  Logger *logger = nullptr;  ///< nullptr: default_logger()
  const StopFlag *stop = nullptr;
  /// Called about twice a second from the calling thread.
  std::function<void(const ExperimentProgress &)> on_progress;
};

/// What happened.
struct ExperimentOutcome {
  ExperimentProgress progress;
  std::vector<std::string> failures;  ///< "run dir: message"
  bool stopped = false;
};

/// Runs (or resumes) every unit of this shard and the baselines.
ExperimentOutcome run_experiment(const ExperimentSpec &spec, const ExperimentOptions &options);

/// A folder-safe form of text.
std::string folder_safe(const std::string &text);

}  // namespace aidrl
