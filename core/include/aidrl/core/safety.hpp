/// @file safety.hpp
/// The safety supervisor: sits between every controller and a real-time
/// plant (and any plant when asked): input clamp and rate limit, a high-level
/// cut-off, and a fallback to the prior when the learner returns NaN or Inf.
#pragma once

#include <aidrl/core/components.hpp>
#include <aidrl/core/params.hpp>

#include <cstdint>
#include <vector>

namespace aidrl {

/// The schema of the [safety] section.
const Schema &safety_schema();

/// What the supervisor did, counted over its lifetime.
struct SafetyCounts {
  uint64_t clamped = 0;       ///< samples whose input was clamped
  uint64_t rate_limited = 0;  ///< samples whose input change was limited
  uint64_t cutoffs = 0;       ///< samples with the input forced safe by the level cut-off
  uint64_t fallbacks = 0;     ///< samples where a non-finite learner action was replaced by the prior
};

/// A resolved supervisor for one plant.
class SafetySupervisor {
 public:
  /// Resolves [safety] for plant; enabled per `enabled` (auto: real-time plants).
  SafetySupervisor(const ParamSet &params, const PlantInfo &plant, Logger *logger);
  /// Whether it acts at all.
  bool enabled() const { return enabled_; }
  /// Whether a non-finite learner action falls back to the prior input.
  bool fallback() const { return enabled_ && fallback_; }
  /// Forgets the last input (a new episode starts from the safe input).
  void reset();
  /// Filters u in place given the current state x.
  void filter(const double *x, double *u);
  /// Records a fallback (called by the loop when it replaced an action).
  void note_fallback();
  /// The counts so far.
  const SafetyCounts &counts() const { return counts_; }

 private:
  void warn_once(bool &warned, const std::string &what, int level = AIDRL_LOG_WARNING);
  bool enabled_ = false, fallback_ = true;
  std::vector<double> lo_, hi_, safe_, last_;
  double max_rate_ = 0.0;  // 0: no rate limit
  int cutoff_state_ = -1;
  double cutoff_level_ = 0.0;
  bool has_last_ = false;
  SafetyCounts counts_;
  Logger *logger_;
  bool warned_clamp_ = false, warned_rate_ = false, warned_cutoff_ = false, warned_fallback_ = false;
};

}  // namespace aidrl
