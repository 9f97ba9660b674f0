// No heap allocation in the hot paths once sized: a gradient step, and act()
// and observe() (with their gradient step) while the replay buffer's storage
// has room. The counting malloc (tests/support/allocation_counter) makes this
// its own test binary.
#include <catch2/catch.hpp>
#include <cmath>

#include "sac.hpp"
#include "support/allocation_counter.hpp"
#include "support/widest_kernel_path.hpp"

namespace {

using aidrl_test::allocations_in;

void run(aidrl::sac::SacLearner &learner, double *obs, int steps) {
  double next[3], action = 0;
  for (int t = 0; t < steps; ++t) {
    learner.act(obs, true, &action);
    for (int i = 0; i < 3; ++i) next[i] = 0.9 * obs[i] + 0.1 * action;
    learner.observe(-std::fabs(obs[2] - next[0]), next, false, (t + 1) % 200 == 0);
    for (int i = 0; i < 3; ++i) obs[i] = next[i];
  }
}

}  // namespace

TEST_CASE("gradient steps, act, observe and update allocate nothing once sized", "[sac][alloc]") {
  if (!aidrl_test::use_widest_kernel_path()) {
    WARN("this CPU has only the generic kernel path, which allocates in Eigen's GEMM: not checked");
    return;
  }
  aidrl::sac::LearnerSetup s;
  s.n_obs = 3;
  s.n_action = 1;
  s.residual = true;
  s.seed = 2;
  aidrl::sac::SacConfig c;  // SB3's sizes: [256, 256], batch 256
  aidrl::sac::SacLearner learner(c, s);
  // The counter sees a malloc.
  CHECK(aidrl_test::allocation_counter_works());
  double obs[3] = {0.1, -0.2, 0.3};
  run(learner, obs, 120);  // past learning_starts; the buffer reserved 4096 slots
  REQUIRE(learner.gradient_steps() == 20);
  CHECK(allocations_in([&] { learner.gradient_step(); }) == 0);
  CHECK(allocations_in([&] { run(learner, obs, 30); }) == 0);
  CHECK(learner.gradient_steps() == 51);
  CHECK(allocations_in([&] { learner.update(); }) == 0);
  double action = 0;
  CHECK(allocations_in([&] { learner.act(obs, false, &action); }) == 0);
}
