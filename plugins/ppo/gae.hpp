/**
 * @file gae.hpp
 * Generalised advantage estimation over one rollout, with Stable-
 * Baselines3's treatment of episode ends:
 *
 *  - terminated (a terminal state): no bootstrap, the value after it is 0;
 *  - truncated (a time limit): the reward is first increased by
 *    gamma * V(next_obs), and the episode is then treated as ended, so the
 *    recursion does not run across the boundary (SB3's collect_rollouts);
 *  - the rollout's last transition, if its episode goes on: bootstrap from
 *    V(next_obs) (SB3's last_values).
 *
 * Then, backwards in t: delta_t = r_t + gamma V_{t+1} (1 - done_t) - V_t,
 * A_t = delta_t + gamma lambda (1 - done_t) A_{t+1}, and returns A_t + V_t.
 */
#ifndef AIDRL_PPO_GAE_HPP
#define AIDRL_PPO_GAE_HPP

#include <cstdint>

namespace aidrl::ppo {

/** Discount and GAE parameter. */
struct GaeConfig {
  double gamma = 0.99;   ///< discount per step
  double lambda = 0.97;  ///< bias/variance trade-off of the estimator
};

/** True when transition t of n needs V(next_obs_t): a truncation that is not
 *  also a termination, or the rollout's last transition whose episode has
 *  not ended. */
inline bool needs_next_value(long t, long n, const uint8_t *terminated, const uint8_t *truncated) {
  if (terminated[t]) return false;
  if (truncated[t]) return true;
  return t == n - 1;
}

/**
 * Advantages and returns of n transitions in collection order.
 * rewards, values (V(obs_t)) and next_values (V(next_obs_t), read only where
 * needs_next_value()) have n entries; terminated and truncated are 0/1 flags.
 */
void compute_gae(long n, const double *rewards, const double *values, const double *next_values,
                 const uint8_t *terminated, const uint8_t *truncated, const GaeConfig &config,
                 double *advantages, double *returns);

/**
 * 1 - Var(returns - values) / Var(returns) over n transitions (SB3's
 * explained_variance: how much of the returns the critic explains), NaN if
 * Var(returns) = 0. Summed in index order, so the figure depends on the
 * numbers only: a vectorised reduction groups its sums by where the arrays
 * lie in memory, which differs between a run and its resumed copy.
 */
double explained_variance(long n, const double *values, const double *returns);

}  // namespace aidrl::ppo

#endif  // AIDRL_PPO_GAE_HPP
