#include "sac.hpp"

#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/format.hpp>
#include <chrono>
#include <cmath>
#include <string>

#include "learner_state/learner_sizes.hpp"

namespace aidrl::sac {

const std::array<const char *, UpdateStats::kCount> UpdateStats::kNames = {
    "actor_loss", "critic_loss", "ent_coef",         "ent_coef_loss", "log_pi",
    "std",        "q_mean",      "n_gradient_steps", "buffer_size",   "update_ms"};

namespace {

using sdk::Error;

SacSpec make_spec(const SacConfig &c, const LearnerSetup &s) {
  SacSpec spec;
  spec.n_obs = s.n_obs;
  spec.n_action = s.n_action;
  spec.hidden.assign(c.hidden_sizes.begin(), c.hidden_sizes.end());
  spec.activation = c.activation;
  return spec;
}

bool residual_of(const SacConfig &c, const LearnerSetup &s) {
  return c.residual_init == ResidualInit::kOn || (c.residual_init == ResidualInit::kAuto && s.residual);
}

nn::Adam<float> adam_over(const SacConfig &c, Index n) {
  return nn::Adam<float>({c.learning_rate, 0.9, 0.999, c.adam_eps}, n, {nn::AdamGroup{0, n, 0}});
}

}  // namespace

SacLearner::SacLearner(const SacConfig &config, const LearnerSetup &setup)
    : config_(learner_state::with_checked_sizes(config, setup)),
      setup_(setup),
      residual_(residual_of(config, setup)),
      core_(make_spec(config, setup), config.batch_size),
      actor_adam_(adam_over(config, core_.actor_params().size())),
      critic_adam_(adam_over(config, core_.critic_params().size())),
      alpha_adam_(adam_over(config, 1)),
      rng_(setup.seed),
      buffer_(setup.n_obs, setup.n_action, config.buffer_size) {
  SacInit init;
  init.zero_mean_head = residual_;
  init.fixed_log_std = residual_;
  init.log_std = std::log(config.initial_std);
  core_.initialize(rng_, init);
  // SB3: log_ent_coef = log(init) as a float32 tensor.
  log_alpha_.setConstant(1, std::log(static_cast<float>(config.ent_coef)));
  log_alpha_grad_.setZero(1);
  const Index n_obs = setup.n_obs, n_act = setup.n_action, b = config.batch_size;
  batch_.reserve(n_obs, n_act, b);
  eps_.setZero(n_act, b);
  eps_next_.setZero(n_act, b);
  pending_obs_.setZero(n_obs);
  next_f_.setZero(n_obs);
  pending_action_.setZero(n_act);
  mean_f_.setZero(n_act);
  log_std_f_.setZero(n_act);
}

double SacLearner::ent_coef() const {
  if (config_.ent_coef_mode == EntCoefMode::kFixed) return static_cast<float>(config_.ent_coef);
  return std::exp(log_alpha_[0]);
}

double SacLearner::target_entropy() const {
  return config_.target_entropy_per_action * static_cast<double>(setup_.n_action);
}

void SacLearner::to_float(const double *in, float *out, const char *what) const {
  for (Index i = 0; i < setup_.n_obs; ++i) {
    if (!std::isfinite(in[i]))
      throw Error(AIDRL_E_INVALID_ARG, std::string(what) + "[" + std::to_string(i) +
                                           "] = " + sdk::format_number(in[i]) +
                                           " is not finite; observations must be finite numbers");
    out[i] = static_cast<float>(in[i]);
  }
}

void SacLearner::explore_action(float *action) {
  const Index n_act = setup_.n_action;
  // SB3 warms up with uniform actions; a residual warms up with its own
  // (small) exploration around the prior instead, so the buffer holds the
  // prior's behaviour rather than +-5 V noise swamping it.
  if (buffer_.added() < static_cast<uint64_t>(config_.learning_starts) && !residual_) {
    for (Index d = 0; d < n_act; ++d) action[d] = static_cast<float>(rng_.uniform(-1.0, 1.0));
    return;
  }
  core_.head_of(pending_obs_.data(), mean_f_.data(), log_std_f_.data());
  for (Index d = 0; d < n_act; ++d) {
    const auto e = static_cast<float>(rng_.normal());
    action[d] = std::tanh(mean_f_[d] + std::exp(log_std_f_[d]) * e);
  }
}

void SacLearner::act(const double *obs, bool explore, double *action) {
  const Index n_act = setup_.n_action;
  if (!explore) {
    to_float(obs, next_f_.data(), "obs");
    core_.mean_action(next_f_.data(), mean_f_.data());
    for (Index d = 0; d < n_act; ++d) action[d] = static_cast<double>(mean_f_[d]);
    return;
  }
  to_float(obs, pending_obs_.data(), "obs");
  explore_action(pending_action_.data());
  pending_ = true;
  for (Index d = 0; d < n_act; ++d) action[d] = static_cast<double>(pending_action_[d]);
}

void SacLearner::observe(double reward, const double *next_obs, bool terminated, bool truncated) {
  (void)truncated;  // a truncation bootstraps: stored as not terminated
  if (!std::isfinite(reward))
    throw Error(AIDRL_E_INVALID_ARG,
                "reward = " + sdk::format_number(reward) + " is not finite; rewards must be finite numbers");
  to_float(next_obs, next_f_.data(), "next_obs");
  if (!pending_)
    throw Error(AIDRL_E_BAD_STATE, "no transition to complete: call act with explore before each observe");
  buffer_.add(pending_obs_.data(), pending_action_.data(), static_cast<float>(reward), next_f_.data(),
              terminated);
  pending_ = false;
  ++since_train_;
  if (config_.train_freq == TrainFreq::kStep) train(since_train_);
}

void SacLearner::train(uint64_t collected) {
  // One training opportunity (SB3: after each rollout): it consumes the
  // transitions collected since the last one, whether or not it trains.
  since_train_ = 0;
  if (buffer_.added() <= static_cast<uint64_t>(config_.learning_starts)) return;
  const uint64_t n = config_.gradient_steps < 0 ? collected : static_cast<uint64_t>(config_.gradient_steps);
  for (uint64_t i = 0; i < n; ++i) gradient_step();
}

void SacLearner::gradient_step() {
  const auto t0 = std::chrono::steady_clock::now();
  const Index b = config_.batch_size, n_act = setup_.n_action;
  buffer_.sample(rng_, b, batch_);
  for (nn::Matrix<float> *eps : {&eps_, &eps_next_})
    for (Index j = 0; j < b; ++j)
      for (Index d = 0; d < n_act; ++d) (*eps)(d, j) = static_cast<float>(rng_.normal());
  const auto alpha = static_cast<float>(ent_coef());  // before the entropy step, as SB3
  const bool critics_only = gradient_steps_ < static_cast<uint64_t>(config_.critic_warmup_steps);
  core_.sample_policy(batch_.obs, eps_);
  const float mean_log_pi = core_.policy().log_prob().mean();
  if (config_.ent_coef_mode == EntCoefMode::kAuto && !critics_only) {
    const float shifted = mean_log_pi + static_cast<float>(target_entropy());
    sums_.ent += -static_cast<double>(log_alpha_[0] * shifted);
    log_alpha_grad_[0] = -shifted;
    alpha_adam_.step(0, log_alpha_.data(), log_alpha_grad_.data());
  }
  const nn::ConstMatrixMap<float> reward(batch_.reward.data(), 1, b), not_done(batch_.not_done.data(), 1, b);
  const auto y =
      core_.td_target(batch_.next_obs, reward, not_done, eps_next_, alpha, static_cast<float>(config_.gamma));
  double q_mean = 0;
  sums_.critic += core_.critic_loss(batch_.obs, batch_.action, y, &q_mean);
  critic_adam_.step(0, core_.critic_params().data(), core_.critic_grad().data());
  if (!critics_only) {
    sums_.actor += core_.actor_loss(batch_.obs, alpha);
    actor_adam_.step(0, core_.actor_params().data(), core_.actor_grad().data());
  }
  // SB3 counts the interval within one train() call; over the run is the
  // same for the default interval of 1.
  if (gradient_steps_ % static_cast<uint64_t>(config_.target_update_interval) == 0)
    offpolicy::polyak_update(core_.target_params().data(), core_.critic_params().data(),
                             core_.target_params().size(), static_cast<float>(config_.tau));
  ++gradient_steps_;
  sums_.log_pi += mean_log_pi;
  sums_.std += core_.policy().stddev().mean();
  sums_.q += q_mean;
  ++sums_.steps;
  sums_.ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

UpdateStats SacLearner::update() {
  if (config_.train_freq == TrainFreq::kUpdate) train(since_train_);
  const double n = sums_.steps > 0 ? static_cast<double>(sums_.steps) : 1.0;
  UpdateStats s;
  s.values = {sums_.actor / n,
              sums_.critic / n,
              ent_coef(),
              sums_.ent / n,
              sums_.log_pi / n,
              sums_.std / n,
              sums_.q / n,
              static_cast<double>(sums_.steps),
              static_cast<double>(buffer_.size()),
              sums_.ms};
  sums_ = StepSums{};
  return s;
}

}  // namespace aidrl::sac
