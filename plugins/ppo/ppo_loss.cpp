#include "ppo_loss.hpp"

#include "gaussian.hpp"

namespace aidrl::ppo {

template <class S>
PpoLoss<S>::PpoLoss(Index n_action, Index max_batch) : d_log_std_(nn::Vector<S>::Zero(n_action)) {
  reserve_batch(max_batch);
}

template <class S>
void PpoLoss<S>::reserve_batch(Index max_batch) {
  if (max_batch <= diff_.cols()) return;
  const Index n_action = d_log_std_.size();
  diff_.setZero(n_action, max_batch);
  log_prob_.setZero(1, max_batch);
  ratio_.setZero(1, max_batch);
  weight_.setZero(1, max_batch);
  d_mean_.setZero(n_action, max_batch);
  d_value_.setZero(1, max_batch);
}

template <class S>
PpoLossTerms PpoLoss<S>::evaluate(const nn::ConstMatrixRef<S> &mean, const nn::ConstVectorRef<S> &log_std,
                                  const nn::ConstMatrixRef<S> &value, const nn::ConstMatrixRef<S> &actions,
                                  const nn::ConstMatrixRef<S> &old_log_prob,
                                  const nn::ConstMatrixRef<S> &advantages,
                                  const nn::ConstMatrixRef<S> &returns, const PpoLossConfig &config,
                                  bool policy_grad) {
  const Index batch = mean.cols();
  batch_ = batch;
  const S inv_batch = S(1) / static_cast<S>(batch);
  const S clip = static_cast<S>(config.clip_range);
  auto diff = diff_.leftCols(batch);
  auto log_prob = log_prob_.leftCols(batch);
  auto ratio = ratio_.leftCols(batch);
  auto weight = weight_.leftCols(batch);

  gaussian_log_prob<S>(actions, mean, log_std, diff, log_prob);
  const auto log_ratio = log_prob.array() - old_log_prob.array();
  ratio.array() = log_ratio.exp();
  const auto adv = advantages.array();
  const auto surr1 = adv * ratio.array();
  const auto surr2 = adv * ratio.array().max(S(1) - clip).min(S(1) + clip);

  PpoLossTerms t;
  t.policy_loss = -static_cast<double>(surr1.min(surr2).mean());
  t.clip_fraction = static_cast<double>(((ratio.array() - S(1)).abs() > clip).template cast<S>().mean());
  t.approx_kl = static_cast<double>(((ratio.array() - S(1)) - log_ratio).mean());
  t.value_loss = static_cast<double>((returns.array() - value.array()).square().mean());
  t.entropy = static_cast<double>(gaussian_entropy<S>(log_std));
  t.total = t.policy_loss + config.value_coef * t.value_loss - config.entropy_coef * t.entropy;

  const S value_coef = static_cast<S>(config.value_coef);
  d_value_.leftCols(batch).array() = (S(2) * value_coef * inv_batch) * (value.array() - returns.array());
  if (policy_grad) {
    // dLoss/dlog_prob per sample: -A ratio / B where the unclipped term is
    // the minimum (ties included), 0 where the clipped term is.
    weight.array() = (surr1 <= surr2).select(-inv_batch * adv * ratio.array(), S(0));
    // dlog_prob/dmu = (a - mu) / var; dlog_prob/dlog_std = (a - mu)^2 / var - 1;
    // per action dimension, vectorised over the batch (see gaussian.hpp).
    auto d_mean = d_mean_.leftCols(batch);
    for (Index d = 0; d < log_std.size(); ++d) {
      const S inv_var = std::exp(S(-2) * log_std[d]);
      d_mean.row(d).array() = (inv_var * diff.row(d).array()) * weight.array();
      d_log_std_[d] = (weight.array() * (inv_var * diff.row(d).array().square() - S(1))).sum() -
                      static_cast<S>(config.entropy_coef);
    }
  }
  return t;
}

template class PpoLoss<float>;
template class PpoLoss<double>;

}  // namespace aidrl::ppo
