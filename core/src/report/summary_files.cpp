// The report's figures as data: summary.json (everything) and the CSV
// tables (summary.csv per method and evaluation step, summary_methods.csv
// per method and baseline, tracking_segments.csv per set-point step). Key
// names follow the other commands: mean_return, std_return,
// mean_abs_error_cm, std_abs_error_cm; every spread is across seeds.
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

json curve_point_json(const CurvePoint &p) {
  return {{"steps", p.steps},
          {"seeds", p.seeds},
          {"mean_return", p.mean_return.mean},
          {"std_return", p.mean_return.std},
          {"mean_abs_error_cm", p.mean_abs_error_cm.mean},
          {"std_abs_error_cm", p.mean_abs_error_cm.std}};
}

json samples_json(const SamplesToLevel &s) {
  json per_seed = json::object();
  for (const auto &[seed, steps] : s.per_seed) per_seed[std::to_string(seed)] = optional_json(steps);
  return {{"level_abs_error_cm", s.level_cm},
          {"comparison", s.strict ? "below" : "at or below"},
          {"steps_of_mean_curve", optional_json(s.of_mean)},
          {"per_seed", per_seed},
          {"seeds_reached", s.seeds_reached},
          {"seeds", s.per_seed.size()},
          {"mean_steps_over_seeds_reached", optional_json(s.mean_over_seeds)}};
}

json segment_json(const SegmentMetrics &s) {
  return {{"start_time_s", s.start_time_s},
          {"setpoint_cm", s.setpoint},
          {"step_size_cm", s.step_size},
          {"periods", s.periods},
          {"iae_cm_s", s.iae},
          {"mean_abs_error_cm", s.mean_abs_error},
          {"rated", s.rated},
          {"overshoot_cm", s.overshoot},
          {"overshoot_pct", optional_json(s.overshoot_pct)},
          {"settled", s.settling_time_s.has_value()},
          {"settling_time_s", optional_json(s.settling_time_s)},
          {"steady_state_error_cm", s.steady_state_error},
          {"input_total_variation_v", s.input_total_variation},
          {"saturation_time_s", s.saturation_time_s}};
}

json tracking_json(const ControllerRuns &c) {
  const TrajectoryMetrics &m = c.tracking_metrics;
  json segments = json::array();
  for (const SegmentMetrics &s : m.segments) segments.push_back(segment_json(s));
  return {{"seed", optional_json(c.tracking_seed)},
          {"duration_s", m.duration_s},
          {"iae_cm_s", m.iae},
          {"mean_abs_error_cm", m.mean_abs_error},
          {"overshoot_pct_mean", optional_json(m.overshoot_pct_mean)},
          {"overshoot_pct_max", optional_json(m.overshoot_pct_max)},
          {"settling_time_s_mean", optional_json(m.settling_time_s_mean)},
          {"settling_time_s_max", optional_json(m.settling_time_s_max)},
          {"segments_rated", m.segments_rated},
          {"segments_settled", m.segments_settled},
          {"steady_state_error_cm", m.steady_state_error_mean},
          {"input_total_variation_v", m.input_total_variation},
          {"saturation_time_s", m.saturation_time_s},
          {"saturation_fraction", m.saturation_fraction},
          {"segments", segments}};
}

// One evaluation-set figure across the seeds that have it.
struct SeedFigure {
  const char *key;  ///< mean_<key> and std_<key>
  std::function<std::optional<double>(const EpisodeSetMetrics &)> get;
};

