#include <aidrl/core/errors.hpp>
#include <aidrl/core/safety.hpp>

#include "schema_builder.hpp"

#include <algorithm>
#include <cmath>

namespace aidrl {

const Schema &safety_schema() {
  static const Schema schema =
      detail::SchemaBuilder("[safety]")
          .text("enabled", "auto", "auto|on|off",
                "Whether the supervisor acts: auto = on for real-time plants (a rig), off for simulators.")
          .real("input_min", 0, -HUGE_VAL, HUGE_VAL, "input unit",
                "Lowest input the supervisor lets through; default: the plant's input_min.",
                AIDRL_PARAM_FLAG_OPTIONAL)
          .real("input_max", 0, -HUGE_VAL, HUGE_VAL, "input unit",
                "Highest input the supervisor lets through; default: the plant's input_max.",
                AIDRL_PARAM_FLAG_OPTIONAL)
          .real("max_rate", 0.0, 0.0, HUGE_VAL, "input unit per sample",
                "Largest change of the input from one sample to the next (0: no rate limit).")
          .integer("cutoff_state", 0, 0, 1e6, "",
                   "Index of the state watched by the high-level cut-off (0: the plant's first state).")
          .real(
              "cutoff_level", 0, -HUGE_VAL, HUGE_VAL, "state unit",
              "When the watched state reaches this level the input is forced to the plant's safe input (pump "
              "off) until it falls below again; unset: no cut-off.",
              AIDRL_PARAM_FLAG_OPTIONAL)
          .boolean("fallback_to_prior", true,
                   "Replace a NaN or Inf learner action by the prior's input (counted and logged).")
          .build();
  return schema;
}

SafetySupervisor::SafetySupervisor(const ParamSet &p, const PlantInfo &plant, Logger *logger)
    : logger_(logger) {
  const std::string &mode = p.text("enabled");
  enabled_ = mode == "on" || (mode == "auto" && plant.realtime);
  fallback_ = p.boolean("fallback_to_prior");
  lo_ = plant.input_min;
  hi_ = plant.input_max;
  safe_ = plant.input_safe;
  if (auto v = p.optional_real("input_min")) lo_.assign(plant.n_input, *v);
  if (auto v = p.optional_real("input_max")) hi_.assign(plant.n_input, *v);
  for (uint32_t k = 0; k < plant.n_input; ++k)
    if (!(lo_[k] <= hi_[k])) throw ManifestError("[safety] input_min must not exceed input_max");
  max_rate_ = p.real("max_rate");
  if (auto level = p.optional_real("cutoff_level")) {
    cutoff_state_ = static_cast<int>(p.integer("cutoff_state"));
    if (cutoff_state_ >= static_cast<int>(plant.n_state))
      throw ManifestError("[safety] cutoff_state " + std::to_string(cutoff_state_) +
                          " is not a state of the plant (it has " + std::to_string(plant.n_state) + ")");
    cutoff_level_ = *level;
  }
  last_.assign(plant.n_input, 0.0);
}

void SafetySupervisor::reset() { has_last_ = false; }

void SafetySupervisor::warn_once(bool &warned, const std::string &what, int level) {
  if (warned || logger_ == nullptr) return;
  warned = true;
  logger_->log(level, "safety", what + " (further occurrences are counted, not logged)");
}

void SafetySupervisor::note_fallback() {
  ++counts_.fallbacks;
  warn_once(warned_fallback_, "the learner returned a non-finite action; the prior's input was applied");
}

void SafetySupervisor::filter(const double *x, double *u) {
  if (!enabled_) return;
  const std::size_t n = lo_.size();
  bool clamped = false, limited = false;
  for (std::size_t k = 0; k < n; ++k) {
    double v = std::isfinite(u[k]) ? u[k] : safe_[k];
    const double c = std::clamp(v, lo_[k], hi_[k]);
    clamped |= c != v;
    v = c;
    if (max_rate_ > 0.0 && has_last_) {
      const double r = std::clamp(v, last_[k] - max_rate_, last_[k] + max_rate_);
      limited |= r != v;
      v = r;
    }
    u[k] = v;
  }
  if (cutoff_state_ >= 0 && x[cutoff_state_] >= cutoff_level_) {
    for (std::size_t k = 0; k < n; ++k) u[k] = safe_[k];
    ++counts_.cutoffs;
    warn_once(warned_cutoff_, "level cut-off: state " + std::to_string(cutoff_state_) + " reached " +
                                  std::to_string(x[cutoff_state_]) + "; input forced to the safe value");
  }
  if (clamped) {
    ++counts_.clamped;
    // Clamping is the normal case near saturation: information, not a warning.
    warn_once(warned_clamp_, "input clamped to the supervisor's bounds", AIDRL_LOG_INFO);
  }
  if (limited) {
    ++counts_.rate_limited;
    warn_once(warned_rate_, "input change limited to max_rate");
  }
  for (std::size_t k = 0; k < n; ++k) last_[k] = u[k];
  has_last_ = true;
}

}  // namespace aidrl
