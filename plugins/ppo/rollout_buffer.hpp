/**
 * @file rollout_buffer.hpp
 * The transitions collected between two updates, one column per step, in
 * collection order (episodes back to back).
 *
 * act() begins a transition (observation, sampled action, its
 * log-probability) and observe() completes it (reward, next observation,
 * how the episode ended). Values are not stored: the update computes them
 * for the whole buffer in one batch with the same, unchanged weights,
 * which is cheaper than one network pass per step.
 */
#ifndef AIDRL_PPO_ROLLOUT_BUFFER_HPP
#define AIDRL_PPO_ROLLOUT_BUFFER_HPP

#include <cstdint>
#include <vector>

#include "nn/tensor.hpp"

namespace aidrl::ppo {

using nn::Index;

/** Growable store of transitions, sized once for the expected count. */
class RolloutBuffer {
 public:
  /** Room for capacity transitions (it grows past that if needed). */
  RolloutBuffer(Index n_obs, Index n_action, Index capacity);

  /** Begins a transition; replaces a begun one that was never completed. */
  void begin(const float *obs, const float *action, float log_prob);
  /** Completes the begun transition. Returns false if none was begun. */
  bool complete(double reward, const float *next_obs, bool terminated, bool truncated);
  /** Forgets every transition (keeps the storage). */
  void clear();

  /** Completed transitions. */
  Index size() const { return size_; }
  /** True between begin() and complete(). */
  bool has_pending() const { return has_pending_; }
  /** Observation size. */
  Index n_obs() const { return n_obs_; }
  /** Action size. */
  Index n_action() const { return n_action_; }

  /** Observations (n_obs x capacity; the first size() columns are valid). */
  const nn::Matrix<float> &obs() const { return obs_; }
  /** Actions (n_action x capacity). */
  const nn::Matrix<float> &actions() const { return actions_; }
  /** Log-probabilities at collection time (1 x capacity). */
  const nn::Matrix<float> &log_probs() const { return log_probs_; }
  /** Next observations (n_obs x capacity). */
  const nn::Matrix<float> &next_obs() const { return next_obs_; }
  /** Rewards (size()). */
  const std::vector<double> &rewards() const { return rewards_; }
  /** 1 where the transition reached a terminal state (size()). */
  const std::vector<uint8_t> &terminated() const { return terminated_; }
  /** 1 where the episode hit its time limit (size()). */
  const std::vector<uint8_t> &truncated() const { return truncated_; }
  /** The begun transition's observation, action and log-probability. */
  const nn::Vector<float> &pending_obs() const { return pending_obs_; }
  /** The begun transition's action. */
  const nn::Vector<float> &pending_action() const { return pending_action_; }
  /** The begun transition's log-probability. */
  float pending_log_prob() const { return pending_log_prob_; }

  /** Replaces the whole content (for load_state). Sizes must agree with
   *  n_obs and n_action; the caller validates. */
  void assign(Index size, const float *obs, const float *actions, const float *log_probs,
              const float *next_obs, const double *rewards, const uint8_t *terminated,
              const uint8_t *truncated, bool has_pending, const float *pending_obs,
              const float *pending_action, float pending_log_prob);

 private:
  void reserve(Index capacity);

  Index n_obs_, n_action_, size_ = 0;
  nn::Matrix<float> obs_, actions_, log_probs_, next_obs_;
  std::vector<double> rewards_;
  std::vector<uint8_t> terminated_, truncated_;
  bool has_pending_ = false;
  nn::Vector<float> pending_obs_, pending_action_;
  float pending_log_prob_ = 0.0f;
};

}  // namespace aidrl::ppo

#endif  // AIDRL_PPO_ROLLOUT_BUFFER_HPP