const std::vector<SeedFigure> &seed_figures() {
  static const std::vector<SeedFigure> figures = {
      {"iae_cm_s", [](const EpisodeSetMetrics &m) { return std::optional<double>(m.iae); }},
      {"abs_error_cm", [](const EpisodeSetMetrics &m) { return std::optional<double>(m.mean_abs_error); }},
      {"overshoot_pct", [](const EpisodeSetMetrics &m) { return m.overshoot_pct_mean; }},
      {"settling_time_s", [](const EpisodeSetMetrics &m) { return m.settling_time_s_mean; }},
      {"settled_fraction",
       [](const EpisodeSetMetrics &m) { return std::optional<double>(m.settled_fraction); }},
      {"steady_state_error_cm",
       [](const EpisodeSetMetrics &m) { return std::optional<double>(m.steady_state_error); }},
      {"input_total_variation_v",
       [](const EpisodeSetMetrics &m) { return std::optional<double>(m.input_total_variation); }},
      {"saturation_time_s",
       [](const EpisodeSetMetrics &m) { return std::optional<double>(m.saturation_time_s); }},
      {"saturation_fraction",
       [](const EpisodeSetMetrics &m) { return std::optional<double>(m.saturation_fraction); }},
  };
  return figures;
}

std::optional<Spread> across_seeds(const ControllerRuns &c, const SeedFigure &f) {
  std::vector<double> values;
  for (const EpisodeSetMetrics &m : c.evaluation)
    if (auto v = f.get(m)) values.push_back(*v);
  if (values.empty()) return std::nullopt;
  return spread_of(values);
}

json evaluation_set_json(const ControllerRuns &c) {
  json j{{"seeds", c.evaluation_seeds},
         {"episodes", c.evaluation.empty() ? 0 : c.evaluation.front().episodes}};
  if (!c.evaluation.empty()) {
    j["segments_rated"] = c.evaluation.front().segments_rated;  // the same set for every seed
  }
  for (const SeedFigure &f : seed_figures()) {
    const std::optional<Spread> s = across_seeds(c, f);
    j[std::string("mean_") + f.key] = s ? json(s->mean) : json(nullptr);
    j[std::string("std_") + f.key] = s ? json(s->std) : json(nullptr);
  }
  return j;
}

json method_json(const MethodReport &m) {
  std::vector<uint64_t> seeds;
  std::size_t finished = 0;
  for (const RunFolder &r : m.runs.runs) {
    seeds.push_back(r.seed);
    finished += r.finished() ? 1 : 0;
  }
  json curve = json::array();
  for (const CurvePoint &p : m.runs.curve) curve.push_back(curve_point_json(p));
  json j{{"method", m.runs.method},
         {"label", m.runs.label},
         {"seeds", seeds},
         {"runs", m.runs.runs.size()},
         {"finished", finished},
         {"final_steps", m.final.steps},
         {"final_seeds", m.final.seeds},
         {"mean_return", m.final.mean_return.mean},
         {"std_return", m.final.mean_return.std},
         {"mean_abs_error_cm", m.final.mean_abs_error_cm.mean},
         {"std_abs_error_cm", m.final.mean_abs_error_cm.std},
         {"samples_to_prior_level", m.to_prior_level ? samples_json(*m.to_prior_level) : json(nullptr)},
         {"samples_to_beat_prior", m.to_beat_prior ? samples_json(*m.to_beat_prior) : json(nullptr)},
         {"curve", curve},
         {"tracking", m.closed_loop ? tracking_json(*m.closed_loop) : json(nullptr)},
         {"evaluation_set", m.closed_loop ? evaluation_set_json(*m.closed_loop) : json(nullptr)}};
  json dirs = json::array();
  for (const RunFolder &r : m.runs.runs) dirs.push_back(r.dir);
  j["run_folders"] = dirs;
  return j;
}

json baseline_json(const BaselineReport &b) {
  return {{"name", b.folder.id},
          {"label", b.folder.label},
          {"episodes", b.folder.episodes},
          {"mean_return", b.folder.mean_return},
          {"std_return", b.folder.std_return},
          {"mean_abs_error_cm", b.folder.mean_abs_error_cm},
          {"std_abs_error_cm", b.folder.std_abs_error_cm},
          {"folder", b.folder.dir},
          {"tracking", b.closed_loop ? tracking_json(*b.closed_loop) : json(nullptr)},
          {"evaluation_set", b.closed_loop ? evaluation_set_json(*b.closed_loop) : json(nullptr)}};
}

void write(const std::string &out_dir, const std::string &name, const std::string &text,
           std::vector<std::string> &files) {
  write_file_atomic((fs::path(out_dir) / name).string(), text);
  files.push_back(name);
}

