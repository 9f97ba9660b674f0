// The SAC learner as a whole: residual start and warm-up, cadence, replay
// storage of terminations and truncations, the entropy coefficient's first
// step, convergence on a task with a known optimum, bit-identical resume
// and the refusals of load_state.
#include <aidrl/sdk/error.hpp>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <vector>

#include "sac.hpp"

namespace {

using aidrl::sac::LearnerSetup;
using aidrl::sac::SacConfig;
using aidrl::sac::SacLearner;

SacConfig small_config() {
  SacConfig c;
  c.hidden_sizes = {16, 16};
  c.batch_size = 32;
  c.learning_starts = 50;
  return c;
}

LearnerSetup setup(bool residual, uint64_t seed = 7) {
  LearnerSetup s;
  s.n_obs = 3;
  s.n_action = 1;
  s.residual = residual;
  s.seed = seed;
  return s;
}

/** A small deterministic plant: x' = 0.9 x + 0.1 a, reward -|x - r|;
 *  episodes of 20 steps, truncated. */
struct ToyPlant {
  double x[3] = {0.3, -0.2, 0.5};
  int t = 0;
  void step(SacLearner &l) {
    double a = 0;
    l.act(x, true, &a);
    double next[3] = {0.9 * x[0] + 0.1 * a, 0.9 * x[1] + 0.05 * x[0], x[2]};
    const bool truncated = ++t % 20 == 0;
    l.observe(-std::fabs(next[0] - x[2]), next, false, truncated);
    std::memcpy(x, next, sizeof x);
  }
};

std::vector<uint8_t> state_of(const SacLearner &l) {
  std::vector<uint8_t> blob(l.state_size());
  l.save_state(blob.data());
  return blob;
}

}  // namespace

TEST_CASE("residual: the deterministic action is exactly 0 and warm-up explores around it",
          "[sac][learner]") {
  SacLearner l(small_config(), setup(true));
  CHECK(l.residual());
  const double obs[3] = {0.4, -0.7, 0.1};
  double a = 1.0;
  l.act(obs, false, &a);
  CHECK(a == 0.0);
  // Warm-up actions are tanh(0.1 eps): small, symmetric, not uniform in [-1, 1].
  double sum_sq = 0, worst = 0;
  for (int i = 0; i < 40; ++i) {
    l.act(obs, true, &a);
    l.observe(0.0, obs, false, false);
    sum_sq += a * a;
    worst = std::max(worst, std::fabs(a));
  }
  CHECK(std::sqrt(sum_sq / 40) == Approx(0.1).epsilon(0.35));
  CHECK(worst < 0.5);
  CHECK(l.gradient_steps() == 0);
}

TEST_CASE("not residual: SB3's uniform warm-up and a nonzero initial mean", "[sac][learner]") {
  SacConfig c = small_config();
  c.learning_starts = 200;
  SacLearner l(c, setup(false));
  CHECK_FALSE(l.residual());
  const double obs[3] = {0.4, -0.7, 0.1};
  double a = 0, sum_sq = 0;
  l.act(obs, false, &a);
  CHECK(a != 0.0);
  for (int i = 0; i < 200; ++i) {
    l.act(obs, true, &a);
    l.observe(0.0, obs, false, false);
    sum_sq += a * a;
  }
  CHECK(sum_sq / 200 == Approx(1.0 / 3.0).epsilon(0.2));  // variance of U(-1, 1)
}

