// Tracking runs: the plan of a manifest's [tracking] section (defaults from
// the plant and the task) and the run itself, shared by `aidrl simulate`,
// the report and experiments.
#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/quote.hpp>
#include <aidrl/core/stop_request.hpp>
#include <aidrl/core/tracking.hpp>

#include "schema_builder.hpp"

#include <climits>
#include <cmath>
#include <cstdio>

namespace aidrl {

int TrackingPlan::total_steps() const { return static_cast<int>(setpoints.size()) * steps_each; }

const std::vector<double> &default_setpoint_fractions() {
  static const std::vector<double> fractions{0.2, 0.6, 0.9, 0.4, 0.1};
  return fractions;
}

const Schema &tracking_schema() {
  static const Schema schema =
      detail::SchemaBuilder("[tracking]")
          .real_list(
              "setpoints", nullptr, -HUGE_VAL, HUGE_VAL, "output unit",
              "Set points held in turn, steps_each samples each: a list for a plant with one output "
              "(setpoints = [20, 60, 45]), one list per output, all of one length, for several "
              "(setpoints = [[5, 10], [8, 12]]). Each inside the output's nominal range widened by its "
              "width on each side; default: 0.2, 0.6, 0.9, 0.4 and 0.1 of each output's nominal range.",
              AIDRL_PARAM_FLAG_OPTIONAL)
          .integer("steps_each", 0, 1, 1e9, "samples",
                   "Samples each set point is held; default: [task] episode_steps.",
                   AIDRL_PARAM_FLAG_OPTIONAL)
          .real_list(
              "start_state", nullptr, -HUGE_VAL, HUGE_VAL, "state unit",
              "State the run starts from: one number for every state or one per state, inside each "
              "state's nominal range widened by its width on each side; default: the plant's nominal "
              "start state (its declared state_start, else the middle of each state range). A real-time "
              "plant starts from the state it is in and takes none.",
              AIDRL_PARAM_FLAG_OPTIONAL)
          .build();
  return schema;
}

namespace {

constexpr const char *kSection = "tracking";

// A quantity with its unit, "x1 = 0 cm" (or "x1 = 0"), to four significant
// digits for titles and report text (an equilibrium's 12.441864220183486 cm overflows a title).
std::string named_value(const std::string &name, double value, const std::string &unit) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return printable(name) + " = " + text + (unit.empty() ? "" : " " + printable(unit));
}

std::string list_of_names(const std::vector<std::string> &names) {
  std::string out;
  for (const std::string &n : names) out += (out.empty() ? "" : ", ") + printable(n);
  return out;
}

// "file:line: [tracking] key: " for messages (the line 0 of an override
// says so, as the manifest's own messages do).
std::string where(const Manifest &m, int line, const std::string &key) {
  const std::string file = printable(m.path(), kQuotePathMaxBytes);
  return (line > 0 ? file + ":" + std::to_string(line) : file + " (command-line override)") +
         ": [tracking] " + key + ": ";
}

std::vector<std::vector<double>> default_setpoints(const PlantInfo &plant) {
  std::vector<std::vector<double>> segments;
  for (double f : default_setpoint_fractions()) {
    std::vector<double> r(plant.n_output);
    // In tenths of the range, so the double tank's [0, 10] cm gives exactly 2, 6, 9, 4, 1.
    const double tenths = std::round(f * 10.0);
    for (uint32_t j = 0; j < plant.n_output; ++j)
      r[j] = plant.output_min[j] + (plant.output_max[j] - plant.output_min[j]) * tenths / 10.0;
    segments.push_back(std::move(r));
  }
  return segments;
}

// The per-output rows of the manifest, turned into segments (one set point
// per output each).
std::vector<std::vector<double>> segments_of(const Manifest &m, const std::vector<ManifestRow> &rows,
                                             const PlantInfo &plant) {
  if (rows.size() != plant.n_output) {
    const std::string example =
        plant.n_output == 1 ? "setpoints = [20, 60, 45]" : "setpoints = [[5, 10], [8, 12]]";
    throw ManifestError(where(m, rows.front().line, "setpoints") + std::to_string(rows.size()) +
                        (rows.size() == 1 ? " list" : " lists") + " of set points, but the plant has " +
                        std::to_string(plant.n_output) + (plant.n_output == 1 ? " output (" : " outputs (") +
                        list_of_names(plant.output_names) + "); give one list per output, e.g. " + example);
  }
  const std::size_t n = rows.front().values.size();
  std::vector<std::vector<double>> segments(n, std::vector<double>(plant.n_output));
  for (uint32_t j = 0; j < plant.n_output; ++j) {
    const ManifestRow &row = rows[j];
    if (row.values.empty() || row.values.size() != n)
      throw ManifestError(where(m, row.line, "setpoints") + "the list of output " +
                          printable(plant.output_names[j]) + " has " + std::to_string(row.values.size()) +
                          " set points, the first list " + std::to_string(n) +
                          "; give every output the same number of set points, at least one");
    for (std::size_t s = 0; s < n; ++s) {
      const std::string problem = setpoint_problem(plant, j, row.values[s]);
      if (!problem.empty()) throw ManifestError(where(m, row.line, "setpoints") + problem);
      segments[s][j] = row.values[s];
    }
  }
  return segments;
}

// The start state given in the manifest (one value broadcasts), checked
// against the plant.
std::vector<double> start_state_of(const Manifest &m, const ParamValue &given, const PlantInfo &plant) {
  const std::string at = where(m, given.line, "start_state");
  if (!plant.simulator)
    throw ManifestError(at + "the plant is " + (plant.realtime ? "a real-time device" : "not a simulator") +
                        ": it starts from the state it is in, which is measured; remove start_state");
  std::vector<double> x = given.list;
  if (x.size() == 1) x.assign(plant.n_state, x.front());
  if (x.size() != plant.n_state)
    throw ManifestError(at + std::to_string(given.list.size()) + " values, but the plant has " +
                        std::to_string(plant.n_state) + " states (" + list_of_names(plant.state_names) +
                        "); give one number for every state or one per state");
  for (uint32_t i = 0; i < plant.n_state; ++i) {
    const std::string problem = initial_state_problem(plant, i, x[i]);
    if (!problem.empty()) throw ManifestError(at + problem);
  }
  return x;
}

// The plant's own start: its declared nominal start state, or (a real-time
// plant) the state it is in.
void set_plant_start(const PlantInfo &plant, TrackingPlan &plan) {
  if (!plant.simulator) {
    plan.start_state.clear();
    plan.start_description = "the state the plant is in (measured)";
    return;
  }
  plan.start_state = plant.state_start;
  plan.start_description = describe_start_state(
      plant, plan.start_state,
      plant.state_start_declared
          ? "the plant's nominal start state"
          : "the middle of each state's nominal range (the plant declares no start state)");
}

// The run's samples must fit an int (the step counter); key and line name
// the value that made it too long.
void require_total_fits(const Manifest &m, const TrackingPlan &plan, const std::string &key, int line) {
  const long long total = static_cast<long long>(plan.setpoints.size()) * plan.steps_each;
  if (total > INT_MAX)
    throw ManifestError(where(m, line, key) + std::to_string(plan.setpoints.size()) + " set points of " +
                        std::to_string(plan.steps_each) + " samples are " + std::to_string(total) +
                        " samples, more than a run can hold (" + std::to_string(INT_MAX) +
                        "); hold each for fewer samples");
}

}  // namespace

