// The learner's behaviour: residual start and warm-up, the training cadence
// (train_freq, gradient_steps, learning_starts), the delayed actor and
// target updates, critic warm-up, how terminations and truncations are
// stored, the statistics, and convergence on a bandit with a known optimum.
#include <aidrl/sdk/error.hpp>

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "offpolicy/replay_buffer.hpp"
#include "td3_test_support.hpp"

namespace {

using aidrl::nn::Vector;
using aidrl::td3::ExplorationNoise;
using aidrl::td3::ResidualInit;
using aidrl::td3::TrainFreq;
using aidrl::td3::UpdateStats;
using namespace td3_test;

/** The actor's part of the parameters. */
Vector<float> actor_params(Td3Learner &l) {
  const auto s = l.nets().actor_segment();
  return l.params().segment(s.first, s.second - s.first);
}

Vector<float> critic_params(Td3Learner &l) {
  const auto s = l.nets().critic_segment();
  return l.params().segment(s.first, s.second - s.first);
}

double stat(const UpdateStats &s, const char *name) {
  for (std::size_t i = 0; i < UpdateStats::kCount; ++i)
    if (std::string(UpdateStats::kNames[i]) == name) return s.values[i];
  FAIL("no statistic " << name);
  return 0;
}

}  // namespace

TEST_CASE("residual: the action starts at exactly zero, the warm-up explores around it", "[td3][learner]") {
  Td3Config c = small_config();
  c.learning_starts = 1000;  // all of this test is warm-up
  Td3Learner learner(c, setup(true));
  CHECK(learner.residual_init());
  const double obs[2] = {0.7, -0.2};
  double a = 1;
  learner.act(obs, false, &a);
  CHECK(a == 0.0);
  double sum = 0, sq = 0, largest = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    learner.act(obs, true, &a);
    sum += a;
    sq += a * a;
    largest = std::max(largest, std::fabs(a));
    learner.observe(0.0, obs, false, false);
  }
  // Policy (0) plus N(0, 0.1): not SB3's uniform warm-up.
  CHECK(std::fabs(sum / n) < 0.01);
  CHECK(std::sqrt(sq / n) == Approx(0.1).epsilon(0.06));
  CHECK(largest < 0.5);

  c.exploration_noise = ExplorationNoise::kNone;
  Td3Learner quiet(c, setup(true));
  quiet.act(obs, true, &a);
  CHECK(a == 0.0);
}

TEST_CASE("non-residual: SB3's uniform warm-up, then the policy plus noise", "[td3][learner]") {
  Td3Config c = small_config();
  c.exploration_noise = ExplorationNoise::kNone;
  c.learning_starts = 200;
  c.train_freq = TrainFreq::kUpdate;
  Td3Learner learner(c, setup(false));
  CHECK_FALSE(learner.residual_init());
  const double obs[2] = {0.1, 0.4};
  double a = 0, lo = 1, hi = -1, greedy = 0;
  for (int i = 0; i < 200; ++i) {
    learner.act(obs, true, &a);
    lo = std::min(lo, a);
    hi = std::max(hi, a);
    learner.observe(0.0, obs, false, false);
  }
  CHECK(lo < -0.9);
  CHECK(hi > 0.9);
  learner.act(obs, false, &greedy);
  CHECK(greedy != 0.0);  // PyTorch's default init: the output layer is not zero
  learner.act(obs, true, &a);
  CHECK(a == greedy);  // warm-up over, no noise: the deterministic action

  c.residual_init = ResidualInit::kOn;  // forced on without a prior
  Td3Learner forced(c, setup(false));
  CHECK(forced.residual_init());
  forced.act(obs, true, &a);
  CHECK(a == 0.0);
}

TEST_CASE("cadence: update trains as many steps as collected, after learning_starts", "[td3][learner]") {
  Td3Config c = small_config();  // train_freq update, gradient_steps -1, learning_starts 10
  Td3Learner learner(c, setup(true));
  ToyEnv env;
  CHECK(stat(learner.update(), "n_gradient_steps") == 0);  // nothing collected: not an error
  env.run(learner, 8);
  CHECK(stat(learner.update(), "n_gradient_steps") == 0);  // 8 <= learning_starts
  env.run(learner, 15);
  CHECK(learner.gradient_steps_done() == 0);  // not before update()
  UpdateStats s = learner.update();
  CHECK(stat(s, "n_gradient_steps") == 15);  // the 8 of the untrained rollout are not carried over
  CHECK(stat(s, "n_actor_updates") == 7);    // policy_delay 2: steps 2, 4, ..., 14
  CHECK(stat(s, "buffer_size") == 23);
  CHECK(learner.gradient_steps_done() == 15);

  c.gradient_steps = 4;
  Td3Learner fixed(c, setup(true));
  env.run(fixed, 30);
  CHECK(stat(fixed.update(), "n_gradient_steps") == 4);
}

