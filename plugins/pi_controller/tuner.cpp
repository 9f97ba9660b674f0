/**
 * @file tuner.cpp
 * The NLopt search of tuner.hpp.
 */
#include "tuner.hpp"

#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/format.hpp>

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace aidrl::pi_controller {
namespace {

using aidrl::sdk::format_number;

constexpr double kHuge = std::numeric_limits<double>::max();

/** Initial step of a local search from the manifest's gains, as a fraction
 *  of each gain's range: large enough to leave a poor start quickly, small
 *  enough that the first simplex stays near the start. */
constexpr double kInitialStepFraction = 0.1;
/** Initial step of the polish after a global search: the global search has
 *  already located the basin, so the polish starts with a finer simplex. */
constexpr double kPolishStepFraction = 0.02;

std::string describe(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "converged";
    case nlopt::STOPVAL_REACHED: return "stop value reached";
    case nlopt::FTOL_REACHED: return "tune_ftol_rel reached";
    case nlopt::XTOL_REACHED: return "tune_xtol_rel reached";
    case nlopt::MAXEVAL_REACHED: return "evaluation budget used";
    case nlopt::MAXTIME_REACHED: return "time limit reached";
    default: return "NLopt result " + std::to_string(static_cast<int>(r));
  }
}

/** The plant's units and names as the tuner's log prints them; a unit is
 *  "" when the plant gives none or its outputs (inputs) differ. */
struct LogUnits {
  explicit LogUnits(const aidrl_plant_info &info)
      : output(common_unit(info.output_units, info.n_output)),
        input(common_unit(info.input_units, info.n_input)),
        output_names(names(info.output_names, info.n_output, "output ")),
        input_names(names(info.input_names, info.n_input, "input ")) {}
  /** " cm" (with the space) or "". */
  static std::string suffix(const std::string &unit) { return unit.empty() ? "" : " " + unit; }
  std::string output, input;
  std::vector<std::string> output_names, input_names;

 private:
  static std::string common_unit(const char *const *units, uint32_t n) {
    if (units == nullptr || n == 0 || units[0] == nullptr) return "";
    for (uint32_t i = 1; i < n; ++i)
      if (units[i] == nullptr || std::string(units[i]) != units[0]) return "";
    return units[0];
  }
  /** The plant's names, or "output 0", ... where it gives none. */
  static std::vector<std::string> names(const char *const *given, uint32_t n, const char *fallback) {
    std::vector<std::string> out;
    for (uint32_t i = 0; i < n; ++i)
      out.push_back(given != nullptr && given[i] != nullptr ? std::string(given[i])
                                                            : fallback + std::to_string(i));
    return out;
  }
};

/** "kp 2 V/cm, ki 0 V/(cm*s), u0 5 V": one loop's gains. */
std::string loop_gains_text(const Gains &g, const LogUnits &units) {
  const bool both = !units.input.empty() && !units.output.empty();
  const std::string kp_unit = both ? " " + units.input + "/" + units.output : "";
  const std::string ki_unit = both ? " " + units.input + "/(" + units.output + "*s)" : "";
  return "kp " + format_number(g.kp) + kp_unit + ", ki " + format_number(g.ki) + ki_unit + ", u0 " +
         format_number(g.u0) + LogUnits::suffix(units.input);
}

/** One loop's gains, or with several loops each as "loop 1 (u2 from h1):
 *  kp ...", separated by "; ". */
std::string gains_text(const LoopGains &gains, const std::vector<uint32_t> &pairing, const LogUnits &units) {
  if (gains.size() == 1) return loop_gains_text(gains[0], units);
  std::string text;
  for (uint32_t k = 0; k < gains.size(); ++k)
    text += (k == 0 ? "loop " : "; loop ") + std::to_string(k) + " (" + units.input_names.at(k) + " from " +
            units.output_names.at(pairing.at(k)) + "): " + loop_gains_text(gains[k], units);
  return text;
}

std::string cost_text(const CostTerms &c, const LogUnits &units) {
  std::string per_output;
  if (c.output_abs_error.size() > 1)
    for (std::size_t j = 0; j < c.output_abs_error.size(); ++j)
      per_output += (j == 0 ? " (" : ", ") + units.output_names[j] + " " +
                    format_number(c.output_abs_error[j]) + (j + 1 == c.output_abs_error.size() ? ")" : "");
  const std::string summed = c.output_abs_error.size() > 1 ? "summed mean |e| " : "mean |e| ";
  return format_number(c.total) + " (" + summed + format_number(c.mean_abs_error) +
         LogUnits::suffix(units.output) + per_output + ", input variation " +
         format_number(c.input_variation) + LogUnits::suffix(units.input) + "/step, overshoot " +
         format_number(c.overshoot) + LogUnits::suffix(units.output) + ")";
}

/** The search state shared by the NLopt phases. */
class Search {
 public:
  Search(const PiLaw &law, const aidrl_tuning_plant &plant, const TuneSettings &settings, const LogFn &log,
         const StopFn &stop)
      : settings_(settings),
        log_(log),
        stop_(stop),
        seed_(plant.seed),
        cost_(plant, law, settings.weights),
        fixed_(law.gains()),
        pairing_(law.pairing()),
        units_(*plant.info) {
    // Loop after loop: kp, ki (and u0) of loop 0, then of loop 1, ...; one
    // loop is the point of the single-loop tuner, unchanged.
    for (std::size_t k = 0; k < fixed_.size(); ++k) {
      lower_.insert(lower_.end(), {settings.kp[k].min, settings.ki[k].min});
      upper_.insert(upper_.end(), {settings.kp[k].max, settings.ki[k].max});
      if (!settings.tune_u0) continue;
      lower_.push_back(settings.u0[k].min);
      upper_.push_back(settings.u0[k].max);
    }
  }

  /** Measures the gains before tuning; false if a stop came first. */
  bool measure_start(TuneReport &report) {
    const std::optional<CostTerms> c = cost_.evaluate(fixed_, stop_);
    if (!c) return false;
    report.cost_before = *c;
    report.has_cost_before = true;
    const std::vector<double> x = to_vector(fixed_);
    // A non-finite start must lose to any finite point found later (a NaN
    // best would compare false against everything and never be replaced).
    CostTerms terms = sanitized(*c);
    if (inside(x)) consider(x, terms);  // only a point in the box may be the result
    return true;
  }

  /** The start of the search: the gains before tuning, clipped into the box. */
  std::vector<double> start_point() const {
    std::vector<double> x = to_vector(fixed_);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lower_[i], upper_[i]);
    return x;
  }

  /** Runs one phase from x with at most budget evaluations; a local
   *  algorithm's first steps are step_fraction of each range. Returns why
   *  the phase ended. Rethrows a plant failure. */
  std::string run(const AlgorithmInfo &algorithm, std::int64_t budget, std::vector<double> x,
                  double step_fraction = kInitialStepFraction) {
    nlopt::opt opt(algorithm.algorithm, static_cast<unsigned>(x.size()));
    opt.set_lower_bounds(lower_);
    opt.set_upper_bounds(upper_);
    opt.set_min_objective(&Search::objective, this);
    opt.set_maxeval(static_cast<int>(std::min<std::int64_t>(budget, std::numeric_limits<int>::max())));
    opt.set_xtol_rel(settings_.xtol_rel);
    opt.set_ftol_rel(settings_.ftol_rel);
    if (!algorithm.global) {
      std::vector<double> step(x.size());
      for (std::size_t i = 0; i < x.size(); ++i) step[i] = step_fraction * (upper_[i] - lower_[i]);
      opt.set_initial_step(step);
    }
    // NLopt's generator is per thread (thread-local in Debian's build), so
    // seeding right before the phase makes it reproducible without
    // disturbing other instances on other threads.
    nlopt::srand(static_cast<unsigned long>(seed_));
    double f = 0.0;
    std::string outcome;
    try {
      outcome = describe(opt.optimize(x, f));
    } catch (const nlopt::forced_stop &) {
      outcome = stopped_ ? "stopped by request" : "forced stop";
    } catch (const nlopt::roundoff_limited &) {
      outcome = "limited by round-off";
    } catch (const std::exception &e) {
      // NLopt itself failed (a generic failure, or arguments it refused):
      // every point evaluated so far is still a valid result, so the best of
      // them is kept rather than the tuning lost.
      outcome = std::string("NLopt failed: ") + e.what();
      if (!failure_)
        log_(AIDRL_LOG_WARNING,
             std::string(algorithm.name) + ": " + outcome + "; keeping the best gains so far");
    }
    if (failure_) std::rethrow_exception(failure_);
    return std::string(algorithm.name) + ": " + outcome;
  }

  /** Evaluations so far. */
  std::int64_t evaluations() const { return evaluations_; }
  /** Whether a stop request ended the search. */
  bool stopped() const { return stopped_; }
  /** Whether any evaluation, the start's included, gave a finite cost. */
  bool finite_seen() const { return finite_seen_; }
  /** Whether any point in the box has been evaluated. */
  bool has_best() const { return has_best_; }
  /** The best point so far. */
  const std::vector<double> &best_x() const { return best_x_; }
  /** Its cost. */
  const CostTerms &best_cost() const { return best_cost_; }

  /** The gains a point stands for (u0 fixed unless tuned). */
  LoopGains to_gains(const std::vector<double> &x) const {
    LoopGains gains = fixed_;
    const std::size_t per_loop = settings_.tune_u0 ? 3 : 2;
    for (std::size_t k = 0; k < gains.size(); ++k) {
      const double *loop = &x[k * per_loop];
      gains[k].kp = loop[0];
      gains[k].ki = loop[1];
      if (settings_.tune_u0) gains[k].u0 = loop[2];
    }
    return gains;
  }

  /** The gains as the log prints them. */
  std::string text(const LoopGains &gains) const { return gains_text(gains, pairing_, units_); }
  /** A cost as the log prints it. */
  std::string text(const CostTerms &cost) const { return cost_text(cost, units_); }

 private:
  std::vector<double> to_vector(const LoopGains &gains) const {
    std::vector<double> x;
    for (const Gains &g : gains) {
      x.insert(x.end(), {g.kp, g.ki});
      if (settings_.tune_u0) x.push_back(g.u0);
    }
    return x;
  }

  /** c with a non-finite total replaced by kHuge (steer away, never pick
   *  it over a finite point); notes whether a finite cost was seen. */
  CostTerms sanitized(CostTerms c) {
    if (std::isfinite(c.total))
      finite_seen_ = true;
    else
      c.total = kHuge;
    return c;
  }

  bool inside(const std::vector<double> &x) const {
    for (std::size_t i = 0; i < x.size(); ++i)
      if (x[i] < lower_[i] || x[i] > upper_[i]) return false;
    return true;
  }

  void consider(const std::vector<double> &x, const CostTerms &c) {
    if (has_best_ && !(c.total < best_cost_.total)) return;  // ties keep the earlier point
    best_x_ = x;
    best_cost_ = c;
    has_best_ = true;
  }

  // NLopt's C++ wrapper turns any exception from the objective into a
  // forced stop and loses it, so a plant failure is kept here and rethrown
  // by run(); a stop request is a forced stop as well.
  static double objective(unsigned n, const double *x, double *grad, void *data) {
    (void)grad;  // derivative-free algorithms only
    auto *self = static_cast<Search *>(data);
    try {
      const std::vector<double> point(x, x + n);
      const std::optional<CostTerms> c = self->cost_.evaluate(self->to_gains(point), self->stop_);
      if (!c) {
        self->stopped_ = true;
        throw nlopt::forced_stop();
      }
      ++self->evaluations_;
      const CostTerms terms = self->sanitized(*c);
      self->consider(point, terms);
      self->log_progress();
      return terms.total;
    } catch (const nlopt::forced_stop &) {
      throw;
    } catch (...) {
      self->failure_ = std::current_exception();
      throw nlopt::forced_stop();
    }
  }

  void log_progress() const {
    if (settings_.log_every <= 0 || evaluations_ % settings_.log_every != 0) return;
    log_(AIDRL_LOG_INFO, std::to_string(evaluations_) + "/" + std::to_string(settings_.max_evaluations) +
                             " evaluations, best cost " + format_number(best_cost_.total) + " at " +
                             text(to_gains(best_x_)));
  }

  const TuneSettings &settings_;
  const LogFn &log_;
  const StopFn &stop_;
  uint64_t seed_;
  ClosedLoopCost cost_;
  LoopGains fixed_;
  std::vector<uint32_t> pairing_;
  LogUnits units_;
  std::vector<double> lower_, upper_;
  std::vector<double> best_x_;
  CostTerms best_cost_;
  bool has_best_ = false;
  bool finite_seen_ = false;
  std::int64_t evaluations_ = 0;
  bool stopped_ = false;
  std::exception_ptr failure_;
};

