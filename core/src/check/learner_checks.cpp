// The rows of a learner (created with reference_learner_config()): every
// call with valid and invalid arguments and out of order, determinism and
// finite actions and statistics on random data.
#include "instances.hpp"
#include "kind_checks.hpp"

#include <cmath>

namespace aidrl::check {

namespace {

constexpr uint32_t kObs = 3, kAction = 1;

void act_arguments(CheckedLearner &l, Draws &draws) {
  const aidrl_learner_api &api = l.api();
  std::vector<double> obs = draws.uniform(kObs, -1.0, 1.0), action(kAction + 1, 0.0);
  l.probe().phase("act");
  expect_status("act with obs = NULL", api.act(l.get(), nullptr, kObs, 1, action.data(), kAction),
                AIDRL_E_INVALID_ARG, l);
  expect_status("act with action = NULL", api.act(l.get(), obs.data(), kObs, 1, nullptr, kAction),
                AIDRL_E_INVALID_ARG, l);
  obs.push_back(0.0);
  expect_status("act with obs of length n_obs + 1",
                api.act(l.get(), obs.data(), kObs + 1, 1, action.data(), kAction), AIDRL_E_INVALID_ARG, l);
  obs.pop_back();
  expect_status("act with action of length n_action + 1",
                api.act(l.get(), obs.data(), kObs, 1, action.data(), kAction + 1), AIDRL_E_INVALID_ARG, l);
  l.act(obs, true);
  std::vector<double> next = draws.uniform(kObs + 1, -1.0, 1.0);
  l.probe().phase("observe");
  expect_status("observe with next_obs = NULL", api.observe(l.get(), -1.0, nullptr, kObs, 0, 0),
                AIDRL_E_INVALID_ARG, l);
  expect_status("observe with next_obs of length n_obs + 1",
                api.observe(l.get(), -1.0, next.data(), kObs + 1, 0, 0), AIDRL_E_INVALID_ARG, l);
  next.pop_back();
  l.observe(-1.0, next);  // the refused calls left the transition open
}

void state_arguments(CheckedLearner &l) {
  const aidrl_learner_api &api = l.api();
  l.probe().phase("state_size");
  expect_status("state_size with bytes = NULL", api.state_size(l.get(), nullptr), AIDRL_E_INVALID_ARG, l);
  std::vector<unsigned char> blob = l.save();
  uint64_t written = 0;
  l.probe().phase("save_state");
  expect_status("save_state with buf = NULL", api.save_state(l.get(), nullptr, blob.size(), &written),
                AIDRL_E_INVALID_ARG, l);
  expect_status("save_state with written = NULL", api.save_state(l.get(), blob.data(), blob.size(), nullptr),
                AIDRL_E_INVALID_ARG, l);
  l.probe().phase("load_state");
  expect_status("load_state with buf = NULL", api.load_state(l.get(), nullptr, blob.size()),
                AIDRL_E_INVALID_ARG, l);
  std::vector<unsigned char> garbage(blob.size(), 0xA5);
  const aidrl_status s = l.load(garbage, garbage.size());
  if (s != AIDRL_E_FORMAT && s != AIDRL_E_VERSION)
    expect_status("load_state of " + std::to_string(garbage.size()) + " bytes of 0xA5", s, AIDRL_E_FORMAT, l);
  expect_error("load_state of garbage", s, l);
  l.probe().phase("update");
  expect_ok("update with stats = NULL", api.update(l.get(), nullptr), l);
}

}  // namespace

std::string learner_create(const Subject &subject, Probe &probe) {
  auto host = open_host(subject, probe);
  LearnerInstance learner = make_learner(*host, probe, subject.seed);
  probe.phase("last_error");
  if (learner.api().last_error(learner.get()) == nullptr)
    fail("last_error() returned NULL; return \"\" instead");
  probe.phase("destroy");
  learner.destroy();
  probe.phase("destroy(NULL)");
  learner.api().destroy(nullptr);
  return "created with 3 observations, 1 action and the schema's defaults, destroyed; "
         "destroy(NULL) is a no-op";
}

std::string learner_invalid_arguments(const Subject &subject, Probe &probe) {
  auto host = open_host(subject, probe);
  CheckedLearner learner(*host, probe, subject.seed);
  Draws draws(subject.seed);
  act_arguments(learner, draws);
  state_arguments(learner);
  return "NULL pointers and wrong lengths refused with AIDRL_E_INVALID_ARG, a garbage state with "
         "AIDRL_E_FORMAT or AIDRL_E_VERSION, each with a message";
}

std::string learner_call_order(const Subject &subject, Probe &probe) {
  auto host = open_host(subject, probe);
  CheckedLearner l(*host, probe, subject.seed);
  Draws draws(subject.seed);
  const std::vector<double> obs = draws.uniform(kObs, -1.0, 1.0);
  auto observe = [&] {
    probe.phase("observe");
    return l.api().observe(l.get(), -1.0, obs.data(), kObs, 0, 0);
  };
  expect_status("observe before any act", observe(), AIDRL_E_BAD_STATE, l);
  l.act(obs, false);
  expect_status("observe after a non-exploring act", observe(), AIDRL_E_BAD_STATE, l);
  l.act(obs, true);
  l.observe(-1.0, obs);
  expect_status("observe twice after one exploring act", observe(), AIDRL_E_BAD_STATE, l);
  l.act(obs, true);
  l.update();
  expect_status("observe after update dropped the open transition", observe(), AIDRL_E_BAD_STATE, l);
  l.act(obs, true);
  l.act(obs, true);  // the second exploring act drops the first's transition
  l.observe(-1.0, obs);
  return "observe without an open transition refused with AIDRL_E_BAD_STATE and a message; act, update in "
         "any order";
}

namespace {

// The actions (mean and exploring) of steps act/observe steps on drawn
// observations and rewards, updating every 64; the statistics of the
// updates go to *stats and their names to *names (when not NULL).
std::vector<double> learner_run(CheckedLearner &l, uint64_t seed, int steps, std::vector<double> *stats,
                                std::vector<std::string> *names) {
  Draws draws(seed);
  std::vector<double> out;
  std::vector<double> obs = draws.uniform(kObs, -1.0, 1.0);
  for (int k = 1; k <= steps; ++k) {
    const std::vector<double> mean = l.act(obs, false);
    const std::vector<double> action = l.act(obs, true);
    obs = draws.uniform(kObs, -1.0, 1.0);
    l.observe(draws.uniform(-2.0, 0.0), obs);
    out.insert(out.end(), mean.begin(), mean.end());
    out.insert(out.end(), action.begin(), action.end());
    if (k % 64 != 0) continue;
    const std::vector<double> values = l.update(names);
    if (stats != nullptr) stats->insert(stats->end(), values.begin(), values.end());
  }
  return out;
}

}  // namespace

std::string learner_determinism(const Subject &subject, Probe &probe) {
  auto host = open_host(subject, probe);
  CheckedLearner first(*host, probe, subject.seed);
  const std::vector<double> a = learner_run(first, subject.seed, 192, nullptr, nullptr);
  CheckedLearner second(*host, probe, subject.seed);
  const std::vector<double> b = learner_run(second, subject.seed, 192, nullptr, nullptr);
  // Actions only: a statistic may be a wall time (update_ms); the actions
  // after each update show whether the update itself was deterministic.
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i]))))
      fail("two learners with the same seed differ at step " + std::to_string(i / 2 + 1) +
           (i % 2 ? " (exploring action): " : " (mean action): ") + number(a[i]) + " and " + number(b[i]) +
           "; every random draw must come from the config's seed");
  return "two learners with the same seed give the same mean and exploring actions over 192 steps and 3 "
         "updates";
}

std::string learner_finite(const Subject &subject, Probe &probe) {
  auto host = open_host(subject, probe);
  CheckedLearner l(*host, probe, subject.seed);
  std::vector<std::string> names;
  std::vector<double> stats;
  const std::vector<double> actions = learner_run(l, subject.seed, 192, &stats, &names);
  for (std::size_t i = 0; i < actions.size(); ++i)
    if (!std::isfinite(actions[i]))
      fail("the action of step " + std::to_string(i / 2 + 1) + " is " + number(actions[i]) +
           " on random observations in [-1, 1] and rewards in [-2, 0]");
  for (std::size_t i = 0; i < stats.size(); ++i)
    if (!std::isfinite(stats[i]))
      fail("statistic '" + names[i % names.size()] + "' of update " + std::to_string(i / names.size() + 1) +
           " is " + number(stats[i]));
  for (const std::string &n : names)
    if (!is_snake_case(n.c_str())) fail("statistic name '" + n + "' is not snake case");
  return "192 steps and 3 updates on random data: actions and " + std::to_string(names.size()) +
         " statistics finite, names snake case";
}

}  // namespace aidrl::check
