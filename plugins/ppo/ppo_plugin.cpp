/**
 * @file ppo_plugin.cpp
 * The PPO learner behind the plugin ABI (plugin.h): its descriptor, its
 * parameter schema (every hyperparameter, defaults from the paper) and the
 * C function table over aidrl::ppo::PpoLearner.
 */
#include <aidrl/plugin.h>

#include <aidrl/plugin_support.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ppo.hpp"

namespace {

using aidrl::plugin::Error;
using aidrl::ppo::PpoConfig;
using aidrl::ppo::PpoLearner;
using aidrl::ppo::UpdateStats;

constexpr double kInf = HUGE_VAL;

constexpr aidrl_param_info real_param(const char* name, double def, double lo, double hi,
                                      const char* unit, const char* doc) {
  return {sizeof(aidrl_param_info),
          AIDRL_PARAM_REAL,
          name,
          def,
          nullptr,
          lo,
          hi,
          unit,
          doc,
          nullptr,
          0u,
          0};
}
constexpr aidrl_param_info int_param(const char* name, double def, double lo, double hi,
                                     const char* unit, const char* doc) {
  return {sizeof(aidrl_param_info),
          AIDRL_PARAM_INT,
          name,
          def,
          nullptr,
          lo,
          hi,
          unit,
          doc,
          nullptr,
          0u,
          0};
}
constexpr aidrl_param_info bool_param(const char* name, bool def, const char* doc) {
  return {sizeof(aidrl_param_info),
          AIDRL_PARAM_BOOL,
          name,
          def ? 1.0 : 0.0,
          nullptr,
          0.0,
          1.0,
          "",
          doc,
          nullptr,
          0u,
          0};
}
constexpr aidrl_param_info string_param(const char* name, const char* def, const char* choices,
                                        const char* doc) {
  return {sizeof(aidrl_param_info),
          AIDRL_PARAM_STRING,
          name,
          0.0,
          def,
          -kInf,
          kInf,
          "",
          doc,
          choices,
          0u,
          0};
}

const aidrl_param_info kLearningRate = real_param(
    "learning_rate", 3e-4, 1e-12, 1.0, "",
    "Adam step size, constant over training. The paper (and SB3's PPO default) uses 3e-4.");
const aidrl_param_info kAdamEps =
    real_param("adam_eps", 1e-5, 1e-16, 1.0, "",
               "Adam's epsilon, added to the root of the second moment; SB3 sets 1e-5 for PPO.");
const aidrl_param_info kHidden = {
    sizeof(aidrl_param_info),
    AIDRL_PARAM_INT_LIST,
    "hidden_sizes",
    0.0,
    "128,128,128",
    1.0,
    65536.0,
    "units",
    "Width of each hidden layer, the same for the actor and the critic (separate networks). "
    "The paper uses three layers of 128.",
    nullptr,
    0u,
    0};
const aidrl_param_info kActivation =
    string_param("activation", "tanh", "tanh|relu",
                 "Nonlinearity of the hidden layers; the output layers are linear.");
const aidrl_param_info kGamma = real_param(
    "gamma", 0.99, 0.0, 1.0, "", "Discount factor per step (one step is one sample period).");
const aidrl_param_info kGaeLambda =
    real_param("gae_lambda", 0.97, 0.0, 1.0, "",
               "Lambda of generalised advantage estimation: 0 is one-step TD, 1 is Monte Carlo.");
const aidrl_param_info kClipRange =
    real_param("clip_range", 0.2, 1e-6, 10.0, "",
               "PPO clips the probability ratio to [1 - clip_range, 1 + clip_range].");
const aidrl_param_info kValueCoef =
    real_param("value_coef", 1.0, 0.0, kInf, "",
               "Weight of the value loss (mean squared error, no 1/2) in the combined loss.");
const aidrl_param_info kEntropyCoef = real_param(
    "entropy_coef", 0.02, -kInf, kInf, "",
    "Weight of the entropy bonus, subtracted from the loss; larger keeps exploring longer.");
const aidrl_param_info kMaxGradNorm = real_param(
    "max_grad_norm", 0.5, 1e-12, kInf, "",
    "The gradient over all parameters is scaled down to this global L2 norm when above it.");
const aidrl_param_info kEpochs = int_param("epochs", 16, 1, 10000, "epochs",
                                           "Passes over the collected transitions per update.");
const aidrl_param_info kMinibatch =
    int_param("minibatch_size", 256, 1, 1 << 20, "samples",
              "Samples per gradient step; the last minibatch of an epoch takes the remainder.");
const aidrl_param_info kLogStdInit =
    real_param("log_std_init", 0.0, -20.0, 20.0, "",
               "Initial log standard deviation of the Gaussian policy (in action units, before the "
               "host's scaling); 0 gives std 1.");
const aidrl_param_info kNormAdv = bool_param(
    "normalize_advantage", true,
    "Normalise advantages to zero mean and unit standard deviation within each minibatch.");
const aidrl_param_info kOrtho = bool_param(
    "ortho_init", true,
    "Orthogonal weight initialisation with zero biases; off gives PyTorch's default uniform "
    "initialisation.");
const aidrl_param_info kHiddenGain =
    real_param("hidden_gain", 1.4142135623730951, 0.0, kInf, "",
               "Gain of the orthogonal initialisation of hidden layers (sqrt 2).");
const aidrl_param_info kPolicyGain = real_param(
    "policy_head_gain", 0.01, 0.0, kInf, "",
    "Gain of the orthogonal initialisation of the policy mean head; small so the initial "
    "policy is near zero mean.");
const aidrl_param_info kValueGain =
    real_param("value_head_gain", 1.0, 0.0, kInf, "",
               "Gain of the orthogonal initialisation of the value head.");
const aidrl_param_info kZeroInit = string_param(
    "zero_init_mean_head", "auto", "auto|on|off",
    "Set the mean head's weights and bias to zero, so the initial mean action is exactly 0 "
    "(the prior alone, for a residual learner). auto: on when the host says residual.");
const aidrl_param_info kWarmup =
    int_param("critic_warmup_updates", 0, 0, 1e9, "updates",
              "The first N updates train only the value function; the policy and its log std stay "
              "frozen (as in residual policy learning).");

const aidrl_param_info* const kParams[] = {&kLearningRate, &kAdamEps,     &kHidden,    &kActivation,
                                           &kGamma,        &kGaeLambda,   &kClipRange, &kValueCoef,
                                           &kEntropyCoef,  &kMaxGradNorm, &kEpochs,    &kMinibatch,
                                           &kLogStdInit,   &kNormAdv,     &kOrtho,     &kHiddenGain,
                                           &kPolicyGain,   &kValueGain,   &kZeroInit,  &kWarmup};

long integral(const aidrl::plugin::Params& p, const char* name) {
  const double v = p.real(name);
  if (v != std::floor(v) || !std::isfinite(v))
    throw Error(AIDRL_E_INVALID_ARG, std::string("parameter '") + name + "' must be an integer");
  return static_cast<long>(v);
}

PpoConfig read_config(const aidrl::plugin::Params& p) {
  PpoConfig c;
  c.learning_rate = p.real("learning_rate");
  c.adam_eps = p.real("adam_eps");
  c.hidden_sizes.clear();
  for (const double h : p.list("hidden_sizes")) {
    if (h != std::floor(h) || h < 1 || h > 65536)
      throw Error(AIDRL_E_INVALID_ARG,
                  "parameter 'hidden_sizes' needs integer widths in [1, 65536]");
    c.hidden_sizes.push_back(static_cast<long>(h));
  }
  c.activation = aidrl::nn::parse_activation(p.text("activation"));
  c.gamma = p.real("gamma");
  c.gae_lambda = p.real("gae_lambda");
  c.clip_range = p.real("clip_range");
  c.value_coef = p.real("value_coef");
  c.entropy_coef = p.real("entropy_coef");
  c.max_grad_norm = p.real("max_grad_norm");
  c.epochs = integral(p, "epochs");
  c.minibatch_size = integral(p, "minibatch_size");
  c.log_std_init = p.real("log_std_init");
  c.normalize_advantage = p.boolean("normalize_advantage");
  c.ortho_init = p.boolean("ortho_init");
  c.hidden_gain = p.real("hidden_gain");
  c.policy_head_gain = p.real("policy_head_gain");
  c.value_head_gain = p.real("value_head_gain");
  c.zero_init_mean_head = aidrl::ppo::parse_zero_init(p.text("zero_init_mean_head"));
  c.critic_warmup_updates = integral(p, "critic_warmup_updates");
  c.validate();
  return c;
}

}  // namespace

