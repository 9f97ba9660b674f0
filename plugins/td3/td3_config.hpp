/**
 * @file td3_config.hpp
 * Every hyperparameter of the TD3 learner, with Stable-Baselines3 2.2.1's
 * TD3 defaults (docs/td3.md) except the exploration noise: SB3 adds none
 * unless the user passes an action noise, which leaves a residual learner
 * without exploration after its warm-up; this toolkit defaults to Gaussian
 * noise of std 0.1 in action units (the one documented deviation).
 */
#ifndef AIDRL_TD3_CONFIG_HPP
#define AIDRL_TD3_CONFIG_HPP

#include <string>
#include <vector>

#include "nn/activation.hpp"

namespace aidrl::td3 {

/** When the gradient steps happen. */
enum class TrainFreq {
  kStep,    ///< after every observe(), once learning_starts transitions are exceeded
  kUpdate,  ///< in update(), between episodes (SB3's train_freq (1, "episode"))
};

/** The exploration noise added to the actor's action. */
enum class ExplorationNoise {
  kGaussian,  ///< N(0, exploration_std) per action, then clipped to [-1, 1]
  kNone,      ///< the deterministic action (SB3's default)
};

/** Whether the actor starts at exactly zero and warms up on its own policy. */
enum class ResidualInit {
  kAuto,  ///< on when the host says the learner is a residual on a prior
  kOn,    ///< always
  kOff,   ///< never
};

/** Parses "step" or "update"; throws std::invalid_argument otherwise. */
TrainFreq parse_train_freq(const std::string &text);
/** Parses "gaussian" or "none"; throws std::invalid_argument otherwise. */
ExplorationNoise parse_exploration_noise(const std::string &text);
/** Parses "auto", "on" or "off"; throws std::invalid_argument otherwise. */
ResidualInit parse_residual_init(const std::string &text);

/** The learner's hyperparameters. Their ranges are the plugin's schema
 *  (td3_plugin.cpp), which the host checks before a learner is made. */
struct Td3Config {
  double learning_rate = 1e-3;                        ///< Adam step size, actor and critics
  double adam_eps = 1e-8;                             ///< Adam epsilon (PyTorch's default)
  long buffer_size = 1000000;                         ///< replay buffer capacity
  long learning_starts = 100;                         ///< transitions before the first training
  long batch_size = 100;                              ///< transitions per gradient step
  double tau = 0.005;                                 ///< Polyak coefficient of the targets
  double gamma = 0.99;                                ///< discount
  TrainFreq train_freq = TrainFreq::kUpdate;          ///< cadence of the gradient steps
  long gradient_steps = -1;                           ///< per training; -1: one per new transition
  long policy_delay = 2;                              ///< critic steps per actor and target step
  double target_policy_noise = 0.2;                   ///< std of the target smoothing noise
  double target_noise_clip = 0.5;                     ///< bound of the target smoothing noise
  std::vector<long> hidden_sizes{400, 300};           ///< hidden widths, actor and critics alike
  nn::Activation activation = nn::Activation::kRelu;  ///< hidden nonlinearity
  ExplorationNoise exploration_noise = ExplorationNoise::kGaussian;  ///< behaviour noise
  double exploration_std = 0.1;                                      ///< its std, in action units
  ResidualInit residual_init = ResidualInit::kAuto;                  ///< zero actor output, policy warm-up
  long critic_warmup_steps = 0;  ///< first gradient steps train critics only

  /** "name=value;..." of every field, exact (17 significant digits): two
   *  configurations train identically iff their texts are equal. Saved
   *  states carry it, so a state is never loaded under other settings. */
  std::string canonical_text() const;
};

}  // namespace aidrl::td3

#endif  // AIDRL_TD3_CONFIG_HPP
