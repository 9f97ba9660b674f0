/**
 * @file td3_plugin.cpp
 * The TD3 learner behind the plugin ABI (plugin.h): its descriptor, its
 * parameter schema (every hyperparameter, Stable-Baselines3 2.2.1's TD3
 * defaults but for the exploration noise) and the SDK's function table over
 * aidrl::td3::Td3Learner. The SDK checks every pointer, length and call
 * order; the host checks every parameter against the schema; what is left
 * here is reading the values.
 */
#include <aidrl/plugin.h>

#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/param_info.hpp>
#include <aidrl/sdk/params.hpp>
#include <aidrl/sdk/plugin_table.hpp>
#include <aidrl/sdk/struct_size.hpp>
#include <aidrl/sdk/value_checks.hpp>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "learner_state/learner_forwarding.hpp"
#include "learner_state/mlp_description.hpp"
#include "nn/log_kernel_path.hpp"
#include "td3.hpp"

namespace {

using aidrl::sdk::bool_param;
using aidrl::sdk::Error;
using aidrl::sdk::int_list_param;
using aidrl::sdk::int_param;
using aidrl::sdk::Params;
using aidrl::sdk::real_param;
using aidrl::sdk::text_param;
using aidrl::td3::LearnerSetup;
using aidrl::td3::Td3Config;
using aidrl::td3::Td3Learner;
using aidrl::td3::UpdateStats;

constexpr aidrl_param_info kParams[] = {
    real_param("learning_rate", 1e-3, 1e-12, 1.0, "",
               "Adam step size of the actor and of the critics, constant (SB3's TD3 default 1e-3)."),
    real_param("adam_eps", 1e-8, 1e-16, 1.0, "", "Adam's epsilon (PyTorch's default 1e-8, which SB3 keeps)."),
    int_param("buffer_size", 1000000, 1, 1e9, "transitions",
              "Replay buffer capacity; the oldest transitions are overwritten beyond it. Memory grows "
              "with use, so a large capacity costs only what a run fills."),
    int_param("learning_starts", 100, 0, 1e9, "transitions",
              "Transitions collected before the first gradient step. During them a non-residual learner "
              "acts uniformly at random (SB3); a residual one acts with its policy, i.e. the prior."),
    int_param("batch_size", 100, 1, 1 << 20, "transitions",
              "Transitions per gradient step, drawn uniformly with replacement (SB3's TD3 default 100)."),
    real_param("tau", 0.005, 0.0, 1.0, "",
               "Polyak coefficient: target = (1 - tau) target + tau online, at every delayed update."),
    real_param("gamma", 0.99, 0.0, 1.0, "", "Discount factor per step (one step is one sample period)."),
    text_param("train_freq", "update",
               "When gradient steps happen. update: in the update call between episodes (so a real-time "
               "plant never waits mid-episode; with [training] episodes_per_update = 1 this is SB3's "
               "train_freq (1, \"episode\")). step: after every observed transition.",
               "step|update"),
    int_param("gradient_steps", -1, -1, 1e6, "steps",
              "Gradient steps per training; -1: as many as transitions collected since the last "
              "training (SB3's TD3 default)."),
    int_param("policy_delay", 2, 1, 1e6, "steps",
              "The actor and all target networks are updated once every this many critic steps."),
    real_param("target_policy_noise", 0.2, 0.0, 10.0, "",
               "Std of the Gaussian noise on the target actor's action (target policy smoothing), in "
               "action units."),
    real_param("target_noise_clip", 0.5, 0.0, 10.0, "",
               "The target smoothing noise is clipped to [-target_noise_clip, target_noise_clip]."),
    int_list_param("hidden_sizes", "400,300", 1.0, 65536.0, "units",
                   "Width of each hidden layer of the actor and of each of the two critics (SB3's TD3 "
                   "default 400, 300)."),
    text_param("activation", "relu",
               "Nonlinearity of the hidden layers (SB3: ReLU); outputs are linear, "
               "the actor's squashed by tanh.",
               "tanh|relu"),
    text_param("exploration_noise", "gaussian",
               "Noise added to the actor's action while exploring, then clipped to [-1, 1]. gaussian: "
               "N(0, exploration_std), the toolkit's default (SB3 adds none unless given an action noise; "
               "its documentation uses NormalActionNoise 0.1); none: the deterministic action.",
               "gaussian|none"),
    real_param("exploration_std", 0.1, 0.0, 10.0, "",
               "Std of the gaussian exploration noise in action units (the host scales actions by "
               "action_scale: 0.5 V at 5 V per unit). Small, so it does not swamp a good prior."),
    text_param("residual_init", "auto",
               "Residual initialisation: the actor's output layer exactly zero (the action is 0, the "
               "controller exactly the prior, at step 0) and the warm-up acting with the policy and its "
               "noise instead of uniformly at random. auto: on when the host says residual.",
               "auto|on|off"),
    int_param("critic_warmup_steps", 0, 0, 1e9, "steps",
              "The first N gradient steps train only the critics; the actor stays frozen (targets are "
              "still updated)."),
};
constexpr auto kSchema = aidrl::sdk::schema_of(kParams);

/** The hyperparameters, each already checked by the host against kParams. */
Td3Config read_config(const Params &p) {
  Td3Config c;
  c.learning_rate = p.real("learning_rate");
  c.adam_eps = p.real("adam_eps");
  c.buffer_size = static_cast<long>(p.integer("buffer_size"));
  c.learning_starts = static_cast<long>(p.integer("learning_starts"));
  c.batch_size = static_cast<long>(p.integer("batch_size"));
  c.tau = p.real("tau");
  c.gamma = p.real("gamma");
  c.train_freq = aidrl::td3::parse_train_freq(p.text("train_freq"));
  c.gradient_steps = static_cast<long>(p.integer("gradient_steps"));
  c.policy_delay = static_cast<long>(p.integer("policy_delay"));
  c.target_policy_noise = p.real("target_policy_noise");
  c.target_noise_clip = p.real("target_noise_clip");
  c.hidden_sizes.clear();
  for (const double h : p.list("hidden_sizes")) c.hidden_sizes.push_back(static_cast<long>(h));
  c.activation = aidrl::nn::parse_activation(p.text("activation"));
  c.exploration_noise = aidrl::td3::parse_exploration_noise(p.text("exploration_noise"));
  c.exploration_std = p.real("exploration_std");
  c.residual_init = aidrl::td3::parse_residual_init(p.text("residual_init"));
  c.critic_warmup_steps = static_cast<long>(p.integer("critic_warmup_steps"));
  return c;
}

/** read_config(), with a text outside the schema's choices (a host that
 *  skipped its check) reported as the bad argument it is. */
Td3Config config_of(const aidrl_host *host) {
  return aidrl::sdk::model_or_invalid_arg([host] { return read_config(Params(host)); });
}

/** The learner class the SDK's table wraps (see plugin_table.hpp). */
class Td3Plugin : public aidrl::learner_state::LearnerForwarding<Td3Learner, UpdateStats> {
 public:
  Td3Plugin(const aidrl_host *host, const aidrl_learner_config &config)
      : LearnerForwarding(config_of(host), aidrl::offpolicy::setup_of(config)) {
    aidrl::nn::log_kernel_path(Params(host));
    Params(host).log(AIDRL_LOG_DEBUG,
                     std::to_string(learner_.nets().n_trainable()) + " trainable parameters" +
                         (learner_.residual_init() ? ", actor output initialised to zero" : ""));
  }

  uint32_t n_obs() const { return static_cast<uint32_t>(learner_.buffer().n_obs()); }
  uint32_t n_action() const { return static_cast<uint32_t>(learner_.buffer().n_action()); }

  /** The deterministic action tanh(actor(obs)), without exploration noise. */
  void describe_policy(aidrl_policy_network &policy) {
    aidrl::learner_state::describe_mlp(description_, learner_.nets().actor(), learner_.params().data(),
                                       AIDRL_ACTIVATION_TANH);
    description_.fill(policy, AIDRL_PRECISION_FLOAT32);
  }
};

constexpr aidrl_learner_api kApi = aidrl::sdk::learner_api<Td3Plugin>();

constexpr aidrl_plugin_descriptor kDescriptor = aidrl::sdk::make_descriptor(
    AIDRL_KIND_LEARNER, "td3", "0.1.0",
    "Twin delayed DDPG (deterministic tanh actor, twin critics, target smoothing, delayed updates), "
    "Stable-Baselines3 semantics, float32 on one core",
    kSchema, &kApi);

}  // namespace

AIDRL_SDK_ENTRY(kDescriptor)