// The per-method and per-baseline table: final figures, samples to the
// prior's level, tracking and evaluation-set metrics.
std::string methods_csv(const ReportData &d) {
  std::string csv =
      "kind,method,label,seeds,finished,final_steps,mean_return,std_return,mean_abs_error_cm,std_abs_error_cm,"
      "prior_level_abs_error_cm,samples_to_prior_level,samples_to_prior_level_seed_mean,seeds_at_prior_level,"
      "samples_to_beat_prior,samples_to_beat_prior_seed_mean,seeds_beating_prior,"
      "tracking_seed,tracking_iae_cm_s,tracking_mean_abs_error_cm,tracking_overshoot_pct_mean,tracking_overshoot_pct_max,"
      "tracking_settling_time_s_mean,tracking_settling_time_s_max,tracking_segments_settled,tracking_segments_rated,"
      "tracking_steady_state_error_cm,tracking_input_total_variation_v,tracking_saturation_time_s,"
      "tracking_saturation_fraction,evaluation_seeds";
  for (const SeedFigure &f : seed_figures())
    csv += std::string(",evaluation_mean_") + f.key + ",evaluation_std_" + f.key;
  csv += "\n";
  auto closed_loop_cells = [&](const std::optional<ControllerRuns> &c) {
    std::string s;
    if (!c) {
      s = std::string(13, ',') + "," + std::string(2 * seed_figures().size(), ',');
      return s;
    }
    const TrajectoryMetrics &t = c->tracking_metrics;
    s += "," + cell(c->tracking_seed) + "," + cell(t.iae) + "," + cell(t.mean_abs_error) + "," +
         cell(t.overshoot_pct_mean) + "," + cell(t.overshoot_pct_max) + "," + cell(t.settling_time_s_mean) +
         "," + cell(t.settling_time_s_max) + "," + cell(t.segments_settled) + "," + cell(t.segments_rated) +
         "," + cell(t.steady_state_error_mean) + "," + cell(t.input_total_variation) + "," +
         cell(t.saturation_time_s) + "," + cell(t.saturation_fraction) + "," + cell(c->evaluation.size());
    for (const SeedFigure &f : seed_figures()) {
      const std::optional<Spread> sp = across_seeds(*c, f);
      s += "," + (sp ? cell(sp->mean) : std::string()) + "," + (sp ? cell(sp->std) : std::string());
    }
    return s;
  };
  const std::optional<double> level =
      d.reference ? std::optional<double>(d.baselines[*d.reference].folder.mean_abs_error_cm) : std::nullopt;
  for (const MethodReport &m : d.methods) {
    std::size_t finished = 0;
    for (const RunFolder &r : m.runs.runs) finished += r.finished() ? 1 : 0;
    csv += "method," + cell_text(m.runs.method) + "," + cell_text(m.runs.label) + "," +
           cell(m.runs.runs.size()) + "," + cell(finished) + "," + std::to_string(m.final.steps) + "," +
           cell(m.final.mean_return.mean) + "," + cell(m.final.mean_return.std) + "," +
           cell(m.final.mean_abs_error_cm.mean) + "," + cell(m.final.mean_abs_error_cm.std) + "," +
           cell(level);
    for (const std::optional<SamplesToLevel> *s : {&m.to_prior_level, &m.to_beat_prior}) {
      if (*s)
        csv +=
            "," + cell((*s)->of_mean) + "," + cell((*s)->mean_over_seeds) + "," + cell((*s)->seeds_reached);
      else
        csv += ",,,";
    }
    csv += closed_loop_cells(m.closed_loop) + "\n";
  }
  for (const BaselineReport &b : d.baselines) {
    csv += "baseline," + cell_text(b.folder.id) + "," + cell_text(b.folder.label) + ",,,," +
           cell(b.folder.mean_return) + "," + cell(b.folder.std_return) + "," +
           cell(b.folder.mean_abs_error_cm) + "," + cell(b.folder.std_abs_error_cm) + "," + cell(level) +
           ",,,,,,";
    csv += closed_loop_cells(b.closed_loop) + "\n";
  }
  return csv;
}

