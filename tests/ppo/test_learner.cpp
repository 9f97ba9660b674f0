// The learner as a whole: zero-initialised mean head, determinism,
// save/load of the complete state (bit-identical continuation, corrupt,
// truncated and foreign blobs rejected with the instance unchanged), critic
// warm-up, statistics, input validation, and a small learning task.
#include <aidrl/sdk/error.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <vector>

#include "ppo.hpp"

namespace {

using aidrl::nn::Rng;
using aidrl::ppo::LearnerSetup;
using aidrl::ppo::PpoConfig;
using aidrl::ppo::PpoLearner;

/** A small deterministic environment with a 3-D observation: episodes of
 *  `length` steps ending by time limit; the dynamics depend on the action,
 *  so any difference in the learner's actions shows in the data. */
struct ToyEnv {
  Rng rng;
  double obs[3] = {0, 0, 0};
  int t = 0, length = 50;

  explicit ToyEnv(uint64_t seed) : rng(seed) { reset(); }
  void reset() {
    for (double &o : obs) o = rng.uniform(-1, 1);
    t = 0;
  }
  /** n steps of act(explore) + observe. */
  void run(PpoLearner &learner, int n) {
    for (int i = 0; i < n; ++i) {
      double a = 0, next[3];
      learner.act(obs, true, &a);
      next[0] = 0.8 * obs[0] + 0.2 * std::tanh(a);
      next[1] = 0.9 * obs[1] + 0.1 * obs[0];
      next[2] = obs[2];
      const bool truncated = ++t == length;
      learner.observe(-std::fabs(next[1] - obs[2]), next, false, truncated);
      std::memcpy(obs, next, sizeof obs);
      if (truncated) reset();
    }
  }
};

PpoConfig small_config() {
  PpoConfig c;
  c.hidden_sizes = {32, 32};
  c.epochs = 4;
  c.minibatch_size = 64;
  return c;
}

LearnerSetup setup(uint64_t seed, bool residual = false, long steps = 200) {
  LearnerSetup s;
  s.n_obs = 3;
  s.n_action = 1;
  s.residual = residual;
  s.seed = seed;
  s.steps_per_update = steps;
  return s;
}

std::vector<uint8_t> save(const PpoLearner &l) {
  std::vector<uint8_t> blob(l.state_size());
  l.save_state(blob.data());
  return blob;
}

bool same_bits(const aidrl::nn::Vector<float> &a, const aidrl::nn::Vector<float> &b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.size()) * sizeof(float)) == 0;
}

aidrl_status load_code(PpoLearner &l, const std::vector<uint8_t> &blob, std::string *message) {
  try {
    l.load_state(blob.data(), blob.size());
    return AIDRL_OK;
  } catch (const aidrl::sdk::Error &e) {
    if (message) *message = e.what();
    return e.code();
  }
}

double det_action(PpoLearner &l, const double *obs) {
  double a = 0;
  l.act(obs, false, &a);
  return a;
}

}  // namespace

TEST_CASE("residual learner: the zero mean head acts exactly 0", "[learner]") {
  const double obs[3] = {0.3, -0.9, 0.5};
  PpoLearner residual(PpoConfig{}, setup(1, true));
  CHECK(residual.zero_mean_head());
  CHECK(det_action(residual, obs) == 0.0);
  PpoLearner plain(PpoConfig{}, setup(1, false));
  CHECK_FALSE(plain.zero_mean_head());
  const double a = det_action(plain, obs);
  CHECK(a != 0.0);
  CHECK(std::fabs(a) < 0.1);  // gain 0.01 head: small but not zero
  PpoConfig on;
  on.zero_init_mean_head = aidrl::ppo::ZeroInitMeanHead::kOn;
  PpoLearner forced(on, setup(1, false));
  CHECK(det_action(forced, obs) == 0.0);
  PpoConfig off;
  off.zero_init_mean_head = aidrl::ppo::ZeroInitMeanHead::kOff;
  PpoLearner unforced(off, setup(1, true));
  CHECK(det_action(unforced, obs) != 0.0);
}

