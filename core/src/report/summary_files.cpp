// The report's figures as data: summary.json (everything) and the CSV
// tables (summary.csv per method and evaluation step, summary_methods.csv
// per method and baseline, tracking_segments.csv per output and set-point
// step). Key names follow the other commands and carry no unit: the units
// stand beside the figures (output_unit, input_unit) and in run.json. With
// several outputs the figures are summed over the outputs at the top level
// and given per output in "outputs" (JSON) or <figure>_<output> columns
// (CSV); every spread is across seeds.
#include <aidrl/core/io.hpp>

#include "report_writers.hpp"

#include <filesystem>
#include <functional>

namespace fs = std::filesystem;

namespace aidrl::report_detail {

namespace {

using json = nlohmann::json;

json optional_json(const std::optional<double> &v) { return v ? json(*v) : json(nullptr); }
json optional_json(const std::optional<uint64_t> &v) { return v ? json(*v) : json(nullptr); }

std::string cell(double v) { return csv_number(v); }
std::string cell(const std::optional<double> &v) { return v ? csv_number(*v) : ""; }
std::string cell(const std::optional<uint64_t> &v) { return v ? std::to_string(*v) : ""; }
std::string cell(std::size_t v) { return std::to_string(v); }
std::string cell_text(const std::string &text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

json units_json(const ReportData &d) {
  return {{"output_unit", d.output_unit}, {"input_unit", d.input_unit}};
}

json signals_json(const std::vector<SignalLabel> &signals) {
  json out = json::array();
  for (const SignalLabel &s : signals) out.push_back({{"name", s.name}, {"unit", s.unit}});
  return out;
}

// The name of output i for per-output keys and columns.
std::string output_name(const ReportData &d, std::size_t i) {
  return i < d.outputs.size() && !d.outputs[i].name.empty() ? d.outputs[i].name : "y" + std::to_string(i + 1);
}
std::string output_unit(const ReportData &d, std::size_t i) {
  return i < d.outputs.size() ? d.outputs[i].unit : d.output_unit;
}

json curve_point_json(const ReportData &d, const CurvePoint &p) {
  json j{{"steps", p.steps},
         {"seeds", p.seeds},
         {"mean_return", p.mean_return.mean},
         {"std_return", p.mean_return.std},
         {"mean_abs_error", p.mean_abs_error.mean},
         {"std_abs_error", p.mean_abs_error.std}};
  j.update(units_json(d));
  if (!p.output_mean_abs_errors.empty()) {
    json outputs = json::array();
    for (std::size_t i = 0; i < p.output_mean_abs_errors.size(); ++i)
      outputs.push_back({{"name", output_name(d, i)},
                         {"unit", output_unit(d, i)},
                         {"mean_abs_error", p.output_mean_abs_errors[i].mean},
                         {"std_abs_error", p.output_mean_abs_errors[i].std}});
    j["outputs"] = outputs;
  }
  return j;
}

json samples_json(const ReportData &d, const SamplesToLevel &s) {
  json per_seed = json::object();
  for (const auto &[seed, steps] : s.per_seed) per_seed[std::to_string(seed)] = optional_json(steps);
  return {{"level_abs_error", s.level},
          {"output_unit", d.output_unit},
          {"comparison", s.strict ? "below" : "at or below"},
          {"steps_of_mean_curve", optional_json(s.of_mean)},
          {"per_seed", per_seed},
          {"seeds_reached", s.seeds_reached},
          {"seeds", s.per_seed.size()},
          {"mean_steps_over_seeds_reached", optional_json(s.mean_over_seeds)}};
}

// An input figure, or null where the figures have no input.
json input_figure(bool has_input, double v) { return has_input ? json(v) : json(nullptr); }

json segment_json(const SegmentMetrics &s, bool has_input) {
  return {{"start_time_s", s.start_time_s},
          {"setpoint", s.setpoint},
          {"step_size", s.step_size},
          {"periods", s.periods},
          {"iae", s.iae},
          {"mean_abs_error", s.mean_abs_error},
          {"rated", s.rated},
          {"overshoot", s.overshoot},
          {"overshoot_pct", optional_json(s.overshoot_pct)},
          {"settled", s.settling_time_s.has_value()},
          {"settling_time_s", optional_json(s.settling_time_s)},
          {"steady_state_error", s.steady_state_error},
          {"input_total_variation", input_figure(has_input, s.input_total_variation)},
          {"saturation_time_s", input_figure(has_input, s.saturation_time_s)}};
}

json trajectory_json(const TrajectoryMetrics &m) {
  json segments = json::array();
  for (const SegmentMetrics &s : m.segments) segments.push_back(segment_json(s, m.has_input));
  return {{"duration_s", m.duration_s},
          {"iae", m.iae},
          {"mean_abs_error", m.mean_abs_error},
          {"overshoot_pct_mean", optional_json(m.overshoot_pct_mean)},
          {"overshoot_pct_max", optional_json(m.overshoot_pct_max)},
          {"settling_time_s_mean", optional_json(m.settling_time_s_mean)},
          {"settling_time_s_max", optional_json(m.settling_time_s_max)},
          {"segments_rated", m.segments_rated},
          {"segments_settled", m.segments_settled},
          {"steady_state_error", m.steady_state_error_mean},
          {"input_total_variation", input_figure(m.has_input, m.input_total_variation)},
          {"saturation_time_s", input_figure(m.has_input, m.saturation_time_s)},
          {"saturation_fraction", input_figure(m.has_input, m.saturation_fraction)},
          {"segments", segments}};
}

// Output i's name and unit, and those of the input paired with it (none: null).
json loop_labels(const ControllerRuns &c, std::size_t i) {
  json j{{"name", c.outputs[i].name}, {"unit", c.outputs[i].unit}};
  j["input"] = i < c.inputs.size() ? json(c.inputs[i].name) : json(nullptr);
  j["input_unit"] = i < c.inputs.size() ? json(c.inputs[i].unit) : json(nullptr);
  return j;
}

json tracking_json(const ReportData &d, const ControllerRuns &c) {
  json j = trajectory_json(c.tracking_metrics.summed);
  j["seed"] = optional_json(c.tracking_seed);
  j.update(units_json(d));
  if (c.outputs.size() > 1) {
    json outputs = json::array();
    for (std::size_t i = 0; i < c.tracking_metrics.outputs.size(); ++i) {
      json o = loop_labels(c, i);
      o.update(trajectory_json(c.tracking_metrics.outputs[i]));
      outputs.push_back(o);
    }
    j["outputs"] = outputs;
  }
  return j;
}

// One evaluation-set figure across the seeds that have it.
struct SeedFigure {
  const char *key;  ///< mean_<key> and std_<key>
  std::function<std::optional<double>(const EpisodeSetMetrics &)> get;
  bool input = false;  ///< an input figure: absent where the figures have no input
};

std::optional<double> value(double v) { return v; }

const std::vector<SeedFigure> &seed_figures() {
  using M = EpisodeSetMetrics;
  static const std::vector<SeedFigure> figures = {
      {"iae", [](const M &m) { return value(m.iae); }},
      {"abs_error", [](const M &m) { return value(m.mean_abs_error); }},
      {"overshoot_pct", [](const M &m) { return m.overshoot_pct_mean; }},
      {"settling_time_s", [](const M &m) { return m.settling_time_s_mean; }},
      {"settled_fraction", [](const M &m) { return value(m.settled_fraction); }},
      {"steady_state_error", [](const M &m) { return value(m.steady_state_error); }},
      {"input_total_variation", [](const M &m) { return value(m.input_total_variation); }, true},
      {"saturation_time_s", [](const M &m) { return value(m.saturation_time_s); }, true},
      {"saturation_fraction", [](const M &m) { return value(m.saturation_fraction); }, true},
  };
  return figures;
}

// output: the figures of that output, else the summed ones.
const EpisodeSetMetrics &figures_of(const MultiEpisodeSetMetrics &m, std::optional<std::size_t> output) {
  return output ? m.outputs.at(*output) : m.summed;
}

std::optional<Spread> across_seeds(const ControllerRuns &c, const SeedFigure &f,
                                   std::optional<std::size_t> output = std::nullopt) {
  std::vector<double> values;
  for (const MultiEpisodeSetMetrics &m : c.evaluation) {
    const EpisodeSetMetrics &e = figures_of(m, output);
    if (f.input && !e.has_input) continue;
    if (auto v = f.get(e)) values.push_back(*v);
  }
  if (values.empty()) return std::nullopt;
  return spread_of(values);
}

void add_seed_figures(const ControllerRuns &c, std::optional<std::size_t> output, json &j) {
  for (const SeedFigure &f : seed_figures()) {
    const std::optional<Spread> s = across_seeds(c, f, output);
    j[std::string("mean_") + f.key] = s ? json(s->mean) : json(nullptr);
    j[std::string("std_") + f.key] = s ? json(s->std) : json(nullptr);
  }
}

json evaluation_set_json(const ReportData &d, const ControllerRuns &c) {
  json j{{"seeds", c.evaluation_seeds},
         {"episodes", c.evaluation.empty() ? 0 : c.evaluation.front().summed.episodes}};
  j.update(units_json(d));
  if (!c.evaluation.empty())
    j["segments_rated"] = c.evaluation.front().summed.segments_rated;  // same set per seed
  add_seed_figures(c, std::nullopt, j);
  if (c.outputs.size() > 1) {
    json outputs = json::array();
    for (std::size_t i = 0; i < c.outputs.size(); ++i) {
      json o = loop_labels(c, i);
      if (!c.evaluation.empty()) o["segments_rated"] = c.evaluation.front().outputs[i].segments_rated;
      add_seed_figures(c, i, o);
      outputs.push_back(o);
    }
    j["outputs"] = outputs;
  }
  return j;
}

// The final evaluation's per-output figures of a method, when its curve has them.
void add_final_outputs(const ReportData &d, const CurvePoint &p, json &j) {
  if (p.output_mean_abs_errors.empty()) return;
  json outputs = json::array();
  for (std::size_t i = 0; i < p.output_mean_abs_errors.size(); ++i)
    outputs.push_back({{"name", output_name(d, i)},
                       {"unit", output_unit(d, i)},
                       {"mean_abs_error", p.output_mean_abs_errors[i].mean},
                       {"std_abs_error", p.output_mean_abs_errors[i].std}});
  j["outputs"] = outputs;
}

json method_json(const ReportData &d, const MethodReport &m) {
  std::vector<uint64_t> seeds;
  std::size_t finished = 0;
  json dirs = json::array();
  for (const RunFolder &r : m.runs.runs) {
    seeds.push_back(r.seed);
    finished += r.finished() ? 1 : 0;
    dirs.push_back(r.dir);
  }
  json curve = json::array();
  for (const CurvePoint &p : m.runs.curve) curve.push_back(curve_point_json(d, p));
  json j{{"method", m.runs.method},
         {"label", m.runs.label},
         {"seeds", seeds},
         {"runs", m.runs.runs.size()},
         {"finished", finished},
         {"final_steps", m.final.steps},
         {"final_seeds", m.final.seeds},
         {"mean_return", m.final.mean_return.mean},
         {"std_return", m.final.mean_return.std},
         {"mean_abs_error", m.final.mean_abs_error.mean},
         {"std_abs_error", m.final.mean_abs_error.std},
         {"samples_to_prior_level", m.to_prior_level ? samples_json(d, *m.to_prior_level) : json(nullptr)},
         {"samples_to_beat_prior", m.to_beat_prior ? samples_json(d, *m.to_beat_prior) : json(nullptr)},
         {"curve", curve},
         {"tracking", m.closed_loop ? tracking_json(d, *m.closed_loop) : json(nullptr)},
         {"evaluation_set", m.closed_loop ? evaluation_set_json(d, *m.closed_loop) : json(nullptr)},
         {"run_folders", dirs}};
  j.update(units_json(d));
  add_final_outputs(d, m.final, j);
  return j;
}

json baseline_json(const ReportData &d, const BaselineReport &b) {
  json j{{"name", b.folder.id},
         {"label", b.folder.label},
         {"episodes", b.folder.episodes},
         {"mean_return", b.folder.mean_return},
         {"std_return", b.folder.std_return},
         {"mean_abs_error", b.folder.mean_abs_error},
         {"std_abs_error", b.folder.std_abs_error},
         {"folder", b.folder.dir},
         {"tracking", b.closed_loop ? tracking_json(d, *b.closed_loop) : json(nullptr)},
         {"evaluation_set", b.closed_loop ? evaluation_set_json(d, *b.closed_loop) : json(nullptr)}};
  j.update(units_json(d));
  return j;
}

json tracking_plan_json(const ReportData &d) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < d.outputs.size(); ++i) names.push_back(output_name(d, i));
  json j{{"setpoints", d.tracking.setpoints},
         {"outputs", names},
         {"steps_each", d.tracking.steps_each},
         {"start_state", d.tracking.start_state},
         {"start_description", d.tracking.start_description}};
  j.update(units_json(d));
  return j;
}

json metric_conventions_json(const ReportData &d) {
  json outputs = json::array(), inputs = json::array();
  for (std::size_t i = 0; i < d.outputs.size(); ++i)
    outputs.push_back({{"name", d.outputs[i].name},
                       {"unit", d.outputs[i].unit},
                       {"min_step_for_relative_figures",
                        i < d.metrics.size() ? json(d.metrics[i].min_step) : json(nullptr)}});
  for (std::size_t j = 0; j < d.inputs.size(); ++j)
    inputs.push_back({{"name", d.inputs[j].name},
                      {"unit", d.inputs[j].unit},
                      {"min", j < d.input_bounds.size() ? json(d.input_bounds[j].min) : json(nullptr)},
                      {"max", j < d.input_bounds.size() ? json(d.input_bounds[j].max) : json(nullptr)}});
  const MetricOptions conventions = d.metrics.empty() ? MetricOptions{} : d.metrics.front();
  json j{{"settling_band_pct_of_step", 100.0 * conventions.settling_band},
         {"steady_state_fraction_of_segment", conventions.steady_state_fraction},
         {"input_pairing",
          "output i with input i (i < number of inputs); summed figures over every output and input"},
         {"outputs", outputs},
         {"inputs", inputs}};
  if (d.metrics.size() == 1) j["min_step_for_relative_figures"] = d.metrics.front().min_step;
  j.update(units_json(d));
  return j;
}

void write(const std::string &out_dir, const std::string &name, const std::string &text,
           std::vector<std::string> &files) {
  write_file_atomic((fs::path(out_dir) / name).string(), text);
  files.push_back(name);
}

// ------------------------------------------------------------ summary_methods.csv

// One row of summary_methods.csv: a method or a baseline.
struct MethodRow {
  const MethodReport *method = nullptr;
  const BaselineReport *baseline = nullptr;
  const std::optional<ControllerRuns> &closed_loop() const {
    return method ? method->closed_loop : baseline->closed_loop;
  }
};

// A column: its name and its cell of a row.
struct Column {
  std::string name;
  std::function<std::string(const MethodRow &)> cell;
};

std::size_t finished_runs(const MethodRuns &m) {
  std::size_t n = 0;
  for (const RunFolder &r : m.runs) n += r.finished() ? 1 : 0;
  return n;
}

// The columns of a method's or baseline's identity and final figures.
void add_final_columns(const ReportData &d, std::vector<Column> &cols) {
  const std::optional<double> level =
      d.reference ? std::optional<double>(d.baselines[*d.reference].folder.mean_abs_error) : std::nullopt;
  cols.push_back({"kind", [](const MethodRow &r) { return std::string(r.method ? "method" : "baseline"); }});
  cols.push_back({"method", [](const MethodRow &r) {
                    return cell_text(r.method ? r.method->runs.method : r.baseline->folder.id);
                  }});
  cols.push_back({"label", [](const MethodRow &r) {
                    return cell_text(r.method ? r.method->runs.label : r.baseline->folder.label);
                  }});
  cols.push_back(
      {"seeds", [](const MethodRow &r) { return r.method ? cell(r.method->runs.runs.size()) : ""; }});
  cols.push_back(
      {"finished", [](const MethodRow &r) { return r.method ? cell(finished_runs(r.method->runs)) : ""; }});
  cols.push_back({"final_steps",
                  [](const MethodRow &r) { return r.method ? std::to_string(r.method->final.steps) : ""; }});
  cols.push_back({"mean_return", [](const MethodRow &r) {
                    return cell(r.method ? r.method->final.mean_return.mean : r.baseline->folder.mean_return);
                  }});
  cols.push_back({"std_return", [](const MethodRow &r) {
                    return cell(r.method ? r.method->final.mean_return.std : r.baseline->folder.std_return);
                  }});
  cols.push_back({"mean_abs_error", [](const MethodRow &r) {
                    return cell(r.method ? r.method->final.mean_abs_error.mean
                                         : r.baseline->folder.mean_abs_error);
                  }});
  cols.push_back({"std_abs_error", [](const MethodRow &r) {
                    return cell(r.method ? r.method->final.mean_abs_error.std
                                         : r.baseline->folder.std_abs_error);
                  }});
  cols.push_back({"prior_level_abs_error", [level](const MethodRow &) { return cell(level); }});
}

void add_samples_columns(std::vector<Column> &cols) {
  using Get = const std::optional<SamplesToLevel> &(*)(const MethodReport &);
  const std::pair<std::string, Get> kinds[] = {
      {"samples_to_prior_level",
       [](const MethodReport &m) -> const std::optional<SamplesToLevel> & { return m.to_prior_level; }},
      {"samples_to_beat_prior",
       [](const MethodReport &m) -> const std::optional<SamplesToLevel> & { return m.to_beat_prior; }}};
  const char *const reached[] = {"seeds_at_prior_level", "seeds_beating_prior"};
  for (std::size_t k = 0; k < 2; ++k) {
    const Get get = kinds[k].second;
    cols.push_back({kinds[k].first, [get](const MethodRow &r) {
                      return r.method && get(*r.method) ? cell(get(*r.method)->of_mean) : "";
                    }});
    cols.push_back({kinds[k].first + "_seed_mean", [get](const MethodRow &r) {
                      return r.method && get(*r.method) ? cell(get(*r.method)->mean_over_seeds) : "";
                    }});
    cols.push_back({reached[k], [get](const MethodRow &r) {
                      return r.method && get(*r.method) ? cell(get(*r.method)->seeds_reached) : "";
                    }});
  }
}

// The tracking run's figures of one output (output) or summed (none).
void add_tracking_columns(const std::string &suffix, std::optional<std::size_t> output,
                          std::vector<Column> &cols) {
  using T = TrajectoryMetrics;
  const std::pair<const char *, std::function<std::string(const T &)>> figures[] = {
      {"tracking_iae", [](const T &t) { return cell(t.iae); }},
      {"tracking_mean_abs_error", [](const T &t) { return cell(t.mean_abs_error); }},
      {"tracking_overshoot_pct_mean", [](const T &t) { return cell(t.overshoot_pct_mean); }},
      {"tracking_overshoot_pct_max", [](const T &t) { return cell(t.overshoot_pct_max); }},
      {"tracking_settling_time_s_mean", [](const T &t) { return cell(t.settling_time_s_mean); }},
      {"tracking_settling_time_s_max", [](const T &t) { return cell(t.settling_time_s_max); }},
      {"tracking_segments_settled", [](const T &t) { return cell(t.segments_settled); }},
      {"tracking_segments_rated", [](const T &t) { return cell(t.segments_rated); }},
      {"tracking_steady_state_error", [](const T &t) { return cell(t.steady_state_error_mean); }},
      {"tracking_input_total_variation",
       [](const T &t) { return t.has_input ? cell(t.input_total_variation) : ""; }},
      {"tracking_saturation_time_s", [](const T &t) { return t.has_input ? cell(t.saturation_time_s) : ""; }},
      {"tracking_saturation_fraction",
       [](const T &t) { return t.has_input ? cell(t.saturation_fraction) : ""; }},
  };
  for (const auto &[name, get] : figures)
    cols.push_back({name + suffix, [get = get, output](const MethodRow &r) {
                      const auto &c = r.closed_loop();
                      if (!c) return std::string();
                      return get(output ? c->tracking_metrics.outputs.at(*output)
                                        : c->tracking_metrics.summed);
                    }});
}

void add_evaluation_columns(const std::string &suffix, std::optional<std::size_t> output,
                            std::vector<Column> &cols) {
  for (const SeedFigure &f : seed_figures())
    for (const bool mean : {true, false})
      cols.push_back({std::string(mean ? "evaluation_mean_" : "evaluation_std_") + f.key + suffix,
                      [&f, mean, output](const MethodRow &r) {
                        const auto &c = r.closed_loop();
                        const std::optional<Spread> s = c ? across_seeds(*c, f, output) : std::nullopt;
                        return s ? cell(mean ? s->mean : s->std) : std::string();
                      }});
}

// Output i's final figures from the curve (methods only).
void add_final_output_columns(const std::string &suffix, std::size_t i, std::vector<Column> &cols) {
  for (const bool mean : {true, false})
    cols.push_back(
        {std::string(mean ? "mean_abs_error" : "std_abs_error") + suffix, [i, mean](const MethodRow &r) {
           if (!r.method || i >= r.method->final.output_mean_abs_errors.size()) return std::string();
           const Spread &s = r.method->final.output_mean_abs_errors[i];
           return cell(mean ? s.mean : s.std);
         }});
}

std::vector<Column> method_columns(const ReportData &d) {
  std::vector<Column> cols;
  add_final_columns(d, cols);
  add_samples_columns(cols);
  cols.push_back({"tracking_seed", [](const MethodRow &r) {
                    return r.closed_loop() ? cell(r.closed_loop()->tracking_seed) : std::string();
                  }});
  add_tracking_columns("", std::nullopt, cols);
  cols.push_back({"evaluation_seeds", [](const MethodRow &r) {
                    return r.closed_loop() ? cell(r.closed_loop()->evaluation.size()) : std::string();
                  }});
  add_evaluation_columns("", std::nullopt, cols);
  if (d.outputs.size() > 1)
    for (std::size_t i = 0; i < d.outputs.size(); ++i) {
      const std::string suffix = "_" + output_name(d, i);
      add_final_output_columns(suffix, i, cols);
      add_tracking_columns(suffix, i, cols);
      add_evaluation_columns(suffix, i, cols);
    }
  return cols;
}

std::string csv_row(const std::vector<Column> &cols, const MethodRow &r) {
  std::string line;
  for (std::size_t i = 0; i < cols.size(); ++i) line += (i ? "," : "") + cols[i].cell(r);
  return line + "\n";
}

// The per-method and per-baseline table: final figures, samples to the
// prior's level, tracking and evaluation-set metrics.
std::string methods_csv(const ReportData &d) {
  const std::vector<Column> cols = method_columns(d);
  std::string csv;
  for (std::size_t i = 0; i < cols.size(); ++i) csv += (i ? "," : "") + cols[i].name;
  csv += "\n";
  for (const MethodReport &m : d.methods) csv += csv_row(cols, MethodRow{&m, nullptr});
  for (const BaselineReport &b : d.baselines) csv += csv_row(cols, MethodRow{nullptr, &b});
  return csv;
}

// ------------------------------------------------------------ tracking_segments.csv

std::string segment_rows(const std::string &id, const ControllerRuns &c) {
  std::string csv;
  for (std::size_t o = 0; o < c.tracking_metrics.outputs.size(); ++o) {
    const TrajectoryMetrics &m = c.tracking_metrics.outputs[o];
    std::size_t i = 0;
    for (const SegmentMetrics &s : m.segments)
      csv += cell_text(id) + "," + cell_text(c.label) + "," + cell_text(c.outputs[o].name) + "," +
             std::to_string(++i) + "," + cell(s.start_time_s) + "," + cell(s.setpoint) + "," +
             cell(s.step_size) + "," + cell(s.iae) + "," + cell(s.mean_abs_error) + "," + cell(s.overshoot) +
             "," + cell(s.overshoot_pct) + "," + cell(s.settling_time_s) + "," + cell(s.steady_state_error) +
             "," + (m.has_input ? cell(s.input_total_variation) : "") + "," +
             (m.has_input ? cell(s.saturation_time_s) : "") + "\n";
  }
  return csv;
}

std::string segments_csv(const ReportData &d) {
  std::string csv =
      "controller,label,output,segment,start_time_s,setpoint,step_size,iae,mean_abs_error,overshoot,"
      "overshoot_pct,settling_time_s,steady_state_error,input_total_variation,saturation_time_s\n";
  for (const BaselineReport &b : d.baselines)
    if (b.closed_loop) csv += segment_rows(b.folder.id, *b.closed_loop);
  for (const MethodReport &m : d.methods)
    if (m.closed_loop) csv += segment_rows(m.runs.method, *m.closed_loop);
  return csv;
}

// ------------------------------------------------------------ summary.csv

std::string curves_csv(const ReportData &d) {
  const std::size_t n_out = d.outputs.size() > 1 ? d.outputs.size() : 0;
  std::string csv = "method,label,steps,seeds,mean_return,std_return,mean_abs_error,std_abs_error";
  for (std::size_t i = 0; i < n_out; ++i)
    csv += ",mean_abs_error_" + output_name(d, i) + ",std_abs_error_" + output_name(d, i);
  csv += "\n";
  for (const MethodReport &m : d.methods)
    for (const CurvePoint &p : m.runs.curve) {
      csv += cell_text(m.runs.method) + "," + cell_text(m.runs.label) + "," + std::to_string(p.steps) + "," +
             cell(p.seeds) + "," + cell(p.mean_return.mean) + "," + cell(p.mean_return.std) + "," +
             cell(p.mean_abs_error.mean) + "," + cell(p.mean_abs_error.std);
      for (std::size_t i = 0; i < n_out; ++i)
        csv += i < p.output_mean_abs_errors.size() ? "," + cell(p.output_mean_abs_errors[i].mean) + "," +
                                                         cell(p.output_mean_abs_errors[i].std)
                                                   : std::string(",,");
      csv += "\n";
    }
  return csv;
}

}  // namespace

