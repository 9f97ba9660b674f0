#include "offpolicy/replay_buffer.hpp"

#include <aidrl/sdk/error.hpp>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace aidrl::offpolicy {
namespace {

[[noreturn]] void malformed(const std::string &what) {
  throw sdk::Error(AIDRL_E_FORMAT, "the state is malformed: replay buffer " + what);
}

void copy_in(std::vector<float> &field, Index slot, Index width, const float *from) {
  std::memcpy(field.data() + slot * width, from, static_cast<std::size_t>(width) * sizeof(float));
}

}  // namespace

void Batch::reserve(Index n_obs, Index n_action, Index b) {
  obs.setZero(n_obs, b);
  action.setZero(n_action, b);
  reward.setZero(b);
  next_obs.setZero(n_obs, b);
  not_done.setZero(b);
}

ReplayBuffer::ReplayBuffer(Index n_obs, Index n_action, Index capacity)
    : n_obs_(n_obs), n_action_(n_action), capacity_(capacity) {
  if (n_obs < 1 || n_action < 1 || capacity < 1)
    throw std::invalid_argument("ReplayBuffer: sizes must be positive");
}

void ReplayBuffer::grow_to(Index transitions) {
  // Geometric growth (at least 4096 slots, never past the capacity), so
  // adds are amortised O(1) and a short run never reserves a million slots.
  const Index reserved = static_cast<Index>(reward_.size());
  if (transitions <= reserved) return;
  const Index slots = std::min(capacity_, std::max<Index>({transitions, 2 * reserved, 4096}));
  obs_.resize(static_cast<std::size_t>(slots * n_obs_));
  action_.resize(static_cast<std::size_t>(slots * n_action_));
  reward_.resize(static_cast<std::size_t>(slots));
  next_obs_.resize(static_cast<std::size_t>(slots * n_obs_));
  terminated_.resize(static_cast<std::size_t>(slots));
}

void ReplayBuffer::add(const float *obs, const float *action, float reward, const float *next_obs,
                       bool terminated) {
  grow_to(next_ + 1);
  copy_in(obs_, next_, n_obs_, obs);
  copy_in(action_, next_, n_action_, action);
  reward_[static_cast<std::size_t>(next_)] = reward;
  copy_in(next_obs_, next_, n_obs_, next_obs);
  terminated_[static_cast<std::size_t>(next_)] = terminated ? 1 : 0;
  next_ = (next_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
  ++added_;
}

void ReplayBuffer::sample(nn::Rng &rng, Index batch, Batch &out) const {
  eigen_assert(size_ >= 1 && batch >= 1 && batch <= out.reward.size());
  for (Index j = 0; j < batch; ++j) {
    const auto i = static_cast<Index>(rng.below(static_cast<uint64_t>(size_)));
    const auto ii = static_cast<std::size_t>(i);
    std::memcpy(out.obs.col(j).data(), obs_.data() + i * n_obs_, static_cast<std::size_t>(n_obs_) * 4);
    std::memcpy(out.action.col(j).data(), action_.data() + i * n_action_,
                static_cast<std::size_t>(n_action_) * 4);
    out.reward[j] = reward_[ii];
    std::memcpy(out.next_obs.col(j).data(), next_obs_.data() + i * n_obs_,
                static_cast<std::size_t>(n_obs_) * 4);
    out.not_done[j] = terminated_[ii] != 0 ? 0.0f : 1.0f;
  }
}

void ReplayBuffer::write(learner_state::BlobWriter &w) const {
  w.value(static_cast<uint64_t>(size_));
  w.value(static_cast<uint64_t>(next_));
  w.value(added_);
  const auto n = static_cast<std::size_t>(size_);
  w.values(obs_.data(), n * static_cast<std::size_t>(n_obs_));
  w.values(action_.data(), n * static_cast<std::size_t>(n_action_));
  w.values(reward_.data(), n);
  w.values(next_obs_.data(), n * static_cast<std::size_t>(n_obs_));
  w.values(terminated_.data(), n);
}

ReplayBuffer ReplayBuffer::read(learner_state::BlobReader &r, Index n_obs, Index n_action, Index capacity) {
  ReplayBuffer b(n_obs, n_action, capacity);
  const auto size = r.value<uint64_t>(), next = r.value<uint64_t>(), added = r.value<uint64_t>();
  if (size > static_cast<uint64_t>(capacity))
    malformed("holds " + std::to_string(size) + " transitions, more than its capacity " +
              std::to_string(capacity));
  if (next >= static_cast<uint64_t>(capacity) || (size < static_cast<uint64_t>(capacity) && next != size) ||
      added < size)
    malformed("position is inconsistent with its size");
  // Bound the count by the bytes left before allocating for it.
  const uint64_t per = (2 * n_obs + n_action + 1) * sizeof(float) + 1;
  if (size > r.remaining() / per) malformed("is truncated");
  const auto n = static_cast<std::size_t>(size);
  b.obs_ = r.values<float>(n * static_cast<std::size_t>(n_obs));
  b.action_ = r.values<float>(n * static_cast<std::size_t>(n_action));
  b.reward_ = r.values<float>(n);
  b.next_obs_ = r.values<float>(n * static_cast<std::size_t>(n_obs));
  b.terminated_ = r.values<uint8_t>(n);
  for (const uint8_t t : b.terminated_)
    if (t > 1) malformed("has an invalid termination flag");
  b.size_ = static_cast<Index>(size);
  b.next_ = static_cast<Index>(next);
  b.added_ = added;
  return b;
}

void polyak_update(float *target, const float *source, Index n, float tau) {
  const float keep = 1.0f - tau;
  for (Index i = 0; i < n; ++i) target[i] = target[i] * keep + tau * source[i];
}

}  // namespace aidrl::offpolicy