std::string segments_csv(const ReportData &d) {
  std::string csv =
      "controller,label,segment,start_time_s,setpoint_cm,step_size_cm,iae_cm_s,mean_abs_error_cm,overshoot_cm,"
      "overshoot_pct,settling_time_s,steady_state_error_cm,input_total_variation_v,saturation_time_s\n";
  auto rows = [&](const std::string &id, const std::optional<ControllerRuns> &c) {
    if (!c) return;
    std::size_t i = 0;
    for (const SegmentMetrics &s : c->tracking_metrics.segments)
      csv += cell_text(id) + "," + cell_text(c->label) + "," + std::to_string(++i) + "," +
             cell(s.start_time_s) + "," + cell(s.setpoint) + "," + cell(s.step_size) + "," + cell(s.iae) +
             "," + cell(s.mean_abs_error) + "," + cell(s.overshoot) + "," + cell(s.overshoot_pct) + "," +
             cell(s.settling_time_s) + "," + cell(s.steady_state_error) + "," +
             cell(s.input_total_variation) + "," + cell(s.saturation_time_s) + "\n";
  };
  for (const BaselineReport &b : d.baselines) rows(b.folder.id, b.closed_loop);
  for (const MethodReport &m : d.methods) rows(m.runs.method, m.closed_loop);
  return csv;
}

}  // namespace

json summary_json(const ReportData &d) {
  json methods = json::array(), baselines = json::array();
  for (const MethodReport &m : d.methods) methods.push_back(method_json(m));
  for (const BaselineReport &b : d.baselines) baselines.push_back(baseline_json(b));
  std::size_t runs = 0;
  for (const MethodReport &m : d.methods) runs += m.runs.runs.size();
  json prior = nullptr;
  if (d.reference) {
    const BaselineFolder &b = d.baselines[*d.reference].folder;
    prior = {
        {"baseline", b.label}, {"mean_return", b.mean_return}, {"mean_abs_error_cm", b.mean_abs_error_cm}};
  }
  return {{"experiment", d.experiment},
          {"sources", d.sources},
          {"runs", runs},
          {"prior_level", prior},
          {"methods", methods},
          {"baselines", baselines},
          {"tracking_run",
           {{"setpoints_cm", d.tracking.setpoints},
            {"steps_each", d.tracking.steps_each},
            {"initial_state", "all zero (empty tanks)"}}},
          {"metric_conventions",
           {{"settling_band_pct_of_step", 100.0 * d.metrics.settling_band},
            {"steady_state_fraction_of_segment", d.metrics.steady_state_fraction},
            {"min_step_for_relative_figures_cm", d.metrics.min_step},
            {"input_min", d.input_bounds.min},
            {"input_max", d.input_bounds.max},
            {"output", d.output_name + " (" + d.output_unit + ")"},
            {"input", d.input_name + " (" + d.input_unit + ")"}}},
          {"warnings", d.warnings}};
}

std::vector<std::string> write_summary_csvs(const ReportData &d, const std::string &out_dir) {
  std::vector<std::string> files;
  std::string curves = "method,label,steps,seeds,mean_return,std_return,mean_abs_error_cm,std_abs_error_cm\n";
  for (const MethodReport &m : d.methods)
    for (const CurvePoint &p : m.runs.curve)
      curves += cell_text(m.runs.method) + "," + cell_text(m.runs.label) + "," + std::to_string(p.steps) +
                "," + cell(p.seeds) + "," + cell(p.mean_return.mean) + "," + cell(p.mean_return.std) + "," +
                cell(p.mean_abs_error_cm.mean) + "," + cell(p.mean_abs_error_cm.std) + "\n";
  write(out_dir, "summary.csv", curves, files);
  write(out_dir, "summary_methods.csv", methods_csv(d), files);
  write(out_dir, "tracking_segments.csv", segments_csv(d), files);
  return files;
}

}  // namespace aidrl::report_detail