/** The opaque learner instance of plugin.h. */
struct aidrl_learner {
  /** The learner. */
  PpoLearner impl;
  /** Text of the last failed call. */
  std::string last_error;
  /** Values handed out by update(); the names are static. */
  UpdateStats stats;

  aidrl_learner(const PpoConfig& c, const aidrl::ppo::LearnerSetup& s) : impl(c, s) {}
};

namespace {

aidrl_status ppo_create(const aidrl_host* host, const aidrl_learner_config* config,
                        aidrl_learner** out, char* err, uint32_t err_cap) {
  return aidrl::plugin::guarded_create(out, err, err_cap, [&]() -> aidrl_learner* {
    try {
      if (config == nullptr) throw Error(AIDRL_E_INVALID_ARG, "create: config is NULL");
      // Every member read below is a 1.0 member, so the 1.0 size suffices;
      // a member added later would be read with aidrl::plugin::member_or().
      aidrl::plugin::require_v1_0_size("ppo: create: aidrl_learner_config", config->struct_size,
                                       AIDRL_LEARNER_CONFIG_SIZE_V1_0);
      const aidrl::plugin::Params params(host);
      const PpoConfig c = read_config(params);
      aidrl::ppo::LearnerSetup s;
      s.n_obs = config->n_obs;
      s.n_action = config->n_action;
      s.residual = config->residual != 0;
      s.seed = config->seed;
      s.steps_per_update = config->steps_per_update;
      auto* learner = new aidrl_learner(c, s);
      params.log(AIDRL_LOG_DEBUG,
                 "ppo: " + std::to_string(learner->impl.net().n_trainable()) + " parameters" +
                     (learner->impl.zero_mean_head() ? ", mean head initialised to zero" : ""));
      return learner;
    } catch (const std::invalid_argument& e) {
      throw Error(AIDRL_E_INVALID_ARG, std::string("ppo: ") + e.what());
    }
  });
}

void ppo_destroy(aidrl_learner* learner) { delete learner; }

const char* ppo_last_error(aidrl_learner* learner) {
  return learner != nullptr ? learner->last_error.c_str() : "learner is NULL";
}

aidrl_status ppo_act(aidrl_learner* l, const double* obs, uint32_t no, int32_t explore,
                     double* action, uint32_t na) {
  return aidrl::plugin::guarded(l->last_error, [&] {
    aidrl::plugin::check_length("act: obs", no, static_cast<uint32_t>(l->impl.net().spec().n_obs));
    aidrl::plugin::check_length("act: action", na,
                                static_cast<uint32_t>(l->impl.net().spec().n_action));
    l->impl.act(obs, explore != 0, action);
    return AIDRL_OK;
  });
}

aidrl_status ppo_observe(aidrl_learner* l, double reward, const double* next_obs, uint32_t no,
                         int32_t terminated, int32_t truncated) {
  return aidrl::plugin::guarded(l->last_error, [&] {
    aidrl::plugin::check_length("observe: next_obs", no,
                                static_cast<uint32_t>(l->impl.net().spec().n_obs));
    l->impl.observe(reward, next_obs, terminated != 0, truncated != 0);
    return AIDRL_OK;
  });
}

aidrl_status ppo_update(aidrl_learner* l, aidrl_learner_stats* stats) {
  return aidrl::plugin::guarded(l->last_error, [&] {
    l->stats = l->impl.update();
    // The host owns stats and its struct_size: fill what it has room for.
    aidrl::plugin::fill_learner_stats(stats, static_cast<uint32_t>(UpdateStats::kCount),
                                      UpdateStats::kNames.data(), l->stats.values.data());
    return AIDRL_OK;
  });
}

aidrl_status ppo_state_size(aidrl_learner* l, uint64_t* bytes) {
  return aidrl::plugin::guarded(l->last_error, [&] {
    if (bytes == nullptr) throw Error(AIDRL_E_INVALID_ARG, "state_size: bytes is NULL");
    *bytes = l->impl.state_size();
    return AIDRL_OK;
  });
}

aidrl_status ppo_save_state(aidrl_learner* l, void* buf, uint64_t cap, uint64_t* written) {
  return aidrl::plugin::guarded(l->last_error, [&] {
    const std::size_t need = l->impl.state_size();
    if (written != nullptr) *written = 0;
    if (buf == nullptr) throw Error(AIDRL_E_INVALID_ARG, "save_state: buf is NULL");
    if (cap < need)
      throw Error(AIDRL_E_INVALID_ARG, "save_state: capacity " + std::to_string(cap) +
                                           " bytes, the state needs " + std::to_string(need));
    l->impl.save_state(static_cast<uint8_t*>(buf));
    if (written != nullptr) *written = need;
    return AIDRL_OK;
  });
}

aidrl_status ppo_load_state(aidrl_learner* l, const void* buf, uint64_t len) {
  return aidrl::plugin::guarded(l->last_error, [&] {
    l->impl.load_state(buf, static_cast<std::size_t>(len));
    return AIDRL_OK;
  });
}

const aidrl_learner_api kApi = {sizeof(aidrl_learner_api),
                                ppo_create,
                                ppo_destroy,
                                ppo_last_error,
                                ppo_act,
                                ppo_observe,
                                ppo_update,
                                ppo_state_size,
                                ppo_save_state,
                                ppo_load_state};

const aidrl_plugin_descriptor kDescriptor = {
    sizeof(aidrl_plugin_descriptor),
    AIDRL_ABI_MAJOR,
    AIDRL_ABI_MINOR,
    AIDRL_KIND_LEARNER,
    "ppo",
    "0.1.0",
    "Proximal policy optimisation (clipped surrogate, GAE, Gaussian policy), "
    "Stable-Baselines3 semantics, float32 on one core",
    static_cast<uint32_t>(sizeof kParams / sizeof kParams[0]),
    kParams,
    &kApi};

}  // namespace

extern "C" AIDRL_PLUGIN_EXPORT const aidrl_plugin_descriptor* aidrl_plugin_entry_v1(
    uint32_t host_abi_minor) {
  (void)host_abi_minor;  // minor 0 is all there is; every host can read it
  return &kDescriptor;
}
