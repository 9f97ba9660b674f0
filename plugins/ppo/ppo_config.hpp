/**
 * @file ppo_config.hpp
 * Every hyperparameter of the PPO learner, with the paper's values as
 * defaults (docs/canonical-task.md, "PPO hyperparameters"; they are
 * Stable-Baselines3's PPO defaults except where the paper says otherwise).
 */
#ifndef AIDRL_PPO_CONFIG_HPP
#define AIDRL_PPO_CONFIG_HPP

#include <string>
#include <vector>

#include "nn/activation.hpp"

namespace aidrl::ppo {

/** Whether the policy mean head starts at exactly zero. */
enum class ZeroInitMeanHead {
  kAuto,  ///< on when the learner is a residual on top of a prior
  kOn,    ///< always
  kOff,   ///< never
};

/** Parses "auto", "on" or "off"; throws std::invalid_argument otherwise. */
ZeroInitMeanHead parse_zero_init(const std::string &text);

/** The learner's hyperparameters. Their ranges are the plugin's schema
 *  (ppo_plugin.cpp), which the host checks before a learner is made. */
struct PpoConfig {
  double learning_rate = 3e-4;                                     ///< Adam step size
  double adam_eps = 1e-5;                                          ///< Adam epsilon (SB3 sets 1e-5)
  std::vector<long> hidden_sizes{128, 128, 128};                   ///< hidden widths, actor and critic alike
  nn::Activation activation = nn::Activation::kTanh;               ///< hidden nonlinearity
  double gamma = 0.99;                                             ///< discount
  double gae_lambda = 0.97;                                        ///< GAE lambda
  double clip_range = 0.2;                                         ///< PPO ratio clip
  double value_coef = 1.0;                                         ///< value loss weight
  double entropy_coef = 0.02;                                      ///< entropy bonus weight
  double max_grad_norm = 0.5;                                      ///< global gradient-norm clip
  long epochs = 16;                                                ///< passes over the rollout per update
  long minibatch_size = 256;                                       ///< samples per gradient step
  double log_std_init = 0.0;                                       ///< initial log standard deviation
  bool normalize_advantage = true;                                 ///< per-minibatch advantage normalisation
  bool ortho_init = true;                                          ///< orthogonal initialisation
  double hidden_gain = 1.4142135623730951;                         ///< orthogonal gain of hidden layers
  double policy_head_gain = 0.01;                                  ///< orthogonal gain of the mean head
  double value_head_gain = 1.0;                                    ///< orthogonal gain of the value head
  ZeroInitMeanHead zero_init_mean_head = ZeroInitMeanHead::kAuto;  ///< zero mean head
  long critic_warmup_updates = 0;                                  ///< first updates train the critic only

  /** "name=value;..." of every field, exact (17 significant digits): two
   *  configurations train identically iff their texts are equal. Saved
   *  states carry it, so a state is never loaded under other settings. */
  std::string canonical_text() const;
};

}  // namespace aidrl::ppo

#endif  // AIDRL_PPO_CONFIG_HPP
