/// @file task.hpp
/// The set-point task: how episodes start, what the reward is, how the
/// learner's observation and action map to the plant. The core's [task]
/// section; every number is a manifest parameter with TASK.md's value.
#pragma once

#include <aidrl/core/components.hpp>
#include <aidrl/core/params.hpp>

#include <string>
#include <vector>

namespace aidrl {

/// The schema of the [task] section.
const Schema &task_schema();

/// The reward after each step.
enum class RewardKind { AbsError, SquaredError };

/// A resolved task for a given plant.
struct Task {
  int episode_steps = 200;                   ///< T
  std::vector<double> setpoint_min, setpoint_max;  ///< per output
  std::vector<double> initial_min, initial_max;    ///< per state
  std::vector<double> obs_state_min, obs_state_max;  ///< normalisation ranges
  double action_scale = 5.0;                 ///< input units per unit of action
  double action_offset = 5.0;                ///< input without a prior
  RewardKind reward = RewardKind::AbsError;

  /// Resolves [task] values against the plant's declared ranges.
  static Task from_params(const ParamSet &params, const PlantInfo &plant);

  /// Number of observation entries: states then set points.
  uint32_t n_obs(const PlantInfo &plant) const { return plant.n_state + plant.n_output; }
  /// Writes the observation [x mapped to [-1,1], r mapped to [-1,1]].
  void observe(const double *x, const double *r, uint32_t nx, uint32_t ny, double *obs) const;
  /// The reward for output y against set point r.
  double reward_of(const double *y, const double *r, uint32_t ny) const;
};

}  // namespace aidrl
