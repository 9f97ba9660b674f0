/**
 * @file ppo_loss.hpp
 * PPO's loss on one minibatch and its gradient with respect to the
 * network outputs (policy mean, value) and the log standard deviation.
 *
 * As Stable-Baselines3's PPO.train() computes it:
 *
 *     ratio  = exp(log_prob - old_log_prob)
 *     policy = -mean(min(A ratio, A clip(ratio, 1 - c, 1 + c)))
 *     value  = mean((returns - V)^2)          (no 1/2, no value clipping)
 *     loss   = policy + value_coef value - entropy_coef entropy
 *
 * The gradient of min() follows PyTorch: where both terms are equal it is
 * split between them, which comes to the unclipped term's gradient.
 */
#ifndef AIDRL_PPO_LOSS_HPP
#define AIDRL_PPO_LOSS_HPP

#include <cmath>

#include "nn/tensor.hpp"

namespace aidrl::ppo {

using nn::Index;

/** Coefficients of the loss. */
struct PpoLossConfig {
  double clip_range = 0.2;     ///< c in clip(ratio, 1 - c, 1 + c)
  double value_coef = 1.0;     ///< weight of the value loss
  double entropy_coef = 0.02;  ///< weight of the entropy bonus
};

/** The loss's parts on one minibatch (for statistics). */
struct PpoLossTerms {
  double policy_loss = 0;    ///< clipped surrogate, negated
  double value_loss = 0;     ///< mean squared error of the value
  double entropy = 0;        ///< entropy of the policy
  double approx_kl = 0;      ///< mean((ratio - 1) - log ratio), SB3's estimator
  double clip_fraction = 0;  ///< share of samples with |ratio - 1| > clip
  double total = 0;          ///< the minimised loss
};

/** Mean and ddof-1 standard deviation normalisation, in place:
 *  (a - mean) / (std + 1e-8), as torch.std does it. Left alone for a
 *  single sample (std undefined), as SB3 does. */
template <class S>
void normalize_advantages(nn::MatrixRef<S> adv) {
  const Index n = adv.size();
  if (n < 2) return;
  const S mean = adv.mean();
  adv.array() -= mean;
  const S std = std::sqrt(adv.squaredNorm() / static_cast<S>(n - 1));
  adv.array() /= std + S(1e-8);
}

/** Evaluates the loss and its output gradients; owns the workspaces. */
template <class S>
class PpoLoss {
 public:
  /** Workspaces for n_action and minibatches of up to max_batch. */
  PpoLoss(Index n_action, Index max_batch);

  /** Grows the workspaces to minibatches of max_batch (allocates). */
  void reserve_batch(Index max_batch);

  /**
   * The loss on a minibatch of B samples. mean and actions are n_action x B;
   * value, old_log_prob, advantages (already normalised) and returns are
   * 1 x B. Always computes dLoss/dValue; with policy_grad also dLoss/dMean
   * and dLoss/dLogStd (else those are left untouched).
   */
  PpoLossTerms evaluate(const nn::ConstMatrixRef<S> &mean, const nn::ConstVectorRef<S> &log_std,
                        const nn::ConstMatrixRef<S> &value, const nn::ConstMatrixRef<S> &actions,
                        const nn::ConstMatrixRef<S> &old_log_prob, const nn::ConstMatrixRef<S> &advantages,
                        const nn::ConstMatrixRef<S> &returns, const PpoLossConfig &config, bool policy_grad);

  /** dLoss/dMean of the last evaluate() (n_action x B). */
  nn::ConstMatrixRef<S> d_mean() const { return d_mean_.leftCols(batch_); }
  /** dLoss/dValue of the last evaluate() (1 x B). */
  nn::ConstMatrixRef<S> d_value() const { return d_value_.leftCols(batch_); }
  /** dLoss/dLogStd of the last evaluate() (n_action). */
  const nn::Vector<S> &d_log_std() const { return d_log_std_; }

 private:
  Index batch_ = 0;
  nn::Matrix<S> diff_, log_prob_, ratio_, weight_, d_mean_, d_value_;
  nn::Vector<S> d_log_std_;
};

extern template class PpoLoss<float>;
extern template class PpoLoss<double>;

}  // namespace aidrl::ppo

#endif  // AIDRL_PPO_LOSS_HPP
