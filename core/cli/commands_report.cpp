// `aidrl report`: merges the run folders under some folders (the shards of
// a job array, or several experiments' outputs) into one report: summary
// CSV and JSON, gnuplot plots, report.md.
#include "arguments.hpp"
#include "cli.hpp"
#include "output.hpp"

#include <aidrl/core/report.hpp>

#include <climits>
#include <cstdio>

namespace aidrl::cli {

namespace {

struct ReportCliOptions {
  std::vector<std::string> sources;
  std::string out;
  long long seed = -1;
  std::string baseline;
  std::vector<std::string> plugin_dirs;
  bool no_plots = false;
  bool no_closed_loop = false;
  bool json = false;
  int verbose = 0;
};

std::string samples_text(const std::optional<SamplesToLevel> &s) {
  if (!s) return "no baseline";
  std::string t = s->of_mean ? std::to_string(*s->of_mean) + " samples" : "not reached";
  char per_seed[96];
  std::snprintf(per_seed, sizeof per_seed, " (per seed: %zu of %zu", s->seeds_reached, s->per_seed.size());
  t += per_seed;
  if (s->mean_over_seeds) {
    std::snprintf(per_seed, sizeof per_seed, ", mean %.0f", *s->mean_over_seeds);
    t += per_seed;
  }
  return t + ")";
}

// "; per output: h1 0.1 <unit> (std 0.01), h2 ..." when every run had
// per-output figures and there are several outputs; "" otherwise.
std::string per_output_text(const CurvePoint &final, const std::vector<SignalLabel> &outputs) {
  if (outputs.size() < 2 || final.output_mean_abs_errors.size() != outputs.size()) return std::string();
  std::string t = "; per output:";
  char mean[32], spread[48];
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    std::snprintf(mean, sizeof mean, "%.6f", final.output_mean_abs_errors[i].mean);
    std::snprintf(spread, sizeof spread, " (std %.6f)", final.output_mean_abs_errors[i].std);
    t += (i == 0 ? " " : ", ") + outputs[i].name + " " + mean + unit_suffix(outputs[i].unit) + spread;
  }
  return t;
}

void print_method(const MethodReport &m, const ReportData &d, const std::string &unit) {
  std::printf(
      "  %s: after %llu samples (%zu seeds): mean return %.4f (std %.4f), mean |e| %.6f%s per step (std %.6f) "
      "across seeds%s\n",
      m.runs.label.c_str(), static_cast<unsigned long long>(m.final.steps), m.final.seeds,
      m.final.mean_return.mean, m.final.mean_return.std, m.final.mean_abs_error.mean, unit.c_str(),
      m.final.mean_abs_error.std, per_output_text(m.final, d.outputs).c_str());
  if (d.reference)
    std::printf("    reaches the prior's level: %s; beats it: %s\n", samples_text(m.to_prior_level).c_str(),
                samples_text(m.to_beat_prior).c_str());
}

void print_text(const ReportResult &r) {
  const ReportData &d = r.data;
  // The summed figures' unit, from the plant (run.json or the closed-loop runs).
  const std::string unit = unit_suffix(d.output_unit);
  std::size_t runs = 0;
  for (const MethodReport &m : d.methods) runs += m.runs.runs.size();
  std::printf("%s%zu runs of %zu method(s)", d.experiment.empty() ? "" : (d.experiment + ": ").c_str(), runs,
              d.methods.size());
  if (d.reference) {
    const BaselineFolder &b = d.baselines[*d.reference].folder;
    std::printf("; prior level (%s): mean |e| %.6f%s per step, mean return %.4f", b.label.c_str(),
                b.mean_abs_error, unit.c_str(), b.mean_return);
  }
  std::printf("\n");
  for (const MethodReport &m : d.methods) print_method(m, d, unit);
  std::printf("report: %s/report.md (%zu files)\n", r.out_dir.c_str(), r.files.size());
}

void run(const ReportCliOptions &o) {
  install_stop_handlers();  // before the closed-loop runs open their plants
  apply_verbosity(o.verbose);
  ReportOptions ro;
  ro.sources = o.sources;
  ro.out_dir = o.out;
  if (o.seed >= 0) ro.seed = static_cast<uint64_t>(o.seed);
  ro.baseline = o.baseline;
  ro.plots = !o.no_plots;
  ro.closed_loop = !o.no_closed_loop;
  ro.stop = &stop_flag();
  ro.plugin_dirs = o.plugin_dirs;
  const ReportResult r = make_report(ro);
  for (const std::string &w : r.data.warnings) std::fprintf(stderr, "aidrl: warning: %s\n", w.c_str());
  if (o.json)
    print_json(nlohmann::json::parse(r.summary_json));
  else
    print_text(r);
}

}  // namespace

void add_report_command(CLI::App &app) {
  auto o = std::make_shared<ReportCliOptions>();
  CLI::App *cmd = app.add_subcommand(
      "report",
      "Merge the run folders under DIR... into one report: learning curves across seeds, samples to the "
      "prior's level, tracking plot, control metrics (summary CSV/JSON, gnuplot plots, report.md)");
  cmd->add_option("dirs", o->sources,
                  "Folders holding run folders, searched recursively (e.g. the shards of a job array)")
      ->required()
      ->check(input_folder());
  cmd->add_option("--out", o->out, "Report folder (default: the first DIR/report)");
  cmd->add_option("--seed", o->seed,
                  "Seed whose policy the tracking plot shows (default: each method's first)")
      ->check(whole_number(0, LLONG_MAX, "NONNEGATIVE"));
  cmd->add_option("--baseline", o->baseline,
                  "Baseline that sets the prior's level (label or id; default: the first)");
  cmd->add_option("--plugin-path", o->plugin_dirs, "Extra folder to search for plugins first, repeatable");
  cmd->add_flag("--no-plots", o->no_plots, "Write no plots (no gnuplot needed)");
  cmd->add_flag("--no-closed-loop", o->no_closed_loop,
                "Only read the logs: no tracking run, no control metrics (no plugins needed)");
  cmd->add_flag("--json", o->json, "Print one JSON object (summary.json) instead of text");
  add_verbose_flag(*cmd, o->verbose);
  cmd->callback([o] { run(*o); });
}

}  // namespace aidrl::cli
