/**
 * @file tune_settings.hpp
 * What the manifest says about tuning: the search box, the cost and the
 * optimiser. Plain data; config.cpp fills and validates it.
 */
#ifndef AIDRL_PI_CONTROLLER_TUNE_SETTINGS_HPP
#define AIDRL_PI_CONTROLLER_TUNE_SETTINGS_HPP

#include "nlopt_algorithms.hpp"

#include <cstdint>
#include <vector>

namespace aidrl::pi_controller {

/** A closed interval [min, max] with min < max, both finite. */
struct Bounds {
  /** Lower end. */
  double min = 0.0;
  /** Upper end. */
  double max = 0.0;
};

/** Weights of the penalties added to the mean |e| per step. */
struct CostWeights {
  /** Weight of the applied input's total variation per step (output unit
   *  per input unit). */
  double input_variation = 0.0;
  /** Weight of the mean overshoot per episode (output unit per output unit). */
  double overshoot = 0.0;
};

/** The tuner's settings. */
struct TuneSettings {
  /** Search range of each loop's kp (input unit per output unit). */
  std::vector<Bounds> kp;
  /** Search range of each loop's ki (input unit per output unit and second). */
  std::vector<Bounds> ki;
  /** Search range of each loop's u0 (input unit), used when tune_u0 is set. */
  std::vector<Bounds> u0;
  /** Whether u0 is tuned too (otherwise it keeps its manifest value). */
  bool tune_u0 = false;
  /** The main algorithm (never NULL after validation). */
  const AlgorithmInfo *algorithm = nullptr;
  /** The local polish after a global algorithm; NULL for none. */
  const AlgorithmInfo *polish = nullptr;
  /** Closed-loop evaluations in all (both phases together). */
  std::int64_t max_evaluations = 0;
  /** Share of max_evaluations left for the polish after a global search. */
  double polish_fraction = 0.0;
  /** Stop when a step changes every gain by less than this fraction. */
  double xtol_rel = 0.0;
  /** Stop when a step changes the cost by less than this fraction. */
  double ftol_rel = 0.0;
  /** Penalty weights of the cost. */
  CostWeights weights;
  /** Log progress every this many evaluations; 0 logs only the summary. */
  std::int64_t log_every = 0;
};

}  // namespace aidrl::pi_controller

#endif  // AIDRL_PI_CONTROLLER_TUNE_SETTINGS_HPP
