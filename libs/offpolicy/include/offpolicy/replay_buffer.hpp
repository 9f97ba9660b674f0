/**
 * @file replay_buffer.hpp
 * The replay buffer of the off-policy learners (SAC, TD3): a ring of
 * transitions (obs, action, reward, next_obs, done) in float32, sampled
 * uniformly with replacement as Stable-Baselines3's ReplayBuffer does.
 *
 * Storage grows with use up to the capacity, so a buffer of a million
 * transitions costs only what a run has filled; save/load write only the
 * used part, in the order it sits in the ring, with the write position, so
 * a resumed run samples exactly what an uninterrupted one would.
 */
#ifndef AIDRL_OFFPOLICY_REPLAY_BUFFER_HPP
#define AIDRL_OFFPOLICY_REPLAY_BUFFER_HPP

#include <cstdint>
#include <vector>

#include "learner_state/state_blob.hpp"
#include "nn/random.hpp"
#include "nn/tensor.hpp"

namespace aidrl::offpolicy {

using nn::Index;

/** A sampled minibatch, one column per transition (the nn layout). */
struct Batch {
  nn::Matrix<float> obs;          ///< n_obs x B
  nn::Matrix<float> action;       ///< n_action x B
  nn::RowVector<float> reward;    ///< 1 x B
  nn::Matrix<float> next_obs;     ///< n_obs x B
  nn::RowVector<float> not_done;  ///< 1 x B: 0 after a termination (no bootstrap), else 1
  /** Sizes every member for batches of up to b (allocates; once). */
  void reserve(Index n_obs, Index n_action, Index b);
};

/** A ring buffer of transitions. */
class ReplayBuffer {
 public:
  /** Empty; holds at most capacity transitions (then overwrites the oldest). */
  ReplayBuffer(Index n_obs, Index n_action, Index capacity);

  /** Appends one transition. terminated: the episode reached a terminal
   *  state, so its target does not bootstrap (a time-limit truncation does,
   *  and is stored with terminated false). Allocates only while the used
   *  part grows past what is reserved. */
  void add(const float *obs, const float *action, float reward, const float *next_obs, bool terminated);

  /** Draws batch transitions uniformly with replacement into out, columns
   *  0..batch-1 (out must be reserved for at least batch). One
   *  rng.below(size()) per transition, in column order. Needs size() >= 1. */
  void sample(nn::Rng &rng, Index batch, Batch &out) const;

  /** Transitions held. */
  Index size() const { return size_; }
  /** Most transitions held. */
  Index capacity() const { return capacity_; }
  /** Transitions added over the buffer's life (also those overwritten). */
  uint64_t added() const { return added_; }
  /** Observation and action sizes. */
  Index n_obs() const { return n_obs_; }
  Index n_action() const { return n_action_; }

  /** Appends the used part and the ring position to a state blob. */
  void write(learner_state::BlobWriter &w) const;
  /** Reads what write() wrote into a new buffer of the same sizes and
   *  capacity; throws sdk::Error(AIDRL_E_FORMAT) naming what is wrong
   *  (counts beyond the capacity, truncation). The buffer read into is
   *  returned, so the caller commits it only once all of its state parsed. */
  static ReplayBuffer read(learner_state::BlobReader &r, Index n_obs, Index n_action, Index capacity);

 private:
  void grow_to(Index transitions);
  Index n_obs_, n_action_, capacity_;
  Index size_ = 0, next_ = 0;  // transitions held; slot the next add() writes
  uint64_t added_ = 0;
  // Per field, transition i at [i * width, (i + 1) * width).
  std::vector<float> obs_, action_, reward_, next_obs_;
  std::vector<uint8_t> terminated_;
};

/** Polyak averaging of target parameters, as SB3's polyak_update:
 *  target = (1 - tau) * target + tau * source, elementwise over n values. */
void polyak_update(float *target, const float *source, Index n, float tau);

}  // namespace aidrl::offpolicy

#endif  // AIDRL_OFFPOLICY_REPLAY_BUFFER_HPP
