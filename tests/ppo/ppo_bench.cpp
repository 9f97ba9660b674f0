/**
 * @file ppo_bench.cpp
 * Speed of the PPO learner at the paper's sizes on one thread: one update
 * (obs 3, action 1, 1000 samples, 16 epochs, minibatches 256/256/256/232,
 * 3 x 128 tanh actor and critic) and one deterministic act().
 *
 * Also prints the GEMM rate of the three products of the hot path and of a
 * forward+backward of both networks alone, so the update time can be read
 * against the arithmetic floor (6.2 GFLOP per update of 128-wide GEMMs).
 * Best-of-N figures are the ones to compare: the other core of the machine
 * may be busy. Every figure is printed once per kernel path this CPU runs
 * (generic, avx2, avx512; kernel_path.hpp), or for one path only.
 * Usage: ppo_bench [updates=20 [generic|avx2|avx512]]
 */
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "actor_critic.hpp"
#include "nn/gemm.hpp"
#include "nn/kernel_path.hpp"
#include "nn/random.hpp"
#include "ppo.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using aidrl::nn::Index;
using aidrl::nn::KernelPath;
using aidrl::nn::Matrix;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Summary {
  double best, median;
};

Summary summarize(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v.front(), v[v.size() / 2]};
}

/** Times f: rounds of reps calls each, per-call seconds. */
template <class F>
Summary time_calls(F &&f, int reps, int rounds) {
  for (int i = 0; i < reps; ++i) f();  // warm-up
  std::vector<double> t;
  for (int r = 0; r < rounds; ++r) {
    const auto t0 = Clock::now();
    for (int i = 0; i < reps; ++i) f();
    t.push_back(seconds_since(t0) / reps);
  }
  return summarize(t);
}

const char *backend() {
#if defined(AIDRL_NN_EIGEN_GEMM) && defined(EIGEN_USE_BLAS)
  return "Eigen over BLAS (EIGEN_USE_BLAS)";
#elif defined(AIDRL_NN_EIGEN_GEMM)
  return "Eigen's own GEMM";
#else
  return aidrl::nn::gemm_uses_kernel<float>(128) ? "register-blocked kernel"
                                                 : "Eigen's own GEMM (baseline x86-64)";
#endif
}

void bench_gemm() {
  using aidrl::nn::Op;
  const Index m = 128, k = 128, n = 256;
  Matrix<float> w = Matrix<float>::Random(m, k), x = Matrix<float>::Random(k, n);
  Matrix<float> dz = Matrix<float>::Random(m, n), z(m, n), dw(m, k), wt(k, m);
  const double flop = 2.0 * m * k * n;
  const auto report = [&](const char *what, Summary s) {
    std::printf("  %-34s best %6.1f GFLOP/s  median %6.1f GFLOP/s\n", what, flop / s.best * 1e-9,
                flop / s.median * 1e-9);
  };
  report("Z = W X        (128x128 * 128x256)",
         time_calls([&] { aidrl::nn::gemm<float>(z, w, x, Op::kNormal); }, 200, 15));
  report("dW = dZ X^T    (128x256 * 256x128)",
         time_calls([&] { aidrl::nn::gemm<float>(dw, dz, x, Op::kTransposed); }, 200, 15));
  report("dX = W^T dZ    (transpose + GEMM)", time_calls(
                                                  [&] {
                                                    aidrl::nn::transpose_into<float>(wt, w);
                                                    aidrl::nn::gemm<float>(z, wt, dz, Op::kNormal);
                                                  },
                                                  200, 15));
}

/** Forward + backward of actor and critic over the 64 minibatches of one
 *  update, nothing else: the arithmetic core of an update. */
void bench_networks() {
  using namespace aidrl::ppo;
  ActorCriticSpec spec;
  spec.n_obs = 3;
  spec.n_action = 1;
  ActorCritic<float> net(spec, 256);
  aidrl::nn::Rng rng(1);
  net.initialize(rng, ActorCriticInit{});
  Matrix<float> obs = Matrix<float>::Random(3, 256), d_out = Matrix<float>::Random(1, 256);
  const auto pass = [&] {
    for (int epoch = 0; epoch < 16; ++epoch)
      for (const Index b : {256, 256, 256, 232}) {
        const float *p = net.params().data();
        net.actor().forward(p, obs.leftCols(b));
        net.critic().forward(p, obs.leftCols(b));
        net.critic().backward(p, d_out.leftCols(b), net.grads().data());
        net.actor().backward(p, d_out.leftCols(b), net.grads().data());
      }
  };
  const Summary s = time_calls(pass, 1, 15);
  // 2 networks x (2 forward + 4 backward) GEMMs of 2*128*128 flop per sample.
  const double flop = 16.0 * 1000 * 2 * 6 * 2 * 128 * 128;
  std::printf(
      "  networks only, 64 minibatches    best %6.2f ms  median %6.2f ms  (%.0f GFLOP/s "
      "on the 128-wide GEMMs)\n",
      s.best * 1e3, s.median * 1e3, flop / s.best * 1e-9);
}

