/**
 * @file sac_plugin.cpp
 * The SAC learner behind the plugin ABI (plugin.h): its descriptor, its
 * parameter schema (every hyperparameter, defaults from Stable-Baselines3
 * 2.2.1's SAC) and the SDK's function table over aidrl::sac::SacLearner.
 * The SDK checks every pointer, length and call order; the host checks
 * every parameter against the schema; what is left here is reading values.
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
#include "sac.hpp"

namespace {

using aidrl::sac::LearnerSetup;
using aidrl::sac::SacConfig;
using aidrl::sac::SacLearner;
using aidrl::sac::UpdateStats;
using aidrl::sdk::Error;
using aidrl::sdk::int_list_param;
using aidrl::sdk::int_param;
using aidrl::sdk::Params;
using aidrl::sdk::real_param;
using aidrl::sdk::text_param;

constexpr double kInf = aidrl::sdk::kUnbounded;

constexpr aidrl_param_info kParams[] = {
    real_param("learning_rate", 3e-4, 1e-12, 1.0, "",
               "Adam step size of the actor, the critics and the entropy coefficient (SB3: 3e-4)."),
    real_param("adam_eps", 1e-8, 1e-16, 1.0, "",
               "Adam's epsilon (PyTorch's default 1e-8, which SB3's SAC keeps)."),
    int_list_param(
        "hidden_sizes", "256,256", 1.0, 65536.0, "units",
        "Width of each hidden layer of the actor and of each of the two critics (SB3: [256, 256])."),
    text_param("activation", "relu", "Nonlinearity of the hidden layers (SB3: ReLU).", "tanh|relu"),
    int_param("buffer_size", 1000000, 1, 1e9, "transitions",
              "Replay buffer capacity; the oldest transitions are overwritten beyond it. Memory grows with "
              "use, not with the capacity."),
    int_param("learning_starts", 100, 0, 1e9, "transitions",
              "Transitions collected before the first gradient step (SB3: 100). Without residual mode they "
              "are uniform random actions, as SB3's; in residual mode the policy's own small exploration."),
    int_param("batch_size", 256, 1, 65536, "transitions", "Transitions per gradient step (SB3: 256)."),
    real_param("tau", 0.005, 0.0, 1.0, "",
               "Polyak coefficient: target = (1 - tau) target + tau critic after each gradient step."),
    real_param("gamma", 0.99, 0.0, 1.0, "", "Discount factor per step (one step is one sample period)."),
    text_param("train_freq", "step",
               "step: gradient steps right after each observed transition (SB3's train_freq 1); update: in "
               "update(), between episodes, so a real-time plant never waits mid-episode.",
               "step|update"),
    int_param("gradient_steps", 1, -1, 1e6, "steps",
              "Gradient steps per training (per transition with train_freq step, per update() with "
              "update); -1: as many as transitions collected since the previous training (SB3's -1)."),
    int_param("target_update_interval", 1, 1, 1e9, "steps",
              "Gradient steps between Polyak updates (SB3: 1)."),
    text_param("ent_coef_mode", "auto",
               "auto: the entropy coefficient is learnt towards the target entropy, starting at ent_coef "
               "(SB3's ent_coef \"auto\"); fixed: constant ent_coef.",
               "auto|fixed"),
    real_param("ent_coef", 1.0, 1e-12, kInf, "",
               "Initial (auto) or constant (fixed) entropy coefficient alpha (SB3 starts \"auto\" at 1)."),
    real_param("target_entropy_per_action", -1.0, -kInf, kInf, "",
               "Target entropy per action dimension; the target is this times dim(A) (SB3's \"auto\": "
               "-dim(A))."),
    text_param("residual_init", "auto",
               "Residual mode: mean head exactly zero (the controller starts as the prior), log-std head "
               "weights zero and bias log(initial_std), warm-up with that exploration instead of uniform "
               "actions. auto: on when the host says residual.",
               "auto|on|off"),
    real_param("initial_std", 0.1, 1e-6, 7.0, "",
               "Residual mode: initial standard deviation of the pre-tanh Gaussian, in action units (the "
               "host scales by action_scale: 0.5 V on the double tank). A good prior needs small noise."),
    int_param("critic_warmup_steps", 0, 0, 1e9, "steps",
              "The first N gradient steps train only the critics; the actor and the entropy coefficient "
              "stay frozen, so the actor first moves on a critic fitted to the prior's behaviour."),
};
constexpr auto kSchema = aidrl::sdk::schema_of(kParams);

/** The hyperparameters, each already checked by the host against kParams. */
SacConfig read_config(const Params &p) {
  SacConfig c;
  c.learning_rate = p.real("learning_rate");
  c.adam_eps = p.real("adam_eps");
  c.hidden_sizes.clear();
  for (const double h : p.list("hidden_sizes")) c.hidden_sizes.push_back(static_cast<long>(h));
  c.activation = aidrl::nn::parse_activation(p.text("activation"));
  c.buffer_size = static_cast<long>(p.integer("buffer_size"));
  c.learning_starts = static_cast<long>(p.integer("learning_starts"));
  c.batch_size = static_cast<long>(p.integer("batch_size"));
  c.tau = p.real("tau");
  c.gamma = p.real("gamma");
  c.train_freq = aidrl::sac::parse_train_freq(p.text("train_freq"));
  c.gradient_steps = static_cast<long>(p.integer("gradient_steps"));
  c.target_update_interval = static_cast<long>(p.integer("target_update_interval"));
  c.ent_coef_mode = aidrl::sac::parse_ent_coef_mode(p.text("ent_coef_mode"));
  c.ent_coef = p.real("ent_coef");
  c.target_entropy_per_action = p.real("target_entropy_per_action");
  c.residual_init = aidrl::sac::parse_residual_init(p.text("residual_init"));
  c.initial_std = p.real("initial_std");
  c.critic_warmup_steps = static_cast<long>(p.integer("critic_warmup_steps"));
  return c;
}

