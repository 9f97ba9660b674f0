// `aidrl report` in the core: find the run folders, merge them per method,
// run each controller once more for the tracking plot and the metrics, then
// write the files (report/report_writers.hpp).
#include <aidrl/core/errors.hpp>
#include <aidrl/core/experiment.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/report.hpp>
#include <aidrl/core/units.hpp>

#include "report/report_writers.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace aidrl {

namespace {

// The experiment file the runs name, if it can still be read: it gives the
// methods' and baselines' order and the tracking run's set points.
std::optional<ExperimentSpec> experiment_of(const std::vector<RunFolder> &runs,
                                            std::vector<std::string> &warnings) {
  for (const RunFolder &r : runs) {
    if (r.experiment_file.empty()) continue;
    try {
      return ExperimentSpec::load(r.experiment_file);
    } catch (const Error &e) {
      warnings.push_back("cannot read the experiment file " + r.experiment_file + " named by " + r.dir +
                         " (" + e.what() + "); using file order and the default tracking set points");
      return std::nullopt;
    }
  }
  return std::nullopt;
}

std::string experiment_name(const std::vector<RunFolder> &runs, std::vector<std::string> &warnings) {
  std::string name;
  for (const RunFolder &r : runs) {
    if (r.experiment.empty()) continue;
    if (name.empty()) name = r.experiment;
    if (r.experiment != name) {
      warnings.push_back("the runs come from more than one experiment ('" + name + "', '" + r.experiment +
                         "', ...)");
      break;
    }
  }
  return name;
}

void order_baselines(std::vector<BaselineFolder> &baselines, const std::optional<ExperimentSpec> &spec) {
  if (!spec) return;
  auto rank = [&](const BaselineFolder &b) {
    for (std::size_t i = 0; i < spec->baselines.size(); ++i)
      if (spec->baselines[i].id == b.id) return i;
    return spec->baselines.size();
  };
  std::stable_sort(baselines.begin(), baselines.end(),
                   [&](const BaselineFolder &a, const BaselineFolder &b) { return rank(a) < rank(b); });
}

std::optional<std::size_t> reference_baseline(const std::vector<BaselineReport> &baselines,
                                              const std::string &wanted) {
  if (baselines.empty()) {
    if (!wanted.empty())
      throw Error("--baseline '" + wanted +
                  "': the folders hold no baseline (baselines/<name>/baseline.json)");
    return std::nullopt;
  }
  if (wanted.empty()) return 0;
  std::string known;
  for (std::size_t i = 0; i < baselines.size(); ++i) {
    if (baselines[i].folder.label == wanted || baselines[i].folder.id == wanted) return i;
    known += (known.empty() ? "'" : ", '") + baselines[i].folder.label + "'";
  }
  throw Error("--baseline '" + wanted + "': no such baseline; the folders hold " + known);
}

// Whether two figures that should be the same computation are (up to the
// last bits, which a different build may change).
bool same_figure(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(b)); }

void note_unfinished(const MethodReport &m, std::vector<std::string> &warnings) {
  std::size_t unfinished = 0;
  for (const RunFolder &r : m.runs.runs) unfinished += r.finished() ? 0 : 1;
  if (unfinished > 0)
    warnings.push_back(
        m.runs.label + ": " + std::to_string(unfinished) + " of " + std::to_string(m.runs.runs.size()) +
        " runs are not finished (running or interrupted); their last evaluation counts where it exists");
  if (!m.runs.curve.empty() && m.final.seeds < m.runs.runs.size())
    warnings.push_back(m.runs.label + ": the last evaluation step (" + std::to_string(m.final.steps) +
                       ") has " + std::to_string(m.final.seeds) + " of " +
                       std::to_string(m.runs.runs.size()) + " seeds");
}

// A stop request ends the report: a half-made one would look complete.
void check_stop(const ReportOptions &o) {
  if (o.stop != nullptr && o.stop->load()) throw Error("report stopped on request; nothing written");
}

