#include "rollout_buffer.hpp"

#include <algorithm>

namespace aidrl::ppo {

RolloutBuffer::RolloutBuffer(Index n_obs, Index n_action, Index capacity)
    : n_obs_(n_obs),
      n_action_(n_action),
      pending_obs_(nn::Vector<float>::Zero(n_obs)),
      pending_action_(nn::Vector<float>::Zero(n_action)) {
  reserve(std::max<Index>(capacity, 1));
}

void RolloutBuffer::reserve(Index capacity) {
  if (capacity <= obs_.cols()) return;
  obs_.conservativeResize(n_obs_, capacity);
  actions_.conservativeResize(n_action_, capacity);
  log_probs_.conservativeResize(1, capacity);
  next_obs_.conservativeResize(n_obs_, capacity);
  rewards_.reserve(static_cast<std::size_t>(capacity));
  terminated_.reserve(static_cast<std::size_t>(capacity));
  truncated_.reserve(static_cast<std::size_t>(capacity));
}

void RolloutBuffer::begin(const float *obs, const float *action, float log_prob) {
  pending_obs_ = nn::ConstVectorMap<float>(obs, n_obs_);
  pending_action_ = nn::ConstVectorMap<float>(action, n_action_);
  pending_log_prob_ = log_prob;
  has_pending_ = true;
}

bool RolloutBuffer::complete(double reward, const float *next_obs, bool terminated, bool truncated) {
  if (!has_pending_) return false;
  // More steps than announced: grow geometrically (outside any update).
  if (size_ == obs_.cols()) reserve(2 * size_);
  obs_.col(size_) = pending_obs_;
  actions_.col(size_) = pending_action_;
  log_probs_(0, size_) = pending_log_prob_;
  next_obs_.col(size_) = nn::ConstVectorMap<float>(next_obs, n_obs_);
  rewards_.push_back(reward);
  terminated_.push_back(terminated ? 1 : 0);
  truncated_.push_back(truncated ? 1 : 0);
  ++size_;
  has_pending_ = false;
  return true;
}

void RolloutBuffer::clear() {
  size_ = 0;
  rewards_.clear();
  terminated_.clear();
  truncated_.clear();
  has_pending_ = false;
}

void RolloutBuffer::assign(Index size, const float *obs, const float *actions, const float *log_probs,
                           const float *next_obs, const double *rewards, const uint8_t *terminated,
                           const uint8_t *truncated, bool has_pending, const float *pending_obs,
                           const float *pending_action, float pending_log_prob) {
  clear();
  reserve(size);
  obs_.leftCols(size) = nn::ConstMatrixMap<float>(obs, n_obs_, size);
  actions_.leftCols(size) = nn::ConstMatrixMap<float>(actions, n_action_, size);
  log_probs_.leftCols(size) = nn::ConstMatrixMap<float>(log_probs, 1, size);
  next_obs_.leftCols(size) = nn::ConstMatrixMap<float>(next_obs, n_obs_, size);
  const auto n = static_cast<std::size_t>(size);
  rewards_.assign(rewards, rewards + n);
  terminated_.assign(terminated, terminated + n);
  truncated_.assign(truncated, truncated + n);
  size_ = size;
  has_pending_ = has_pending;
  pending_obs_ = nn::ConstVectorMap<float>(pending_obs, n_obs_);
  pending_action_ = nn::ConstVectorMap<float>(pending_action, n_action_);
  pending_log_prob_ = pending_log_prob;
}

}  // namespace aidrl::ppo
