#include "td3_nets.hpp"

#include <algorithm>
#include <cmath>

#include "nn/init.hpp"

namespace aidrl::td3 {
namespace {

nn::MlpSpec actor_spec(const Td3NetsSpec &s) { return {s.n_obs, s.hidden, s.n_action, s.activation}; }
nn::MlpSpec critic_spec(const Td3NetsSpec &s) { return {s.n_obs + s.n_action, s.hidden, 1, s.activation}; }

}  // namespace

template <class S>
Td3Nets<S>::Td3Nets(const Td3NetsSpec &spec, Index max_batch)
    : spec_(spec),
      actor_(actor_spec(spec), 0, max_batch),
      critic1_(critic_spec(spec), actor_.param_end(), max_batch),
      critic2_(critic_spec(spec), critic1_.param_end(), max_batch) {
  const Index n_in = spec.n_obs + spec.n_action;
  sa_.setZero(n_in, max_batch);
  action_.setZero(spec.n_action, max_batch);
  d_q_.setZero(1, max_batch);
  d_sa_.setZero(n_in, max_batch);
  d_z_.setZero(spec.n_action, max_batch);
}

template <class S>
void Td3Nets<S>::initialize(S *params, nn::Rng &rng, bool zero_actor_output) const {
  nn::MlpInit init;
  init.orthogonal = false;
  init.zero_output = zero_actor_output;
  nn::init_mlp(actor_, params, rng, init);
  init.zero_output = false;
  nn::init_mlp(critic1_, params, rng, init);
  nn::init_mlp(critic2_, params, rng, init);
}

template <class S>
void Td3Nets<S>::stack_input(const nn::ConstMatrixRef<S> &obs, const nn::ConstMatrixRef<S> &action) {
  const Index b = obs.cols();
  sa_.topLeftCorner(spec_.n_obs, b) = obs;
  sa_.block(spec_.n_obs, 0, spec_.n_action, b) = action;
}

template <class S>
void Td3Nets<S>::act(const S *params, const nn::ConstMatrixRef<S> &obs, nn::MatrixRef<S> out) {
  out = actor_.forward(params, obs).array().tanh().matrix();
}

template <class S>
void Td3Nets<S>::target_values(const S *target, const Td3Batch<S> &b, const nn::ConstMatrixRef<S> &eps,
                               S noise_clip, S gamma, S *y) {
  const Index n = b.obs.cols();
  auto a = action_.leftCols(n);
  // Target policy smoothing: clipped noise on the target actor's action.
  a = actor_.forward(target, b.next_obs).array().tanh().matrix();
  a = (a.array() + eps.array().max(-noise_clip).min(noise_clip)).max(S(-1)).min(S(1)).matrix();
  stack_input(b.next_obs, a);
  const auto sa = sa_.leftCols(n);
  const auto q1 = critic1_.forward(target, sa);
  const auto q2 = critic2_.forward(target, sa);
  for (Index j = 0; j < n; ++j) y[j] = b.reward[j] + b.not_done[j] * gamma * std::min(q1(0, j), q2(0, j));
}

template <class S>
S Td3Nets<S>::critic_loss(const S *params, const Td3Batch<S> &b, const S *y, S *grads, S *q1_mean) {
  const Index n = b.obs.cols();
  stack_input(b.obs, b.action);
  const auto sa = sa_.leftCols(n);
  const nn::ConstMatrixMap<S> target(y, 1, n);
  auto d_q = d_q_.leftCols(n);
  S loss = 0;
  nn::Mlp<S> *critics[2] = {&critic1_, &critic2_};
  for (int i = 0; i < 2; ++i) {
    const auto q = critics[i]->forward(params, sa);
    if (i == 0 && q1_mean != nullptr) *q1_mean = q.mean();
    d_q = q - target;
    loss += d_q.squaredNorm() / static_cast<S>(n);
    // d/dQ_ij of mean_j (Q_ij - y_j)^2 = 2 (Q_ij - y_j) / B.
    d_q *= S(2) / static_cast<S>(n);
    critics[i]->backward(params, d_q, grads);
  }
  return loss;
}

template <class S>
S Td3Nets<S>::actor_loss(const S *params, const nn::ConstMatrixRef<S> &obs, S *grads) {
  const Index n = obs.cols(), n_obs = spec_.n_obs, n_act = spec_.n_action;
  auto a = action_.leftCols(n);
  a = actor_.forward(params, obs).array().tanh().matrix();
  stack_input(obs, a);
  const S loss = -critic1_.forward(params, sa_.leftCols(n)).mean();
  auto d_q = d_q_.leftCols(n);
  d_q.setConstant(S(-1) / static_cast<S>(n));
  // dQ/da only: the critic is fixed in the actor's loss.
  critic1_.backward(params, d_q, nullptr, d_sa_.data());
  const nn::ConstMatrixMap<S> d_sa(d_sa_.data(), n_obs + n_act, n);
  auto d_z = d_z_.leftCols(n);
  d_z = (d_sa.bottomRows(n_act).array() * (S(1) - a.array().square())).matrix();
  actor_.backward(params, d_z, grads);
  return loss;
}

template class Td3Nets<float>;
template class Td3Nets<double>;

}  // namespace aidrl::td3
