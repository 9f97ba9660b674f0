/// @file report.hpp
/// Experiment reports: the run folders of one experiment (found anywhere
/// under some folders, e.g. the shards of a cluster job array) merged into
/// one table per method, the across-seed learning curves, the samples each
/// method needs to reach the prior's level, the control-engineering figures
/// of each method's policy (metrics.hpp) on a tracking run and on the
/// evaluation set, and the files of the report: summary CSV and JSON,
/// gnuplot plots (PNG and SVG) and a markdown page.
///
/// Spreads across seeds are population standard deviations (n), as the
/// evaluation's spreads across episodes are (docs/design-decisions.md).
///
/// Names and units come from the plant (run.json, or the plant of the
/// closed-loop runs); with several outputs every error figure exists per
/// output (paired as metrics.hpp says) and summed over the outputs.
#pragma once

#include <aidrl/core/evaluation.hpp>
#include <aidrl/core/logging.hpp>
#include <aidrl/core/metrics.hpp>
#include <aidrl/core/tracking.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace aidrl {

// ------------------------------------------------------------ plant signals

/// A plant signal as the report labels it.
struct SignalLabel {
  std::string name;
  std::string unit;
};

/// The unit of figures summed over signals: their common unit, "mixed" when
/// they differ, "" when there are none (unknown).
std::string common_unit(const std::vector<SignalLabel> &signals);

// ------------------------------------------------------------ run folders

/// One row of a run's evaluations.csv (one evaluation on the fixed set).
struct EvaluationRow {
  uint64_t steps = 0;        ///< environment steps trained before it
  uint64_t updates = 0;      ///< learner updates before it
  double mean_return = 0.0;  ///< over the evaluation episodes
  double std_return = 0.0;
  double mean_abs_error = 0.0;  ///< mean |e| per step (summed over the outputs), over the episodes
  double std_abs_error = 0.0;
  /// [output], with several outputs (columns mean_abs_error_<output>):
  /// each output's mean |e| per step over the episodes; else empty.
  std::vector<double> output_mean_abs_errors;
};

/// An evaluations.csv: its rows and the outputs its per-output columns name.
struct EvaluationLog {
  std::vector<std::string> output_names;  ///< empty: one output (no per-output columns)
  std::vector<EvaluationRow> rows;
};

/// Reads an evaluations.csv written by the trainer, also one of an older
/// aidrl whose columns carried the unit (mean_abs_error_cm,
/// std_abs_error_cm). Throws DataError naming the file and line of any
/// problem.
EvaluationLog read_evaluation_log(const std::string &path);
/// The rows of read_evaluation_log.
std::vector<EvaluationRow> read_evaluations_csv(const std::string &path);

/// A training run folder (aidrl experiment or plain aidrl train).
struct RunFolder {
  std::string dir;              ///< the folder
  std::string method;           ///< group key: run.json's method, else derived from the folder
  std::string label;            ///< for tables and plots
  uint64_t seed = 0;            ///< training seed
  std::string status;           ///< run.json's: running, finished, interrupted; "" without run.json
  std::string experiment;       ///< run.json's experiment name ("" without run.json)
  std::string experiment_file;  ///< run.json's experiment file ("" without run.json)
  uint64_t total_steps = 0;     ///< the run's target (run.json, else [training] total_steps)
  /// The plant's signals (run.json; older folders: outputs named by the
  /// per-output columns of evaluations.csv, units unknown "").
  std::vector<SignalLabel> outputs, inputs;
  std::vector<EvaluationRow> evaluations;  ///< in file order (increasing steps)
  bool has_final_checkpoint = false;       ///< final.ckpt exists

  std::string manifest_path() const;     ///< dir/manifest.toml
  std::string final_checkpoint() const;  ///< dir/final.ckpt
  /// Finished: final.ckpt exists and run.json (if any) does not say otherwise.
  bool finished() const;
};

/// A baseline folder: a controller without a learner evaluated on the set.
struct BaselineFolder {
  std::string dir;
  std::string id;     ///< baseline.json's name (folder-safe)
  std::string label;  ///< for tables and plots
  std::size_t episodes = 0;
  double mean_return = 0.0, std_return = 0.0;
  double mean_abs_error = 0.0, std_abs_error = 0.0;  ///< mean |e| per step, summed over the outputs

  std::string manifest_path() const;  ///< dir/manifest.toml
};