TEST_CASE("determinism: same seed and data give bit-identical parameters", "[learner]") {
  // The paper's configuration and sizes (1000 samples, 16 epochs, 3 x 128).
  PpoLearner a(PpoConfig{}, setup(5, true, 1000)), b(PpoConfig{}, setup(5, true, 1000));
  ToyEnv ea(3), eb(3);
  for (int u = 0; u < 2; ++u) {
    ea.run(a, 1000);
    eb.run(b, 1000);
    a.update();
    b.update();
  }
  CHECK(same_bits(a.net().params(), b.net().params()));
  CHECK(same_bits(a.optimizer().v(), b.optimizer().v()));
  PpoLearner c(PpoConfig{}, setup(6, true, 1000));
  ToyEnv ec(3);
  ec.run(c, 1000);
  c.update();
  CHECK_FALSE(same_bits(a.net().params(), c.net().params()));
}

TEST_CASE("save/load: continuing from a state is bit-identical", "[learner][state]") {
  const PpoConfig c = small_config();
  PpoLearner a(c, setup(11));
  ToyEnv env(21);
  env.run(a, 200);
  a.update();
  env.run(a, 77);  // mid-rollout and mid-episode: the buffer is part of the state
  const std::vector<uint8_t> blob = save(a);
  const ToyEnv env_at_save = env;
  env.run(a, 123);
  a.update();
  env.run(a, 200);
  a.update();
  const aidrl::nn::Vector<float> want = a.net().params();

  // Another instance with another seed takes the whole state over.
  PpoLearner b(c, setup(999));
  REQUIRE(load_code(b, blob, nullptr) == AIDRL_OK);
  CHECK(b.buffered() == 77);
  ToyEnv env_b = env_at_save;
  env_b.run(b, 123);
  b.update();
  env_b.run(b, 200);
  b.update();
  CHECK(same_bits(b.net().params(), want));
  CHECK(b.update_count() == a.update_count());

  // And the original goes back in time.
  REQUIRE(load_code(a, blob, nullptr) == AIDRL_OK);
  ToyEnv env_a = env_at_save;
  env_a.run(a, 123);
  a.update();
  env_a.run(a, 200);
  a.update();
  CHECK(same_bits(a.net().params(), want));
  CHECK(save(a) == save(b));
}

TEST_CASE("load_state rejects corrupt, truncated and foreign blobs, unchanged", "[learner][state]") {
  const PpoConfig c = small_config();
  PpoLearner l(c, setup(12));
  ToyEnv env(1);
  env.run(l, 200);
  l.update();
  env.run(l, 10);
  const std::vector<uint8_t> good = save(l);
  const std::vector<uint8_t> before = good;
  std::string msg;

  for (const std::size_t pos : {std::size_t{30}, good.size() / 2, good.size() - 1}) {
    std::vector<uint8_t> bad = good;
    bad[pos] ^= 0x10;
    INFO("byte " << pos);
    CHECK(load_code(l, bad, &msg) == AIDRL_E_FORMAT);
    CHECK(msg.find("checksum") != std::string::npos);
  }
  std::vector<uint8_t> cut(good.begin(), good.end() - 9);
  CHECK(load_code(l, cut, &msg) == AIDRL_E_FORMAT);
  CHECK(msg.find("length") != std::string::npos);
  cut.resize(10);
  CHECK(load_code(l, cut, &msg) == AIDRL_E_FORMAT);
  std::vector<uint8_t> magic = good;
  magic[0] = 'X';
  CHECK(load_code(l, magic, &msg) == AIDRL_E_FORMAT);
  CHECK(msg.find("magic") != std::string::npos);
  std::vector<uint8_t> version = good;
  version[8] = 2;  // format version 2
  CHECK(load_code(l, version, &msg) == AIDRL_E_VERSION);
  CHECK(msg ==
        "the state has format version 2, this build reads version 1; load it with the build "
        "that saved it");

  PpoConfig other = c;
  other.epochs = 5;
  PpoLearner foreign(other, setup(12));
  CHECK(load_code(foreign, good, &msg) == AIDRL_E_INVALID_ARG);
  CHECK(msg ==
        "the state was saved with other hyperparameters (saved epochs=4, this learner "
        "epochs=5); load it into a learner with the same settings");

  // After all the failures the instance is exactly as it was.
  CHECK(save(l) == before);
}

