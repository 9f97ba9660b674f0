/**
 * @file tuner.hpp
 * Tuning the PI gains with NLopt on the host's simulation plant.
 *
 * The search runs over kp, ki (and u0 with tune_u0) of every loop at once,
 * one NLopt problem, inside the manifest's box, from the current gains
 * clipped into it; the cost sums the outputs' errors (closed_loop_cost.hpp). A local algorithm gets the
 * whole budget. A global one gets (1 - tune_polish_fraction) of it and the
 * local polish the rest, starting from the global search's best point.
 * Stochastic algorithms draw from NLopt's generator, seeded with the tuning
 * plant's seed before each phase, so a seed gives the same gains every
 * time. The result is the best point evaluated, whatever NLopt reports; so
 * a stop request or a failed phase still leaves the best gains so far.
 */
#ifndef AIDRL_PI_CONTROLLER_TUNER_HPP
#define AIDRL_PI_CONTROLLER_TUNER_HPP

#include "closed_loop_cost.hpp"
#include "pi_law.hpp"
#include "tune_settings.hpp"

#include <aidrl/plugin.h>

#include <cstdint>
#include <functional>
#include <string>

namespace aidrl::pi_controller {

/** What a tuning run did. */
struct TuneReport {
  /** Gains of every loop before tuning. */
  LoopGains before;
  /** Gains of every loop after tuning: the best evaluated (before, if
   *  nothing was). */
  LoopGains after;
  /** Cost of the gains before tuning (valid when has_cost_before). */
  CostTerms cost_before;
  /** Whether cost_before was measured (false after an immediate stop). */
  bool has_cost_before = false;
  /** Cost of the gains after tuning (valid when has_cost_before). */
  CostTerms cost_after;
  /** Closed-loop evaluations the search made (the one of the gains before
   *  tuning not included). */
  std::int64_t evaluations = 0;
  /** Whether the host's stop request ended the search early. */
  bool stopped = false;
  /** Why the search ended, for people ("xtol_rel reached", ...). */
  std::string outcome;
  /** Wall time of the whole tuning (s). */
  double seconds = 0.0;
};

/** Writes one log line at a level (AIDRL_LOG_*). */
using LogFn = std::function<void(int32_t level, const std::string &message)>;
/** Returns true once the host asks to stop. */
using StopFn = std::function<bool()>;

/** Tunes law's gains on plant (checked with check_tuning_plant) within
 *  settings. Does not modify law; the caller installs report.after. Throws
 *  aidrl::sdk::Error with the plant's status when the plant fails, and
 *  with AIDRL_E_INTERNAL when no evaluation gave a finite cost (a point
 *  with a non-finite cost is otherwise just worse than any finite one); when
 *  NLopt itself fails it logs a warning and keeps the best gains so far. */
TuneReport tune_gains(const PiLaw &law, const aidrl_tuning_plant &plant, const TuneSettings &settings,
                      const LogFn &log, const StopFn &stop);

}  // namespace aidrl::pi_controller

#endif  // AIDRL_PI_CONTROLLER_TUNER_HPP
