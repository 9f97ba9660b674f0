// No heap allocation in the hot paths once the learner is built: act(),
// update() (its gradient steps), a gradient step on its own, and observe()
// once the replay buffer has reached its capacity. The counting malloc
// (tests/support/allocation_counter) makes this its own test binary.
#include <catch2/catch.hpp>
#include <cmath>

#include "support/allocation_counter.hpp"
#include "support/widest_kernel_path.hpp"
#include "td3.hpp"

namespace {

using aidrl_test::allocations_in;

void collect(aidrl::td3::Td3Learner &learner, aidrl::nn::Rng &env, int steps) {
  double obs[3], next[3], action = 0;
  for (double &o : obs) o = env.uniform(-1, 1);
  for (int t = 0; t < steps; ++t) {
    learner.act(obs, true, &action);
    for (int i = 0; i < 3; ++i) next[i] = 0.9 * obs[i] + 0.1 * std::tanh(action);
    learner.observe(-std::fabs(obs[2] - next[1]), next, false, (t + 1) % 200 == 0);
    for (int i = 0; i < 3; ++i) obs[i] = next[i];
  }
}

}  // namespace

TEST_CASE("act, observe, update and the gradient step allocate nothing", "[td3][alloc]") {
  // The benchmark's sizes. SB3's default [400, 300] is not a multiple of the
  // GEMM kernel's 16 rows, so libs/nn hands those products to Eigen's GEMM,
  // which puts its packing blocks on the heap above 128 KB (about 8
  // allocations per step; docs/td3.md, "Performance").
  if (!aidrl_test::use_widest_kernel_path()) {
    WARN("this CPU has only the generic kernel path, which allocates in Eigen's GEMM: not checked");
    return;
  }
  aidrl::td3::Td3Config c;
  c.hidden_sizes = {256, 256};
  c.batch_size = 256;
  c.buffer_size = 300;  // small, so the buffer is full (no more growth) within the test
  aidrl::td3::LearnerSetup s;
  s.n_obs = 3;
  s.n_action = 1;
  s.residual = true;
  s.seed = 2;
  aidrl::td3::Td3Learner learner(c, s);
  aidrl::nn::Rng env(3);
  // The counter sees a malloc.
  CHECK(aidrl_test::allocation_counter_works());
  collect(learner, env, 300);  // fills the buffer

  CHECK(allocations_in([&] { collect(learner, env, 200); }) == 0);
  CHECK(allocations_in([&] { learner.update(); }) == 0);
  CHECK(allocations_in([&] { learner.gradient_step(); }) == 0);
  const double obs[3] = {0.1, 0.2, 0.3};
  double action = 0;
  CHECK(allocations_in([&] { learner.act(obs, false, &action); }) == 0);

  c.train_freq = aidrl::td3::TrainFreq::kStep;  // gradient steps inside observe()
  c.gradient_steps = 1;
  aidrl::td3::Td3Learner stepping(c, s);
  collect(stepping, env, 300);
  CHECK(allocations_in([&] { collect(stepping, env, 50); }) == 0);
  CHECK(stepping.gradient_steps_done() > 240);
}