/// Reads one run folder (evaluations.csv and manifest.toml, run.json if
/// present). Throws DataError.
RunFolder read_run_folder(const std::string &dir);
/// Reads one baseline folder (baseline.json; an older one's
/// mean_abs_error_cm and std_abs_error_cm too). Throws DataError.
BaselineFolder read_baseline_folder(const std::string &dir);

/// Every run and baseline folder under some folders.
struct FoundFolders {
  std::vector<RunFolder> runs;            ///< in the order found (names sorted at each level)
  std::vector<BaselineFolder> baselines;  ///< one per id, in the order found
  std::vector<std::string> warnings;      ///< duplicates skipped, unreadable folders
};

/// Walks each root recursively (names sorted at each level, symbolic links
/// followed once). A folder holding evaluations.csv and manifest.toml is a
/// run folder, one holding baseline.json a baseline folder; neither is
/// descended into. The same (method, seed) found twice keeps the run with
/// more evaluations (a finished one on a tie) and warns; so does a baseline
/// id found twice. Throws IoError if a root does not exist.
FoundFolders find_run_folders(const std::vector<std::string> &roots);

// ------------------------------------------------------------ across seeds

/// The across-seed figures at one evaluation step.
struct CurvePoint {
  uint64_t steps = 0;
  std::size_t seeds = 0;  ///< runs that have an evaluation at this step
  Spread mean_return;     ///< across seeds of each run's mean return
  Spread mean_abs_error;  ///< across seeds of each run's mean |e| per step (summed over the outputs)
  /// [output], when every run at this step has per-output figures: across
  /// seeds of each output's mean |e| per step; else empty.
  std::vector<Spread> output_mean_abs_errors;
};

/// The runs of one method, merged.
struct MethodRuns {
  std::string method;  ///< id
  std::string label;
  std::vector<RunFolder> runs;    ///< sorted by seed
  std::vector<CurvePoint> curve;  ///< sorted by steps
};

/// Groups runs by method; methods follow `order` (ids, e.g. the experiment
/// file's), then the rest in the order first seen.
std::vector<MethodRuns> group_by_method(const std::vector<RunFolder> &runs,
                                        const std::vector<std::string> &order = {});

/// The learning curve across seeds: one point per step at which any run
/// was evaluated.
std::vector<CurvePoint> across_seed_curve(const std::vector<RunFolder> &runs);

/// Samples a method needs to reach a level of mean |e| per step.
struct SamplesToLevel {
  double level = 0.0;   ///< the level (the prior's mean |e| per step, output unit)
  bool strict = false;  ///< below (true) or at or below (false)
  /// First step at which the across-seed mean reaches the level.
  std::optional<uint64_t> of_mean;
  /// Per seed, the first step at which that seed's own evaluation does.
  std::vector<std::pair<uint64_t, std::optional<uint64_t>>> per_seed;
  std::size_t seeds_reached = 0;          ///< seeds with a value
  std::optional<double> mean_over_seeds;  ///< over the seeds that reached it
};

/// The samples to reach level: strict=false asks for "at or below" (a
/// residual learner whose policy starts as the prior is at the level at
/// step 0), strict=true for "below" (the step it first beats the prior).
SamplesToLevel samples_to_level(const MethodRuns &method, double level, bool strict = false);

// ------------------------------------------------------------ closed-loop runs

/// One controller's closed-loop figures: a tracking run and the evaluation
/// set, per output and summed (metrics.hpp).
struct ControllerRuns {
  std::string label;
  std::optional<uint64_t> tracking_seed;  ///< which seed's policy (methods)
  TrackingPlan tracking_plan;             ///< what the tracking run ran
  MultiTrajectory tracking;               ///< the tracking run
  MultiTrajectoryMetrics tracking_metrics;
  /// Evaluation-set figures, one entry per seed (one entry for a baseline).
  std::vector<uint64_t> evaluation_seeds;
  std::vector<MultiEpisodeSetMetrics> evaluation;
  /// The evaluation's mean |e| per step recomputed from these runs, per
  /// entry: equal to the run's last evaluations.csv row (a check that the
  /// report ran the same policy on the same episodes).
  std::vector<double> evaluation_mean_abs_error;
  // What the figures were measured with (from the plant and the task).
  std::vector<MetricOptions> metrics;     ///< [output]: conventions used
  std::vector<InputBounds> input_bounds;  ///< [input]: the plant's input limits
  std::vector<SignalLabel> outputs, inputs;
  std::vector<std::string> notes;  ///< for the report's warnings
};

/// Set points that replace those of the manifests' tracking plans (an
/// experiment file's tracking_setpoints and tracking_steps_each).
struct TrackingOverride {
  std::vector<std::vector<double>> setpoints;  ///< [segment][output]
  int steps_each = 0;
};

