#include "ppo_config.hpp"

#include <cstdio>
#include <stdexcept>

namespace aidrl::ppo {
namespace {

// Part of the state format, not error text: a saved state carries
// canonical_text() and loads only where the text is the same, so numbers keep
// the 17-digit form every state so far was written with (the SDK's shortest
// format_number() would make those states unloadable).
std::string state_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

const char *zero_init_name(ZeroInitMeanHead z) {
  switch (z) {
    case ZeroInitMeanHead::kOn: return "on";
    case ZeroInitMeanHead::kOff: return "off";
    default: return "auto";
  }
}

}  // namespace

ZeroInitMeanHead parse_zero_init(const std::string &text) {
  if (text == "auto") return ZeroInitMeanHead::kAuto;
  if (text == "on") return ZeroInitMeanHead::kOn;
  if (text == "off") return ZeroInitMeanHead::kOff;
  throw std::invalid_argument("parameter 'zero_init_mean_head' is '" + text + "' (expected auto, on or off)");
}

std::string PpoConfig::canonical_text() const {
  std::string hidden;
  for (std::size_t i = 0; i < hidden_sizes.size(); ++i)
    hidden += (i ? "," : "") + std::to_string(hidden_sizes[i]);
  std::string t;
  t += "learning_rate=" + state_number(learning_rate) + ";";
  t += "adam_eps=" + state_number(adam_eps) + ";";
  t += "hidden_sizes=" + hidden + ";";
  t += std::string("activation=") + nn::activation_name(activation) + ";";
  t += "gamma=" + state_number(gamma) + ";";
  t += "gae_lambda=" + state_number(gae_lambda) + ";";
  t += "clip_range=" + state_number(clip_range) + ";";
  t += "value_coef=" + state_number(value_coef) + ";";
  t += "entropy_coef=" + state_number(entropy_coef) + ";";
  t += "max_grad_norm=" + state_number(max_grad_norm) + ";";
  t += "epochs=" + std::to_string(epochs) + ";";
  t += "minibatch_size=" + std::to_string(minibatch_size) + ";";
  t += "log_std_init=" + state_number(log_std_init) + ";";
  t += std::string("normalize_advantage=") + (normalize_advantage ? "1" : "0") + ";";
  t += std::string("ortho_init=") + (ortho_init ? "1" : "0") + ";";
  t += "hidden_gain=" + state_number(hidden_gain) + ";";
  t += "policy_head_gain=" + state_number(policy_head_gain) + ";";
  t += "value_head_gain=" + state_number(value_head_gain) + ";";
  t += std::string("zero_init_mean_head=") + zero_init_name(zero_init_mean_head) + ";";
  t += "critic_warmup_updates=" + std::to_string(critic_warmup_updates);
  return t;
}

}  // namespace aidrl::ppo
