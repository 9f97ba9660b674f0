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

// " (<unit>)" after a column title, "" when the unit is unknown.
std::string in_unit(const std::string &unit) { return unit.empty() ? "" : " (" + unit + ")"; }
// " <unit>" after a number, "" when the unit is unknown.
std::string unit_after(const std::string &unit) { return unit.empty() ? "" : " " + unit; }

bool several_outputs(const ReportData &d) { return d.outputs.size() > 1; }
bool several_outputs_of(const ControllerRuns &c) { return c.outputs.size() > 1; }

// The set points of the tracking run: "2, 6, 9, 4, 1 <unit>" for one
// output, "(h1, h2) = (2, 3), (6, 7) <unit>" for several.
std::string setpoints_text(const ReportData &d) {
  std::string s;
  const bool several = several_outputs(d);
  if (several) {
    s = "(";
    for (std::size_t i = 0; i < d.outputs.size(); ++i) s += (i ? ", " : "") + d.outputs[i].name;
    s += ") = ";
  }
  for (std::size_t k = 0; k < d.tracking.setpoints.size(); ++k) {
    std::string segment;
    for (std::size_t i = 0; i < d.tracking.setpoints[k].size(); ++i)
      segment += (i ? ", " : "") + csv_number(d.tracking.setpoints[k][i]);
    s += (k ? ", " : "") + (several ? "(" + segment + ")" : segment);
  }
  return s + unit_after(d.output_unit);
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
  const bool several = several_outputs(d);
  std::vector<std::string> head{
      "Controller", "Seeds", "Samples", "Mean return",
      std::string(several ? "Mean \\|e\\| per step, summed over the outputs" : "Mean \\|e\\| per step") +
          in_unit(d.output_unit)};
  if (several)
    for (const SignalLabel &o : d.outputs)
      head.push_back("Mean \\|e\\| of " + cell(o.name) + in_unit(o.unit));
  head.push_back("Samples to reach the prior's level");
  head.push_back("Samples to beat the prior");
  std::string s = header(head);
  for (const MethodReport &m : d.methods) {
    std::vector<std::string> r{
        cell(m.runs.label), std::to_string(m.final.seeds) + " of " + std::to_string(m.runs.runs.size()),
        samples(m.final.steps), pm(m.final.mean_return.mean, m.final.mean_return.std, 2),
        pm(m.final.mean_abs_error.mean, m.final.mean_abs_error.std, 4)};
    for (std::size_t i = 0; several && i < d.outputs.size(); ++i)
      r.push_back(i < m.final.output_mean_abs_errors.size()
                      ? pm(m.final.output_mean_abs_errors[i].mean, m.final.output_mean_abs_errors[i].std, 4)
                      : "–");
    r.push_back(samples_cell(m.to_prior_level));
    r.push_back(samples_cell(m.to_beat_prior));
    s += row(r);
  }
  for (const BaselineReport &b : d.baselines) {
    std::vector<std::string> r{cell(b.folder.label) + " (baseline)", "–", "–",
                               pm(b.folder.mean_return, b.folder.std_return, 2) + " ¹",
                               pm(b.folder.mean_abs_error, b.folder.std_abs_error, 4) + " ¹"};
    for (std::size_t i = 0; several && i < d.outputs.size(); ++i) r.push_back("–");
    r.push_back("–");
    r.push_back("–");
    s += row(r);
  }
  return s;
}

// The rows of one controller: the summed figures (one output: its
// figures), then with several outputs one row per output.
template <class Figures, class Row>
void controller_rows(const std::string &label, const Figures &summed, const std::vector<Figures> &outputs,
                     const ControllerRuns &c, Row add_row) {
  add_row(several_outputs_of(c) ? label + ", summed" : label, summed);
  if (!several_outputs_of(c)) return;
  for (std::size_t i = 0; i < outputs.size(); ++i) add_row(label + ", " + c.outputs[i].name, outputs[i]);
}

std::string input_cell(bool has_input, double v, int digits) { return has_input ? fixed(v, digits) : "–"; }

std::string tracking_table(const ReportData &d) {
  const std::string u = d.output_unit, v = d.input_unit;
  std::string s =
      header({"Controller", "IAE" + in_unit(u.empty() ? "" : u + "·s"), "Mean \\|e\\|" + in_unit(u),
              "Overshoot mean / max (%)", "Settling time mean / max (s)", "Steps settled",
              "Steady-state error" + in_unit(u), "Input TV" + in_unit(v), "Time at saturation (s)"});
  for (const auto &[label, c] : controllers(d)) {
    auto add = [&s](const std::string &name, const TrajectoryMetrics &t) {
      s += row({cell(name), fixed(t.iae, 1), fixed(t.mean_abs_error, 4),
                fixed(t.overshoot_pct_mean, 1) + " / " + fixed(t.overshoot_pct_max, 1),
                fixed(t.settling_time_s_mean, 0) + " / " + fixed(t.settling_time_s_max, 0),
                std::to_string(t.segments_settled) + " of " + std::to_string(t.segments_rated),
                fixed(t.steady_state_error_mean, 4), input_cell(t.has_input, t.input_total_variation, 2),
                t.has_input
                    ? fixed(t.saturation_time_s, 0) + " (" + fixed(100.0 * t.saturation_fraction, 1) + " %)"
                    : "–"});
    };
    controller_rows(label, c->tracking_metrics.summed, c->tracking_metrics.outputs, *c, add);
  }
  return s;
}