/** "kp in [0, 10]", or with loops of other ranges "kp in [0, 10], [0, 5]". */
std::string ranges_text(const char *name, const std::vector<Bounds> &ranges) {
  std::string text = std::string(name) + " in ";
  const auto same = [&](const Bounds &b) { return b.min == ranges[0].min && b.max == ranges[0].max; };
  const std::size_t shown = std::all_of(ranges.begin(), ranges.end(), same) ? 1 : ranges.size();
  for (std::size_t k = 0; k < shown; ++k)
    text += (k == 0 ? "[" : ", [") + format_number(ranges[k].min) + ", " + format_number(ranges[k].max) + "]";
  return text;
}

/** "tuning with sbplx: kp in [0, 10], ...": what the search will do. */
std::string plan_text(const TuneSettings &settings, const aidrl_tuning_plant &plant) {
  const AlgorithmInfo &main = *settings.algorithm;
  std::string text = std::string("tuning with ") + main.name;
  if (main.global && settings.polish != nullptr) text += std::string(" + ") + settings.polish->name;
  text += ": " + ranges_text("kp", settings.kp) + ", " + ranges_text("ki", settings.ki);
  if (settings.tune_u0) text += ", " + ranges_text("u0", settings.u0);
  if (settings.kp.size() > 1)
    text += " (" + std::to_string(settings.kp.size()) + " loops tuned together on the summed cost)";
  return text + ", budget " + std::to_string(settings.max_evaluations) + " evaluations of " +
         std::to_string(plant.n_episodes) + " episodes x " + std::to_string(plant.episode_steps) + " steps";
}

