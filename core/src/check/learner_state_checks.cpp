// The state blob of a learner: saved and loaded into another instance, the
// same actions follow; a truncated blob is refused and changes nothing.
#include "instances.hpp"
#include "kind_checks.hpp"

#include <aidrl/core/errors.hpp>

namespace aidrl::check {

namespace {

// Trains l a little (100 steps, one update) on data drawn from seed.
void train_a_little(CheckedLearner &l, uint64_t seed) {
  Draws draws(seed);
  std::vector<double> obs = draws.uniform(3, -1.0, 1.0);
  for (int k = 1; k <= 100; ++k) {
    l.act(obs, true);
    obs = draws.uniform(3, -1.0, 1.0);
    l.observe(draws.uniform(-2.0, 0.0), obs);
    if (k == 64) l.update();
  }
}

// The mean and exploring actions of 20 steps (observed, so that the
// learner's own state moves on as in training).
std::vector<double> next_actions(CheckedLearner &l, uint64_t seed) {
  Draws draws(seed);
  std::vector<double> out;
  for (int k = 0; k < 20; ++k) {
    const std::vector<double> obs = draws.uniform(3, -1.0, 1.0);
    const std::vector<double> mean = l.act(obs, false), action = l.act(obs, true);
    l.observe(-1.0, obs);
    out.insert(out.end(), mean.begin(), mean.end());
    out.insert(out.end(), action.begin(), action.end());
  }
  return out;
}

}  // namespace

std::string learner_state_round_trip(const Subject &subject, Probe &probe) {
  auto host = open_host(subject, probe);
  CheckedLearner original(*host, probe, subject.seed);
  train_a_little(original, subject.seed);
  const std::vector<unsigned char> blob = original.save();
  CheckedLearner copy(*host, probe, subject.seed + 1);  // another seed: everything must come from the blob
  expect_ok("load_state of a blob save_state wrote", copy.load(blob, blob.size()), copy);
  if (copy.save() != blob)
    fail("saving the loaded state does not give back the blob it was loaded from (" +
         std::to_string(blob.size()) + " bytes): load_state must restore everything save_state writes");
  const std::vector<double> a = next_actions(original, subject.seed + 7);
  const std::vector<double> b = next_actions(copy, subject.seed + 7);
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i])
      fail("after load_state, action " + std::to_string(i / 2 + 1) + (i % 2 ? " (exploring)" : " (mean)") +
           " is " + number(b[i]) + " where the saved learner gives " + number(a[i]) +
           "; the blob must hold the complete state: weights, optimiser moments and the generator's state");
  return "a " + std::to_string(blob.size()) +
         "-byte state loaded into a learner of another seed gives the same blob and the same next 20 actions";
}

std::string learner_truncated_state(const Subject &subject, Probe &probe) {
  auto host = open_host(subject, probe);
  CheckedLearner source(*host, probe, subject.seed);
  train_a_little(source, subject.seed);
  const std::vector<unsigned char> blob = source.save();
  CheckedLearner target(*host, probe, subject.seed + 2);
  train_a_little(target, subject.seed + 2);
  const std::vector<unsigned char> before = target.save();
  std::vector<std::size_t> lengths = {blob.size() - 1, blob.size() / 2, 1};
  for (std::size_t len : lengths) {
    const std::string call =
        "load_state of the first " + std::to_string(len) + " of " + std::to_string(blob.size()) + " bytes";
    const aidrl_status s = target.load(blob, len);
    expect_status(call, s, AIDRL_E_FORMAT, target);
    if (target.save() != before)
      fail(call + " was refused but changed the learner: a refused load leaves it unchanged");
  }
  return "a blob cut to " + std::to_string(lengths[0]) + ", " + std::to_string(lengths[1]) +
         " and 1 bytes is refused with AIDRL_E_FORMAT and a message, and the learner is unchanged";
}

}  // namespace aidrl::check