// The per-step table of output i.
std::string segment_table(const ReportData &d, std::size_t output) {
  const auto cs = controllers(d);
  if (cs.empty() || output >= cs.front().second->tracking_metrics.outputs.size()) return "";
  const std::string u = output < d.outputs.size() ? d.outputs[output].unit : d.output_unit;
  std::vector<std::string> head{"Step", "Set point" + in_unit(u)};
  for (const auto &[label, c] : cs)
    head.push_back(cell(label) + ": overshoot (%), settling (s), steady-state error" + in_unit(u));
  std::string s = header(head);
  const auto &segments_of = [output](const ControllerRuns *c) -> const std::vector<SegmentMetrics> & {
    return c->tracking_metrics.outputs.at(output).segments;
  };
  const std::size_t n = segments_of(cs.front().second).size();
  for (std::size_t i = 0; i < n; ++i) {
    const SegmentMetrics &first = segments_of(cs.front().second)[i];
    std::vector<std::string> r{std::to_string(i + 1) + " at " + fixed(first.start_time_s, 0) + " s",
                               fixed(first.setpoint, 2) + " (step " + fixed(first.step_size, 2) + ")"};
    for (const auto &[label, c] : cs) {
      const auto &segs = segments_of(c);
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

std::string segment_tables(const ReportData &d) {
  if (!several_outputs(d)) return segment_table(d, 0);
  std::string s;
  for (std::size_t i = 0; i < d.outputs.size(); ++i)
    s += (i ? "\n" : "") + std::string("Output ") + d.outputs[i].name + ":\n\n" + segment_table(d, i);
  return s;
}

// mean ± std across seeds of one evaluation-set figure (output: of that
// output, else summed).
template <class Get>
std::string across(const ControllerRuns &c, std::optional<std::size_t> output, Get get, int digits,
                   double scale = 1.0) {
  std::vector<double> values;
  for (const MultiEpisodeSetMetrics &m : c.evaluation)
    if (std::optional<double> v = get(output ? m.outputs.at(*output) : m.summed))
      values.push_back(scale * *v);
  if (values.empty()) return "–";
  const Spread s = spread_of(values);
  return values.size() == 1 ? fixed(s.mean, digits) : pm(s.mean, s.std, digits);
}

void evaluation_row(std::string &s, const std::string &label, const ControllerRuns &c,
                    std::optional<std::size_t> output) {
  using M = EpisodeSetMetrics;
  const bool has_input = c.evaluation.empty() || (output ? c.evaluation.front().outputs.at(*output).has_input
                                                         : c.evaluation.front().summed.has_input);
  auto input = [&](auto get, int digits) { return has_input ? across(c, output, get, digits) : "–"; };
  s += row({cell(label), std::to_string(c.evaluation.size()),
            across(
                c, output, [](const M &m) { return std::optional<double>(m.iae); }, 1),
            across(
                c, output, [](const M &m) { return m.overshoot_pct_mean; }, 1),
            across(
                c, output, [](const M &m) { return m.settling_time_s_mean; }, 0),
            across(
                c, output, [](const M &m) { return std::optional<double>(m.settled_fraction); }, 1, 100.0),
            across(
                c, output, [](const M &m) { return std::optional<double>(m.steady_state_error); }, 4),
            input([](const M &m) { return std::optional<double>(m.input_total_variation); }, 2),
            input([](const M &m) { return std::optional<double>(m.saturation_time_s); }, 1)});
}

std::string evaluation_table(const ReportData &d) {
  const std::string u = d.output_unit, v = d.input_unit;
  std::string s = header({"Controller", "Seeds", "IAE" + in_unit(u.empty() ? "" : u + "·s"), "Overshoot (%)",
                          "Settling time (s)", "Settled (%)", "Steady-state error" + in_unit(u),
                          "Input TV" + in_unit(v), "Time at saturation (s)"});
  auto add = [&](const std::string &label, const ControllerRuns &c) {
    const bool several = several_outputs_of(c);
    evaluation_row(s, several ? label + ", summed" : label, c, std::nullopt);
    for (std::size_t i = 0; several && i < c.outputs.size(); ++i)
      evaluation_row(s, label + ", " + c.outputs[i].name, c, i);
  };
  for (const BaselineReport &b : d.baselines)
    if (b.closed_loop) add(b.folder.label + " (baseline)", *b.closed_loop);
  for (const MethodReport &m : d.methods)
    if (m.closed_loop) add(m.runs.label, *m.closed_loop);
  return s;
}

// "1 <unit>" for one output; "1 <unit> for h1, 2 <unit> for h2" for several.
std::string min_steps_text(const ReportData &d) {
  std::string s;
  for (std::size_t i = 0; i < d.metrics.size(); ++i) {
    const std::string unit = i < d.outputs.size() ? d.outputs[i].unit : d.output_unit;
    s += (i ? ", " : "") + fixed(d.metrics[i].min_step, 2) + unit_after(unit);
    if (several_outputs(d) && i < d.outputs.size()) s += " for " + d.outputs[i].name;
  }
  return s.empty() ? "10 % of the set-point range" : s + " (10 % of the set-point range)";
}

// "0 and 10 <unit>" per input.
std::string input_limits_text(const ReportData &d) {
  std::string s;
  for (std::size_t j = 0; j < d.input_bounds.size(); ++j) {
    const std::string unit = j < d.inputs.size() ? d.inputs[j].unit : d.input_unit;
    s += (j ? "; " : "") + csv_number(d.input_bounds[j].min) + " and " + csv_number(d.input_bounds[j].max) +
         unit_after(unit);
    if (d.input_bounds.size() > 1 && j < d.inputs.size()) s += " for " + d.inputs[j].name;
  }
  return s.empty() ? "its declared range" : s;
}

std::string several_outputs_definition(const ReportData &d) {
  if (!several_outputs(d)) return "";
  return "- **Several outputs**: \\|e\\| of a step is the sum over the outputs of \\|set point − output\\|; IAE, "
         "mean \\|e\\| and steady-state error are summed over the outputs (unit: " +
         d.output_unit +
         "), input TV over every input, time at saturation is the time with any input at a limit. Each output i "
         "also has its own figures, with input i for its input figures (outputs without an input of that index "
         "have none); overshoot and settling time exist per output only.\n";
}

std::string definitions(const ReportData &d) {
  const std::string u = d.output_unit;
  const MetricOptions o = d.metrics.empty() ? MetricOptions{} : d.metrics.front();
  return "- **Mean \\|e\\| per step**: the mean over the steps of an episode of \\|set point − output\\| after each "
         "step, averaged over the evaluation episodes; with the default reward (abs_error, weights 1) the return "
         "is minus the number of steps times it. Each seed's value comes from its run's evaluations.csv; the table "
         "gives mean ± std across seeds (population std).\n"
         "- **Samples to reach the prior's level**: the first evaluation step at which the across-seed mean of mean "
         "\\|e\\| is at or below the prior's; per seed, the first step at which that seed's is, averaged over the "
         "seeds that got there. A residual learner starts as the prior, so it is at the level at step 0; **samples "
         "to beat the prior** asks for strictly below.\n"
         "- **IAE**: Ts · Σ\\|e\\|" +
         in_unit(u.empty() ? "" : u + "·s") +
         ".\n"
         "- **Overshoot**: the largest excursion of the output beyond the set point in the direction of the step, in "
         "% of the step size (the change of set point; for the first step, from the initial output).\n"
         "- **Settling time**: from the step until the output enters the band \\|e\\| ≤ " +
         fixed(100.0 * o.settling_band, 0) +
         " % of the step size and stays in it to the end of the segment; \"not settled\" when the segment ends "
         "outside the band. Overshoot and settling time are given only for steps of at least " +
         min_steps_text(d) +
         ": on smaller steps the band is below any useful resolution.\n"
         "- **Steady-state error**: mean \\|e\\| over the last " +
         fixed(100.0 * o.steady_state_fraction, 0) +
         " % of each segment.\n"
         "- **Input TV**: total variation of the applied input, Σ\\|u(k) − u(k−1)\\|" +
         in_unit(d.input_unit) +
         ".\n"
         "- **Time at saturation**: time with the applied input at one of its limits (" +
         input_limits_text(d) +
         ").\n"
         "- **Evaluation-set metrics**: each episode is one step from its initial state to its set point, run with "
         "the deterministic policy of every seed's final checkpoint; figures are averaged over the episodes "
         "(overshoot and settling time over the episodes where they are defined), then mean ± std across seeds.\n" +
         several_outputs_definition(d);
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
          fixed(d.baselines[*d.reference].folder.mean_abs_error, 4) + unit_after(d.output_unit) + ".\n";
  auto image = [&](const std::string &name, const std::string &alt) {
    for (const std::string &p : plots)
      if (p == name) md += "\n![" + alt + "](" + name + ".png)\n";
  };
  md += "\n## Learning curves\n";
  image("learning_curve_abs_error", "Mean |e| per step over training samples");
  image("learning_curve_return", "Mean return over training samples");
  md += "\nThe numbers behind them: `summary.csv` (per method and evaluation step).\n";
  if (!controllers(d).empty()) {
    md += "\n## Tracking run\n\nSet points " + setpoints_text(d) + ", " +
          std::to_string(d.tracking.steps_each) + " samples each, from " + d.tracking.start_description +
          ", with each method's final policy.\n";
    image("tracking_output", "Tracking run: output and set point");
    image("tracking_input", "Tracking run: applied input");
    md +=
        "\n" + tracking_table(d) + "\nPer set-point step (`tracking_segments.csv`):\n\n" + segment_tables(d);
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
