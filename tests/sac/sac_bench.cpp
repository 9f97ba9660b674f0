/**
 * @file sac_bench.cpp
 * Speed of the SAC learner on one thread at one gradient step per env step
 * (SB3's train_freq 1, gradient_steps 1), batch 256, obs 3, action 1 (the
 * double tank), for actor and critics of [256, 256] and [64, 64]: the time
 * of one gradient step, env steps per second (act + observe, which runs the
 * gradient step, + a trivial plant), and the arithmetic floor: the FLOPs of
 * one gradient step (every GEMM of the passes it makes) at the GEMM rate
 * measured here on a 256 x 256 x 256 product. Best-of-N figures are the ones
 * to compare: the other core may be busy. Usage: sac_bench [steps=300] [only=256|64]
 */
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "nn/gemm.hpp"
#include "sac.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using aidrl::nn::Index;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/** Best and median per-call seconds of f over rounds of reps calls. */
template <class F>
std::pair<double, double> time_calls(F &&f, int reps, int rounds) {
  std::vector<double> t;
  for (int r = 0; r < rounds; ++r) {
    const auto t0 = Clock::now();
    for (int i = 0; i < reps; ++i) f();
    t.push_back(seconds_since(t0) / reps);
  }
  std::sort(t.begin(), t.end());
  return {t.front(), t[t.size() / 2]};
}

/** FLOPs of the GEMMs of one gradient step (sac_core.cpp's passes). */
double step_flop(const std::vector<Index> &hidden, Index n_obs, Index n_act, Index batch) {
  // Per network: sum over layers of 2 out in B, and the same without the first layer.
  const auto passes = [&](Index n_in, Index n_out, bool skip_first) {
    double f = 0;
    Index in = n_in;
    std::vector<Index> outs = hidden;
    outs.push_back(n_out);
    for (std::size_t l = 0; l < outs.size(); ++l) {
      if (!(skip_first && l == 0)) f += 2.0 * static_cast<double>(outs[l] * in * batch);
      in = outs[l];
    }
    return f;
  };
  const double actor = passes(n_obs, 2 * n_act, false), actor_in = passes(n_obs, 2 * n_act, true);
  const double critic = passes(n_obs + n_act, 1, false), critic_in = passes(n_obs + n_act, 1, true);
  // Actor: forward at s and s', backward params + input below the first layer.
  // Each critic: target forward, forward + params + input (no first), forward at a~ + input (all).
  return 3 * actor + actor_in + 2 * (5 * critic + critic_in);
}

double gemm_rate() {
  const Index n = 256;
  aidrl::nn::Matrix<float> a = aidrl::nn::Matrix<float>::Random(n, n), b = a, c(n, n);
  const auto t = time_calls([&] { aidrl::nn::gemm<float>(c, a, b, aidrl::nn::Op::kNormal); }, 200, 15);
  return 2.0 * n * n * n / t.first;
}

void bench(const std::vector<long> &hidden, int steps, double rate) {
  aidrl::sac::SacConfig c;
  c.hidden_sizes = hidden;
  aidrl::sac::LearnerSetup s;
  s.n_obs = 3;
  s.n_action = 1;
  s.residual = true;
  s.seed = 1;
  aidrl::sac::SacLearner learner(c, s);
  double obs[3] = {0.1, -0.3, 0.4}, next[3], action = 0;
  int t = 0;
  const auto env_step = [&] {
    learner.act(obs, true, &action);
    next[0] = 0.95 * obs[0] + 0.05 * action;
    next[1] = 0.95 * obs[1] + 0.05 * obs[0];
    next[2] = obs[2];
    learner.observe(-std::fabs(next[1] - obs[2]), next, false, ++t % 200 == 0);
    std::copy(next, next + 3, obs);
  };
  for (int i = 0; i < 200; ++i) env_step();  // past learning_starts, warm caches
  const auto g = time_calls([&] { learner.gradient_step(); }, steps / 5, 5);
  const auto e = time_calls(env_step, steps / 5, 5);
  std::vector<Index> h(hidden.begin(), hidden.end());
  const double flop = step_flop(h, 3, 1, c.batch_size);
  std::printf(
      "hidden [%ld, %ld], batch %ld: gradient step best %.3f ms (median %.3f ms); env steps/s best "
      "%.0f (median %.0f)\n",
      hidden[0], hidden[1], c.batch_size, g.first * 1e3, g.second * 1e3, 1.0 / e.first, 1.0 / e.second);
  std::printf(
      "  floor: %.3f GFLOP per gradient step at %.0f GFLOP/s = %.3f ms (%.0f steps/s); best step at "
      "%.0f GFLOP/s, %.2fx the floor\n",
      flop * 1e-9, rate * 1e-9, flop / rate * 1e3, rate / flop, flop / g.first * 1e-9,
      g.first / (flop / rate));
}

}  // namespace

int main(int argc, char **argv) {
  const int steps = argc > 1 ? std::max(10, std::atoi(argv[1])) : 300;
  const double rate = gemm_rate();
  std::printf("SAC, one thread, one gradient step per env step; GEMM 256x256x256 %.0f GFLOP/s (kernel %s)\n",
              rate * 1e-9, aidrl::nn::gemm_uses_kernel<float>(256) ? "on" : "off: Eigen");
  const int only = argc > 2 ? std::atoi(argv[2]) : 0;  // 256 or 64: that size alone (profiling)
  if (only != 64) bench({256, 256}, steps, rate);
  if (only != 256) bench({64, 64}, steps * 4, rate);
  return 0;
}
