// A 2-output, 2-input tuning plant for the multi-loop tests: two decoupled
// first-order lags with their own time constants and gains, so the two PI
// loops want different gains. Optionally crossed: input 0 then drives
// output 1 and input 1 output 0, which only pairing = [1, 0] controls.
#ifndef AIDRL_TESTS_LAG_PAIR_PLANT_HPP
#define AIDRL_TESTS_LAG_PAIR_PLANT_HPP

#include "prior_instance.hpp"

#include <aidrl/plugin.h>

#include <cstdint>
#include <vector>

namespace pi_test {

/** Set points and initial outputs of one episode of the lag pair. */
struct PairEpisode {
  double setpoint[2] = {0.0, 0.0};
  double initial[2] = {0.0, 0.0};
};

/** n episodes: set points in [1, 9] and [0.5, 4.5], initial outputs in
 *  [0, 10] and [0, 5], from std::mt19937_64(seed) with 53-bit uniforms. */
std::vector<PairEpisode> draw_pair_episodes(uint32_t n, uint64_t seed);

/** The lag pair, sampled every Ts = 1 s (exact discretisation):
 *
 *     y_j <- a_j*y_j + (1 - a_j)*g_j*u_i,   a_j = exp(-1 s / tau_j)
 *
 * with tau = (5 s, 20 s), g = (1, 0.5) output unit per input unit, i = j
 * (i = 1 - j when crossed), inputs saturated to [0, 10]. Deterministic. */
class LagPairPlant {
 public:
  LagPairPlant(const std::vector<PairEpisode> &episodes, uint32_t steps, uint64_t seed, bool crossed = false);
  LagPairPlant(const LagPairPlant &) = delete;
  LagPairPlant &operator=(const LagPairPlant &) = delete;

  /** The struct to hand to tune(). */
  const aidrl_tuning_plant *get() const { return &plant_; }
  /** The plant info a prior is created for. */
  const aidrl_plant_info &info() const { return info_; }
  /** Sample periods simulated so far. */
  int64_t steps_taken() const { return steps_taken_; }

  /** The prior alone on every episode: mean |r_j - y_j| per step of each
   *  output (index 0, 1) and their sum (index 2). Throws std::runtime_error
   *  if a prior call fails. */
  std::vector<double> mean_abs_errors(PriorInstance &prior);

 private:
  static aidrl_status on_reset(void *ctx, uint64_t seed, const double *x0, double *x, double *y);
  static aidrl_status on_step(void *ctx, const double *u, double *x, double *y, double *u_applied);

  bool crossed_;
  double y_[2] = {0.0, 0.0};
  std::vector<double> setpoints_, initial_states_;
  double u_min_[2] = {0.0, 0.0}, u_max_[2] = {10.0, 10.0}, u_safe_[2] = {0.0, 0.0};
  double y_min_[2] = {0.0, 0.0}, y_max_[2] = {10.0, 5.0};
  aidrl_plant_info info_{};
  aidrl_tuning_plant plant_{};
  int64_t steps_taken_ = 0;
};

}  // namespace pi_test

#endif  // AIDRL_TESTS_LAG_PAIR_PLANT_HPP
