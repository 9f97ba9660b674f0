#include "sac_core.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "nn/init.hpp"
#include "sac_config.hpp"

namespace aidrl::sac {
namespace {

nn::MlpSpec actor_spec(const SacSpec &s) {
  return nn::MlpSpec{s.n_obs, s.hidden, 2 * s.n_action, s.activation};
}

nn::MlpSpec critic_spec(const SacSpec &s) {
  return nn::MlpSpec{s.n_obs + s.n_action, s.hidden, 1, s.activation};
}

}  // namespace

template <class S>
SacCore<S>::SacCore(const SacSpec &spec, Index batch)
    : spec_(spec),
      batch_(batch),
      actor_(actor_spec(spec), 0, batch),
      actor_next_(actor_spec(spec), 0, batch),
      q1_(critic_spec(spec), 0, batch),
      q2_(critic_spec(spec), q1_.param_end(), batch),
      pi_(spec.n_action, batch),
      pi_next_(spec.n_action, batch) {
  if (spec.n_obs < 1 || spec.n_action < 1 || batch < 1)
    throw std::invalid_argument("SacCore: sizes must be positive");
  actor_params_.setZero(actor_.param_end());
  actor_grad_.setZero(actor_.param_end());
  critic_params_.setZero(q2_.param_end());
  critic_grad_.setZero(q2_.param_end());
  target_params_.setZero(q2_.param_end());
  const Index n_in = spec.n_obs + spec.n_action;
  x_.setZero(n_in, batch);
  for (nn::Matrix<S> *m : {&qa_, &qb_, &dqa_, &dqb_, &y_}) m->setZero(1, batch);
  dxa_.setZero(n_in, batch);
  dxb_.setZero(n_in, batch);
  d_head_.setZero(2 * spec.n_action, batch);
  one_obs_.setZero(spec.n_obs, 1);
}

template <class S>
void SacCore<S>::initialize(nn::Rng &rng, const SacInit &init) {
  nn::MlpInit torch_default;
  torch_default.orthogonal = false;
  nn::init_mlp(actor_, actor_params_.data(), rng, torch_default);
  const nn::DenseLayout &head = actor_.layers().back();
  nn::MatrixMap<S> w(actor_params_.data() + head.w_offset, head.out, head.in);
  nn::VectorMap<S> b(actor_params_.data() + head.b_offset, head.out);
  const Index n = spec_.n_action;
  if (init.zero_mean_head) {
    w.topRows(n).setZero();
    b.head(n).setZero();
  }
  if (init.fixed_log_std) {
    w.bottomRows(n).setZero();
    b.tail(n).setConstant(static_cast<S>(init.log_std));
  }
  nn::init_mlp(q1_, critic_params_.data(), rng, torch_default);
  nn::init_mlp(q2_, critic_params_.data(), rng, torch_default);
  target_params_ = critic_params_;
}

template <class S>
void SacCore<S>::stack_input(const nn::ConstMatrixRef<S> &obs, const nn::ConstMatrixRef<S> &action) {
  const Index b = obs.cols();
  x_.topLeftCorner(spec_.n_obs, b) = obs;
  x_.bottomLeftCorner(spec_.n_action, b) = action;
}

template <class S>
void SacCore<S>::sample_policy(const nn::ConstMatrixRef<S> &obs, const nn::ConstMatrixRef<S> &eps) {
  pi_.forward(actor_.forward(actor_params_.data(), obs), eps);
}

template <class S>
nn::ConstMatrixRef<S> SacCore<S>::td_target(const nn::ConstMatrixRef<S> &next_obs,
                                            const nn::ConstMatrixRef<S> &reward,
                                            const nn::ConstMatrixRef<S> &not_done,
                                            const nn::ConstMatrixRef<S> &eps_next, S alpha, S gamma) {
  const Index b = next_obs.cols();
  pi_next_.forward(actor_next_.forward(actor_params_.data(), next_obs), eps_next);
  stack_input(next_obs, pi_next_.action());
  const auto x = x_.leftCols(b);
  qa_.leftCols(b) = q1_.forward(target_params_.data(), x);
  const auto qb = q2_.forward(target_params_.data(), x);
  auto y = y_.leftCols(b);
  for (Index j = 0; j < b; ++j) {
    const S next_q = std::min(qa_(0, j), qb(0, j)) - alpha * pi_next_.log_prob()(0, j);
    y(0, j) = reward(0, j) + not_done(0, j) * gamma * next_q;
  }
  return y;
}

template <class S>
S SacCore<S>::critic_loss(const nn::ConstMatrixRef<S> &obs, const nn::ConstMatrixRef<S> &action,
                          const nn::ConstMatrixRef<S> &y, double *q_mean) {
  const Index b = obs.cols();
  const S inv_b = S(1) / static_cast<S>(b);
  stack_input(obs, action);
  const auto x = x_.leftCols(b);
  S loss = 0;
  nn::Mlp<S> *nets[2] = {&q1_, &q2_};
  for (int i = 0; i < 2; ++i) {
    const auto q = nets[i]->forward(critic_params_.data(), x);
    if (i == 0 && q_mean != nullptr) *q_mean = static_cast<double>(q.mean());
    auto d = dqa_.leftCols(b);
    d = (q - y) * inv_b;  // d/dQ of 0.5 * mean((Q - y)^2)
    loss += S(0.5) * (q - y).squaredNorm() * inv_b;
    nets[i]->backward(critic_params_.data(), d, critic_grad_.data());
  }
  return loss;
}

template <class S>
S SacCore<S>::actor_loss(const nn::ConstMatrixRef<S> &obs, S alpha) {
  const Index b = obs.cols(), n_obs = spec_.n_obs, n_act = spec_.n_action;
  const S inv_b = S(1) / static_cast<S>(b);
  stack_input(obs, pi_.action());
  const auto x = x_.leftCols(b);
  qa_.leftCols(b) = q1_.forward(critic_params_.data(), x);
  qb_.leftCols(b) = q2_.forward(critic_params_.data(), x);
  S loss = 0;
  for (Index j = 0; j < b; ++j) {
    // torch.min's gradient goes to the first of equal values.
    const bool first = qa_(0, j) <= qb_(0, j);
    dqa_(0, j) = first ? -inv_b : S(0);
    dqb_(0, j) = first ? S(0) : -inv_b;
    loss += alpha * pi_.log_prob()(0, j) - (first ? qa_(0, j) : qb_(0, j));
  }
  // dQ/da only: the critics' own gradients are not needed.
  q1_.backward(critic_params_.data(), dqa_.leftCols(b), nullptr, dxa_.data());
  q2_.backward(critic_params_.data(), dqb_.leftCols(b), nullptr, dxb_.data());
  // The input gradients are contiguous n_obs + n_action x B; the action rows are dLoss/da~.
  nn::MatrixMap<S> dxa(dxa_.data(), n_obs + n_act, b);
  const nn::ConstMatrixMap<S> dxb(dxb_.data(), n_obs + n_act, b);
  dxa.bottomRows(n_act) += dxb.bottomRows(n_act);
  pi_.backward(dxa.bottomRows(n_act), alpha * inv_b, d_head_.leftCols(b));
  actor_.backward(actor_params_.data(), d_head_.leftCols(b), actor_grad_.data());
  return loss * inv_b;
}

template <class S>
void SacCore<S>::head_of(const S *obs, S *mean, S *log_std) {
  for (Index i = 0; i < spec_.n_obs; ++i) one_obs_(i, 0) = obs[i];
  const auto head = actor_.forward(actor_params_.data(), one_obs_);
  const Index n = spec_.n_action;
  for (Index d = 0; d < n; ++d) {
    mean[d] = head(d, 0);
    log_std[d] = std::min(std::max(head(n + d, 0), static_cast<S>(kLogStdMin)), static_cast<S>(kLogStdMax));
  }
}

template <class S>
void SacCore<S>::mean_action(const S *obs, S *action) {
  for (Index i = 0; i < spec_.n_obs; ++i) one_obs_(i, 0) = obs[i];
  const auto head = actor_.forward(actor_params_.data(), one_obs_);
  for (Index d = 0; d < spec_.n_action; ++d) action[d] = std::tanh(head(d, 0));
}

template class SacCore<float>;
template class SacCore<double>;

}  // namespace aidrl::sac
