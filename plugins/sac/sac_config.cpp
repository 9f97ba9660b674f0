#include "sac_config.hpp"

#include <cstdio>
#include <stdexcept>

namespace aidrl::sac {
namespace {

// Part of the state format: a saved state carries canonical_text() and loads
// only where the text is the same, so numbers are written in full.
std::string state_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string integer(long v) { return std::to_string(v); }

}  // namespace

TrainFreq parse_train_freq(const std::string &text) {
  if (text == "step") return TrainFreq::kStep;
  if (text == "update") return TrainFreq::kUpdate;
  throw std::invalid_argument("parameter 'train_freq' is '" + text + "' (expected step or update)");
}

ResidualInit parse_residual_init(const std::string &text) {
  if (text == "auto") return ResidualInit::kAuto;
  if (text == "on") return ResidualInit::kOn;
  if (text == "off") return ResidualInit::kOff;
  throw std::invalid_argument("parameter 'residual_init' is '" + text + "' (expected auto, on or off)");
}

EntCoefMode parse_ent_coef_mode(const std::string &text) {
  if (text == "auto") return EntCoefMode::kAuto;
  if (text == "fixed") return EntCoefMode::kFixed;
  throw std::invalid_argument("parameter 'ent_coef_mode' is '" + text + "' (expected auto or fixed)");
}

std::string SacConfig::canonical_text() const {
  static const char *const kResidual[] = {"auto", "on", "off"};
  std::string hidden;
  for (std::size_t i = 0; i < hidden_sizes.size(); ++i) hidden += (i ? "," : "") + integer(hidden_sizes[i]);
  std::string t;
  t += "learning_rate=" + state_number(learning_rate) + ";";
  t += "adam_eps=" + state_number(adam_eps) + ";";
  t += "hidden_sizes=" + hidden + ";";
  t += std::string("activation=") + nn::activation_name(activation) + ";";
  t += "buffer_size=" + integer(buffer_size) + ";";
  t += "learning_starts=" + integer(learning_starts) + ";";
  t += "batch_size=" + integer(batch_size) + ";";
  t += "tau=" + state_number(tau) + ";";
  t += "gamma=" + state_number(gamma) + ";";
  t += std::string("train_freq=") + (train_freq == TrainFreq::kStep ? "step" : "update") + ";";
  t += "gradient_steps=" + integer(gradient_steps) + ";";
  t += "target_update_interval=" + integer(target_update_interval) + ";";
  t += std::string("ent_coef_mode=") + (ent_coef_mode == EntCoefMode::kAuto ? "auto" : "fixed") + ";";
  t += "ent_coef=" + state_number(ent_coef) + ";";
  t += "target_entropy_per_action=" + state_number(target_entropy_per_action) + ";";
  t += std::string("residual_init=") + kResidual[static_cast<int>(residual_init)] + ";";
  t += "initial_std=" + state_number(initial_std) + ";";
  t += "critic_warmup_steps=" + integer(critic_warmup_steps);
  return t;
}

}  // namespace aidrl::sac
