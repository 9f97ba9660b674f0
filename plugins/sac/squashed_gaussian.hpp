/**
 * @file squashed_gaussian.hpp
 * SAC's policy distribution over a minibatch: a diagonal Gaussian in the
 * pre-squash space, its sample squashed by tanh into [-1, 1], and the
 * log-probability of the squashed sample (Stable-Baselines3's
 * SquashedDiagGaussianDistribution with the actor's log-std clamp):
 *
 *     log_std = clamp(head_log_std, -20, 2),  u = mean + exp(log_std) eps,
 *     a = tanh(u),
 *     log pi(a) = sum_d [ -eps_d^2 / 2 - log_std_d - log(2 pi) / 2
 *                         - log(1 - a_d^2 + 1e-6) ].
 *
 * SB3 evaluates the Gaussian term as -(u - mean)^2 / (2 var); (u - mean) / std
 * is eps, so the term is -eps^2 / 2 and this form is its exact value without
 * the rounding of the round trip. Its gradient with respect to mean and
 * log_std is therefore zero along the reparameterised path (the -1 per
 * log_std remains), as in PyTorch's autograd of the same graph.
 */
#ifndef AIDRL_SAC_SQUASHED_GAUSSIAN_HPP
#define AIDRL_SAC_SQUASHED_GAUSSIAN_HPP

#include "nn/tensor.hpp"

namespace aidrl::sac {

using nn::Index;

/** SB3's epsilon inside the log of the tanh correction. */
constexpr double kSquashEps = 1e-6;

/** Forward and backward of the squashed Gaussian over the columns of a
 *  batch. The actor's output (2 n_action x B) holds the means in rows
 *  [0, n_action) and the unclamped log stds in rows [n_action, 2 n_action). */
template <class S>
class SquashedGaussian {
 public:
  /** Workspaces for batches of up to max_batch (allocates; once). */
  SquashedGaussian(Index n_action, Index max_batch);

  /** Samples a = tanh(mean + std eps) for each column of head with the
   *  standard normal draws eps (n_action x B) and its log-probability. */
  void forward(const nn::ConstMatrixRef<S> &head, const nn::ConstMatrixRef<S> &eps);

  /** dLoss/dHead (2 n_action x B) of a loss whose gradient is d_action with
   *  respect to the squashed actions of the last forward() and d_log_prob
   *  (the same for every column) with respect to each log-probability. The
   *  clamp passes the gradient where the log std is inside [-20, 2]
   *  (bounds included), as torch.clamp does. */
  void backward(const nn::ConstMatrixRef<S> &d_action, S d_log_prob, nn::MatrixRef<S> d_head) const;

  /** Squashed actions of the last forward() (n_action x B). */
  auto action() const { return action_.leftCols(batch_); }
  /** Their log-probabilities (1 x B). */
  auto log_prob() const { return log_prob_.leftCols(batch_); }
  /** Standard deviations (after the clamp) of the last forward(). */
  auto stddev() const { return std_.leftCols(batch_); }

 private:
  Index n_, batch_ = 0;
  nn::Matrix<S> std_, eps_, action_;
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> in_range_;
  nn::RowVector<S> log_prob_;
};

extern template class SquashedGaussian<float>;
extern template class SquashedGaussian<double>;

}  // namespace aidrl::sac

#endif  // AIDRL_SAC_SQUASHED_GAUSSIAN_HPP
