#include "actor_critic.hpp"

namespace aidrl::ppo {
namespace {

nn::MlpSpec net_spec(const ActorCriticSpec &spec, Index n_out) {
  nn::MlpSpec s;
  s.n_in = spec.n_obs;
  s.hidden = spec.hidden;
  s.n_out = n_out;
  s.activation = spec.activation;
  return s;
}

}  // namespace

template <class S>
ActorCritic<S>::ActorCritic(const ActorCriticSpec &spec, Index max_batch)
    : spec_(spec),
      actor_(net_spec(spec, spec.n_action), 0, max_batch),
      log_std_offset_(actor_.param_end()),
      critic_(net_spec(spec, 1), nn::align_up<S>(log_std_offset_ + spec.n_action), max_batch),
      params_(nn::Vector<S>::Zero(critic_.param_end())),
      grads_(nn::Vector<S>::Zero(critic_.param_end())) {}

template <class S>
void ActorCritic<S>::initialize(nn::Rng &rng, const ActorCriticInit &init) {
  params_.setZero();
  nn::MlpInit actor_init;
  actor_init.orthogonal = init.orthogonal;
  actor_init.hidden_gain = init.hidden_gain;
  actor_init.output_gain = init.policy_head_gain;
  actor_init.zero_output = init.zero_mean_head;
  nn::init_mlp(actor_, params_.data(), rng, actor_init);
  params_.segment(log_std_offset_, spec_.n_action).setConstant(static_cast<S>(init.log_std_init));
  nn::MlpInit critic_init = actor_init;
  critic_init.output_gain = init.value_head_gain;
  critic_init.zero_output = false;
  nn::init_mlp(critic_, params_.data(), rng, critic_init);
}

template <class S>
PpoLossTerms ActorCritic<S>::loss_and_gradient(const Minibatch<S> &mb, PpoLoss<S> &loss,
                                               const PpoLossConfig &config, bool train_policy) {
  const S *p = params_.data();
  const auto mean = actor_.forward(p, mb.obs);
  const auto value = critic_.forward(p, mb.obs);
  const PpoLossTerms terms = loss.evaluate(mean, log_std(), value, mb.actions, mb.old_log_prob, mb.advantages,
                                           mb.returns, config, train_policy);
  critic_.backward(p, loss.d_value(), grads_.data());
  if (train_policy) {
    actor_.backward(p, loss.d_mean(), grads_.data());
    grads_.segment(log_std_offset_, spec_.n_action) = loss.d_log_std();
  }
  return terms;
}

template class ActorCritic<float>;
template class ActorCritic<double>;

}  // namespace aidrl::ppo