/// What the closed-loop runs share.
struct ControllerRunOptions {
  /// Empty: the tracking plan of each controller's manifest ([tracking],
  /// defaults from the plant, tracking.hpp).
  std::optional<TrackingOverride> tracking;
  /// Empty: report_metric_options() for each output's set-point range.
  std::optional<MetricOptions> metrics;
  Logger *logger = nullptr;  ///< nullptr: default_logger()
  const StopFlag *stop = nullptr;
  std::vector<std::string> plugin_dirs;
};

/// One policy to run: a manifest (a run or baseline folder's manifest.toml)
/// and the checkpoint to load its learner from ("" : none, a baseline).
struct PolicySource {
  uint64_t seed = 0;
  std::string manifest;
  std::string checkpoint;
};

/// The closed-loop runs of one controller: the evaluation set with the
/// deterministic policy of every source, and the tracking run with the
/// policy of sources[tracking_index]. Refuses a real-time plant: a report
/// never drives hardware. Throws Error.
ControllerRuns run_controller(const std::string &label, const std::vector<PolicySource> &sources,
                              std::size_t tracking_index, const ControllerRunOptions &options);

/// The metric options of a report for one output: relative figures only for
/// steps of at least 10 % of its set-point range.
MetricOptions report_metric_options(double setpoint_range);

// ------------------------------------------------------------ the report

/// How to make a report.
struct ReportOptions {
  std::vector<std::string> sources;  ///< folders searched for run folders
  std::string out_dir;               ///< "" : sources[0]/report
  std::optional<uint64_t>
      seed;                 ///< the seed whose policy the tracking plot shows (default: each method's first)
  std::string baseline;     ///< the prior level: a baseline's label or id ("" : the first)
  bool plots = true;        ///< render plots with gnuplot
  bool closed_loop = true;  ///< run the policies (tracking plot, metrics)
  std::string gnuplot = "gnuplot";  ///< the program (name on PATH or path)
  Logger *logger = nullptr;
  const StopFlag *stop = nullptr;
  std::vector<std::string> plugin_dirs;
};

/// One method in the report.
struct MethodReport {
  MethodRuns runs;
  CurvePoint final;                              ///< the last evaluation step of the curve
  std::optional<SamplesToLevel> to_prior_level;  ///< at or below (no baseline: empty)
  std::optional<SamplesToLevel> to_beat_prior;   ///< strictly below
  std::optional<ControllerRuns> closed_loop;     ///< empty when no run finished or closed_loop is off
};

/// One baseline in the report.
struct BaselineReport {
  BaselineFolder folder;
  std::optional<ControllerRuns> closed_loop;
};

/// Everything the report shows.
struct ReportData {
  std::string experiment;  ///< name (from run.json), or ""
  std::vector<std::string> sources;
  std::vector<MethodReport> methods;
  std::vector<BaselineReport> baselines;
  std::optional<std::size_t> reference;  ///< index into baselines: the prior level
  /// The tracking run (of the first controller run; every controller runs
  /// the same set points).
  TrackingPlan tracking;
  // From the plant: the closed-loop runs', else the run folders' run.json.
  std::vector<MetricOptions> metrics;  ///< [output]; empty without closed-loop runs
  std::vector<SignalLabel> outputs, inputs;
  std::string output_unit, input_unit;    ///< common_unit() of each: of the summed figures
  std::vector<InputBounds> input_bounds;  ///< [input]: saturation limits
  std::vector<std::string> warnings;
};

/// What make_report wrote.
struct ReportResult {
  ReportData data;
  std::string out_dir;
  std::vector<std::string> files;  ///< every file written, in out_dir
  std::string summary_json;        ///< the text of summary.json
};

/// Finds, merges and runs what the report needs (no files written).
/// Throws Error when no run folder is found.
ReportData collect_report(const ReportOptions &options);

/// The whole report: collect_report, then summary.csv (per method and
/// evaluation step), summary_methods.csv (per method and baseline: final
/// figures, samples to the prior's level, metrics), summary.json, the
/// plots (gnuplot script and data files, PNG and SVG) and report.md.
/// Checks for gnuplot first and fails naming the Debian package gnuplot-nox
/// when plots are asked for and it is missing.
ReportResult make_report(const ReportOptions &options);

/// The path of a program (gnuplot), or "" if it is not found: a name is
/// searched on PATH, a path is checked as given.
std::string find_program(const std::string &name_or_path);

}  // namespace aidrl