json summary_json(const ReportData &d) {
  json methods = json::array(), baselines = json::array();
  for (const MethodReport &m : d.methods) methods.push_back(method_json(d, m));
  for (const BaselineReport &b : d.baselines) baselines.push_back(baseline_json(d, b));
  std::size_t runs = 0;
  for (const MethodReport &m : d.methods) runs += m.runs.runs.size();
  json prior = nullptr;
  if (d.reference) {
    const BaselineFolder &b = d.baselines[*d.reference].folder;
    prior = {{"baseline", b.label},
             {"mean_return", b.mean_return},
             {"mean_abs_error", b.mean_abs_error},
             {"output_unit", d.output_unit}};
  }
  return {{"experiment", d.experiment},
          {"sources", d.sources},
          {"runs", runs},
          {"output_unit", d.output_unit},
          {"input_unit", d.input_unit},
          {"outputs", signals_json(d.outputs)},
          {"inputs", signals_json(d.inputs)},
          {"prior_level", prior},
          {"methods", methods},
          {"baselines", baselines},
          {"tracking_run", tracking_plan_json(d)},
          {"metric_conventions", metric_conventions_json(d)},
          {"warnings", d.warnings}};
}

std::vector<std::string> write_summary_csvs(const ReportData &d, const std::string &out_dir) {
  std::vector<std::string> files;
  write(out_dir, "summary.csv", curves_csv(d), files);
  write(out_dir, "summary_methods.csv", methods_csv(d), files);
  write(out_dir, "tracking_segments.csv", segments_csv(d), files);
  return files;
}

}  // namespace aidrl::report_detail