void run_method_policies(MethodReport &m, const ReportOptions &o, const ControllerRunOptions &ro,
                         std::vector<std::string> &warnings) {
  std::vector<PolicySource> sources;
  std::vector<const RunFolder *> used;
  std::size_t tracking = 0;
  for (const RunFolder &r : m.runs.runs) {
    if (!r.has_final_checkpoint) continue;
    if (o.seed && r.seed == *o.seed) tracking = sources.size();
    sources.push_back({r.seed, r.manifest_path(), r.final_checkpoint()});
    used.push_back(&r);
  }
  if (sources.empty()) {
    warnings.push_back(m.runs.label + ": no run has a final.ckpt yet; no tracking run or metrics for it");
    return;
  }
  if (o.seed && sources[tracking].seed != *o.seed)
    warnings.push_back(m.runs.label + ": seed " + std::to_string(*o.seed) +
                       " has no final.ckpt; the tracking plot shows seed " +
                       std::to_string(sources[tracking].seed));
  try {
    m.closed_loop = run_controller(m.runs.label, sources, tracking, ro);
  } catch (const Error &e) {
    check_stop(o);
    warnings.push_back(m.runs.label + ": closed-loop runs failed: " + e.what());
    return;
  }
  for (const std::string &n : m.closed_loop->notes) warnings.push_back(n);
  for (std::size_t i = 0; i < used.size(); ++i) {
    const double again = m.closed_loop->evaluation_mean_abs_error[i];
    const double logged = used[i]->evaluations.empty() ? again : used[i]->evaluations.back().mean_abs_error;
    const std::string unit = unit_suffix(common_unit(m.closed_loop->outputs));
    if (!same_figure(again, logged))
      warnings.push_back(m.runs.label + " seed " + std::to_string(used[i]->seed) +
                         ": the report's evaluation gives mean |e| " + csv_number(again) + unit +
                         ", the run's last evaluation " + csv_number(logged) + unit +
                         "; the plugins or the build changed since training");
  }
}

void run_baseline_policy(BaselineReport &b, const ReportOptions &o, const ControllerRunOptions &ro,
                         std::vector<std::string> &warnings) {
  try {
    b.closed_loop = run_controller(b.folder.label, {{0, b.folder.manifest_path(), ""}}, 0, ro);
  } catch (const Error &e) {
    check_stop(o);
    warnings.push_back(b.folder.label + ": closed-loop runs failed: " + e.what());
    return;
  }
  for (const std::string &n : b.closed_loop->notes) warnings.push_back(n);
  const double again = b.closed_loop->evaluation_mean_abs_error[0];
  const std::string unit = unit_suffix(common_unit(b.closed_loop->outputs));
  if (!same_figure(again, b.folder.mean_abs_error))
    warnings.push_back(b.folder.label + ": the report's evaluation gives mean |e| " + csv_number(again) +
                       unit + ", baseline.json " + csv_number(b.folder.mean_abs_error) + unit);
}

/// One MethodReport per method, in order, with the samples each needed to
/// reach and to beat the reference baseline's level.
void summarise_methods(std::vector<MethodRuns> grouped, ReportData &data) {
  for (MethodRuns &runs : grouped) {
    MethodReport m;
    m.runs = std::move(runs);
    if (!m.runs.curve.empty()) m.final = m.runs.curve.back();
    if (data.reference) {
      const double level = data.baselines[*data.reference].folder.mean_abs_error;
      m.to_prior_level = samples_to_level(m.runs, level, false);
      m.to_beat_prior = samples_to_level(m.runs, level, true);
    }
    note_unfinished(m, data.warnings);
    data.methods.push_back(std::move(m));
  }
}

/// The plant's names, units and limits: from the first closed-loop run,
/// else (names and units only) from the first run folder's run.json.
void adopt_plant_signals(ReportData &data) {
  auto adopt = [&](const std::optional<ControllerRuns> &c) {
    if (!c || !data.metrics.empty()) return;
    data.metrics = c->metrics;
    data.input_bounds = c->input_bounds;
    data.outputs = c->outputs;
    data.inputs = c->inputs;
    data.tracking = c->tracking_plan;
  };
  for (const BaselineReport &b : data.baselines) adopt(b.closed_loop);
  for (const MethodReport &m : data.methods) adopt(m.closed_loop);
  auto same_plan = [&](const std::optional<ControllerRuns> &c) {
    if (!c || (c->tracking_plan.setpoints == data.tracking.setpoints &&
               c->tracking_plan.steps_each == data.tracking.steps_each))
      return;
    data.warnings.push_back(
        c->label +
        ": its manifest's [tracking] plan differs from the first controller's; the tracking "
        "plot and tables show each controller's own run");
  };
  for (const BaselineReport &b : data.baselines) same_plan(b.closed_loop);
  for (const MethodReport &m : data.methods) same_plan(m.closed_loop);
  for (const MethodReport &m : data.methods)
    for (const RunFolder &r : m.runs.runs)
      if (data.outputs.empty() && !r.outputs.empty()) {
        data.outputs = r.outputs;
        data.inputs = r.inputs;
      }
  data.output_unit = common_unit(data.outputs);
  data.input_unit = common_unit(data.inputs);
}

