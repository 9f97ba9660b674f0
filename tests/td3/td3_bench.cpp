// Speed of the TD3 learner, single thread: milliseconds per gradient step
// and environment steps per second at one gradient step per environment
// step (train_freq "step", gradient_steps 1), for the sizes (batch
// 256 with [256, 256] and [64, 64]) and SB3's TD3 default ([400, 300],
// batch 100), with the floor the FLOP count and the measured GEMM rate give.
// Not a test: run it by hand (build-x/tests/td3/td3_bench).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "nn/gemm.hpp"
#include "td3.hpp"

namespace {

using aidrl::nn::Index;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/** FLOPs of one pass of an MLP with these widths over a batch of b. */
double mlp_flops(Index n_in, const std::vector<long> &hidden, Index n_out, Index b) {
  double f = 0;
  Index in = n_in;
  for (const long h : hidden) {
    f += 2.0 * static_cast<double>(in * h * b);
    in = h;
  }
  return f + 2.0 * static_cast<double>(in * n_out * b);
}

/** FLOPs of one gradient step, averaged over the policy delay: the target
 *  actor and twin target critics forward; both critics forward and backward
 *  (dW and dX, about twice the forward); every policy_delay-th step the
 *  actor forward and backward and critic 1 forward and input-backward. */
double step_flops(const std::vector<long> &hidden, Index b, double delay) {
  const double a = mlp_flops(3, hidden, 1, b), c = mlp_flops(4, hidden, 1, b);
  return a + 2 * c + 2 * 3 * c + (3 * a + 2 * c) / delay;
}

/** GFLOP/s of the GEMM kernel on a square product of the hidden width. */
double gemm_rate(Index n, Index b) {
  aidrl::nn::Matrix<float> w = aidrl::nn::Matrix<float>::Random(n, n),
                           x = aidrl::nn::Matrix<float>::Random(n, b), z(n, b);
  int reps = 0;
  const auto t0 = Clock::now();
  while (seconds_since(t0) < 0.3) {
    aidrl::nn::gemm<float>(z, w, x, aidrl::nn::Op::kNormal);
    ++reps;
  }
  return 2.0 * static_cast<double>(n * n * b) * reps / seconds_since(t0) / 1e9;
}

void bench(const std::vector<long> &hidden, long batch) {
  aidrl::td3::Td3Config c;
  c.hidden_sizes = hidden;
  c.batch_size = batch;
  c.train_freq = aidrl::td3::TrainFreq::kStep;
  c.gradient_steps = 1;
  c.learning_starts = 1000;
  aidrl::td3::LearnerSetup s;
  s.n_obs = 3;
  s.n_action = 1;
  s.residual = true;
  s.seed = 1;
  aidrl::td3::Td3Learner learner(c, s);
  double obs[3] = {0.1, -0.2, 0.3}, next[3], a = 0;
  const auto env_step = [&] {
    learner.act(obs, true, &a);
    for (int i = 0; i < 3; ++i) next[i] = 0.95 * obs[i] + 0.05 * a;
    learner.observe(-std::fabs(next[0] - next[2]), next, false, false);
    std::copy(next, next + 3, obs);
  };
  for (int t = 0; t < 1200; ++t) env_step();  // past learning_starts: 200 warm gradient steps
  const int n = 2000;
  auto t0 = Clock::now();
  for (int t = 0; t < n; ++t) learner.gradient_step();
  const double ms = 1e3 * seconds_since(t0) / n;
  t0 = Clock::now();
  for (int t = 0; t < n; ++t) env_step();
  const double rate = n / seconds_since(t0);
  const double gflop = step_flops(hidden, batch, static_cast<double>(c.policy_delay)) / 1e9;
  const double peak = gemm_rate(hidden.front(), batch);
  std::printf(
      "[%ld, %ld] batch %ld: %.3f ms per gradient step, %.0f env steps/s at one gradient step per "
      "env step; %.3f GFLOP per step, %.0f GFLOP/s achieved; GEMM %.0f GFLOP/s, floor %.3f ms "
      "(%.0f steps/s)\n",
      hidden[0], hidden[1], batch, ms, rate, gflop, gflop / (ms / 1e3), peak, 1e3 * gflop / peak,
      peak / gflop);
}

}  // namespace

int main() {
  std::printf("TD3 (twin critics, targets, policy_delay 2), single thread, 3 observations, 1 action\n");
  bench({256, 256}, 256);
  bench({64, 64}, 256);
  bench({400, 300}, 100);
  return 0;
}