std::string describe_start_state(const PlantInfo &plant, const std::vector<double> &state,
                                 const std::string &what) {
  std::string values;
  for (std::size_t i = 0; i < state.size(); ++i)
    values += (i ? ", " : "") +
              named_value(i < plant.state_names.size() ? plant.state_names[i] : "x" + std::to_string(i + 1),
                          state[i], i < plant.state_units.size() ? plant.state_units[i] : "");
  return what + " (" + values + ")";
}

TrackingPlan default_tracking_plan(const PlantInfo &plant, const Task &task) {
  TrackingPlan plan;
  plan.setpoints = default_setpoints(plant);
  plan.steps_each = task.episode_steps;
  set_plant_start(plant, plan);
  return plan;
}

TrackingPlan tracking_plan(const Manifest &m, const PlantInfo &plant, const Task &task) {
  const ParamSet values = m.resolve(kSection, tracking_schema(), {"setpoints"});
  TrackingPlan plan = default_tracking_plan(plant, task);
  const std::vector<ManifestRow> rows = m.number_rows(kSection, "setpoints");
  if (!rows.empty()) plan.setpoints = segments_of(m, rows, plant);
  if (values.has("steps_each")) {
    plan.steps_each = static_cast<int>(values.integer("steps_each"));
    require_total_fits(m, plan, "steps_each", values.at("steps_each").line);
  } else if (!rows.empty()) {
    require_total_fits(m, plan, "setpoints", rows.front().line);
  }
  if (values.has("start_state")) {
    const std::vector<double> given = start_state_of(m, values.at("start_state"), plant);
    // A resolved manifest (a run folder's) writes the plant's own start
    // out; it is still the plant's start, and the report says so.
    if (given != plan.start_state) {
      plan.start_state = given;
      plan.start_description = describe_start_state(plant, plan.start_state, "the start state of [tracking]");
    }
  }
  return plan;
}

