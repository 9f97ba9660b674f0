/// @file task.hpp
/// The set-point task: how episodes start, what the reward is, how the
/// learner's observation and action map to the plant. The core's [task]
/// section: every value is a manifest parameter whose default comes from
/// the plant's declared ranges (docs/canonical-task.md, docs/observation.md).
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

/// One entry of the learner's observation (docs/observation.md): which
/// signal it holds and how it is scaled.
struct ObservationEntry {
  enum class Kind {
    State,         ///< state `of`, mapped linearly from [lo, hi] onto [-1, 1]
    Setpoint,      ///< set point of output `of`, mapped the same way
    IntegralError  ///< integrated error of output `of`: clip(z / scale) to +-clip (clip 0: none)
  };
  Kind kind = Kind::State;
  uint32_t of = 0;  ///< the state or output index
  double lo = 0.0, hi = 0.0;
  double scale = 0.0, clip = 0.0;
};

/// A resolved task for a given plant. Every vector has one entry per
/// output, state or input of the plant, as its comment says.
struct Task {
  int episode_steps = 200;                           ///< T
  std::vector<double> setpoint_min, setpoint_max;    ///< per output: set points drawn from here
  std::vector<double> initial_min, initial_max;      ///< per state: initial states drawn from here
  std::vector<double> obs_state_min, obs_state_max;  ///< per state: normalisation ranges
  std::vector<double> action_scale;                  ///< per input: input units per unit of action
  std::vector<double> action_offset;                 ///< per input: input at zero action without a prior
  std::vector<double> error_weights;                 ///< per output: w_i in the reward
  RewardKind reward = RewardKind::AbsError;
  bool integral_error = false;          ///< observation includes the integrated error
  double integral_scale = 100.0;        ///< z is observed as z / integral_scale
  double integral_clip = 3.0;           ///< ... clipped to +-integral_clip
  std::vector<EnsembleRange> ensemble;  ///< plant parameters redrawn per episode

  /// Resolves [task] values against the plant: a per-entry key takes one
  /// number for every entry or a list with one per entry, and defaults to
  /// the plant's declared ranges. A wrong length, a limit outside the
  /// plant's nominal range or an empty range is a ManifestError that names
  /// manifest_path, the line and the key.
  static Task from_params(const ParamSet &params, const PlantInfo &plant,
                          const std::string &manifest_path = "");

  /// Number of observation entries: states, set points, then (optionally)
  /// the integrated errors.
  uint32_t n_obs(const PlantInfo &plant) const {
    return plant.n_state + plant.n_output * (integral_error ? 2u : 1u);
  }
  /// What each entry of the observation holds, in order (n_obs entries).
  std::vector<ObservationEntry> observation_layout(const PlantInfo &plant) const;
  /// Writes the observation [x mapped to [-1,1], r mapped to [-1,1], and
  /// with integral_error clip(z / integral_scale)].
  void observe(const double *x, const double *r, const double *z, uint32_t nx, uint32_t ny,
               double *obs) const;
  /// The reward for outputs y against set points r (ny = error_weights.size()):
  /// -sum_i w_i |r_i - y_i|, or -sum_i w_i (r_i - y_i)^2.
  double reward_of(const double *y, const double *r, uint32_t ny) const;
};

}  // namespace aidrl
