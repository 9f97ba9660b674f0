/**
 * @file gaussian.hpp
 * The policy's action distribution: a diagonal Gaussian whose mean comes
 * from the actor network and whose log standard deviation is one free
 * parameter per action dimension (state-independent), as in
 * Stable-Baselines3's DiagGaussianDistribution.
 */
#ifndef AIDRL_PPO_GAUSSIAN_HPP
#define AIDRL_PPO_GAUSSIAN_HPP

#include <cmath>

#include "nn/tensor.hpp"

namespace aidrl::ppo {

using nn::Index;

/** log(sqrt(2 pi)), the constant of the normal log-density. */
constexpr double kLogSqrt2Pi = 0.91893853320467274178032973640562;

/**
 * Log-density of each column of actions (n_action x B) under
 * N(mean column, diag(exp(log_std))^2), summed over action dimensions:
 * sum_d -(a_d - mu_d)^2 / (2 var_d) - log_std_d - log(sqrt(2 pi)).
 * diff (n_action x B) receives a - mu, which the gradient reuses.
 */
template <class S>
void gaussian_log_prob(const nn::ConstMatrixRef<S> &actions, const nn::ConstMatrixRef<S> &mean,
                       const nn::ConstVectorRef<S> &log_std, nn::MatrixRef<S> diff,
                       nn::MatrixRef<S> log_prob) {
  const S constant = log_std.sum() + static_cast<S>(log_std.size()) * static_cast<S>(kLogSqrt2Pi);
  diff = actions - mean;
  log_prob.setConstant(-constant);
  // One action dimension at a time, vectorised over the batch. (A colwise()
  // broadcast of the per-dimension 1 / (2 var) would make Eigen evaluate it
  // into a heap temporary once per column.)
  for (Index d = 0; d < log_std.size(); ++d) {
    const S inv_two_var = S(0.5) * std::exp(S(-2) * log_std[d]);
    log_prob.array() -= inv_two_var * diff.row(d).array().square();
  }
}

/** Entropy of the distribution (the same for every state):
 *  sum_d 0.5 + log(sqrt(2 pi)) + log_std_d. */
template <class S>
S gaussian_entropy(const nn::ConstVectorRef<S> &log_std) {
  return (S(0.5) + static_cast<S>(kLogSqrt2Pi) + log_std.array()).sum();
}

}  // namespace aidrl::ppo

#endif  // AIDRL_PPO_GAUSSIAN_HPP