namespace {

std::string toml_list(const std::vector<double> &values) {
  ParamValue v;
  v.type = AIDRL_PARAM_REAL_LIST;
  v.list = values;
  return format_value(v);
}

}  // namespace

std::string tracking_toml(const TrackingPlan &plan, const PlantInfo &plant) {
  // One list per output (the manifest's form), the outer list only with several.
  std::string setpoints;
  for (uint32_t j = 0; j < plant.n_output; ++j) {
    std::vector<double> row;
    for (const std::vector<double> &segment : plan.setpoints) row.push_back(segment.at(j));
    setpoints += (j ? ", " : "") + toml_list(row);
  }
  if (plant.n_output > 1) setpoints = "[" + setpoints + "]";
  std::string text = "setpoints = " + setpoints + "  # output unit\n" +
                     "steps_each = " + std::to_string(plan.steps_each) + "  # samples\n";
  if (!plan.start_state.empty()) text += "start_state = " + toml_list(plan.start_state) + "  # state unit\n";
  return text;
}

namespace {

// The plan must fit the plant it runs on (a plan made for another plant, or
// by hand, is a programming error, not a manifest's).
void require_plan_fits(const PlantInfo &plant, const TrackingPlan &plan) {
  if (plan.setpoints.empty() || plan.steps_each <= 0)
    throw Error("the tracking run needs at least one set point and steps_each > 0 (it has " +
                std::to_string(plan.setpoints.size()) + " set points of " + std::to_string(plan.steps_each) +
                " samples)");
  for (std::size_t s = 0; s < plan.setpoints.size(); ++s)
    if (plan.setpoints[s].size() != plant.n_output)
      throw Error("the tracking run's set point " + std::to_string(s + 1) + " has " +
                  std::to_string(plan.setpoints[s].size()) + " values; the plant has " +
                  std::to_string(plant.n_output) + " outputs");
  if (!plan.start_state.empty() && plan.start_state.size() != plant.n_state)
    throw Error("the tracking run's start state has " + std::to_string(plan.start_state.size()) +
                " values; the plant has " + std::to_string(plant.n_state) + " states");
}

}  // namespace

void run_tracking(ClosedLoop &loop, const PlantInfo &plant, const TrackingPlan &plan, uint64_t seed,
                  const StopFlag *stop, const TrackingCallback &on_sample) {
  require_plan_fits(plant, plan);
  const int total = plan.total_steps();
  const double *x0 = plan.start_state.empty() ? nullptr : plan.start_state.data();
  loop.start(seed, x0, plan.setpoints.front().data());
  if (on_sample) on_sample(loop, TrackingSample{0, 0, 0.0});
  int step = 0;
  for (std::size_t s = 0; s < plan.setpoints.size(); ++s) {
    if (s > 0) loop.set_setpoint(plan.setpoints[s].data());
    for (int k = 0; k < plan.steps_each; ++k) {
      // Checked before each sample: a real-time plant stops within one.
      if (stop_requested(stop))
        throw StopRequested("stopped on request during the tracking run at sample " + std::to_string(step) +
                            " of " + std::to_string(total));
      const double reward = loop.step(false, false, false);
      ++step;
      if (on_sample) on_sample(loop, TrackingSample{step, s, reward});
    }
  }
}

}  // namespace aidrl
