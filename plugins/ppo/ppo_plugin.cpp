/**
 * @file ppo_plugin.cpp
 * The PPO learner behind the plugin ABI (plugin.h): its descriptor, its
 * parameter schema (every hyperparameter, defaults from the paper) and the
 * SDK's function table over aidrl::ppo::PpoLearner. The SDK checks every
 * pointer, length and call order; the host checks every parameter against
 * the schema; what is left here is reading the values.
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
#include "ppo.hpp"

namespace {

using aidrl::ppo::LearnerSetup;
using aidrl::ppo::PpoConfig;
using aidrl::ppo::PpoLearner;
using aidrl::ppo::UpdateStats;
using aidrl::sdk::bool_param;
using aidrl::sdk::Error;
using aidrl::sdk::int_list_param;
using aidrl::sdk::int_param;
using aidrl::sdk::Params;
using aidrl::sdk::real_param;
using aidrl::sdk::text_param;

constexpr double kInf = aidrl::sdk::kUnbounded;

constexpr aidrl_param_info kParams[] = {
    real_param("learning_rate", 3e-4, 1e-12, 1.0, "",
               "Adam step size, constant over training. The paper (and SB3's PPO default) uses 3e-4."),
    real_param("adam_eps", 1e-5, 1e-16, 1.0, "",
               "Adam's epsilon, added to the root of the second moment; SB3 sets 1e-5 for PPO."),
    int_list_param("hidden_sizes", "128,128,128", 1.0, 65536.0, "units",
                   "Width of each hidden layer, the same for the actor and the critic (separate "
                   "networks). The paper uses three layers of 128."),
    text_param("activation", "tanh", "Nonlinearity of the hidden layers; the output layers are linear.",
               "tanh|relu"),
    real_param("gamma", 0.99, 0.0, 1.0, "", "Discount factor per step (one step is one sample period)."),
    real_param("gae_lambda", 0.97, 0.0, 1.0, "",
               "Lambda of generalised advantage estimation: 0 is one-step TD, 1 is Monte Carlo."),
    real_param("clip_range", 0.2, 1e-6, 10.0, "",
               "PPO clips the probability ratio to [1 - clip_range, 1 + clip_range]."),
    real_param("value_coef", 1.0, 0.0, kInf, "",
               "Weight of the value loss (mean squared error, no 1/2) in the combined loss."),
    real_param("entropy_coef", 0.02, -kInf, kInf, "",
               "Weight of the entropy bonus, subtracted from the loss; larger keeps exploring longer."),
    real_param("max_grad_norm", 0.5, 1e-12, kInf, "",
               "The gradient over all parameters is scaled down to this global L2 norm when above it."),
    int_param("epochs", 16, 1, 10000, "epochs", "Passes over the collected transitions per update."),
    int_param("minibatch_size", 256, 1, 1 << 20, "samples",
              "Samples per gradient step; the last minibatch of an epoch takes the remainder."),
    real_param("log_std_init", 0.0, -20.0, 20.0, "",
               "Initial log standard deviation of the Gaussian policy (in action units, before the "
               "host's scaling); 0 gives std 1."),
    bool_param("normalize_advantage", true,
               "Normalise advantages to zero mean and unit standard deviation within each minibatch."),
    bool_param("ortho_init", true,
               "Orthogonal weight initialisation with zero biases; off gives PyTorch's default uniform "
               "initialisation."),
    real_param("hidden_gain", 1.4142135623730951, 0.0, kInf, "",
               "Gain of the orthogonal initialisation of hidden layers (sqrt 2)."),
    real_param("policy_head_gain", 0.01, 0.0, kInf, "",
               "Gain of the orthogonal initialisation of the policy mean head; small so the initial "
               "policy is near zero mean."),
    real_param("value_head_gain", 1.0, 0.0, kInf, "",
               "Gain of the orthogonal initialisation of the value head."),
    text_param("zero_init_mean_head", "auto",
               "Set the mean head's weights and bias to zero, so the initial mean action is exactly 0 "
               "(the prior alone, for a residual learner). auto: on when the host says residual.",
               "auto|on|off"),
    int_param("critic_warmup_updates", 0, 0, 1e9, "updates",
              "The first N updates train only the value function; the policy and its log std stay "
              "frozen (as in residual policy learning)."),
};
constexpr auto kSchema = aidrl::sdk::schema_of(kParams);

/** The hyperparameters, each already checked by the host against kParams. */
PpoConfig read_config(const Params &p) {
  PpoConfig c;
  c.learning_rate = p.real("learning_rate");
  c.adam_eps = p.real("adam_eps");
  c.hidden_sizes.clear();
  for (const double h : p.list("hidden_sizes")) c.hidden_sizes.push_back(static_cast<long>(h));
  c.activation = aidrl::nn::parse_activation(p.text("activation"));
  c.gamma = p.real("gamma");
  c.gae_lambda = p.real("gae_lambda");
  c.clip_range = p.real("clip_range");
  c.value_coef = p.real("value_coef");
  c.entropy_coef = p.real("entropy_coef");
  c.max_grad_norm = p.real("max_grad_norm");
  c.epochs = static_cast<long>(p.integer("epochs"));
  c.minibatch_size = static_cast<long>(p.integer("minibatch_size"));
  c.log_std_init = p.real("log_std_init");
  c.normalize_advantage = p.boolean("normalize_advantage");
  c.ortho_init = p.boolean("ortho_init");
  c.hidden_gain = p.real("hidden_gain");
  c.policy_head_gain = p.real("policy_head_gain");
  c.value_head_gain = p.real("value_head_gain");
  c.zero_init_mean_head = aidrl::ppo::parse_zero_init(p.text("zero_init_mean_head"));
  c.critic_warmup_updates = static_cast<long>(p.integer("critic_warmup_updates"));
  return c;
}

