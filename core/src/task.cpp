#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/quote.hpp>
#include <aidrl/core/task.hpp>

#include "schema_builder.hpp"

#include <algorithm>
#include <cmath>

namespace aidrl {

const Schema &task_schema() {
  static const Schema schema =
      detail::SchemaBuilder("[task]")
          .integer("episode_steps", 200, 1, 1e9, "steps",
                   "Length T of an episode in samples (docs/canonical-task.md: 200 = 400 s).")
          .real("setpoint_min", 0, -HUGE_VAL, HUGE_VAL, "output unit",
                "Lower end of the set-point range episodes draw from and observations are scaled by; "
                "default: the plant's nominal output range.",
                AIDRL_PARAM_FLAG_OPTIONAL)
          .real("setpoint_max", 0, -HUGE_VAL, HUGE_VAL, "output unit",
                "Upper end of the set-point range; default: the plant's nominal output range.",
                AIDRL_PARAM_FLAG_OPTIONAL)
          .real("initial_state_min", 0, -HUGE_VAL, HUGE_VAL, "state unit",
                "Lower end of the range initial states are drawn from (every state); default: the plant's "
                "nominal state range.",
                AIDRL_PARAM_FLAG_OPTIONAL)
          .real("initial_state_max", 0, -HUGE_VAL, HUGE_VAL, "state unit",
                "Upper end of the initial-state range; default: the plant's nominal state range.",
                AIDRL_PARAM_FLAG_OPTIONAL)
          .real(
              "action_scale", 5.0, 0.0, HUGE_VAL, "input unit",
              "Input per unit of learner action: u = u_prior + action_scale * a (docs/canonical-task.md: 5 V).")
          .real(
              "action_offset", 5.0, -HUGE_VAL, HUGE_VAL, "input unit",
              "Input at zero action when there is no prior: u = action_offset + action_scale * a (docs/canonical-task.md: 5 V).")
          .text(
              "reward", "abs_error", "abs_error|squared_error",
              "Reward after each step: -|r - y| (docs/canonical-task.md) or -(r - y)^2, summed over outputs.")
          .boolean(
              "integral_error", false,
              "Add the integrated tracking error z = sum(e*Ts) to the observation (the follow-up paper's "
              "integrator input); it stops integrating while the input is saturated against it (anti-windup).")
          .real(
              "integral_scale", 100.0, 1e-9, HUGE_VAL, "output unit*s",
              "The integrated error is observed as z / integral_scale; pick it so that typical |z| maps to about 1.")
          .real(
              "integral_clip", 3.0, 0.0, HUGE_VAL, "",
              "The scaled integrated error is clipped to +-integral_clip in the observation (0: no clipping).")
          .build();
  return schema;
}

ValueLimits admissible_limits(double nominal_min, double nominal_max) {
  const double width = nominal_max - nominal_min;
  if (!(width > 0.0) || !std::isfinite(width)) return {nominal_min, nominal_max};
  return {nominal_min - width, nominal_max + width};
}

namespace {

/// " cm", or "" for a quantity without a unit.
std::string unit_suffix(const std::string &unit) {
  return unit.empty() ? std::string() : " " + printable(unit);
}

/// Why value is not admissible for a quantity with this nominal range (what:
/// "set point", "initial value"; of: "output x2", "state x1"), or "".
std::string range_problem(const std::string &what, const std::string &of, const std::string &unit,
                          double nominal_min, double nominal_max, double value) {
  const std::string u = unit_suffix(unit);
  if (!std::isfinite(value)) return what + " " + csv_number(value) + " of " + of + " is not a finite number";
  const ValueLimits limits = admissible_limits(nominal_min, nominal_max);
  if (value >= limits.lo && value <= limits.hi) return {};
  return what + " " + csv_number(value) + u + " of " + of + " is outside [" + csv_number(limits.lo) + ", " +
         csv_number(limits.hi) + "]" + u + ", the plant's nominal range [" + csv_number(nominal_min) + ", " +
         csv_number(nominal_max) + "]" + u + " widened by its width on each side";
}

/// names[i], or "" for a PlantInfo built without names (as in tests).
std::string entry(const std::vector<std::string> &names, uint32_t i) {
  return i < names.size() ? names[i] : "";
}

/// "output x2", or "output 1" when the plant gave no name.
std::string quantity(const char *kind, const std::vector<std::string> &names, uint32_t i) {
  const std::string name = entry(names, i);
  return std::string(kind) + " " + (name.empty() ? std::to_string(i + 1) : printable(name));
}

/// "file:line" of a [task] value, as the manifest's own messages say it.
std::string where_given(const std::string &manifest_path, const ParamValue &value) {
  const std::string file =
      manifest_path.empty() ? std::string("manifest") : printable(manifest_path, kQuotePathMaxBytes);
  return value.line > 0 ? file + ":" + std::to_string(value.line) : file + " (command-line override)";
}

}  // namespace

std::string setpoint_problem(const PlantInfo &plant, uint32_t output, double value) {
  return range_problem("set point", quantity("output", plant.output_names, output),
                       entry(plant.output_units, output), plant.output_min.at(output),
                       plant.output_max.at(output), value);
}

std::string initial_state_problem(const PlantInfo &plant, uint32_t state, double value) {
  return range_problem("initial value", quantity("state", plant.state_names, state),
                       entry(plant.state_units, state), plant.state_min.at(state), plant.state_max.at(state),
                       value);
}

void require_admissible_setpoints(const PlantInfo &plant, const std::vector<double> &values,
                                  const std::string &source) {
  for (double v : values)
    for (uint32_t j = 0; j < plant.n_output; ++j)
      if (std::string problem = setpoint_problem(plant, j, v); !problem.empty())
        throw ManifestError(source + ": " + problem);
}

void require_admissible_initial_state(const PlantInfo &plant, const std::vector<double> &x0,
                                      const std::string &source) {
  for (uint32_t i = 0; i < plant.n_state && i < x0.size(); ++i)
    if (std::string problem = initial_state_problem(plant, i, x0[i]); !problem.empty())
      throw ManifestError(source + ": " + problem);
}

// Checks [task] key (a set-point or initial-state limit, one value for every
// output or state) against what the plant admits.
static void check_task_limit(const ParamSet &p, const std::string &key, const PlantInfo &plant,
                             bool of_outputs, const std::string &manifest_path) {
  if (!p.has(key)) return;
  const ParamValue &value = p.at(key);
  const uint32_t n = of_outputs ? plant.n_output : plant.n_state;
  for (uint32_t i = 0; i < n; ++i) {
    const std::string problem =
        of_outputs ? setpoint_problem(plant, i, value.number) : initial_state_problem(plant, i, value.number);
    if (!problem.empty())
      throw ManifestError(where_given(manifest_path, value) + ": [task] " + key + ": " + problem +
                          "; give a value inside it, or leave " + key + " out to use the nominal range");
  }
}

Task Task::from_params(const ParamSet &p, const PlantInfo &plant, const std::string &manifest_path) {
  check_task_limit(p, "setpoint_min", plant, true, manifest_path);
  check_task_limit(p, "setpoint_max", plant, true, manifest_path);
  check_task_limit(p, "initial_state_min", plant, false, manifest_path);
  check_task_limit(p, "initial_state_max", plant, false, manifest_path);
  Task t;
  t.episode_steps = static_cast<int>(p.integer("episode_steps"));
  t.setpoint_min = plant.output_min;
  t.setpoint_max = plant.output_max;
  if (auto v = p.optional_real("setpoint_min")) t.setpoint_min.assign(plant.n_output, *v);
  if (auto v = p.optional_real("setpoint_max")) t.setpoint_max.assign(plant.n_output, *v);
  t.initial_min = plant.state_min;
  t.initial_max = plant.state_max;
  if (auto v = p.optional_real("initial_state_min")) t.initial_min.assign(plant.n_state, *v);
  if (auto v = p.optional_real("initial_state_max")) t.initial_max.assign(plant.n_state, *v);
  t.obs_state_min = plant.state_min;
  t.obs_state_max = plant.state_max;
  for (uint32_t i = 0; i < plant.n_output; ++i)
    if (!(t.setpoint_min[i] < t.setpoint_max[i]))
      throw ManifestError("[task] setpoint_min must be below setpoint_max (got " +
                          std::to_string(t.setpoint_min[i]) + " and " + std::to_string(t.setpoint_max[i]) +
                          ")");
  for (uint32_t i = 0; i < plant.n_state; ++i) {
    if (!(t.initial_min[i] <= t.initial_max[i]))
      throw ManifestError("[task] initial_state_min must not exceed initial_state_max");
    if (!(t.obs_state_min[i] < t.obs_state_max[i]))
      throw PluginError("plant declares an empty nominal range for state " + plant.state_names[i] +
                        "; observations cannot be scaled");
  }
  t.action_scale = p.real("action_scale");
  t.action_offset = p.real("action_offset");
  t.reward = p.text("reward") == "squared_error" ? RewardKind::SquaredError : RewardKind::AbsError;
  t.integral_error = p.boolean("integral_error");
  t.integral_scale = p.real("integral_scale");
  t.integral_clip = p.real("integral_clip");
  return t;
}

void Task::observe(const double *x, const double *r, const double *z, uint32_t nx, uint32_t ny,
                   double *obs) const {
  // Linear map of each nominal range onto [-1, 1], not clipped (docs/canonical-task.md).
  for (uint32_t i = 0; i < nx; ++i)
    obs[i] = 2.0 * (x[i] - obs_state_min[i]) / (obs_state_max[i] - obs_state_min[i]) - 1.0;
  for (uint32_t j = 0; j < ny; ++j)
    obs[nx + j] = 2.0 * (r[j] - setpoint_min[j]) / (setpoint_max[j] - setpoint_min[j]) - 1.0;
  if (!integral_error) return;
  for (uint32_t j = 0; j < ny; ++j) {
    double v = z[j] / integral_scale;
    if (integral_clip > 0.0) v = std::clamp(v, -integral_clip, integral_clip);
    obs[nx + ny + j] = v;
  }
}

double Task::reward_of(const double *y, const double *r, uint32_t ny) const {
  double sum = 0.0;
  for (uint32_t j = 0; j < ny; ++j) {
    const double e = r[j] - y[j];
    sum += reward == RewardKind::AbsError ? std::fabs(e) : e * e;
  }
  return -sum;
}

}  // namespace aidrl
