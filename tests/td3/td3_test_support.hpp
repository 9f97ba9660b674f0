// What the TD3 tests share: a small learner and a toy environment.
#ifndef AIDRL_TESTS_TD3_SUPPORT_HPP
#define AIDRL_TESTS_TD3_SUPPORT_HPP

#include <cmath>

#include "nn/random.hpp"
#include "td3.hpp"

namespace td3_test {

using aidrl::td3::LearnerSetup;
using aidrl::td3::Td3Config;
using aidrl::td3::Td3Learner;

/** Small networks and batches, so each test takes milliseconds. */
inline Td3Config small_config() {
  Td3Config c;
  c.hidden_sizes = {16, 16};
  c.batch_size = 32;
  c.learning_starts = 10;
  return c;
}

/** Two observations, one action. */
inline LearnerSetup setup(bool residual, uint64_t seed = 1) {
  LearnerSetup s;
  s.n_obs = 2;
  s.n_action = 1;
  s.residual = residual;
  s.seed = seed;
  return s;
}

/** A stable linear system x' = 0.9 x + 0.1 a (2 states), reward -|x|:
 *  act, observe, and return the action. */
struct ToyEnv {
  aidrl::nn::Rng rng{7};
  double x[2] = {0.5, -0.3};
  double step(Td3Learner &learner, bool terminated = false, bool truncated = false) {
    double a = 0, next[2];
    learner.act(x, true, &a);
    next[0] = 0.9 * x[0] + 0.1 * a;
    next[1] = 0.8 * x[1] + 0.1 * rng.uniform(-1, 1);
    learner.observe(-std::fabs(next[0]) - std::fabs(next[1]), next, terminated, truncated);
    x[0] = next[0];
    x[1] = next[1];
    return a;
  }
  void run(Td3Learner &learner, int steps) {
    for (int t = 0; t < steps; ++t) step(learner, false, (t + 1) % 25 == 0);
  }
};

}  // namespace td3_test

#endif  // AIDRL_TESTS_TD3_SUPPORT_HPP
