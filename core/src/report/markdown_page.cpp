// report.md: the report for people. The tables of summary_methods.csv and
// tracking_segments.csv, the plots, and what each figure means.
#include <aidrl/core/io.hpp>

#include "report_writers.hpp"

#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;

namespace aidrl::report_detail {

namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}
std::string fixed(const std::optional<double> &v, int digits) { return v ? fixed(*v, digits) : "–"; }
std::string pm(double mean, double std, int digits) {
  return fixed(mean, digits) + " ± " + fixed(std, digits);
}

// 50000 -> "50,000"
std::string samples(uint64_t n) {
  std::string s = std::to_string(n);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<std::size_t>(i), ",");
  return s;
}

// A table cell's text: '|' would end the cell.
std::string cell(const std::string &text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string row(const std::vector<std::string> &cells) {
  std::string s = "|";
  for (const std::string &c : cells) s += " " + c + " |";
  return s + "\n";
}
std::string header(const std::vector<std::string> &cells) {
  std::string s = row(cells) + "|";
  for (std::size_t i = 0; i < cells.size(); ++i) s += i == 0 ? "---|" : "---:|";
  return s + "\n";
}

std::string samples_cell(const std::optional<SamplesToLevel> &s) {
  if (!s) return "–";
  std::string text = s->of_mean ? samples(*s->of_mean) : "not reached";
  text += "; per seed: ";
  if (s->mean_over_seeds)
    text += "mean " + samples(static_cast<uint64_t>(*s->mean_over_seeds + 0.5)) + " over ";
  text += std::to_string(s->seeds_reached) + " of " + std::to_string(s->per_seed.size()) + " seeds";
  return text;
}

// Controllers with closed-loop runs, baselines first.
std::vector<std::pair<std::string, const ControllerRuns *>> controllers(const ReportData &d) {
  std::vector<std::pair<std::string, const ControllerRuns *>> out;
  for (const BaselineReport &b : d.baselines)
    if (b.closed_loop) out.emplace_back(b.folder.label + " (baseline)", &*b.closed_loop);
  for (const MethodReport &m : d.methods)
    if (m.closed_loop) {
      const auto &seed = m.closed_loop->tracking_seed;
      out.emplace_back(m.runs.label + (seed ? ", seed " + std::to_string(*seed) : ""), &*m.closed_loop);
    }
  return out;
}

std::string final_table(const ReportData &d) {
  const std::string u = d.output_unit;
  std::string s =
      header({"Controller", "Seeds", "Samples", "Mean return", "Mean \\|e\\| per step (" + u + ")",
              "Samples to reach the prior's level", "Samples to beat the prior"});
  for (const MethodReport &m : d.methods)
    s += row({cell(m.runs.label), std::to_string(m.final.seeds) + " of " + std::to_string(m.runs.runs.size()),
              samples(m.final.steps), pm(m.final.mean_return.mean, m.final.mean_return.std, 2),
              pm(m.final.mean_abs_error_cm.mean, m.final.mean_abs_error_cm.std, 4),
              samples_cell(m.to_prior_level), samples_cell(m.to_beat_prior)});
  for (const BaselineReport &b : d.baselines)
    s += row({cell(b.folder.label) + " (baseline)", "–", "–",
              pm(b.folder.mean_return, b.folder.std_return, 2) + " ¹",
              pm(b.folder.mean_abs_error_cm, b.folder.std_abs_error_cm, 4) + " ¹", "–", "–"});
  return s;
}

std::string tracking_table(const ReportData &d) {
  const std::string u = d.output_unit, v = d.input_unit;
  std::string s =
      header({"Controller", "IAE (" + u + "·s)", "Mean \\|e\\| (" + u + ")", "Overshoot mean / max (%)",
              "Settling time mean / max (s)", "Steps settled", "Steady-state error (" + u + ")",
              "Input TV (" + v + ")", "Time at saturation (s)"});
  for (const auto &[label, c] : controllers(d)) {
    const TrajectoryMetrics &t = c->tracking_metrics;
    s += row({cell(label), fixed(t.iae, 1), fixed(t.mean_abs_error, 4),
              fixed(t.overshoot_pct_mean, 1) + " / " + fixed(t.overshoot_pct_max, 1),
              fixed(t.settling_time_s_mean, 0) + " / " + fixed(t.settling_time_s_max, 0),
              std::to_string(t.segments_settled) + " of " + std::to_string(t.segments_rated),
              fixed(t.steady_state_error_mean, 4), fixed(t.input_total_variation, 2),
              fixed(t.saturation_time_s, 0) + " (" + fixed(100.0 * t.saturation_fraction, 1) + " %)"});
  }
  return s;
}

std::string segment_table(const ReportData &d) {
  const auto cs = controllers(d);
  if (cs.empty()) return "";
  std::vector<std::string> head{"Step", "Set point (" + d.output_unit + ")"};
  for (const auto &[label, c] : cs)
    head.push_back(cell(label) + ": overshoot (%), settling (s), steady-state error (" + d.output_unit + ")");
  std::string s = header(head);
  const std::size_t n = cs.front().second->tracking_metrics.segments.size();
  for (std::size_t i = 0; i < n; ++i) {
    const SegmentMetrics &first = cs.front().second->tracking_metrics.segments[i];
    std::vector<std::string> r{std::to_string(i + 1) + " at " + fixed(first.start_time_s, 0) + " s",
                               fixed(first.setpoint, 2) + " (step " + fixed(first.step_size, 2) + ")"};
    for (const auto &[label, c] : cs) {
      const auto &segs = c->tracking_metrics.segments;
      if (i >= segs.size()) {
        r.push_back("–");
        continue;
      }
      const SegmentMetrics &g = segs[i];
      r.push_back(fixed(g.overshoot_pct, 1) + ", " +
                  (g.settling_time_s ? fixed(*g.settling_time_s, 0) : "not settled") + ", " +
                  fixed(g.steady_state_error, 4));
    }
    s += row(r);
  }
  return s;
}

// mean ± std across seeds of one evaluation-set figure.
template <class Get>
std::string across(const ControllerRuns &c, Get get, int digits, double scale = 1.0) {
  std::vector<double> values;
  for (const EpisodeSetMetrics &m : c.evaluation)
    if (std::optional<double> v = get(m)) values.push_back(scale * *v);
  if (values.empty()) return "–";
  const Spread s = spread_of(values);
  return values.size() == 1 ? fixed(s.mean, digits) : pm(s.mean, s.std, digits);
}

std::string evaluation_table(const ReportData &d) {
  const std::string u = d.output_unit, v = d.input_unit;
  std::string s =
      header({"Controller", "Seeds", "IAE (" + u + "·s)", "Overshoot (%)", "Settling time (s)", "Settled (%)",
              "Steady-state error (" + u + ")", "Input TV (" + v + ")", "Time at saturation (s)"});
  auto add = [&](const std::string &label, const ControllerRuns &c) {
    using M = EpisodeSetMetrics;
    s += row({cell(label), std::to_string(c.evaluation.size()),
              across(
                  c, [](const M &m) { return std::optional<double>(m.iae); }, 1),
              across(
                  c, [](const M &m) { return m.overshoot_pct_mean; }, 1),
              across(
                  c, [](const M &m) { return m.settling_time_s_mean; }, 0),
              across(
                  c, [](const M &m) { return std::optional<double>(m.settled_fraction); }, 1, 100.0),
              across(
                  c, [](const M &m) { return std::optional<double>(m.steady_state_error); }, 4),
              across(
                  c, [](const M &m) { return std::optional<double>(m.input_total_variation); }, 2),
              across(
                  c, [](const M &m) { return std::optional<double>(m.saturation_time_s); }, 1)});
  };
  for (const BaselineReport &b : d.baselines)
    if (b.closed_loop) add(b.folder.label + " (baseline)", *b.closed_loop);
  for (const MethodReport &m : d.methods)
    if (m.closed_loop) add(m.runs.label, *m.closed_loop);
  return s;
}

std::string definitions(const ReportData &d) {
  const std::string u = d.output_unit;
  const MetricOptions &o = d.metrics;
  return "- **Mean \\|e\\| per step**: the mean over the 200 steps of an episode of \\|set point − output\\| after each "
         "step, averaged over the evaluation episodes; the return is −200 times it. Each seed's value comes from its run's "
         "evaluations.csv; the table gives mean ± std across seeds (population std).\n"
         "- **Samples to reach the prior's level**: the first evaluation step at which the across-seed mean of mean \\|e\\| "
         "is at or below the prior's; per seed, the first step at which that seed's is, averaged over the seeds that got "
         "there. A residual learner starts as the prior, so it is at the level at step 0; **samples to beat the prior** "
         "asks for strictly below.\n"
         "- **IAE**: Ts · Σ\\|e\\| (" +
         u +
         "·s).\n"
         "- **Overshoot**: the largest excursion of the output beyond the set point in the direction of the step, in % of "
         "the step size (the change of set point; for the first step, from the initial output).\n"
         "- **Settling time**: from the step until the output enters the band \\|e\\| ≤ " +
         fixed(100.0 * o.settling_band, 0) +
         " % of the step size and stays in it to the end of the segment; \"not settled\" when the segment ends outside "
         "the band. Overshoot and settling time are given only for steps of at least " +
         fixed(o.min_step, 2) + " " + u +
         " (10 % of the set-point range): on smaller steps the band is below any useful resolution.\n"
         "- **Steady-state error**: mean \\|e\\| over the last " +
         fixed(100.0 * o.steady_state_fraction, 0) +
         " % of each segment.\n"
         "- **Input TV**: total variation of the applied input, Σ\\|u(k) − u(k−1)\\| (" +
         d.input_unit +
         ").\n"
         "- **Time at saturation**: time with the applied input at one of its limits (" +
         csv_number(d.input_bounds.min) + " and " + csv_number(d.input_bounds.max) + " " + d.input_unit +
         ").\n"
         "- **Evaluation-set metrics**: each episode is one step from its initial state to its set point, run with the "
         "deterministic policy of every seed's final checkpoint; figures are averaged over the episodes (overshoot and "
         "settling time over the episodes where they are defined), then mean ± std across seeds.\n";
}

}  // namespace

