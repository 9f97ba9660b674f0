#include "ppo.hpp"

#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/format.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "gaussian.hpp"
#include "learner_state/learner_sizes.hpp"
#include "nn/grad_clip.hpp"

namespace aidrl::ppo {

const std::array<const char *, UpdateStats::kCount> UpdateStats::kNames = {
    "policy_loss",        "value_loss", "entropy",   "approx_kl", "clip_fraction",
    "explained_variance", "std",        "grad_norm", "n_samples", "update_ms"};

namespace {

using sdk::Error;

ActorCriticSpec make_spec(const PpoConfig &c, const LearnerSetup &s) {
  ActorCriticSpec spec;
  spec.n_obs = s.n_obs;
  spec.n_action = s.n_action;
  spec.hidden.assign(c.hidden_sizes.begin(), c.hidden_sizes.end());
  spec.activation = c.activation;
  return spec;
}

std::vector<nn::AdamGroup> adam_groups(const ActorCritic<float> &net) {
  const nn::Segment p = net.policy_segment(), v = net.value_segment();
  return {nn::AdamGroup{p.first, p.second, 0}, nn::AdamGroup{v.first, v.second, 0}};
}

}  // namespace

PpoLearner::PpoLearner(const PpoConfig &config, const LearnerSetup &setup)
    : config_(learner_state::with_checked_sizes(config, setup)),
      setup_(setup),
      zero_mean_head_(config.zero_init_mean_head == ZeroInitMeanHead::kOn ||
                      (config.zero_init_mean_head == ZeroInitMeanHead::kAuto && setup.residual)),
      max_batch_(std::max<Index>(
          1, std::min<Index>(config.minibatch_size, std::max<Index>(setup.steps_per_update, 1)))),
      net_(make_spec(config, setup), max_batch_),
      adam_({config.learning_rate, 0.9, 0.999, config.adam_eps}, net_.params().size(), adam_groups(net_)),
      loss_(setup.n_action, max_batch_),
      rng_(setup.seed),
      buffer_(setup.n_obs, setup.n_action, std::max<Index>(setup.steps_per_update, 1)) {
  ActorCriticInit init;
  init.orthogonal = config.ortho_init;
  init.hidden_gain = config.hidden_gain;
  init.policy_head_gain = config.policy_head_gain;
  init.value_head_gain = config.value_head_gain;
  init.zero_mean_head = zero_mean_head_;
  init.log_std_init = config.log_std_init;
  net_.initialize(rng_, init);

  const Index n_obs = setup.n_obs, n_act = setup.n_action;
  obs_f_.setZero(n_obs);
  action_f_.setZero(n_act);
  noise_f_.setZero(n_act);
  diff1_.setZero(n_act, 1);
  log_prob1_.setZero(1, 1);
  const auto cap = static_cast<std::size_t>(std::max<Index>(setup.steps_per_update, 1));
  for (auto *v : {&values_, &next_values_, &advantages_, &returns_}) v->reserve(cap);
  perm_.reserve(cap);
  reserve_batch(max_batch_);
}

void PpoLearner::reserve_batch(Index max_batch) {
  max_batch_ = max_batch;
  net_.reserve_batch(max_batch);
  loss_.reserve_batch(max_batch);
  const Index n_obs = setup_.n_obs, n_act = setup_.n_action;
  mb_obs_.setZero(n_obs, max_batch);
  mb_actions_.setZero(n_act, max_batch);
  mb_log_prob_.setZero(1, max_batch);
  mb_adv_.setZero(1, max_batch);
  mb_ret_.setZero(1, max_batch);
}

void PpoLearner::to_float(const double *in, float *out, const char *what) const {
  for (Index i = 0; i < setup_.n_obs; ++i) {
    if (!std::isfinite(in[i]))
      throw Error(AIDRL_E_INVALID_ARG, std::string(what) + "[" + std::to_string(i) +
                                           "] = " + sdk::format_number(in[i]) +
                                           " is not finite; observations must be finite numbers");
    out[i] = static_cast<float>(in[i]);
  }
}

void PpoLearner::act(const double *obs, bool explore, double *action) {
  to_float(obs, obs_f_.data(), "obs");
  const float *p = net_.params().data();
  const Index n_act = setup_.n_action;
  const auto mean = net_.actor().forward(p, nn::ConstMatrixMap<float>(obs_f_.data(), setup_.n_obs, 1));
  if (!explore) {
    for (Index d = 0; d < n_act; ++d) action[d] = static_cast<double>(mean(d, 0));
    return;
  }
  // rsample(): mean + std * eps, in float as the network's output is.
  for (Index d = 0; d < n_act; ++d) noise_f_[d] = static_cast<float>(rng_.normal());
  const auto log_std = net_.log_std();
  action_f_ = mean.col(0) + (log_std.array().exp() * noise_f_.array()).matrix();
  gaussian_log_prob<float>(nn::ConstMatrixMap<float>(action_f_.data(), n_act, 1), mean, log_std, diff1_,
                           log_prob1_);
  buffer_.begin(obs_f_.data(), action_f_.data(), log_prob1_(0, 0));
  for (Index d = 0; d < n_act; ++d) action[d] = static_cast<double>(action_f_[d]);
}

void PpoLearner::observe(double reward, const double *next_obs, bool terminated, bool truncated) {
  if (!std::isfinite(reward))
    throw Error(AIDRL_E_INVALID_ARG,
                "reward = " + sdk::format_number(reward) + " is not finite; rewards must be finite numbers");
  nn::Vector<float> &next = obs_f_;  // act()'s scratch is free here
  to_float(next_obs, next.data(), "next_obs");
  if (!buffer_.complete(reward, next.data(), terminated, truncated))
    throw Error(AIDRL_E_BAD_STATE, "no transition to complete: call act with explore before each observe");
}

void PpoLearner::compute_values(const nn::Matrix<float> &obs, Index n, double *out) {
  const float *p = net_.params().data();
  for (Index start = 0; start < n; start += max_batch_) {
    const Index b = std::min(max_batch_, n - start);
    const auto v = net_.critic().forward(p, obs.middleCols(start, b));
    Eigen::Map<Eigen::RowVectorXd>(out + start, b) = v.row(0).cast<double>();
  }
}

UpdateStats PpoLearner::update() {
  const auto t0 = std::chrono::steady_clock::now();
  const Index n = buffer_.size();
  if (n == 0)
    throw Error(AIDRL_E_BAD_STATE,
                "no transitions collected since the last update: call act with explore and observe "
                "before update");
  const Index batch = std::min<Index>(config_.minibatch_size, n);
  if (batch > max_batch_) reserve_batch(batch);  // more steps than announced
  compute_advantages(n);
  const StepSums sums = run_epochs(n, batch);
  ++update_count_;
  const double ev = explained_variance(static_cast<long>(n), values_.data(), returns_.data());
  buffer_.clear();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return make_stats(sums, n, ev, ms);
}

// GAE advantages and returns of the whole buffer, from the values of every
// observation and of the next observations that bootstrap, all with the
// weights that collected them (unchanged since).
void PpoLearner::compute_advantages(Index n) {
  const auto un = static_cast<std::size_t>(n);
  values_.resize(un);
  compute_values(buffer_.obs(), n, values_.data());
  bootstrap_next_values(n);
  advantages_.resize(un);
  returns_.resize(un);
  compute_gae(static_cast<long>(n), buffer_.rewards().data(), values_.data(), next_values_.data(),
              buffer_.terminated().data(), buffer_.truncated().data(),
              GaeConfig{config_.gamma, config_.gae_lambda}, advantages_.data(), returns_.data());
  adv_f_ = Eigen::Map<const Eigen::RowVectorXd>(advantages_.data(), n).cast<float>();
  ret_f_ = Eigen::Map<const Eigen::RowVectorXd>(returns_.data(), n).cast<float>();
}

// next_values_[t] = V(next_obs[t]) where GAE bootstraps from it (a truncated
// episode, the unfinished last one), 0 elsewhere.
void PpoLearner::bootstrap_next_values(Index n) {
  next_values_.assign(static_cast<std::size_t>(n), 0.0);
  const uint8_t *term = buffer_.terminated().data();
  const uint8_t *trunc = buffer_.truncated().data();
  std::vector<int> &boot = perm_;  // indices needing V(next_obs); perm_ is free until the epochs
  boot.clear();
  for (Index t = 0; t < n; ++t)
    if (needs_next_value(t, n, term, trunc)) boot.push_back(static_cast<int>(t));
  if (boot.empty()) return;
  const auto k = static_cast<Index>(boot.size());
  boot_obs_.resize(setup_.n_obs, k);
  // A Map as the index: Eigen copies a std::vector index list to the heap.
  boot_obs_ = buffer_.next_obs()(Eigen::all, Eigen::Map<const Eigen::ArrayXi>(boot.data(), k));
  std::vector<double> &boot_values = advantages_;  // scratch before GAE fills it
  boot_values.resize(boot.size());
  compute_values(boot_obs_, k, boot_values.data());
  for (std::size_t i = 0; i < boot.size(); ++i)
    next_values_[static_cast<std::size_t>(boot[i])] = boot_values[i];
}

// The epochs: each a fresh permutation of the buffer, cut into minibatches
// of batch samples (the last one takes the remainder).
PpoLearner::StepSums PpoLearner::run_epochs(Index n, Index batch) {
  const bool train_policy = update_count_ >= static_cast<uint64_t>(config_.critic_warmup_updates);
  StepSums sums;
  for (long epoch = 0; epoch < config_.epochs; ++epoch) {
    rng_.permutation(perm_, static_cast<int>(n));
    sums.last_epoch_kl = 0;
    sums.last_epoch_steps = 0;
    for (Index start = 0; start < n; start += batch) {
      const Index b = std::min(batch, n - start);
      gather_minibatch(start, b);
      gradient_step(b, train_policy, sums);
    }
  }
  return sums;
}

// Copies samples perm_[start, start + b) into the minibatch workspaces.
void PpoLearner::gather_minibatch(Index start, Index b) {
  const Eigen::Map<const Eigen::ArrayXi> idx(perm_.data() + start, b);
  mb_obs_.leftCols(b) = buffer_.obs()(Eigen::all, idx);
  mb_actions_.leftCols(b) = buffer_.actions()(Eigen::all, idx);
  mb_log_prob_.leftCols(b) = buffer_.log_probs()(Eigen::all, idx);
  mb_adv_.leftCols(b) = adv_f_(Eigen::all, idx);
  mb_ret_.leftCols(b) = ret_f_(Eigen::all, idx);
  if (config_.normalize_advantage) normalize_advantages<float>(mb_adv_.leftCols(b));
}

// One gradient step on the gathered minibatch of b samples: loss and
// gradient, the global norm clip, Adam; its loss terms go into sums.
void PpoLearner::gradient_step(Index b, bool train_policy, StepSums &sums) {
  const PpoLossConfig loss_config{config_.clip_range, config_.value_coef, config_.entropy_coef};
  const Minibatch<float> mb{mb_obs_.leftCols(b), mb_actions_.leftCols(b), mb_log_prob_.leftCols(b),
                            mb_adv_.leftCols(b), mb_ret_.leftCols(b)};
  const PpoLossTerms t = net_.loss_and_gradient(mb, loss_, loss_config, train_policy);
  float *params = net_.params().data();
  float *grads = net_.grads().data();
  const nn::Segment policy = net_.policy_segment(), value = net_.value_segment();
  // A frozen policy has no gradient: it takes no part in the norm, as
  // parameters without .grad take none in clip_grad_norm_.
  const double norm = train_policy ? nn::clip_global_norm(grads, {policy, value}, config_.max_grad_norm)
                                   : nn::clip_global_norm(grads, {value}, config_.max_grad_norm);
  if (train_policy) adam_.step(0, params, grads);
  adam_.step(1, params, grads);
  sums.policy += t.policy_loss;
  sums.value += t.value_loss;
  sums.entropy += t.entropy;
  sums.clip += t.clip_fraction;
  sums.grad_norm += norm;
  sums.last_epoch_kl += t.approx_kl;
  ++sums.steps;
  ++sums.last_epoch_steps;
}

// The statistics in kNames order: means over every gradient step, except
// approx_kl, the last epoch's mean (as SB3 logs it).
UpdateStats PpoLearner::make_stats(const StepSums &sums, Index n, double explained_var, double ms) const {
  UpdateStats s;
  const auto steps = static_cast<double>(sums.steps);
  s.values = {sums.policy / steps,
              sums.value / steps,
              sums.entropy / steps,
              sums.last_epoch_kl / static_cast<double>(sums.last_epoch_steps),
              sums.clip / steps,
              explained_var,
              static_cast<double>(net_.log_std().array().exp().mean()),
              sums.grad_norm / steps,
              static_cast<double>(n),
              ms};
  return s;
}

}  // namespace aidrl::ppo
