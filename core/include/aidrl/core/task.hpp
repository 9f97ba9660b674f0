/// @file task.hpp
/// The set-point task: how episodes start, what the reward is, how the
/// learner's observation and action map to the plant. The core's [task]
/// section; every number is a manifest parameter with docs/canonical-task.md's value.
#pragma once

#include <aidrl/core/components.hpp>
#include <aidrl/core/params.hpp>

#include <string>
#include <vector>

namespace aidrl {

/// The schema of the [task] section.
const Schema &task_schema();

/// The values the core accepts as a plant's set points and initial states,
/// from [task] and from the evaluation CSV alike: finite, and inside the
/// plant's nominal range widened by the width of that range on each side
/// (the double tank's nominal [0, 10] cm gives [-10, 20] cm). The ABI
/// declares no physical limits of a plant, so its nominal range is the
/// scale: the widening leaves room to track beyond the nominal range, and
/// still stops a wrong unit or a typo (a set point of -50 cm or 1e300, a
/// level of 1e6 cm) before it reaches the plant and its figures.
struct ValueLimits {
  double lo = 0.0, hi = 0.0;
};
/// The admissible limits for a nominal range [nominal_min, nominal_max].
ValueLimits admissible_limits(double nominal_min, double nominal_max);
/// Why value cannot be a set point of output `output` of plant, e.g. "set
/// point -50 cm of output x2 is outside [-10, 20] cm, ...", or "" if it can.
std::string setpoint_problem(const PlantInfo &plant, uint32_t output, double value);
/// Why value cannot be the initial value of state `state`, or "" if it can.
std::string initial_state_problem(const PlantInfo &plant, uint32_t state, double value);
/// Throws ManifestError "<source>: <problem>" unless every value is a set
/// point the plant admits for each of its outputs (source: "--setpoints").
void require_admissible_setpoints(const PlantInfo &plant, const std::vector<double> &values,
                                  const std::string &source);
/// Throws ManifestError "<source>: <problem>" unless x0 (n_state values) is
/// an initial state the plant admits.
void require_admissible_initial_state(const PlantInfo &plant, const std::vector<double> &x0,
                                      const std::string &source);

/// The reward after each step.
enum class RewardKind { AbsError, SquaredError };

/// One plant parameter redrawn per training episode (a model ensemble).
struct EnsembleRange {
  std::string name;       ///< plant parameter (flagged AIDRL_PARAM_FLAG_VARIES)
  double lo = 0, hi = 0;  ///< drawn uniformly in [lo, hi)
  double nominal = 0;     ///< the manifest's value, restored for evaluation
};

/// A resolved task for a given plant.
struct Task {
  int episode_steps = 200;                           ///< T
  std::vector<double> setpoint_min, setpoint_max;    ///< per output
  std::vector<double> initial_min, initial_max;      ///< per state
  std::vector<double> obs_state_min, obs_state_max;  ///< normalisation ranges
  double action_scale = 5.0;                         ///< input units per unit of action
  double action_offset = 5.0;                        ///< input without a prior
  RewardKind reward = RewardKind::AbsError;
  bool integral_error = false;          ///< observation includes the integrated error
  double integral_scale = 100.0;        ///< z is observed as z / integral_scale
  double integral_clip = 3.0;           ///< ... clipped to +-integral_clip
  std::vector<EnsembleRange> ensemble;  ///< plant parameters redrawn per episode

  /// Resolves [task] values against the plant's declared ranges. A set-point
  /// or initial-state limit outside admissible_limits() is a ManifestError
  /// that names manifest_path, the line and the key.
  static Task from_params(const ParamSet &params, const PlantInfo &plant,
                          const std::string &manifest_path = "");

  /// Number of observation entries: states, set points, then (optionally)
  /// the integrated errors.
  uint32_t n_obs(const PlantInfo &plant) const {
    return plant.n_state + plant.n_output * (integral_error ? 2u : 1u);
  }
  /// Writes the observation [x mapped to [-1,1], r mapped to [-1,1], and
  /// with integral_error clip(z / integral_scale)].
  void observe(const double *x, const double *r, const double *z, uint32_t nx, uint32_t ny,
               double *obs) const;
  /// The reward for output y against set point r.
  double reward_of(const double *y, const double *r, uint32_t ny) const;
};

}  // namespace aidrl