/** The evaluations the main algorithm may use: all of them, or with a
 *  polish to follow, (1 - tune_polish_fraction) of them and at least one. */
std::int64_t main_budget(const TuneSettings &settings, bool polish) {
  if (!polish) return settings.max_evaluations;
  const double share =
      std::round(static_cast<double>(settings.max_evaluations) * (1.0 - settings.polish_fraction));
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(share));
}

/** The error when no evaluation gave a finite cost: the plant, not the
 *  gains, is at fault. */
aidrl::sdk::Error no_finite_cost(const Search &search, const TuneReport &report) {
  return aidrl::sdk::Error(AIDRL_E_INTERNAL,
                           "the closed-loop cost was not finite at any of the " +
                               std::to_string(search.evaluations() + 1) + " points evaluated (at the start " +
                               search.text(report.before) + ": " + search.text(report.cost_before) +
                               "); the tuning plant gives non-finite levels; the gains are unchanged");
}

/** Runs the main algorithm from the start point and, after a global one,
 *  the polish from its best point; fills the report's outcome, stop flag
 *  and result. */
void run_phases(Search &search, const TuneSettings &settings, TuneReport &report) {
  const AlgorithmInfo &main = *settings.algorithm;
  const bool polish = main.global && settings.polish != nullptr;
  report.outcome = search.run(main, main_budget(settings, polish), search.start_point());
  const std::int64_t left = settings.max_evaluations - search.evaluations();
  if (polish && !search.stopped() && left > 0 && search.has_best())
    report.outcome += "; " + search.run(*settings.polish, left, search.best_x(), kPolishStepFraction);
  report.stopped = search.stopped();
  if (!search.finite_seen() && !report.stopped) throw no_finite_cost(search, report);
  if (search.has_best()) {
    report.after = search.to_gains(search.best_x());
    report.cost_after = search.best_cost();
  } else {
    report.cost_after = report.cost_before;  // nothing in the box was evaluated
  }
}

