/**
 * @file sac_config.hpp
 * Every hyperparameter of the SAC learner, with Stable-Baselines3 2.2.1's
 * SAC defaults (docs/sac.md lists each with its SB3 name), plus the
 * residual-mode settings SB3 does not have.
 */
#ifndef AIDRL_SAC_CONFIG_HPP
#define AIDRL_SAC_CONFIG_HPP

#include <string>
#include <vector>

#include "nn/activation.hpp"

namespace aidrl::sac {

/** When the gradient steps run. */
enum class TrainFreq {
  kStep,    ///< after each observe() (SB3's train_freq 1)
  kUpdate,  ///< in update(), between episodes (SB3's train_freq (1, "episode"))
};

/** Whether the learner starts as a residual on a prior (zero mean head,
 *  small state-independent exploration, warm-up with its own policy). */
enum class ResidualInit {
  kAuto,  ///< when the host says residual
  kOn,    ///< always
  kOff,   ///< never (SB3's SAC exactly)
};

/** How the entropy coefficient is set. */
enum class EntCoefMode {
  kAuto,   ///< learnt towards target_entropy, starting at ent_coef (SB3's "auto")
  kFixed,  ///< constant ent_coef (SB3's float ent_coef)
};

/** "step" or "update"; throws std::invalid_argument otherwise. */
TrainFreq parse_train_freq(const std::string &text);
/** "auto", "on" or "off"; throws std::invalid_argument otherwise. */
ResidualInit parse_residual_init(const std::string &text);
/** "auto" or "fixed"; throws std::invalid_argument otherwise. */
EntCoefMode parse_ent_coef_mode(const std::string &text);

/** SB3's clamp of the actor's log standard deviation. */
constexpr double kLogStdMin = -20.0;
/** Upper end of the clamp. */
constexpr double kLogStdMax = 2.0;

/** The learner's hyperparameters. Their ranges are the plugin's schema
 *  (sac_plugin.cpp), which the host checks before a learner is made. */
struct SacConfig {
  double learning_rate = 3e-4;                        ///< Adam step size of actor, critics and ent_coef
  double adam_eps = 1e-8;                             ///< Adam epsilon (PyTorch's default)
  std::vector<long> hidden_sizes{256, 256};           ///< hidden widths, actor and each critic
  nn::Activation activation = nn::Activation::kRelu;  ///< hidden nonlinearity
  long buffer_size = 1000000;                         ///< replay capacity (transitions)
  long learning_starts = 100;                         ///< transitions collected before training
  long batch_size = 256;                              ///< transitions per gradient step
  double tau = 0.005;                                 ///< Polyak coefficient of the target critics
  double gamma = 0.99;                                ///< discount
  TrainFreq train_freq = TrainFreq::kStep;            ///< cadence of the gradient steps
  long gradient_steps = 1;                            ///< steps per training; -1: one per new transition
  long target_update_interval = 1;                    ///< gradient steps between Polyak updates
  EntCoefMode ent_coef_mode = EntCoefMode::kAuto;     ///< learnt or fixed entropy coefficient
  double ent_coef = 1.0;                              ///< initial (auto) or constant (fixed) coefficient
  double target_entropy_per_action = -1.0;            ///< target entropy / dim(A) (SB3 "auto": -1)
  ResidualInit residual_init = ResidualInit::kAuto;   ///< residual initialisation and warm-up
  double initial_std = 0.1;                           ///< residual: initial std of the pre-tanh Gaussian
  long critic_warmup_steps = 0;                       ///< first gradient steps train only the critics

  /** "name=value;..." of every field, exact (17 significant digits): two
   *  configurations train identically iff their texts are equal. Saved
   *  states carry it, so a state is never loaded under other settings. */
  std::string canonical_text() const;
};

}  // namespace aidrl::sac

#endif  // AIDRL_SAC_CONFIG_HPP