TEST_CASE("cadence: step trains after every transition beyond learning_starts", "[td3][learner]") {
  Td3Config c = small_config();
  c.train_freq = TrainFreq::kStep;
  c.gradient_steps = 1;
  Td3Learner learner(c, setup(true));
  ToyEnv env;
  env.run(learner, 10);
  CHECK(learner.gradient_steps_done() == 0);  // SB3: trains once num_timesteps > learning_starts
  env.run(learner, 1);
  CHECK(learner.gradient_steps_done() == 1);
  env.run(learner, 5);
  CHECK(learner.gradient_steps_done() == 6);
  const UpdateStats s = learner.update();  // reports, trains nothing more
  CHECK(stat(s, "n_gradient_steps") == 6);
  CHECK(learner.gradient_steps_done() == 6);
  CHECK(stat(s, "critic_loss") > 0);
  CHECK(stat(learner.update(), "n_gradient_steps") == 0);
}

TEST_CASE("delayed updates: the actor and the targets move every policy_delay steps", "[td3][learner]") {
  Td3Config c = small_config();
  c.tau = 0.25;
  Td3Learner learner(c, setup(false));
  ToyEnv env;
  env.run(learner, 40);
  const Vector<float> actor0 = actor_params(learner), critic0 = critic_params(learner);
  const Vector<float> target0 = learner.target();
  CHECK(target0 == learner.params());  // the targets start as copies
  learner.gradient_step();
  CHECK(actor_params(learner) == actor0);
  CHECK(critic_params(learner) != critic0);
  CHECK(learner.target() == target0);
  learner.gradient_step();
  CHECK(actor_params(learner) != actor0);
  Vector<float> expected = target0;
  aidrl::offpolicy::polyak_update(expected.data(), learner.params().data(), expected.size(), 0.25f);
  CHECK(learner.target() == expected);
  CHECK(learner.optimizer().groups()[0].step == 1);
  CHECK(learner.optimizer().groups()[1].step == 2);
}

TEST_CASE("critic warm-up: the first steps leave the actor where it is", "[td3][learner]") {
  Td3Config c = small_config();
  c.critic_warmup_steps = 4;
  Td3Learner learner(c, setup(true));
  ToyEnv env;
  env.run(learner, 40);
  const Vector<float> actor0 = actor_params(learner), target0 = learner.target();
  for (int i = 0; i < 4; ++i) learner.gradient_step();
  CHECK(actor_params(learner) == actor0);
  CHECK(learner.target() != target0);  // the critics' targets follow during the warm-up
  CHECK(learner.optimizer().groups()[0].step == 0);
  learner.gradient_step();
  CHECK(actor_params(learner) == actor0);
  learner.gradient_step();
  CHECK(actor_params(learner) != actor0);
  CHECK(learner.optimizer().groups()[0].step == 1);
}

TEST_CASE("time limits: a termination does not bootstrap, a truncation does", "[td3][learner]") {
  Td3Learner learner(small_config(), setup(true));
  const double obs[2] = {0, 0};
  double a = 0;
  learner.act(obs, true, &a);
  learner.observe(1.0, obs, true, false);
  learner.act(obs, true, &a);
  learner.observe(2.0, obs, false, true);
  learner.act(obs, true, &a);
  learner.observe(3.0, obs, true, true);  // both: terminated wins
  aidrl::offpolicy::Batch b;
  b.reserve(2, 1, 64);
  aidrl::nn::Rng rng(5);
  learner.buffer().sample(rng, 64, b);
  int seen[3] = {0, 0, 0};
  for (long j = 0; j < 64; ++j) {
    const int r = static_cast<int>(b.reward[j]);
    REQUIRE((r >= 1 && r <= 3));
    ++seen[r - 1];
    CHECK(b.not_done[j] == (r == 2 ? 1.0f : 0.0f));
  }
  CHECK((seen[0] > 0 && seen[1] > 0 && seen[2] > 0));
}