/** Collects one rollout of 5 episodes x 200 steps on a 1-D toy task. */
void collect(aidrl::ppo::PpoLearner &learner, aidrl::nn::Rng &env) {
  double obs[3], next[3], action[1];
  for (int episode = 0; episode < 5; ++episode) {
    for (double &o : obs) o = env.uniform(-1, 1);
    for (int t = 0; t < 200; ++t) {
      learner.act(obs, true, action);
      for (int i = 0; i < 3; ++i) next[i] = 0.9 * obs[i] + 0.1 * std::tanh(action[0]);
      learner.observe(-std::fabs(obs[2] - next[1]), next, false, t == 199);
      std::copy(next, next + 3, obs);
    }
  }
}

/** The paper's update, timed over `updates` updates after two warm-ups;
 *  returns the learner for the act() timings. */
std::unique_ptr<aidrl::ppo::PpoLearner> bench_update(int updates) {
  aidrl::ppo::PpoConfig config;  // the paper's hyperparameters
  aidrl::ppo::LearnerSetup setup;
  setup.n_obs = 3;
  setup.n_action = 1;
  setup.residual = true;
  setup.seed = 7;
  setup.steps_per_update = 1000;
  auto learner = std::make_unique<aidrl::ppo::PpoLearner>(config, setup);
  aidrl::nn::Rng env(11);
  std::vector<double> wall, internal;
  for (int u = 0; u < updates + 2; ++u) {
    collect(*learner, env);
    const auto t0 = Clock::now();
    const aidrl::ppo::UpdateStats s = learner->update();
    const double ms = seconds_since(t0) * 1e3;
    if (u >= 2) {  // two warm-up updates
      wall.push_back(ms);
      internal.push_back(s.values[9]);
    }
  }
  const Summary w = summarize(wall);
  std::printf(
      "PPO update (obs 3, action 1, 1000 samples, 16 epochs, minibatches 256/256/256/232, "
      "3x128 tanh):\n");
  std::printf("  %d updates: best %.2f ms  median %.2f ms  (update_ms stat: best %.2f ms)\n", updates, w.best,
              w.median, summarize(internal).best);
  return learner;
}

void bench_act(aidrl::ppo::PpoLearner &learner) {
  const double obs[3] = {0.1, -0.4, 0.7};
  double action[1];
  const Summary a = time_calls([&] { learner.act(obs, false, action); }, 20000, 15);
  std::printf("deterministic act(): best %.3f us  median %.3f us\n", a.best * 1e6, a.median * 1e6);
  const Summary e = time_calls(
      [&] {
        learner.act(obs, true, action);
        learner.observe(0.0, obs, false, false);
      },
      1000, 15);
  std::printf("exploring act() + observe(): best %.3f us  median %.3f us\n", e.best * 1e6, e.median * 1e6);
}

/** The kernel paths to time: every one this CPU runs, widest last; a build
 *  that always uses Eigen (AIDRL_NN_EIGEN_GEMM) has only its own. */
std::vector<KernelPath> paths_to_time(const char *only) {
#ifdef AIDRL_NN_EIGEN_GEMM
  (void)only;
  return {aidrl::nn::kernel_path()};
#else
  std::vector<KernelPath> out;
  for (const KernelPath p : aidrl::nn::kKernelPaths)
    if (aidrl::nn::cpu_supports(p) &&
        (only == nullptr || std::string(only) == aidrl::nn::kernel_path_name(p)))
      out.push_back(p);
  return out;
#endif
}

}  // namespace

int main(int argc, char **argv) {
  const int updates = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20;
  std::printf("ppo_bench: one thread; kernel path chosen at start: %s\n",
              aidrl::nn::kernel_path_reason().c_str());
#ifdef EIGEN_USE_BLAS
  // OpenBLAS starts its own threads unless told otherwise.
  const char *threads = std::getenv("OPENBLAS_NUM_THREADS");
  std::printf("  OPENBLAS_NUM_THREADS=%s%s\n", threads ? threads : "(unset)",
              threads && std::string(threads) == "1" ? "" : "  (set it to 1 for a one-thread figure)");
#endif
  const KernelPath chosen = aidrl::nn::kernel_path();
  const std::vector<KernelPath> paths = paths_to_time(argc > 2 ? argv[2] : nullptr);
  if (paths.empty()) {
    std::fprintf(stderr, "ppo_bench: '%s' is not a kernel path this CPU runs (generic, avx2 or avx512)\n",
                 argv[2]);
    return 2;
  }
  for (const KernelPath path : paths) {
    aidrl::nn::use_kernel_path(path);
    std::printf("\n== kernel path %s, GEMM backend: %s\n", aidrl::nn::kernel_path_name(path), backend());
    std::printf("GEMMs of the hot path (float):\n");
    bench_gemm();
    bench_networks();
    const auto learner = bench_update(updates);
    if (path == chosen) bench_act(*learner);
  }
  aidrl::nn::use_kernel_path(chosen);
  return 0;
}
