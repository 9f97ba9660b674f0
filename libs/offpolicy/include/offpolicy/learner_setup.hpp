/**
 * @file learner_setup.hpp
 * What the host's learner config tells an off-policy learner besides its
 * hyperparameters, read once for SAC and TD3 alike.
 */
#ifndef AIDRL_OFFPOLICY_LEARNER_SETUP_HPP
#define AIDRL_OFFPOLICY_LEARNER_SETUP_HPP

#include <aidrl/plugin.h>

#include <cstdint>

#include "nn/tensor.hpp"

namespace aidrl::offpolicy {

/** The host's sizes, residual flag and seed. */
struct LearnerSetup {
  nn::Index n_obs = 0;     ///< observation size
  nn::Index n_action = 0;  ///< action size
  bool residual = false;   ///< the action is added to a prior controller's
  uint64_t seed = 0;       ///< seed of every random draw
};

/** The setup from the host's config: 1.0 members only, which the SDK has
 *  checked the config has (steps_per_update sizes nothing here: the replay
 *  buffer grows with use). */
inline LearnerSetup setup_of(const aidrl_learner_config &config) {
  LearnerSetup s;
  s.n_obs = config.n_obs;
  s.n_action = config.n_action;
  s.residual = config.residual != 0;
  s.seed = config.seed;
  return s;
}

}  // namespace aidrl::offpolicy

#endif  // AIDRL_OFFPOLICY_LEARNER_SETUP_HPP
