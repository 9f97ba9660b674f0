#include "td3.hpp"

#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/format.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "learner_state/learner_sizes.hpp"

namespace aidrl::td3 {

const std::array<const char *, UpdateStats::kCount> UpdateStats::kNames = {
    "critic_loss", "actor_loss", "q_mean", "n_gradient_steps", "n_actor_updates", "buffer_size", "update_ms"};

namespace {

using sdk::Error;

Td3NetsSpec make_spec(const Td3Config &c, const LearnerSetup &s) {
  Td3NetsSpec spec;
  spec.n_obs = s.n_obs;
  spec.n_action = s.n_action;
  spec.hidden.assign(c.hidden_sizes.begin(), c.hidden_sizes.end());
  spec.activation = c.activation;
  return spec;
}

bool residual_init_of(const Td3Config &c, const LearnerSetup &s) {
  return c.residual_init == ResidualInit::kOn || (c.residual_init == ResidualInit::kAuto && s.residual);
}

// Two optimisers in SB3 (actor, critic), each with its own step count: here
// one Adam with a group each, which updates the same way.
std::vector<nn::AdamGroup> adam_groups(const Td3Nets<float> &nets) {
  const nn::Segment a = nets.actor_segment(), c = nets.critic_segment();
  return {nn::AdamGroup{a.first, a.second, 0}, nn::AdamGroup{c.first, c.second, 0}};
}

}  // namespace

Td3Learner::Td3Learner(const Td3Config &config, const LearnerSetup &setup)
    : config_(learner_state::with_checked_sizes(config, setup)),
      setup_(setup),
      residual_init_(residual_init_of(config, setup)),
      batch_size_(static_cast<Index>(config.batch_size)),
      nets_(make_spec(config, setup), batch_size_),
      adam_({config.learning_rate, 0.9, 0.999, config.adam_eps}, nets_.n_params(), adam_groups(nets_)),
      rng_(setup.seed),
      buffer_(setup.n_obs, setup.n_action, static_cast<Index>(config.buffer_size)) {
  // Zeros first: the alignment padding between tensors is then zero in all
  // three arrays and stays zero under Adam and the Polyak update.
  params_.setZero(nets_.n_params());
  grads_.setZero(nets_.n_params());
  nets_.initialize(params_.data(), rng_, residual_init_);
  target_ = params_;
  obs_f_.setZero(setup.n_obs);
  pending_obs_.setZero(setup.n_obs);
  pending_action_.setZero(setup.n_action);
  next_obs_f_.setZero(setup.n_obs);
  action1_.setZero(setup.n_action, 1);
  batch_.reserve(setup.n_obs, setup.n_action, batch_size_);
  eps_.setZero(setup.n_action, batch_size_);
  y_.setZero(batch_size_);
}

void Td3Learner::to_float(const double *in, float *out, const char *what) const {
  for (Index i = 0; i < setup_.n_obs; ++i) {
    if (!std::isfinite(in[i]))
      throw Error(AIDRL_E_INVALID_ARG, std::string(what) + "[" + std::to_string(i) +
                                           "] = " + sdk::format_number(in[i]) +
                                           " is not finite; observations must be finite numbers");
    out[i] = static_cast<float>(in[i]);
  }
}

void Td3Learner::act(const double *obs, bool explore, double *action) {
  // Converted into scratch first: a refused obs leaves a begun transition intact.
  to_float(obs, obs_f_.data(), "obs");
  const float *o = obs_f_.data();
  const Index n_act = setup_.n_action;
  // SB3 acts uniformly at random while fewer than learning_starts steps are
  // done; a residual learner instead acts with its own policy (exactly the
  // prior at first), so the warm-up data is the prior's behaviour.
  const bool uniform =
      explore && !residual_init_ && buffer_.added() < static_cast<uint64_t>(config_.learning_starts);
  if (uniform) {
    for (Index d = 0; d < n_act; ++d) action1_(d, 0) = static_cast<float>(rng_.uniform(-1.0, 1.0));
  } else {
    nets_.act(params_.data(), nn::ConstMatrixMap<float>(o, setup_.n_obs, 1), action1_);
  }
  if (explore && config_.exploration_noise == ExplorationNoise::kGaussian) {
    const double std = config_.exploration_std;
    for (Index d = 0; d < n_act; ++d)
      action1_(d, 0) = std::clamp(action1_(d, 0) + static_cast<float>(std * rng_.normal()), -1.0f, 1.0f);
  }
  for (Index d = 0; d < n_act; ++d) action[d] = static_cast<double>(action1_(d, 0));
  if (!explore) return;
  pending_obs_ = obs_f_;
  pending_action_ = action1_.col(0);
  has_pending_ = true;
}

void Td3Learner::observe(double reward, const double *next_obs, bool terminated, bool truncated) {
  (void)truncated;  // a truncation bootstraps: stored as not terminated
  if (!has_pending_)
    throw Error(AIDRL_E_BAD_STATE, "observe without a begun transition: call act with explore first");
  if (!std::isfinite(reward))
    throw Error(AIDRL_E_INVALID_ARG,
                "reward = " + sdk::format_number(reward) + " is not finite; rewards must be finite numbers");
  to_float(next_obs, next_obs_f_.data(), "next_obs");
  buffer_.add(pending_obs_.data(), pending_action_.data(), static_cast<float>(reward), next_obs_f_.data(),
              terminated);
  has_pending_ = false;
  ++since_train_;
  if (config_.train_freq == TrainFreq::kStep) train_if_due();
}

void Td3Learner::train_if_due() {
  // SB3 trains once more than learning_starts steps are done, and with
  // gradient_steps -1 as many steps as the rollout collected; the steps of
  // a rollout that did not train are not carried over.
  const uint64_t collected = since_train_;
  since_train_ = 0;
  if (buffer_.added() <= static_cast<uint64_t>(config_.learning_starts)) return;
  const uint64_t steps =
      config_.gradient_steps >= 0 ? static_cast<uint64_t>(config_.gradient_steps) : collected;
  const auto start = std::chrono::steady_clock::now();
  for (uint64_t i = 0; i < steps; ++i) gradient_step();
  sums_.ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void Td3Learner::gradient_step() {
  const Index b = batch_size_, n_act = setup_.n_action;
  buffer_.sample(rng_, b, batch_);
  const double sigma = config_.target_policy_noise;
  for (Index j = 0; j < b; ++j)
    for (Index d = 0; d < n_act; ++d) eps_(d, j) = static_cast<float>(sigma * rng_.normal());
  const Td3Batch<float> tb{batch_.obs, batch_.action, batch_.reward.data(), batch_.next_obs,
                           batch_.not_done.data()};
  nets_.target_values(target_.data(), tb, eps_, static_cast<float>(config_.target_noise_clip),
                      static_cast<float>(config_.gamma), y_.data());
  float q_mean = 0;
  sums_.critic_loss += nets_.critic_loss(params_.data(), tb, y_.data(), grads_.data(), &q_mean);
  sums_.q += q_mean;
  adam_.step(1, params_.data(), grads_.data());
  ++n_updates_;
  ++sums_.steps;
  if (n_updates_ % static_cast<uint64_t>(config_.policy_delay) != 0) return;
  // Delayed policy update: the actor (after any critic warm-up) against the
  // critic just updated, then the targets of all three networks.
  if (n_updates_ > static_cast<uint64_t>(config_.critic_warmup_steps)) {
    sums_.actor_loss += nets_.actor_loss(params_.data(), batch_.obs, grads_.data());
    adam_.step(0, params_.data(), grads_.data());
    ++sums_.actor_steps;
  }
  offpolicy::polyak_update(target_.data(), params_.data(), params_.size(), static_cast<float>(config_.tau));
}

UpdateStats Td3Learner::update() {
  has_pending_ = false;
  if (config_.train_freq == TrainFreq::kUpdate) train_if_due();
  const auto mean = [](double sum, uint64_t n) { return n > 0 ? sum / static_cast<double>(n) : 0.0; };
  UpdateStats s;
  s.values = {mean(sums_.critic_loss, sums_.steps),
              mean(sums_.actor_loss, sums_.actor_steps),
              mean(sums_.q, sums_.steps),
              static_cast<double>(sums_.steps),
              static_cast<double>(sums_.actor_steps),
              static_cast<double>(buffer_.size()),
              sums_.ms};
  sums_ = StepSums{};
  return s;
}

}  // namespace aidrl::td3
