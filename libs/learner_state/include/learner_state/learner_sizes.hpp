/**
 * @file learner_sizes.hpp
 * The check every learner makes of the sizes in the host's learner config,
 * which no parameter schema covers (the host checked the hyperparameters),
 * with one wording for all of them.
 */
#ifndef AIDRL_LEARNER_STATE_LEARNER_SIZES_HPP
#define AIDRL_LEARNER_STATE_LEARNER_SIZES_HPP

#include <aidrl/plugin.h>

#include <aidrl/sdk/error.hpp>
#include <string>

namespace aidrl::learner_state {

/** config itself, once setup's sizes are at least one each; else
 *  sdk::Error(AIDRL_E_INVALID_ARG) naming the size. For a constructor's
 *  initialiser list: config_(with_checked_sizes(config, setup)). */
template <class Config, class Setup>
const Config &with_checked_sizes(const Config &config, const Setup &setup) {
  if (setup.n_obs < 1)
    throw sdk::Error(AIDRL_E_INVALID_ARG, "observation size " + std::to_string(setup.n_obs) +
                                              ": a learner needs at least one observation");
  if (setup.n_action < 1)
    throw sdk::Error(AIDRL_E_INVALID_ARG, "action size " + std::to_string(setup.n_action) +
                                              ": a learner needs at least one action");
  return config;
}

}  // namespace aidrl::learner_state

#endif  // AIDRL_LEARNER_STATE_LEARNER_SIZES_HPP