/** read_config(), with a text outside the schema's choices (a host that
 *  skipped its check) reported as the bad argument it is. */
SacConfig config_of(const aidrl_host *host) {
  return aidrl::sdk::model_or_invalid_arg([host] { return read_config(Params(host)); });
}

/** The learner class the SDK's table wraps (see plugin_table.hpp). */
class SacPlugin : public aidrl::learner_state::LearnerForwarding<SacLearner, UpdateStats> {
 public:
  SacPlugin(const aidrl_host *host, const aidrl_learner_config &config)
      : LearnerForwarding(config_of(host), aidrl::offpolicy::setup_of(config)) {
    aidrl::nn::log_kernel_path(Params(host));
    const auto &c = learner_.core();
    Params(host).log(AIDRL_LOG_DEBUG, std::to_string(c.actor().n_params()) + " actor and " +
                                          std::to_string(c.q1().n_params() + c.q2().n_params()) +
                                          " critic parameters (and target critics)" +
                                          (learner_.residual() ? ", residual: mean head zero" : ""));
  }

  uint32_t n_obs() const { return static_cast<uint32_t>(learner_.core().spec().n_obs); }
  uint32_t n_action() const { return static_cast<uint32_t>(learner_.core().spec().n_action); }

  /** The deterministic action tanh(mean): the actor's output layer stacks
   *  the mean head over the log-std head, and only the mean rows count. */
  void describe_policy(aidrl_policy_network &policy) {
    const auto &core = learner_.core();
    aidrl::learner_state::describe_mlp(description_, core.actor(), core.actor_params().data(),
                                       AIDRL_ACTIVATION_TANH, core.spec().n_action);
    description_.fill(policy, AIDRL_PRECISION_FLOAT32);
  }
};

constexpr aidrl_learner_api kApi = aidrl::sdk::learner_api<SacPlugin>();

constexpr aidrl_plugin_descriptor kDescriptor = aidrl::sdk::make_descriptor(
    AIDRL_KIND_LEARNER, "sac", "0.1.0",
    "Soft actor-critic (squashed Gaussian actor, twin critics, automatic entropy tuning, replay), "
    "Stable-Baselines3 2.2.1 semantics, residual mode on a prior, float32 on one core",
    kSchema, &kApi);

}  // namespace

AIDRL_SDK_ENTRY(kDescriptor)