TEST_CASE("critic warm-up: the policy and log std stay frozen", "[learner]") {
  PpoConfig c = small_config();
  c.critic_warmup_updates = 2;
  PpoLearner l(c, setup(13));
  ToyEnv env(2);
  const auto policy = l.net().policy_segment(), value = l.net().value_segment();
  const auto seg = [&](aidrl::nn::Segment s) {
    return aidrl::nn::Vector<float>(l.net().params().segment(s.first, s.second - s.first));
  };
  const auto p0 = seg(policy), v0 = seg(value);
  for (int u = 0; u < 2; ++u) {
    env.run(l, 200);
    l.update();
  }
  CHECK(same_bits(seg(policy), p0));
  CHECK_FALSE(same_bits(seg(value), v0));
  CHECK(l.optimizer().groups()[0].step == 0);
  CHECK(l.optimizer().groups()[1].step == 2 * 4 * 4);  // 2 updates x 4 epochs x 4 minibatches
  env.run(l, 200);
  l.update();
  CHECK_FALSE(same_bits(seg(policy), p0));
  CHECK(l.optimizer().groups()[0].step == 16);
}

TEST_CASE("update statistics: names, order and values", "[learner]") {
  PpoLearner l(PpoConfig{}, setup(14, false, 1000));
  ToyEnv env(4);
  env.run(l, 1000);
  const auto s = l.update();
  const char *names[] = {"policy_loss",        "value_loss", "entropy",   "approx_kl", "clip_fraction",
                         "explained_variance", "std",        "grad_norm", "n_samples", "update_ms"};
  for (std::size_t i = 0; i < aidrl::ppo::UpdateStats::kCount; ++i) {
    CHECK(std::string(aidrl::ppo::UpdateStats::kNames[i]) == names[i]);
    CHECK(std::isfinite(s.values[i]));
  }
  CHECK(s.values[8] == 1000.0);
  CHECK(s.values[6] == Approx(std::exp(l.net().log_std()[0])));
  // Entropy of the Gaussian with the mean log std over the update: near the
  // initial 0.5 + log sqrt(2 pi) = 1.419 after one update.
  CHECK(s.values[2] == Approx(1.419).margin(0.05));
  CHECK(s.values[3] >= 0.0);  // (r - 1) - log r >= 0
  CHECK(s.values[4] >= 0.0);
  CHECK(s.values[4] <= 1.0);
  CHECK(s.values[5] <= 1.0);
  CHECK(s.values[7] > 0.0);
  CHECK(s.values[9] > 0.0);
  CHECK(l.buffered() == 0);
}

