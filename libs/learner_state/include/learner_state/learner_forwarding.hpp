/**
 * @file learner_forwarding.hpp
 * What every learner plugin's class for sdk::learner_api() does the same
 * way: it forwards act, observe, update and the state calls to its learner
 * class, keeps the statistics of the last update alive for the host (the
 * ABI lends the host the arrays until the next call) and refuses a
 * save_state buffer that is too small. A plugin derives from it and adds
 * only what is its own: the constructor (reading its parameters) and
 * n_obs() / n_action().
 *
 * L needs act(obs, explore, action), observe(reward, next_obs, terminated,
 * truncated), update() returning Stats, state_size(), save_state(uint8_t *)
 * and load_state(blob, len); Stats needs kCount, kNames and values.
 *
 * describe_policy() (ABI 1.2) is the plugin's own, since only it knows
 * which network and which squashing act() uses; it fills description_
 * (mlp_description.hpp), which lives as long as the instance, as the ABI
 * asks of the arrays it hands out.
 */
#ifndef AIDRL_LEARNER_STATE_LEARNER_FORWARDING_HPP
#define AIDRL_LEARNER_STATE_LEARNER_FORWARDING_HPP

#include <aidrl/plugin.h>

#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/policy_description.hpp>
#include <aidrl/sdk/struct_size.hpp>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

namespace aidrl::learner_state {

/** The forwarding half of a learner plugin's class over learner class L. */
template <class L, class Stats>
class LearnerForwarding {
 public:
  void act(const double *obs, bool explore, double *action) { learner_.act(obs, explore, action); }

  void observe(double reward, const double *next_obs, bool terminated, bool truncated) {
    learner_.observe(reward, next_obs, terminated, truncated);
  }

  void update(aidrl_learner_stats *stats) {
    stats_ = learner_.update();
    // The host owns stats and its struct_size: fill what it has room for.
    sdk::fill_learner_stats(stats, static_cast<uint32_t>(Stats::kCount), Stats::kNames.data(),
                            stats_.values.data());
  }

  uint64_t state_size() const { return learner_.state_size(); }

  uint64_t save_state(void *buf, uint64_t cap) const {
    const std::size_t need = learner_.state_size();
    if (cap < need)
      throw sdk::Error(AIDRL_E_INVALID_ARG, "capacity " + std::to_string(cap) + " bytes, the state needs " +
                                                std::to_string(need) + "; size the buffer with state_size");
    learner_.save_state(static_cast<uint8_t *>(buf));
    return need;
  }

  void load_state(const void *buf, uint64_t len) { learner_.load_state(buf, static_cast<std::size_t>(len)); }

 protected:
  /** Constructs the learner from args (its config and setup). */
  template <class... Args>
  explicit LearnerForwarding(Args &&...args) : learner_(std::forward<Args>(args)...) {}

  L learner_;
  /** The layers the last describe_policy() pointed the host at. */
  sdk::PolicyDescription description_;

 private:
  /** The values update() handed out; they stay valid until the next update. */
  Stats stats_;
};

}  // namespace aidrl::learner_state

#endif  // AIDRL_LEARNER_STATE_LEARNER_FORWARDING_HPP
