#include "ppo_config.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace aidrl::ppo {
namespace {

void require(bool ok, const char* name, const std::string& rule) {
  if (!ok) throw std::invalid_argument(std::string("parameter '") + name + "' " + rule);
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

const char* zero_init_name(ZeroInitMeanHead z) {
  switch (z) {
    case ZeroInitMeanHead::kOn: return "on";
    case ZeroInitMeanHead::kOff: return "off";
    default: return "auto";
  }
}

}  // namespace

ZeroInitMeanHead parse_zero_init(const std::string& text) {
  if (text == "auto") return ZeroInitMeanHead::kAuto;
  if (text == "on") return ZeroInitMeanHead::kOn;
  if (text == "off") return ZeroInitMeanHead::kOff;
  throw std::invalid_argument("parameter 'zero_init_mean_head' is '" + text +
                              "' (expected auto, on or off)");
}

void PpoConfig::validate() const {
  const auto finite = [](double v) { return std::isfinite(v); };
  require(finite(learning_rate) && learning_rate > 0, "learning_rate", "must be > 0");
  require(finite(adam_eps) && adam_eps > 0, "adam_eps", "must be > 0");
  for (const long h : hidden_sizes)
    require(h >= 1 && h <= 65536, "hidden_sizes", "needs widths in [1, 65536]");
  require(finite(gamma) && gamma >= 0 && gamma <= 1, "gamma", "must be in [0, 1]");
  require(finite(gae_lambda) && gae_lambda >= 0 && gae_lambda <= 1, "gae_lambda",
          "must be in [0, 1]");
  require(finite(clip_range) && clip_range > 0, "clip_range", "must be > 0");
  require(finite(value_coef) && value_coef >= 0, "value_coef", "must be >= 0");
  require(finite(entropy_coef), "entropy_coef", "must be finite");
  require(finite(max_grad_norm) && max_grad_norm > 0, "max_grad_norm", "must be > 0");
  require(epochs >= 1, "epochs", "must be >= 1");
  require(minibatch_size >= 1, "minibatch_size", "must be >= 1");
  require(finite(log_std_init) && std::fabs(log_std_init) <= 20, "log_std_init",
          "must be in [-20, 20]");
  require(finite(hidden_gain) && hidden_gain >= 0, "hidden_gain", "must be >= 0");
  require(finite(policy_head_gain) && policy_head_gain >= 0, "policy_head_gain", "must be >= 0");
  require(finite(value_head_gain) && value_head_gain >= 0, "value_head_gain", "must be >= 0");
  require(critic_warmup_updates >= 0, "critic_warmup_updates", "must be >= 0");
}

std::string PpoConfig::canonical_text() const {
  std::string hidden;
  for (std::size_t i = 0; i < hidden_sizes.size(); ++i)
    hidden += (i ? "," : "") + std::to_string(hidden_sizes[i]);
  std::string t;
  t += "learning_rate=" + number(learning_rate) + ";";
  t += "adam_eps=" + number(adam_eps) + ";";
  t += "hidden_sizes=" + hidden + ";";
  t += std::string("activation=") + nn::activation_name(activation) + ";";
  t += "gamma=" + number(gamma) + ";";
  t += "gae_lambda=" + number(gae_lambda) + ";";
  t += "clip_range=" + number(clip_range) + ";";
  t += "value_coef=" + number(value_coef) + ";";
  t += "entropy_coef=" + number(entropy_coef) + ";";
  t += "max_grad_norm=" + number(max_grad_norm) + ";";
  t += "epochs=" + std::to_string(epochs) + ";";
  t += "minibatch_size=" + std::to_string(minibatch_size) + ";";
  t += "log_std_init=" + number(log_std_init) + ";";
  t += std::string("normalize_advantage=") + (normalize_advantage ? "1" : "0") + ";";
  t += std::string("ortho_init=") + (ortho_init ? "1" : "0") + ";";
  t += "hidden_gain=" + number(hidden_gain) + ";";
  t += "policy_head_gain=" + number(policy_head_gain) + ";";
  t += "value_head_gain=" + number(value_head_gain) + ";";
  t += std::string("zero_init_mean_head=") + zero_init_name(zero_init_mean_head) + ";";
  t += "critic_warmup_updates=" + std::to_string(critic_warmup_updates);
  return t;
}

}  // namespace aidrl::ppo