/** read_config(), with a text outside the schema's choices (a host that
 *  skipped its check) reported as the bad argument it is. */
PpoConfig config_of(const aidrl_host *host) {
  return aidrl::sdk::model_or_invalid_arg([host] { return read_config(Params(host)); });
}

/** What the host's learner config says besides the hyperparameters. Every
 *  member read is a 1.0 member, which the SDK has checked the config has; a
 *  member added later would be read with aidrl::sdk::member_or(). */
LearnerSetup setup_of(const aidrl_learner_config &config) {
  LearnerSetup s;
  s.n_obs = config.n_obs;
  s.n_action = config.n_action;
  s.residual = config.residual != 0;
  s.seed = config.seed;
  s.steps_per_update = config.steps_per_update;
  return s;
}

/** The learner class the SDK's table wraps (see plugin_table.hpp). */
class PpoPlugin : public aidrl::learner_state::LearnerForwarding<PpoLearner, UpdateStats> {
 public:
  PpoPlugin(const aidrl_host *host, const aidrl_learner_config &config)
      : LearnerForwarding(config_of(host), setup_of(config)) {
    aidrl::nn::log_kernel_path(Params(host));
    Params(host).log(AIDRL_LOG_DEBUG,
                     std::to_string(learner_.net().n_trainable()) + " trainable parameters" +
                         (learner_.zero_mean_head() ? ", mean head initialised to zero" : ""));
  }

  uint32_t n_obs() const { return static_cast<uint32_t>(learner_.net().spec().n_obs); }
  uint32_t n_action() const { return static_cast<uint32_t>(learner_.net().spec().n_action); }

  /** The deterministic action is the actor's mean, its linear head as it
   *  comes: act() neither normalises the observation nor clips the action,
   *  so every configuration has a description. */
  void describe_policy(aidrl_policy_network &policy) {
    aidrl::learner_state::describe_mlp(description_, learner_.net().actor(), learner_.net().params().data(),
                                       AIDRL_ACTIVATION_IDENTITY);
    description_.fill(policy, AIDRL_PRECISION_FLOAT32);
  }
};

constexpr aidrl_learner_api kApi = aidrl::sdk::learner_api<PpoPlugin>();

constexpr aidrl_plugin_descriptor kDescriptor =
    aidrl::sdk::make_descriptor(AIDRL_KIND_LEARNER, "ppo", "0.1.0",
                                "Proximal policy optimisation (clipped surrogate, GAE, Gaussian policy), "
                                "Stable-Baselines3 semantics, float32 on one core",
                                kSchema, &kApi);

}  // namespace

AIDRL_SDK_ENTRY(kDescriptor)