TEST_CASE("train_freq step trains after learning_starts, update mode between episodes", "[sac][learner]") {
  SacLearner step_mode(small_config(), setup(true));
  ToyPlant p;
  for (int i = 0; i < 50; ++i) p.step(step_mode);
  CHECK(step_mode.gradient_steps() == 0);  // SB3 trains once more than learning_starts are stored
  p.step(step_mode);
  CHECK(step_mode.gradient_steps() == 1);
  for (int i = 0; i < 9; ++i) p.step(step_mode);
  CHECK(step_mode.gradient_steps() == 10);
  auto stats = step_mode.update();
  CHECK(stats.values[7] == 10);              // n_gradient_steps
  CHECK(stats.values[8] == 60);              // buffer_size
  CHECK(step_mode.update().values[7] == 0);  // nothing since: no failure

  SacConfig c = small_config();
  c.train_freq = aidrl::sac::TrainFreq::kUpdate;
  c.gradient_steps = -1;
  SacLearner update_mode(c, setup(true));
  CHECK(update_mode.update().values[7] == 0);  // nothing collected: fine
  ToyPlant q;
  for (int i = 0; i < 40; ++i) q.step(update_mode);
  CHECK(update_mode.update().values[7] == 0);  // 40 <= learning_starts
  for (int i = 0; i < 40; ++i) q.step(update_mode);
  CHECK(update_mode.gradient_steps() == 0);
  CHECK(update_mode.update().values[7] == 40);  // -1: one per transition since the last update
}

TEST_CASE("terminations are stored without bootstrap, truncations with", "[sac][learner]") {
  SacLearner l(small_config(), setup(true));
  const double obs[3] = {0.1, 0.2, 0.3};
  double a = 0;
  l.act(obs, true, &a);
  l.observe(1.0, obs, true, false);
  l.act(obs, true, &a);
  l.observe(2.0, obs, false, true);
  aidrl::offpolicy::Batch b;
  b.reserve(3, 1, 64);
  aidrl::nn::Rng rng(1);
  l.buffer().sample(rng, 64, b);
  for (aidrl::nn::Index j = 0; j < 64; ++j) CHECK(b.not_done[j] == (b.reward[j] == 1.0f ? 0.0f : 1.0f));
  CHECK_THROWS_MATCHES(
      l.observe(0.0, obs, false, false), aidrl::sdk::Error,
      Catch::Predicate<aidrl::sdk::Error>([](const auto &e) { return e.code() == AIDRL_E_BAD_STATE; }));
  const double bad[3] = {0.1, NAN, 0.3};
  CHECK_THROWS_AS(l.act(bad, true, &a), aidrl::sdk::Error);
}

TEST_CASE("the entropy coefficient's first Adam step moves log alpha by the learning rate",
          "[sac][learner]") {
  SacConfig c = small_config();
  c.initial_std = 0.01;  // log pi ~ 3.2 > target entropy -1: alpha must grow
  SacLearner l(c, setup(true));
  ToyPlant p;
  for (int i = 0; i < 51; ++i) p.step(l);
  REQUIRE(l.gradient_steps() == 1);
  // Adam's first step is lr * g / (|g| + eps): exactly lr up to 1e-8 / |g|.
  CHECK(std::log(l.ent_coef()) == Approx(3e-4).epsilon(1e-4));

  c.critic_warmup_steps = 5;  // frozen while the critics warm up
  SacLearner frozen(c, setup(true));
  ToyPlant q;
  for (int i = 0; i < 55; ++i) q.step(frozen);
  CHECK(frozen.gradient_steps() == 5);
  CHECK(frozen.ent_coef() == 1.0);
  const double obs[3] = {0.4, -0.7, 0.1};
  double a = 1.0;
  frozen.act(obs, false, &a);
  CHECK(a == 0.0);  // the actor has not moved either
  q.step(frozen);
  frozen.act(obs, false, &a);
  CHECK(a != 0.0);
}

