// No heap allocation in the hot paths once the buffers are sized: act(),
// observe() and update() after the first update. The counting malloc
// (tests/support/allocation_counter) makes this its own test binary.
#include <catch2/catch.hpp>
#include <cmath>

#include "ppo.hpp"
#include "support/allocation_counter.hpp"

namespace {

using aidrl_test::allocations_in;

void collect(aidrl::ppo::PpoLearner &learner, aidrl::nn::Rng &env) {
  double obs[3], next[3], action = 0;
  for (int episode = 0; episode < 5; ++episode) {
    for (double &o : obs) o = env.uniform(-1, 1);
    for (int t = 0; t < 200; ++t) {
      learner.act(obs, true, &action);
      for (int i = 0; i < 3; ++i) next[i] = 0.9 * obs[i] + 0.1 * std::tanh(action);
      learner.observe(-std::fabs(obs[2] - next[1]), next, false, t == 199);
      for (int i = 0; i < 3; ++i) obs[i] = next[i];
    }
  }
}

}  // namespace

TEST_CASE("act, observe and update allocate nothing once sized", "[learner][alloc]") {
  aidrl::ppo::LearnerSetup s;
  s.n_obs = 3;
  s.n_action = 1;
  s.seed = 2;
  s.steps_per_update = 1000;
  aidrl::ppo::PpoLearner learner(aidrl::ppo::PpoConfig{}, s);  // the paper's sizes
  aidrl::nn::Rng env(3);
  // The counter sees a malloc, and Eigen's allocation of a matrix.
  CHECK(aidrl_test::allocation_counter_works());
  CHECK(allocations_in([] {
          aidrl::nn::Matrix<float> m(64, 64);
          m.setZero();
          aidrl_test::escape(m.data());
        }) == 1);
  collect(learner, env);
  learner.update();  // sizes the per-update scratch once

  CHECK(allocations_in([&] { collect(learner, env); }) == 0);
  CHECK(allocations_in([&] { learner.update(); }) == 0);
  const double obs[3] = {0.1, 0.2, 0.3};
  double action = 0;
  CHECK(allocations_in([&] { learner.act(obs, false, &action); }) == 0);
}
