// The learner's complete state: what save_state() writes and load_state()
// checks and restores (blob framing in learner_state/state_blob.hpp).
#include <aidrl/sdk/error.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "learner_state/state_blob.hpp"
#include "ppo.hpp"

namespace aidrl::ppo {
namespace {

using learner_state::BlobReader;
using learner_state::BlobWriter;
using learner_state::first_difference;
using learner_state::kStateHeaderBytes;
using learner_state::kStateTrailerBytes;
using sdk::Error;

/** The PPO state's magic and the format version this build reads. */
constexpr learner_state::StateFormat kFormat = {{'A', 'I', 'D', 'R', 'L', 'P', 'P', 'O'}, 1, "PPO"};

}  // namespace

void PpoLearner::write_body(BlobWriter &w) const {
  w.text(config_.canonical_text());
  w.value(static_cast<uint32_t>(setup_.n_obs));
  w.value(static_cast<uint32_t>(setup_.n_action));
  const auto n = static_cast<std::size_t>(net_.params().size());
  w.value(static_cast<uint64_t>(n));
  w.values(net_.params().data(), n);
  w.values(adam_.m().data(), n);
  w.values(adam_.v().data(), n);
  w.value(static_cast<uint32_t>(adam_.groups().size()));
  for (const nn::AdamGroup &g : adam_.groups()) w.value(static_cast<int64_t>(g.step));
  w.value(update_count_);
  const std::vector<uint64_t> words = rng_.state();
  w.value(static_cast<uint32_t>(words.size()));
  w.values(words.data(), words.size());
  const auto size = static_cast<std::size_t>(buffer_.size());
  const auto n_obs = static_cast<std::size_t>(setup_.n_obs);
  const auto n_act = static_cast<std::size_t>(setup_.n_action);
  w.value(static_cast<uint64_t>(size));
  w.values(buffer_.obs().data(), n_obs * size);
  w.values(buffer_.actions().data(), n_act * size);
  w.values(buffer_.log_probs().data(), size);
  w.values(buffer_.next_obs().data(), n_obs * size);
  w.values(buffer_.rewards().data(), size);
  w.values(buffer_.terminated().data(), size);
  w.values(buffer_.truncated().data(), size);
  w.value(static_cast<uint8_t>(buffer_.has_pending() ? 1 : 0));
  w.values(buffer_.pending_obs().data(), n_obs);
  w.values(buffer_.pending_action().data(), n_act);
  w.value(buffer_.pending_log_prob());
}

std::size_t PpoLearner::state_size() const {
  BlobWriter counter;
  write_body(counter);
  return kStateHeaderBytes + counter.size() + kStateTrailerBytes;
}

void PpoLearner::save_state(uint8_t *out) const {
  BlobWriter w(out);
  write_state_header(w, kFormat, state_size());
  write_body(w);
  write_state_trailer(w, out);
}

void PpoLearner::load_state(const void *blob, std::size_t len) {
  BlobReader r = open_state_blob(kFormat, blob, len);
  const auto malformed = [](const std::string &what) {
    return Error(AIDRL_E_FORMAT, "the state is malformed: " + what);
  };
  const std::string saved = r.text();
  const std::string ours = config_.canonical_text();
  if (saved != ours)
    throw Error(AIDRL_E_INVALID_ARG, "the state was saved with other hyperparameters (" +
                                         first_difference(saved, ours) +
                                         "); load it into a learner with the same settings");
  const auto n_obs = r.value<uint32_t>(), n_act = r.value<uint32_t>();
  if (n_obs != setup_.n_obs || n_act != setup_.n_action)
    throw Error(AIDRL_E_INVALID_ARG, "the state was saved for " + std::to_string(n_obs) +
                                         " observations and " + std::to_string(n_act) +
                                         " actions, this learner has " + std::to_string(setup_.n_obs) +
                                         " and " + std::to_string(setup_.n_action));
  const auto n = r.value<uint64_t>();
  if (n != static_cast<uint64_t>(net_.params().size()))
    throw malformed("parameter count " + std::to_string(n) + " does not match the architecture");
  const auto params = r.values<float>(n), m = r.values<float>(n), v = r.values<float>(n);
  const auto n_groups = r.value<uint32_t>();
  if (n_groups != adam_.groups().size()) throw malformed("wrong number of optimiser groups");
  const auto group_steps = r.values<int64_t>(n_groups);
  for (const int64_t s : group_steps)
    if (s < 0) throw malformed("negative optimiser step count");
  const auto update_count = r.value<uint64_t>();
  const auto n_words = r.value<uint32_t>();
  nn::Rng rng;
  if (!rng.set_state(r.values<uint64_t>(n_words))) throw malformed("invalid generator state");
  const auto size = r.value<uint64_t>();
  // Bound the count by the bytes left before allocating for it.
  const uint64_t per_step = (2 * n_obs + n_act + 1) * sizeof(float) + sizeof(double) + 2;
  if (size > r.remaining() / per_step) throw malformed("truncated rollout buffer");
  const auto steps = static_cast<std::size_t>(size);
  const auto obs = r.values<float>(n_obs * steps), actions = r.values<float>(n_act * steps);
  const auto log_probs = r.values<float>(steps), next_obs = r.values<float>(n_obs * steps);
  const auto rewards = r.values<double>(steps);
  const auto terminated = r.values<uint8_t>(steps), truncated = r.values<uint8_t>(steps);
  const auto has_pending = r.value<uint8_t>();
  const auto pending_obs = r.values<float>(n_obs), pending_action = r.values<float>(n_act);
  const auto pending_log_prob = r.value<float>();
  if (has_pending > 1) throw malformed("invalid pending flag");
  if (r.remaining() != 0) throw malformed(std::to_string(r.remaining()) + " unread bytes at the end");

  // Everything parsed and checked: commit.
  std::copy(params.begin(), params.end(), net_.params().data());
  std::copy(m.begin(), m.end(), adam_.m().data());
  std::copy(v.begin(), v.end(), adam_.v().data());
  for (std::size_t g = 0; g < n_groups; ++g) adam_.groups()[g].step = group_steps[g];
  update_count_ = update_count;
  rng_ = rng;
  buffer_.assign(static_cast<Index>(steps), obs.data(), actions.data(), log_probs.data(), next_obs.data(),
                 rewards.data(), terminated.data(), truncated.data(), has_pending != 0, pending_obs.data(),
                 pending_action.data(), pending_log_prob);
}

}  // namespace aidrl::ppo