TEST_CASE("converges on a contextual bandit with a known optimum", "[sac][learner][toy]") {
  // One-step episodes (terminated): reward -(a - 0.5 s)^2 for s ~ U(-1, 1),
  // so the best action is 0.5 s.
  SacConfig c;
  c.hidden_sizes = {32, 32};
  c.batch_size = 64;
  c.learning_rate = 1e-3;
  SacLearner l(c, setup(false, 3));
  aidrl::nn::Rng env(9);
  double obs[3] = {0, 0, 0}, a = 0;
  for (int t = 0; t < 3000; ++t) {
    obs[0] = env.uniform(-1, 1);
    l.act(obs, true, &a);
    l.observe(-(a - 0.5 * obs[0]) * (a - 0.5 * obs[0]), obs, true, false);
  }
  for (const double s : {-0.8, -0.3, 0.0, 0.4, 0.9}) {
    obs[0] = s;
    l.act(obs, false, &a);
    INFO("s = " << s);
    CHECK(a == Approx(0.5 * s).margin(0.06));
  }
}

TEST_CASE("save mid-run, load into a fresh learner: both continue to the same bytes",
          "[sac][learner][state]") {
  SacLearner a(small_config(), setup(true));
  ToyPlant pa;
  for (int i = 0; i < 80; ++i) pa.step(a);
  double act = 0;
  a.act(pa.x, true, &act);  // a pending half-transition is part of the state
  const std::vector<uint8_t> mid = state_of(a);
  SacLearner b(small_config(), setup(true, 999));  // another seed: everything comes from the state
  b.load_state(mid.data(), mid.size());
  CHECK(state_of(b) == mid);
  ToyPlant pb = pa;
  const double next[3] = {0.2, 0.1, 0.5};
  a.observe(-0.1, next, false, false);
  b.observe(-0.1, next, false, false);
  for (int i = 0; i < 30; ++i) {
    pa.step(a);
    pb.step(b);
  }
  auto sa = a.update().values, sb = b.update().values;
  sa[9] = sb[9] = 0;  // update_ms is wall time
  CHECK(sa == sb);
  CHECK(state_of(a) == state_of(b));
}

TEST_CASE("load_state refuses bad input with the exact status and changes nothing", "[sac][learner][state]") {
  SacLearner l(small_config(), setup(true));
  ToyPlant p;
  for (int i = 0; i < 60; ++i) p.step(l);
  const std::vector<uint8_t> good = state_of(l);
  SacLearner target(small_config(), setup(true, 5));
  const std::vector<uint8_t> before = state_of(target);
  const auto status_of = [&](const std::vector<uint8_t> &blob) {
    try {
      target.load_state(blob.data(), blob.size());
    } catch (const aidrl::sdk::Error &e) {
      return e.code();
    }
    return AIDRL_OK;
  };
  std::vector<uint8_t> corrupt = good;
  corrupt[good.size() / 2] ^= 0x40;
  CHECK(status_of(corrupt) == AIDRL_E_FORMAT);
  std::vector<uint8_t> truncated(good.begin(), good.end() - 9);
  CHECK(status_of(truncated) == AIDRL_E_FORMAT);
  std::vector<uint8_t> version = good;
  version[8] = 2;
  CHECK(status_of(version) == AIDRL_E_VERSION);
  std::vector<uint8_t> ppo = good;
  std::memcpy(ppo.data(), "AIDRLPPO", 8);
  CHECK(status_of(ppo) == AIDRL_E_FORMAT);
  CHECK(state_of(target) == before);

  SacConfig other = small_config();
  other.tau = 0.01;
  SacLearner different(other, setup(true));
  try {
    different.load_state(good.data(), good.size());
    FAIL("loaded a state saved with other hyperparameters");
  } catch (const aidrl::sdk::Error &e) {
    CHECK(e.code() == AIDRL_E_INVALID_ARG);
    CHECK_THAT(e.what(), Catch::Contains("saved tau=0.0050000000000000001, this learner tau=0.01"));
  }
  SacLearner not_residual(small_config(), setup(false));
  const std::vector<uint8_t> nr_before = state_of(not_residual);
  CHECK_THROWS_AS(not_residual.load_state(good.data(), good.size()), aidrl::sdk::Error);
  CHECK(state_of(not_residual) == nr_before);
  target.load_state(good.data(), good.size());  // and the good one loads
  CHECK(state_of(target) == good);
}
