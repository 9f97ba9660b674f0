/**
 * @file closed_loop_cost.hpp
 * The tuner's objective: the PI law in closed loop with the simulation
 * plant the host lends, over the host's tuning episodes.
 *
 *     cost = mean |r - y| per step
 *          + tune_tv_weight        * mean |u_k - u_{k-1}| per step (applied input)
 *          + tune_overshoot_weight * mean overshoot per episode
 *
 * |r - y| is taken after each step, as the task's reward -|r - y_{t+1}|, so
 * the first term is exactly the evaluation figure "mean |e| per step". The
 * overshoot of an episode is how far the output goes past the set point in
 * the direction it started towards it (0 if it never crosses). With several
 * outputs or inputs every term is summed over them, as the host sums the
 * outputs' errors into "mean |e|": all loops are tuned on one cost.
 */
#ifndef AIDRL_PI_CONTROLLER_CLOSED_LOOP_COST_HPP
#define AIDRL_PI_CONTROLLER_CLOSED_LOOP_COST_HPP

#include "pi_law.hpp"
#include "tune_settings.hpp"

#include <aidrl/plugin.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace aidrl::pi_controller {

/** The cost of one set of gains, term by term (units: the plant's). */
struct CostTerms {
  /** Mean |r - y| per step, summed over outputs. */
  double mean_abs_error = 0.0;
  /** Mean |r_j - y_j| per step of each output j. */
  std::vector<double> output_abs_error;
  /** Mean |u_k - u_{k-1}| of the applied input per step, summed over inputs. */
  double input_variation = 0.0;
  /** Mean overshoot per episode, summed over outputs. */
  double overshoot = 0.0;
  /** The weighted sum that is minimised. */
  double total = 0.0;
};

/** Throws aidrl::sdk::Error (AIDRL_E_INVALID_ARG) unless plant is a
 *  complete tuning plant whose sizes match the plant the prior was created
 *  for, with at least one episode of at least one step and finite episode
 *  data. (The SDK's table has already refused a NULL plant and one shorter
 *  than ABI 1.0.) */
void check_tuning_plant(const aidrl_tuning_plant &plant, const aidrl_plant_info &prior_plant);

/** Runs the closed loop for candidate gains. Holds its own copy of the law,
 *  so evaluating never disturbs the prior's running state. */
class ClosedLoopCost {
 public:
  /** A cost over plant's episodes (checked with check_tuning_plant, must
   *  outlive this object) for a copy of law, weighted by weights. */
  ClosedLoopCost(const aidrl_tuning_plant &plant, const PiLaw &law, const CostWeights &weights);

  /** The cost of gains (one per loop) over every episode. Before each episode stop() is
   *  polled; when it returns true the evaluation is abandoned and
   *  std::nullopt returned (a partial cost must never count as a result).
   *  Throws aidrl::sdk::Error when the plant fails. */
  std::optional<CostTerms> evaluate(const LoopGains &gains, const std::function<bool()> &stop);

 private:
  /** The sums of one evaluation, over its episodes, steps and channels. */
  struct Sums {
    std::vector<double> abs_error;  ///< of |r_j - y_j| after each step, per output j
    double variation = 0.0;         ///< of |u_k - u_{k-1}| of the applied input
    double overshoot = 0.0;         ///< of each episode's largest overshoot
  };

  /** Runs episode ep from its initial state and adds its terms to sums. */
  void run_episode(uint32_t ep, Sums &sums);
  /** One step of episode ep at step t towards set point r. */
  void step(uint32_t ep, uint32_t t, const double *r, Sums &sums);
  /** The means and their weighted total. */
  CostTerms terms(const Sums &sums) const;

  const aidrl_tuning_plant &plant_;
  PiLaw law_;
  CostWeights weights_;
  std::vector<double> x_, y_, u_, u_applied_, u_previous_, direction_, max_overshoot_;
};

}  // namespace aidrl::pi_controller

#endif  // AIDRL_PI_CONTROLLER_CLOSED_LOOP_COST_HPP