TEST_CASE("observe needs a begun transition, update drops one left open", "[td3][learner]") {
  Td3Learner learner(small_config(), setup(true));
  const double obs[2] = {0, 0};
  double a = 0;
  try {
    learner.observe(0.0, obs, false, false);
    FAIL("observe without act was accepted");
  } catch (const aidrl::sdk::Error &e) {
    CHECK(e.code() == AIDRL_E_BAD_STATE);
  }
  learner.act(obs, true, &a);
  learner.update();
  CHECK_THROWS_AS(learner.observe(0.0, obs, false, false), aidrl::sdk::Error);
  const double bad[2] = {0.5, NAN};
  learner.act(obs, true, &a);
  CHECK_THROWS_WITH(learner.act(bad, true, &a),
                    "obs[1] = nan is not finite; observations must be finite numbers");
  CHECK_THROWS_WITH(learner.observe(INFINITY, obs, false, false),
                    "reward = inf is not finite; rewards must be finite numbers");
  CHECK(learner.buffer().size() == 0);
  // The refused act left the begun transition as it was: obs (0, 0).
  learner.observe(0.0, obs, false, false);
  aidrl::offpolicy::Batch b;
  b.reserve(2, 1, 1);
  aidrl::nn::Rng rng(1);
  learner.buffer().sample(rng, 1, b);
  CHECK(b.obs(0, 0) == 0.0f);
}

TEST_CASE("setup: the host's sizes need one observation and one action", "[td3][learner]") {
  LearnerSetup s = setup(true);
  s.n_action = 0;
  CHECK_THROWS_WITH(Td3Learner(small_config(), s), "action size 0: a learner needs at least one action");
}

TEST_CASE("learning: on a one-step bandit the actor converges to the optimum a = 0.5 s", "[td3][learning]") {
  // Reward -(a - 0.5 s)^2 and every episode one step (terminated), so
  // Q(s, a) is the reward itself and the best action is 0.5 s.
  Td3Config c;
  c.hidden_sizes = {32, 32};
  c.batch_size = 64;
  c.learning_starts = 100;
  c.train_freq = TrainFreq::kStep;
  c.gradient_steps = 1;
  c.policy_delay = 1;
  c.exploration_std = 0.3;
  LearnerSetup s;
  s.n_obs = 1;
  s.n_action = 1;
  s.seed = 4;
  Td3Learner learner(c, s);
  aidrl::nn::Rng env(9);
  for (int t = 0; t < 3000; ++t) {
    const double obs = env.uniform(-1, 1);
    double a = 0;
    learner.act(&obs, true, &a);
    learner.observe(-(a - 0.5 * obs) * (a - 0.5 * obs), &obs, true, false);
  }
  double worst = 0;
  for (double obs = -0.9; obs <= 0.9; obs += 0.1) {
    double a = 0;
    learner.act(&obs, false, &a);
    worst = std::max(worst, std::fabs(a - 0.5 * obs));
  }
  CHECK(worst < 0.05);
}

TEST_CASE("learning: on a 1-D linear system with absolute cost the actor finds the deadbeat law",
          "[td3][learning]") {
  // x' = x + 0.5 a, reward -|x'| (the tank task's cost), episodes of 10
  // steps ended by truncation (they bootstrap). For |x| <= 0.5 the optimum
  // is a = -2 x (x' = 0 in one step and zero cost afterwards), whatever
  // gamma. (A quadratic cost makes Q so flat near the optimum that the
  // deterministic actor settles 0.2 away from it.)
  Td3Config c;
  c.hidden_sizes = {32, 32};
  c.batch_size = 64;
  c.train_freq = TrainFreq::kStep;
  c.gradient_steps = 1;
  c.gamma = 0.9;
  c.exploration_std = 0.3;
  LearnerSetup s;
  s.n_obs = 1;
  s.n_action = 1;
  s.seed = 6;
  Td3Learner learner(c, s);
  aidrl::nn::Rng env(10);
  double x = 0;
  for (int t = 0; t < 8000; ++t) {
    if (t % 10 == 0) x = env.uniform(-1, 1);
    double a = 0;
    learner.act(&x, true, &a);
    const double next = x + 0.5 * a;
    learner.observe(-std::fabs(next), &next, false, t % 10 == 9);
    x = next;
  }
  double worst = 0;
  for (double obs = -0.4; obs <= 0.4; obs += 0.05) {
    double a = 0;
    learner.act(&obs, false, &a);
    worst = std::max(worst, std::fabs(a + 2 * obs));
  }
  CHECK(worst < 0.03);
}
