// The learner's complete state: what save_state() writes and load_state()
// checks and restores (blob framing in learner_state/state_blob.hpp).
#include <aidrl/sdk/error.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "learner_state/state_blob.hpp"
#include "sac.hpp"

namespace aidrl::sac {
namespace {

using learner_state::BlobReader;
using learner_state::BlobWriter;
using sdk::Error;

/** The SAC state's magic and the format version this build reads. */
constexpr learner_state::StateFormat kFormat = {{'A', 'I', 'D', 'R', 'L', 'S', 'A', 'C'}, 1, "SAC"};

Error malformed(const std::string &what) { return Error(AIDRL_E_FORMAT, "the state is malformed: " + what); }

void write_adam(BlobWriter &w, const nn::Adam<float> &adam) {
  const auto n = static_cast<std::size_t>(adam.m().size());
  w.values(adam.m().data(), n);
  w.values(adam.v().data(), n);
  w.value(static_cast<int64_t>(adam.groups()[0].step));
}

/** An optimiser's saved moments and step count, parsed and checked. */
struct AdamState {
  std::vector<float> m, v;
  int64_t step = 0;
};

AdamState read_adam(BlobReader &r, std::size_t n) {
  AdamState s;
  s.m = r.values<float>(n);
  s.v = r.values<float>(n);
  s.step = r.value<int64_t>();
  if (s.step < 0) throw malformed("negative optimiser step count");
  return s;
}

void commit_adam(nn::Adam<float> &adam, const AdamState &s) {
  std::copy(s.m.begin(), s.m.end(), adam.m().data());
  std::copy(s.v.begin(), s.v.end(), adam.v().data());
  adam.groups()[0].step = s.step;
}

/** Reads n floats after checking the saved count is n. */
std::vector<float> read_params(BlobReader &r, std::size_t n, const char *what) {
  const auto saved = r.value<uint64_t>();
  if (saved != n)
    throw malformed(std::string(what) + " parameter count " + std::to_string(saved) +
                    " does not match the architecture (" + std::to_string(n) + ")");
  return r.values<float>(n);
}

}  // namespace

void SacLearner::write_body(BlobWriter &w) const {
  w.text(config_.canonical_text());
  w.value(static_cast<uint32_t>(setup_.n_obs));
  w.value(static_cast<uint32_t>(setup_.n_action));
  w.value(static_cast<uint8_t>(residual_ ? 1 : 0));
  for (const nn::Vector<float> *p : {&core_.actor_params(), &core_.critic_params(), &core_.target_params()}) {
    w.value(static_cast<uint64_t>(p->size()));
    w.values(p->data(), static_cast<std::size_t>(p->size()));
  }
  write_adam(w, actor_adam_);
  write_adam(w, critic_adam_);
  write_adam(w, alpha_adam_);
  w.value(log_alpha_[0]);
  w.value(gradient_steps_);
  w.value(since_train_);
  w.value(static_cast<uint8_t>(pending_ ? 1 : 0));
  w.values(pending_obs_.data(), static_cast<std::size_t>(setup_.n_obs));
  w.values(pending_action_.data(), static_cast<std::size_t>(setup_.n_action));
  const std::vector<uint64_t> words = rng_.state();
  w.value(static_cast<uint32_t>(words.size()));
  w.values(words.data(), words.size());
  // The statistics' sums (not their timing), so update() after a resume
  // reports what the uninterrupted run would.
  for (const double v : {sums_.actor, sums_.critic, sums_.ent, sums_.log_pi, sums_.std, sums_.q}) w.value(v);
  w.value(sums_.steps);
  buffer_.write(w);
}

std::size_t SacLearner::state_size() const {
  BlobWriter counter;
  write_body(counter);
  return learner_state::kStateHeaderBytes + counter.size() + learner_state::kStateTrailerBytes;
}

void SacLearner::save_state(uint8_t *out) const {
  BlobWriter w(out);
  write_state_header(w, kFormat, state_size());
  write_body(w);
  write_state_trailer(w, out);
}

void SacLearner::load_state(const void *blob, std::size_t len) {
  BlobReader r = open_state_blob(kFormat, blob, len);
  const std::string saved = r.text(), ours = config_.canonical_text();
  if (saved != ours)
    throw Error(AIDRL_E_INVALID_ARG, "the state was saved with other hyperparameters (" +
                                         learner_state::first_difference(saved, ours) +
                                         "); load it into a learner with the same settings");
  const auto n_obs = r.value<uint32_t>(), n_act = r.value<uint32_t>();
  const auto residual = r.value<uint8_t>();
  if (n_obs != setup_.n_obs || n_act != setup_.n_action || residual != (residual_ ? 1 : 0))
    throw Error(AIDRL_E_INVALID_ARG,
                "the state was saved for " + std::to_string(n_obs) + " observations, " +
                    std::to_string(n_act) + " actions and residual " + (residual ? "on" : "off") +
                    "; this learner has " + std::to_string(setup_.n_obs) + ", " +
                    std::to_string(setup_.n_action) + " and " + (residual_ ? "on" : "off"));
  const auto n_a = static_cast<std::size_t>(core_.actor_params().size());
  const auto n_c = static_cast<std::size_t>(core_.critic_params().size());
  const auto actor = read_params(r, n_a, "actor"), critic = read_params(r, n_c, "critic");
  const auto target = read_params(r, n_c, "target critic");
  const AdamState actor_adam = read_adam(r, n_a), critic_adam = read_adam(r, n_c),
                  alpha_adam = read_adam(r, 1);
  const auto log_alpha = r.value<float>();
  const auto gradient_steps = r.value<uint64_t>(), since_train = r.value<uint64_t>();
  const auto pending = r.value<uint8_t>();
  if (pending > 1) throw malformed("invalid pending flag");
  const auto pending_obs = r.values<float>(n_obs), pending_action = r.values<float>(n_act);
  nn::Rng rng;
  const auto n_words = r.value<uint32_t>();
  if (!rng.set_state(r.values<uint64_t>(n_words))) throw malformed("invalid generator state");
  StepSums sums;
  for (double *v : {&sums.actor, &sums.critic, &sums.ent, &sums.log_pi, &sums.std, &sums.q})
    *v = r.value<double>();
  sums.steps = r.value<uint64_t>();
  offpolicy::ReplayBuffer buffer = offpolicy::ReplayBuffer::read(r, n_obs, n_act, config_.buffer_size);
  if (r.remaining() != 0) throw malformed(std::to_string(r.remaining()) + " unread bytes at the end");

  // Everything parsed and checked: commit.
  std::copy(actor.begin(), actor.end(), core_.actor_params().data());
  std::copy(critic.begin(), critic.end(), core_.critic_params().data());
  std::copy(target.begin(), target.end(), core_.target_params().data());
  commit_adam(actor_adam_, actor_adam);
  commit_adam(critic_adam_, critic_adam);
  commit_adam(alpha_adam_, alpha_adam);
  log_alpha_[0] = log_alpha;
  gradient_steps_ = gradient_steps;
  since_train_ = since_train;
  pending_ = pending != 0;
  std::copy(pending_obs.begin(), pending_obs.end(), pending_obs_.data());
  std::copy(pending_action.begin(), pending_action.end(), pending_action_.data());
  rng_ = rng;
  sums_ = sums;
  buffer_ = std::move(buffer);
}

}  // namespace aidrl::sac
