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

/// One plant parameter redrawn per training episode (a model ensemble).
struct EnsembleRange {
  std::string name;      ///< plant parameter (flagged AIDRL_PARAM_FLAG_VARIES)
  double lo = 0, hi = 0;  ///< drawn uniformly in [lo, hi)
  double nominal = 0;    ///< the manifest's value, restored for evaluation
};

/// A resolved task for a given plant.
struct Task {
  int episode_steps = 200;                   ///< T
  std::vector<double> setpoint_min, setpoint_max;  ///< per output
  std::vector<double> initial_min, initial_max;    ///< per state
  std::vector<double> obs_state_min, obs_state_max;  ///< normalisation ranges
  double action_scale = 5.0;                 ///< input units per unit of action
  double action_offset = 5.0;                ///< input without a prior
  RewardKind reward = RewardKind::AbsError;
  bool integral_error = false;   ///< observation includes the integrated error
  double integral_scale = 100.0;  ///< z is observed as z / integral_scale
  double integral_clip = 3.0;    ///< ... clipped to +-integral_clip
  std::vector<EnsembleRange> ensemble;  ///< plant parameters redrawn per episode

  /// Resolves [task] values against the plant's declared ranges.
  static Task from_params(const ParamSet &params, const PlantInfo &plant);

  /// Number of observation entries: states, set points, then (optionally)
  /// the integrated errors.
  uint32_t n_obs(const PlantInfo &plant) const {
    return plant.n_state + plant.n_output * (integral_error ? 2u : 1u);
  }
  /// Writes the observation [x mapped to [-1,1], r mapped to [-1,1], and
  /// with integral_error clip(z / integral_scale)].
  void observe(const double *x, const double *r, const double *z, uint32_t nx, uint32_t ny, double *obs) const;
  /// The reward for output y against set point r.
  double reward_of(const double *y, const double *r, uint32_t ny) const;
};

}  // namespace aidrl
