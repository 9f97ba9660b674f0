#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/quote.hpp>
#include <aidrl/core/task.hpp>
#include <aidrl/sdk/format.hpp>

#include "schema_builder.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aidrl {

const Schema &task_schema() {
  static const Schema schema =
      detail::SchemaBuilder("[task]")
          .integer("episode_steps", 200, 1, 1e9, "samples",
                   "Length T of an episode in samples (T times the plant's sample time in seconds).")
          .real_list("setpoint_min", nullptr, -HUGE_VAL, HUGE_VAL, "output unit",
                     "Lower end of each output's set-point range, which episodes draw from and observations "
                     "are scaled by: one number for every output or a list with one per output, inside the "
                     "plant's nominal output range; default: that range.",
                     AIDRL_PARAM_FLAG_OPTIONAL)
          .real_list(
              "setpoint_max", nullptr, -HUGE_VAL, HUGE_VAL, "output unit",
              "Upper end of each output's set-point range (one number or one per output); default: the "
              "plant's nominal output range.",
              AIDRL_PARAM_FLAG_OPTIONAL)
          .real_list(
              "initial_state_min", nullptr, -HUGE_VAL, HUGE_VAL, "state unit",
              "Lower end of each state's initial range, which episodes draw from: one number for every "
              "state or a list with one per state, inside the plant's nominal state range; default: "
              "that range.",
              AIDRL_PARAM_FLAG_OPTIONAL)
          .real_list("initial_state_max", nullptr, -HUGE_VAL, HUGE_VAL, "state unit",
                     "Upper end of each state's initial range (one number or one per state); default: the "
                     "plant's nominal state range.",
                     AIDRL_PARAM_FLAG_OPTIONAL)
          .real_list(
              "action_scale", nullptr, 0.0, HUGE_VAL, "input unit",
              "Input per unit of learner action, per input: u = u_prior + action_scale * a (one number "
              "or one per input); default: half of each input's range.",
              AIDRL_PARAM_FLAG_OPTIONAL)
          .real_list("action_offset", nullptr, -HUGE_VAL, HUGE_VAL, "input unit",
                     "Input at zero action when there is no prior, per input: u = action_offset + "
                     "action_scale * a (one number or one per input); default: the middle of each input's "
                     "range.",
                     AIDRL_PARAM_FLAG_OPTIONAL)
          .real_list(
              "error_weights", "1", 0.0, HUGE_VAL, "",
              "Weight w_i of each output's error in the reward (one number or one per output; not all 0).")
          .text("reward", "abs_error", "abs_error|squared_error",
                "Reward after each step: -sum_i w_i |r_i - y_i| (abs_error, docs/canonical-task.md) or "
                "-sum_i w_i (r_i - y_i)^2 (squared_error).")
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

/// The manifest's name for messages.
std::string file_named(const std::string &manifest_path) {
  return manifest_path.empty() ? std::string("manifest") : printable(manifest_path, kQuotePathMaxBytes);
}

/// "file:line" of a [task] value, as the manifest's own messages say it.
std::string where_given(const std::string &manifest_path, const ParamValue &value) {
  const std::string file = file_named(manifest_path);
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

namespace {

/// The entries of the plant a per-entry [task] key holds one value for.
struct Entries {
  const char *kind;                       ///< "output", "state", "input"
  const std::vector<std::string> &names;  ///< may be empty (a PlantInfo built in a test)
  const std::vector<std::string> &units;
  uint32_t count;
};

Entries outputs_of(const PlantInfo &plant) {
  return {"output", plant.output_names, plant.output_units, plant.n_output};
}
Entries states_of(const PlantInfo &plant) {
  return {"state", plant.state_names, plant.state_units, plant.n_state};
}
Entries inputs_of(const PlantInfo &plant) {
  return {"input", plant.input_names, plant.input_units, plant.n_input};
}

/// "output x2" for entry i.
std::string entry_name(const Entries &of, uint32_t i) { return quantity(of.kind, of.names, i); }

/// "6 cm": a number with entry i's unit.
std::string with_unit(const Entries &of, uint32_t i, double value) {
  return sdk::format_number(value) + unit_suffix(entry(of.units, i));
}

/// "[0, 10] cm": a range with entry i's unit.
std::string range_with_unit(const Entries &of, uint32_t i, double lo, double hi) {
  return "[" + sdk::format_number(lo) + ", " + sdk::format_number(hi) + "]" + unit_suffix(entry(of.units, i));
}

/// "(x1, x2)", or "" when the plant gave no names.
std::string names_listed(const Entries &of) {
  std::string out;
  for (uint32_t i = 0; i < of.count; ++i) out += (i ? ", " : "") + printable(entry(of.names, i));
  return out.find_first_not_of(", ") == std::string::npos ? std::string() : " (" + out + ")";
}

/// The "file:line: [task] key: " that starts a message about a given key.
std::string key_prefix(const ParamSet &p, const std::string &key, const std::string &manifest_path) {
  return where_given(manifest_path, p.at(key)) + ": [task] " + key + ": ";
}

/// The values of per-entry key: its one number for every entry, or its list
/// of one per entry; fallback when the manifest leaves it out.
std::vector<double> per_entry(const ParamSet &p, const std::string &key, const Entries &of,
                              const std::string &manifest_path, std::vector<double> fallback) {
  if (!p.has(key)) return fallback;
  const std::vector<double> &given = p.at(key).list;
  if (given.size() == 1) return std::vector<double>(of.count, given.front());
  if (given.size() == of.count) return given;
  const std::string count = std::to_string(of.count) + " " + of.kind + (of.count == 1 ? "" : "s");
  const std::string fix = of.count == 1
                              ? "give one number" + names_listed(of)
                              : "give one number for every " + std::string(of.kind) + " or a list of " +
                                    std::to_string(of.count) + ", one per " + of.kind + names_listed(of);
  throw ManifestError(key_prefix(p, key, manifest_path) + std::to_string(given.size()) + " values for " +
                      count + "; " + fix);
}

/// Refuses a given limit outside its entry's nominal range [lo, hi]: the
/// plant's declared range is what episodes, observations and figures are
/// built for.
void require_nominal(const ParamSet &p, const std::string &key, const Entries &of,
                     const std::vector<double> &values, const std::vector<double> &lo,
                     const std::vector<double> &hi, const std::string &manifest_path) {
  if (!p.has(key)) return;
  for (uint32_t i = 0; i < of.count; ++i) {
    if (values[i] >= lo[i] && values[i] <= hi[i]) continue;
    if (!std::isfinite(values[i]))
      throw ManifestError(key_prefix(p, key, manifest_path) + sdk::format_number(values[i]) + " for " +
                          entry_name(of, i) +
                          " is not a finite number; give a value inside the plant's nominal range " +
                          range_with_unit(of, i, lo[i], hi[i]));
    throw ManifestError(key_prefix(p, key, manifest_path) + with_unit(of, i, values[i]) + " for " +
                        entry_name(of, i) + " is outside the plant's nominal range " +
                        range_with_unit(of, i, lo[i], hi[i]) + "; give a value inside it, or leave " + key +
                        " out to use that range");
  }
}

/// Refuses a nominal range the plant declares that cannot scale an
/// observation: empty, reversed or not finite. The plant's fault, not the
/// manifest's.
void require_scalable(const Entries &of, const std::vector<double> &lo, const std::vector<double> &hi) {
  for (uint32_t i = 0; i < of.count; ++i) {
    if (std::isfinite(lo[i]) && std::isfinite(hi[i]) && lo[i] < hi[i]) continue;
    throw PluginError("the plant declares the nominal range " + range_with_unit(of, i, lo[i], hi[i]) +
                      " for " + entry_name(of, i) +
                      ", which cannot scale an observation: it must be finite and its lower end below its "
                      "upper end");
  }
}

/// Refuses an empty range [mins[i], maxs[i]] from the manifest, naming the
/// key it gave (the lower one when it gave both).
void require_nonempty(const ParamSet &p, const std::string &min_key, const std::string &max_key,
                      const Entries &of, const std::vector<double> &mins, const std::vector<double> &maxs,
                      const std::string &manifest_path) {
  if (!p.has(min_key) && !p.has(max_key)) return;  // the plant's own range, already checked
  for (uint32_t i = 0; i < of.count; ++i) {
    if (mins[i] < maxs[i]) continue;
    const std::string key = p.has(min_key) ? min_key : max_key;
    throw ManifestError(key_prefix(p, key, manifest_path) + "the range " +
                        range_with_unit(of, i, mins[i], maxs[i]) + " of " + entry_name(of, i) +
                        " is empty: " + min_key + " must be below " + max_key);
  }
}

/// A range [lo[i], hi[i]] read from the manifest's min_key and max_key:
/// by default the plant's nominal range, and each limit inside it.
struct RangeKeys {
  const char *min_key, *max_key;
};
void resolve_range(const ParamSet &p, RangeKeys keys, const Entries &of,
                   const std::vector<double> &nominal_lo, const std::vector<double> &nominal_hi,
                   const std::string &manifest_path, std::vector<double> &lo, std::vector<double> &hi) {
  require_scalable(of, nominal_lo, nominal_hi);
  lo = per_entry(p, keys.min_key, of, manifest_path, nominal_lo);
  hi = per_entry(p, keys.max_key, of, manifest_path, nominal_hi);
  require_nominal(p, keys.min_key, of, lo, nominal_lo, nominal_hi, manifest_path);
  require_nominal(p, keys.max_key, of, hi, nominal_lo, nominal_hi, manifest_path);
  require_nonempty(p, keys.min_key, keys.max_key, of, lo, hi, manifest_path);
}

/// The default of an input key from each input's declared range: the middle
/// (action_offset) or half its width (action_scale). A plant without a
/// finite input range must be given the key.
std::vector<double> from_input_ranges(const ParamSet &p, const std::string &key, const PlantInfo &plant,
                                      bool half_width, const std::string &manifest_path) {
  std::vector<double> out(plant.n_input);
  const Entries of = inputs_of(plant);
  for (uint32_t k = 0; k < plant.n_input; ++k) {
    const double lo = plant.input_min[k], hi = plant.input_max[k];
    out[k] = half_width ? 0.5 * (hi - lo) : 0.5 * (lo + hi);
    const bool usable = std::isfinite(out[k]) && (!half_width || out[k] > 0.0);
    if (usable || p.has(key)) continue;
    throw ManifestError(file_named(manifest_path) + ": [task] " + key + ": the plant declares " +
                        "the range " + range_with_unit(of, k, lo, hi) + " for " + entry_name(of, k) +
                        ", which gives no default; give " + key + " in [task]");
  }
  return out;
}

/// The error weights: one per output, and not all zero (the reward would
/// then say nothing).
std::vector<double> resolve_weights(const ParamSet &p, const PlantInfo &plant,
                                    const std::string &manifest_path) {
  std::vector<double> w = per_entry(p, "error_weights", outputs_of(plant), manifest_path,
                                    std::vector<double>(plant.n_output, 1.0));
  if (std::any_of(w.begin(), w.end(), [](double v) { return v > 0.0; })) return w;
  throw ManifestError(key_prefix(p, "error_weights", manifest_path) +
                      "every weight is 0, so the reward would be 0 whatever the plant does; give at least "
                      "one output a weight above 0");
}

}  // namespace

Task Task::from_params(const ParamSet &p, const PlantInfo &plant, const std::string &manifest_path) {
  Task t;
  t.episode_steps = static_cast<int>(p.integer("episode_steps"));
  resolve_range(p, {"setpoint_min", "setpoint_max"}, outputs_of(plant), plant.output_min, plant.output_max,
                manifest_path, t.setpoint_min, t.setpoint_max);
  resolve_range(p, {"initial_state_min", "initial_state_max"}, states_of(plant), plant.state_min,
                plant.state_max, manifest_path, t.initial_min, t.initial_max);
  // The plant's declared state range scales the observation (no manifest key).
  t.obs_state_min = plant.state_min;
  t.obs_state_max = plant.state_max;
  t.action_scale = per_entry(p, "action_scale", inputs_of(plant), manifest_path,
                             from_input_ranges(p, "action_scale", plant, true, manifest_path));
  t.action_offset = per_entry(p, "action_offset", inputs_of(plant), manifest_path,
                              from_input_ranges(p, "action_offset", plant, false, manifest_path));
  t.error_weights = resolve_weights(p, plant, manifest_path);
  t.reward = p.text("reward") == "squared_error" ? RewardKind::SquaredError : RewardKind::AbsError;
  t.integral_error = p.boolean("integral_error");
  t.integral_scale = p.real("integral_scale");
  t.integral_clip = p.real("integral_clip");
  return t;
}

std::vector<ObservationEntry> Task::observation_layout(const PlantInfo &plant) const {
  using Kind = ObservationEntry::Kind;
  std::vector<ObservationEntry> out;
  for (uint32_t i = 0; i < plant.n_state; ++i)
    out.push_back({Kind::State, i, obs_state_min[i], obs_state_max[i], 0.0, 0.0});
  for (uint32_t j = 0; j < plant.n_output; ++j)
    out.push_back({Kind::Setpoint, j, setpoint_min[j], setpoint_max[j], 0.0, 0.0});
  if (integral_error)
    for (uint32_t j = 0; j < plant.n_output; ++j)
      out.push_back({Kind::IntegralError, j, 0.0, 0.0, integral_scale, integral_clip});
  return out;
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
  if (ny != error_weights.size())
    throw std::logic_error("Task::reward_of: " + std::to_string(ny) + " outputs, " +
                           std::to_string(error_weights.size()) + " error weights");
  double sum = 0.0;
  for (uint32_t j = 0; j < ny; ++j) {
    const double e = r[j] - y[j];
    sum += error_weights[j] * (reward == RewardKind::AbsError ? std::fabs(e) : e * e);
  }
  return -sum;
}

}  // namespace aidrl
