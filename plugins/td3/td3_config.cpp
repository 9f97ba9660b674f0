#include "td3_config.hpp"

#include <cstdio>
#include <stdexcept>

namespace aidrl::td3 {
namespace {

// Part of the state format: a saved state carries canonical_text() and loads
// only where the text is the same, so numbers are written exactly.
std::string state_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

const char *residual_init_name(ResidualInit r) {
  switch (r) {
    case ResidualInit::kOn: return "on";
    case ResidualInit::kOff: return "off";
    default: return "auto";
  }
}

}  // namespace

TrainFreq parse_train_freq(const std::string &text) {
  if (text == "step") return TrainFreq::kStep;
  if (text == "update") return TrainFreq::kUpdate;
  throw std::invalid_argument("parameter 'train_freq' is '" + text + "' (expected step or update)");
}

ExplorationNoise parse_exploration_noise(const std::string &text) {
  if (text == "gaussian") return ExplorationNoise::kGaussian;
  if (text == "none") return ExplorationNoise::kNone;
  throw std::invalid_argument("parameter 'exploration_noise' is '" + text + "' (expected gaussian or none)");
}

ResidualInit parse_residual_init(const std::string &text) {
  if (text == "auto") return ResidualInit::kAuto;
  if (text == "on") return ResidualInit::kOn;
  if (text == "off") return ResidualInit::kOff;
  throw std::invalid_argument("parameter 'residual_init' is '" + text + "' (expected auto, on or off)");
}

std::string Td3Config::canonical_text() const {
  std::string hidden;
  for (std::size_t i = 0; i < hidden_sizes.size(); ++i)
    hidden += (i ? "," : "") + std::to_string(hidden_sizes[i]);
  std::string t;
  t += "learning_rate=" + state_number(learning_rate) + ";";
  t += "adam_eps=" + state_number(adam_eps) + ";";
  t += "buffer_size=" + std::to_string(buffer_size) + ";";
  t += "learning_starts=" + std::to_string(learning_starts) + ";";
  t += "batch_size=" + std::to_string(batch_size) + ";";
  t += "tau=" + state_number(tau) + ";";
  t += "gamma=" + state_number(gamma) + ";";
  t += std::string("train_freq=") + (train_freq == TrainFreq::kStep ? "step" : "update") + ";";
  t += "gradient_steps=" + std::to_string(gradient_steps) + ";";
  t += "policy_delay=" + std::to_string(policy_delay) + ";";
  t += "target_policy_noise=" + state_number(target_policy_noise) + ";";
  t += "target_noise_clip=" + state_number(target_noise_clip) + ";";
  t += "hidden_sizes=" + hidden + ";";
  t += std::string("activation=") + nn::activation_name(activation) + ";";
  t += std::string("exploration_noise=") +
       (exploration_noise == ExplorationNoise::kGaussian ? "gaussian" : "none") + ";";
  t += "exploration_std=" + state_number(exploration_std) + ";";
  t += std::string("residual_init=") + residual_init_name(residual_init) + ";";
  t += "critic_warmup_steps=" + std::to_string(critic_warmup_steps);
  return t;
}

}  // namespace aidrl::td3