TEST_CASE("input validation: lengths are checked by the plugin, values here", "[learner]") {
  PpoLearner l(small_config(), setup(15));
  const double nan_obs[3] = {0.0, std::nan(""), 0.0};
  double a = 0;
  try {
    l.act(nan_obs, true, &a);
    FAIL("no error for a NaN observation");
  } catch (const aidrl::sdk::Error &e) {
    CHECK(e.code() == AIDRL_E_INVALID_ARG);
    CHECK(std::string(e.what()) == "obs[1] = nan is not finite; observations must be finite numbers");
  }
  const double obs[3] = {0, 0, 0};
  try {
    l.observe(0.0, obs, false, false);
    FAIL("observe without act");
  } catch (const aidrl::sdk::Error &e) {
    CHECK(e.code() == AIDRL_E_BAD_STATE);
    CHECK(std::string(e.what()) == "no transition to complete: call act with explore before each observe");
  }
  try {
    l.update();
    FAIL("update without data");
  } catch (const aidrl::sdk::Error &e) {
    CHECK(e.code() == AIDRL_E_BAD_STATE);
    CHECK(std::string(e.what()) ==
          "no transitions collected since the last update: call act with explore and observe "
          "before update");
  }
  l.act(obs, true, &a);
  const double inf_obs[3] = {0.0, 0.0, -INFINITY};
  CHECK_THROWS_WITH(l.observe(0.0, inf_obs, false, false),
                    "next_obs[2] = -inf is not finite; observations must be finite numbers");
  CHECK_THROWS_WITH(l.observe(INFINITY, obs, false, false),
                    "reward = inf is not finite; rewards must be finite numbers");
  CHECK_THROWS_AS(PpoLearner(PpoConfig{}, setup(1, false, 0)).update(), aidrl::sdk::Error);
}

TEST_CASE("setup: the host's sizes need one observation and one action", "[learner]") {
  const auto create_error = [](LearnerSetup s) -> std::string {
    try {
      PpoLearner l(small_config(), s);
      return "";
    } catch (const aidrl::sdk::Error &e) {
      CHECK(e.code() == AIDRL_E_INVALID_ARG);
      return e.what();
    }
  };
  LearnerSetup no_obs = setup(1);
  no_obs.n_obs = 0;
  CHECK(create_error(no_obs) == "observation size 0: a learner needs at least one observation");
  LearnerSetup no_action = setup(1);
  no_action.n_action = 0;
  CHECK(create_error(no_action) == "action size 0: a learner needs at least one action");
  CHECK(create_error(setup(1)).empty());
}

TEST_CASE("more steps than announced: the buffer and workspaces grow", "[learner]") {
  PpoLearner l(small_config(), setup(16, false, 10));
  ToyEnv env(5);
  env.run(l, 300);
  const auto s = l.update();
  CHECK(s.values[8] == 300.0);
  CHECK(std::isfinite(s.values[0]));
}

TEST_CASE("learning: the mean action approaches a state-dependent target", "[learner][learning]") {
  // One-step episodes: obs x ~ U(-1, 1), reward -|a - (0.5 x + 0.2)|.
  // Measured on this build (hidden 64 x 64, 500 steps per update, 30
  // updates): the mean |a - target| on a grid of x starts at 0.29 and ends
  // in [0.008, 0.049] over seeds 1..20. The best constant action scores
  // 0.25, so the bound 0.1 also shows the policy uses the observation.
  PpoConfig c;
  c.hidden_sizes = {64, 64};
  LearnerSetup s;
  s.n_obs = 1;
  s.n_action = 1;
  s.seed = 1;
  s.steps_per_update = 500;
  PpoLearner l(c, s);
  const auto target = [](double x) { return 0.5 * x + 0.2; };
  const auto error = [&] {
    double e = 0;
    for (int i = 0; i <= 100; ++i) {
      const double x = -1 + 0.02 * i;
      e += std::fabs(det_action(l, &x) - target(x));
    }
    return e / 101;
  };
  const double initial = error();
  CHECK(initial > 0.25);
  Rng env(101);
  for (int u = 0; u < 30; ++u) {
    for (int t = 0; t < 500; ++t) {
      const double x = env.uniform(-1, 1);
      double a = 0;
      l.act(&x, true, &a);
      l.observe(-std::fabs(a - target(x)), &x, true, false);
    }
    l.update();
  }
  const double final_error = error();
  INFO("mean |a - target|: " << initial << " -> " << final_error);
  CHECK(final_error < 0.1);
}