// The tracking set points an experiment file gives (the old single-output
// [experiment] keys), replacing those of the manifests' plans.
std::optional<TrackingOverride> tracking_override(const std::optional<ExperimentSpec> &spec) {
  if (!spec || spec->tracking_setpoints.empty()) return std::nullopt;
  TrackingOverride o;
  for (double r : spec->tracking_setpoints) o.setpoints.push_back({r});
  o.steps_each = spec->tracking_steps_each;
  return o;
}

}  // namespace

ReportData collect_report(const ReportOptions &o) {
  if (o.sources.empty()) throw Error("report: give at least one folder of run folders");
  ReportData data;
  data.sources = o.sources;
  FoundFolders found = find_run_folders(o.sources);
  data.warnings = found.warnings;
  if (found.runs.empty()) {
    std::string where;
    for (const std::string &s : o.sources) where += (where.empty() ? "" : ", ") + s;
    throw Error(
        "no run folders under " + where +
        " (a run folder holds evaluations.csv and manifest.toml: the --out of aidrl experiment or aidrl train)");
  }
  const std::optional<ExperimentSpec> spec = experiment_of(found.runs, data.warnings);
  data.experiment = experiment_name(found.runs, data.warnings);
  std::vector<std::string> order;
  if (spec)
    for (const ExperimentMethod &m : spec->methods) order.push_back(m.id);
  order_baselines(found.baselines, spec);
  for (BaselineFolder &b : found.baselines) data.baselines.push_back({std::move(b), std::nullopt});
  data.reference = reference_baseline(data.baselines, o.baseline);

  summarise_methods(group_by_method(found.runs, order), data);

  if (o.closed_loop) {
    ControllerRunOptions ro;
    ro.tracking = tracking_override(spec);
    ro.logger = o.logger;
    ro.stop = o.stop;
    ro.plugin_dirs = o.plugin_dirs;
    for (BaselineReport &b : data.baselines) run_baseline_policy(b, o, ro, data.warnings);
    for (MethodReport &m : data.methods) run_method_policies(m, o, ro, data.warnings);
    check_stop(o);
  }
  adopt_plant_signals(data);
  return data;
}

std::string find_program(const std::string &name) {
  if (name.empty()) return "";
  if (name.find('/') != std::string::npos) return ::access(name.c_str(), X_OK) == 0 ? name : "";
  const char *path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    std::size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const std::string dir = dirs.substr(start, end - start);
    const std::string candidate = (fs::path(dir.empty() ? "." : dir) / name).string();
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return "";
}

ReportResult make_report(const ReportOptions &o) {
  // Before any work: a missing gnuplot should not cost the user a minute.
  std::string gnuplot;
  if (o.plots) {
    gnuplot = find_program(o.gnuplot);
    if (gnuplot.empty())
      throw Error("gnuplot ('" + o.gnuplot +
                  "') is not installed or not on PATH; the report renders its plots with it. "
                  "Install the Debian package gnuplot-nox (apt-get install gnuplot-nox), or pass --no-plots");
  }
  ReportResult result;
  result.data = collect_report(o);
  result.out_dir = o.out_dir.empty() ? (fs::path(o.sources.front()) / "report").string() : o.out_dir;
  make_dirs(result.out_dir);
  for (const std::string &f : report_detail::write_summary_csvs(result.data, result.out_dir))
    result.files.push_back(f);
  std::vector<std::string> plots;
  if (o.plots) {
    for (const std::string &f : report_detail::write_plots(result.data, result.out_dir, gnuplot))
      result.files.push_back(f);
    plots = report_detail::plot_names(result.data);
  }
  result.files.push_back(report_detail::write_markdown(result.data, result.out_dir, plots));
  result.files.push_back("summary.json");
  nlohmann::json j = report_detail::summary_json(result.data);
  j["out"] = result.out_dir;
  j["files"] = result.files;
  result.summary_json = j.dump(2) + "\n";
  write_file_atomic((fs::path(result.out_dir) / "summary.json").string(), result.summary_json);
  return result;
}

}  // namespace aidrl
