#include <aidrl/core/errors.hpp>
#include <aidrl/core/task.hpp>

#include "schema_builder.hpp"

#include <algorithm>
#include <cmath>

namespace aidrl {

const Schema &task_schema() {
  static const Schema schema =
      detail::SchemaBuilder("[task]")
          .integer("episode_steps", 200, 1, 1e9, "steps", "Length T of an episode in samples (TASK.md: 200 = 400 s).")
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
          .real("action_scale", 5.0, 0.0, HUGE_VAL, "input unit",
                "Input per unit of learner action: u = u_prior + action_scale * a (TASK.md: 5 V).")
          .real("action_offset", 5.0, -HUGE_VAL, HUGE_VAL, "input unit",
                "Input at zero action when there is no prior: u = action_offset + action_scale * a (TASK.md: 5 V).")
          .text("reward", "abs_error", "abs_error|squared_error",
                "Reward after each step: -|r - y| (TASK.md) or -(r - y)^2, summed over outputs.")
          .boolean("integral_error", false,
                   "Add the integrated tracking error z = sum(e*Ts) to the observation (the follow-up paper's "
                   "integrator input); it stops integrating while the input is saturated against it (anti-windup).")
          .real("integral_scale", 100.0, 1e-9, HUGE_VAL, "output unit*s",
                "The integrated error is observed as z / integral_scale; pick it so that typical |z| maps to about 1.")
          .real("integral_clip", 3.0, 0.0, HUGE_VAL, "",
                "The scaled integrated error is clipped to +-integral_clip in the observation (0: no clipping).")
          .build();
  return schema;
}

Task Task::from_params(const ParamSet &p, const PlantInfo &plant) {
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
      throw ManifestError("[task] setpoint_min must be below setpoint_max (got " + std::to_string(t.setpoint_min[i]) +
                          " and " + std::to_string(t.setpoint_max[i]) + ")");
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

void Task::observe(const double *x, const double *r, const double *z, uint32_t nx, uint32_t ny, double *obs) const {
  // Linear map of each nominal range onto [-1, 1], not clipped (TASK.md).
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