/** "tuning done (...): gains before -> after; cost before -> after". The
 *  time is rounded to 10 ms, so its shortest form is short. */
std::string summary_text(const Search &search, const TuneReport &report) {
  std::string summary = "tuning done (" + report.outcome + ", " + std::to_string(report.evaluations) +
                        " evaluations, " + format_number(std::round(report.seconds * 100.0) / 100.0) +
                        " s): " + search.text(report.before) + " -> " + search.text(report.after);
  if (report.has_cost_before)
    summary += "; cost " + search.text(report.cost_before) + " -> " + search.text(report.cost_after);
  return summary;
}

}  // namespace

TuneReport tune_gains(const PiLaw &law, const aidrl_tuning_plant &plant, const TuneSettings &settings,
                      const LogFn &log, const StopFn &stop) {
  const auto t0 = std::chrono::steady_clock::now();
  TuneReport report;
  report.before = report.after = law.gains();
  Search search(law, plant, settings, log, stop);
  log(AIDRL_LOG_INFO, plan_text(settings, plant));
  if (search.measure_start(report)) {
    log(AIDRL_LOG_INFO,
        "tuning starts from " + search.text(report.before) + ", cost " + search.text(report.cost_before));
    run_phases(search, settings, report);
  } else {
    report.stopped = true;
    report.outcome = "stopped by request before the first evaluation";
  }
  report.evaluations = search.evaluations();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (report.stopped)
    log(AIDRL_LOG_WARNING, "tuning stopped by request after " + std::to_string(report.evaluations) +
                               " evaluations; keeping the best gains so far");
  log(AIDRL_LOG_INFO, summary_text(search, report));
  return report;
}

}  // namespace aidrl::pi_controller
