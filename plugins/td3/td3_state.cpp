// The learner's complete state: what save_state() writes and load_state()
// checks and restores (blob framing in learner_state/state_blob.hpp). A
// resumed learner continues bit-identically: the parameters, the targets,
// both optimisers' moments and step counts, the counters that time the
// delayed updates and the trainings, the statistics sums (except their
// wall-clock time), the begun transition, the generator and the replay
// buffer are all here.
#include <aidrl/sdk/error.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "learner_state/state_blob.hpp"
#include "td3.hpp"

namespace aidrl::td3 {
namespace {

using learner_state::BlobReader;
using learner_state::BlobWriter;
using learner_state::first_difference;
using learner_state::kStateHeaderBytes;
using learner_state::kStateTrailerBytes;
using sdk::Error;

/** The TD3 state's magic and the format version this build reads. */
constexpr learner_state::StateFormat kFormat = {{'A', 'I', 'D', 'R', 'L', 'T', 'D', '3'}, 1, "TD3"};

Error malformed(const std::string &what) { return Error(AIDRL_E_FORMAT, "the state is malformed: " + what); }

}  // namespace

void Td3Learner::write_body(BlobWriter &w) const {
  w.text(config_.canonical_text());
  w.value(static_cast<uint32_t>(setup_.n_obs));
  w.value(static_cast<uint32_t>(setup_.n_action));
  const auto n = static_cast<std::size_t>(params_.size());
  w.value(static_cast<uint64_t>(n));
  w.values(params_.data(), n);
  w.values(target_.data(), n);
  w.values(adam_.m().data(), n);
  w.values(adam_.v().data(), n);
  w.value(static_cast<uint32_t>(adam_.groups().size()));
  for (const nn::AdamGroup &g : adam_.groups()) w.value(static_cast<int64_t>(g.step));
  w.value(n_updates_);
  w.value(since_train_);
  w.value(sums_.critic_loss);
  w.value(sums_.actor_loss);
  w.value(sums_.q);
  w.value(sums_.steps);
  w.value(sums_.actor_steps);
  const std::vector<uint64_t> words = rng_.state();
  w.value(static_cast<uint32_t>(words.size()));
  w.values(words.data(), words.size());
  w.value(static_cast<uint8_t>(has_pending_ ? 1 : 0));
  w.values(pending_obs_.data(), static_cast<std::size_t>(setup_.n_obs));
  w.values(pending_action_.data(), static_cast<std::size_t>(setup_.n_action));
  buffer_.write(w);
}

std::size_t Td3Learner::state_size() const {
  BlobWriter counter;
  write_body(counter);
  return kStateHeaderBytes + counter.size() + kStateTrailerBytes;
}

void Td3Learner::save_state(uint8_t *out) const {
  BlobWriter w(out);
  write_state_header(w, kFormat, state_size());
  write_body(w);
  write_state_trailer(w, out);
}

namespace {

/** Checks the parts of a blob that say which learner it belongs to. */
void check_identity(BlobReader &r, const std::string &ours, Index n_obs, Index n_action) {
  const std::string saved = r.text();
  if (saved != ours)
    throw Error(AIDRL_E_INVALID_ARG, "the state was saved with other hyperparameters (" +
                                         first_difference(saved, ours) +
                                         "); load it into a learner with the same settings");
  const auto o = r.value<uint32_t>(), a = r.value<uint32_t>();
  if (o != n_obs || a != n_action)
    throw Error(AIDRL_E_INVALID_ARG, "the state was saved for " + std::to_string(o) + " observations and " +
                                         std::to_string(a) + " actions, this learner has " +
                                         std::to_string(n_obs) + " and " + std::to_string(n_action));
}

}  // namespace

void Td3Learner::load_state(const void *blob, std::size_t len) {
  BlobReader r = open_state_blob(kFormat, blob, len);
  check_identity(r, config_.canonical_text(), setup_.n_obs, setup_.n_action);
  const auto n = r.value<uint64_t>();
  if (n != static_cast<uint64_t>(params_.size()))
    throw malformed("parameter count " + std::to_string(n) + " does not match the architecture");
  const auto params = r.values<float>(n), target = r.values<float>(n);
  const auto m = r.values<float>(n), v = r.values<float>(n);
  const auto n_groups = r.value<uint32_t>();
  if (n_groups != adam_.groups().size()) throw malformed("wrong number of optimiser groups");
  const auto group_steps = r.values<int64_t>(n_groups);
  for (const int64_t s : group_steps)
    if (s < 0) throw malformed("negative optimiser step count");
  StepSums sums;
  const auto n_updates = r.value<uint64_t>(), since_train = r.value<uint64_t>();
  sums.critic_loss = r.value<double>();
  sums.actor_loss = r.value<double>();
  sums.q = r.value<double>();
  sums.steps = r.value<uint64_t>();
  sums.actor_steps = r.value<uint64_t>();
  nn::Rng rng;
  if (!rng.set_state(r.values<uint64_t>(r.value<uint32_t>()))) throw malformed("invalid generator state");
  const auto has_pending = r.value<uint8_t>();
  if (has_pending > 1) throw malformed("invalid pending flag");
  const auto pending_obs = r.values<float>(static_cast<std::size_t>(setup_.n_obs));
  const auto pending_action = r.values<float>(static_cast<std::size_t>(setup_.n_action));
  offpolicy::ReplayBuffer buffer =
      offpolicy::ReplayBuffer::read(r, setup_.n_obs, setup_.n_action, buffer_.capacity());
  if (r.remaining() != 0) throw malformed(std::to_string(r.remaining()) + " unread bytes at the end");

  // Everything parsed and checked: commit.
  std::copy(params.begin(), params.end(), params_.data());
  std::copy(target.begin(), target.end(), target_.data());
  std::copy(m.begin(), m.end(), adam_.m().data());
  std::copy(v.begin(), v.end(), adam_.v().data());
  for (std::size_t g = 0; g < n_groups; ++g) adam_.groups()[g].step = group_steps[g];
  n_updates_ = n_updates;
  since_train_ = since_train;
  sums_ = sums;
  rng_ = rng;
  has_pending_ = has_pending != 0;
  std::copy(pending_obs.begin(), pending_obs.end(), pending_obs_.data());
  std::copy(pending_action.begin(), pending_action.end(), pending_action_.data());
  buffer_ = std::move(buffer);
}

}  // namespace aidrl::td3