std::string write_markdown(const ReportData &d, const std::string &out_dir,
                           const std::vector<std::string> &plots) {
  std::size_t runs = 0;
  for (const MethodReport &m : d.methods) runs += m.runs.runs.size();
  std::string sources;
  for (const std::string &s : d.sources) sources += (sources.empty() ? "`" : ", `") + s + "`";
  std::string md = "# Report" + (d.experiment.empty() ? std::string() : ": " + d.experiment) + "\n\n";
  md +=
      "Made by `aidrl report` from " + std::to_string(runs) + " runs of " + std::to_string(d.methods.size()) +
      " method(s) and " + std::to_string(d.baselines.size()) + " baseline(s) under " + sources +
      ". Every evaluation runs the fixed set of evaluation episodes with the deterministic policy; ± is one standard "
      "deviation across seeds.\n\n";
  md += "## Final figures\n\n" + final_table(d);
  if (!d.baselines.empty()) md += "\n¹ over the evaluation episodes (a baseline has no seeds).\n";
  if (d.reference)
    md += "\nThe prior's level is " + d.baselines[*d.reference].folder.label + "'s mean \\|e\\| per step, " +
          fixed(d.baselines[*d.reference].folder.mean_abs_error_cm, 4) + " " + d.output_unit + ".\n";
  auto image = [&](const std::string &name, const std::string &alt) {
    for (const std::string &p : plots)
      if (p == name) md += "\n![" + alt + "](" + name + ".png)\n";
  };
  md += "\n## Learning curves\n";
  image("learning_curve_abs_error", "Mean |e| per step over training samples");
  image("learning_curve_return", "Mean return over training samples");
  md += "\nThe numbers behind them: `summary.csv` (per method and evaluation step).\n";
  if (!controllers(d).empty()) {
    md += "\n## Tracking run\n\nSet points ";
    for (std::size_t i = 0; i < d.tracking.setpoints.size(); ++i)
      md += (i ? ", " : "") + csv_number(d.tracking.setpoints[i]);
    md += " " + d.output_unit + ", " + std::to_string(d.tracking.steps_each) +
          " samples each, from empty tanks, with each method's final policy.\n";
    image("tracking_output", "Tracking run: output and set point");
    image("tracking_input", "Tracking run: applied input");
    md += "\n" + tracking_table(d) + "\nPer set-point step (`tracking_segments.csv`):\n\n" + segment_table(d);
    md +=
        "\n## Evaluation set\n\nThe control figures on the evaluation episodes, mean ± std across seeds:\n\n" +
        evaluation_table(d);
  }
  md += "\n## Definitions\n\n" + definitions(d);
  if (!d.warnings.empty()) {
    md += "\n## Warnings\n\n";
    for (const std::string &w : d.warnings) md += "- " + cell(w) + "\n";
  }
  md +=
      "\n## Files\n\n`summary.json` (everything), `summary.csv`, `summary_methods.csv`, `tracking_segments.csv`";
  if (!plots.empty())
    md += ", `plots.gp` with its data in `plot_data/` (re-render with `gnuplot plots.gp` here)";
  md += ".\n";
  write_file_atomic((fs::path(out_dir) / "report.md").string(), md);
  return "report.md";
}

}  // namespace aidrl::report_detail
