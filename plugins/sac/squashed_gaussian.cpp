#include "squashed_gaussian.hpp"

#include <cmath>

#include "sac_config.hpp"

namespace aidrl::sac {

template <class S>
SquashedGaussian<S>::SquashedGaussian(Index n_action, Index max_batch) : n_(n_action) {
  std_.setZero(n_action, max_batch);
  eps_.setZero(n_action, max_batch);
  action_.setZero(n_action, max_batch);
  in_range_.setConstant(n_action, max_batch, true);
  log_prob_.setZero(max_batch);
}

template <class S>
void SquashedGaussian<S>::forward(const nn::ConstMatrixRef<S> &head, const nn::ConstMatrixRef<S> &eps) {
  const Index batch = head.cols();
  eigen_assert(head.rows() == 2 * n_ && eps.rows() == n_ && eps.cols() == batch && batch <= std_.cols());
  batch_ = batch;
  const S lo = static_cast<S>(kLogStdMin), hi = static_cast<S>(kLogStdMax);
  const S half_log_2pi = static_cast<S>(0.5 * std::log(2.0 * 3.14159265358979323846));
  const S squash_eps = static_cast<S>(kSquashEps);
  for (Index j = 0; j < batch; ++j) {
    S lp = 0;
    for (Index d = 0; d < n_; ++d) {
      const S raw = head(n_ + d, j);
      const S log_std = std::min(std::max(raw, lo), hi);
      const S sd = std::exp(log_std), e = eps(d, j);
      const S a = std::tanh(head(d, j) + sd * e);
      std_(d, j) = sd;
      eps_(d, j) = e;
      action_(d, j) = a;
      in_range_(d, j) = raw >= lo && raw <= hi;
      lp += -S(0.5) * e * e - log_std - half_log_2pi - std::log(S(1) - a * a + squash_eps);
    }
    log_prob_[j] = lp;
  }
}

template <class S>
void SquashedGaussian<S>::backward(const nn::ConstMatrixRef<S> &d_action, S d_log_prob,
                                   nn::MatrixRef<S> d_head) const {
  eigen_assert(d_action.rows() == n_ && d_action.cols() == batch_ && d_head.rows() == 2 * n_);
  const S squash_eps = static_cast<S>(kSquashEps);
  for (Index j = 0; j < batch_; ++j)
    for (Index d = 0; d < n_; ++d) {
      const S a = action_(d, j), one_minus = S(1) - a * a;
      // d/du of a = tanh(u) and of -log(1 - tanh(u)^2 + 1e-6).
      const S g_u = d_action(d, j) * one_minus + d_log_prob * S(2) * a * one_minus / (one_minus + squash_eps);
      d_head(d, j) = g_u;
      d_head(n_ + d, j) = in_range_(d, j) ? g_u * std_(d, j) * eps_(d, j) - d_log_prob : S(0);
    }
}

template class SquashedGaussian<float>;
template class SquashedGaussian<double>;

}  // namespace aidrl::sac
