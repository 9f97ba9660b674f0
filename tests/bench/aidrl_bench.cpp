// Benchmarks of the whole toolkit, printed as figures (no pass/fail):
//   - env steps per second of training (Algorithm 1 with PPO updates), with
//     and without the evaluations of the schedule;
//   - latency of one control step (prior + policy mean) as a caller-owned
//     loop would call it, and of one plant step.
//   - the C export's step (aidrl export --format c) compiled for baseline
//     x86-64 and for this CPU, with its stack and flash (export_bench.cpp);
//   - one plant step of the double tank through the fmu plugin (the test
//     FMUs: FMI 2.0 co-simulation and model exchange, FMI 3.0 co-simulation)
//     against the native plugin (fmu_bench.cpp);
//   - the off-policy learners (SAC, TD3): env steps per second at one
//     gradient step per env step, the gradient step, and its floor
//     (offpolicy_bench.cpp).
// Usage: aidrl_bench [--quick] [--manifest FILE] [--offpolicy-only]
// Run single-threaded work on an otherwise idle machine; figures are the
// best of several repetitions, since a busy second core disturbs them.
#include <aidrl/core/session.hpp>
#include <aidrl/core/trainer.hpp>

#include "export_bench.hpp"
#include "fmu_bench.hpp"
#include "nn/kernel_path.hpp"
#include "offpolicy_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#ifndef AIDRL_TEST_FMU_DIR
#define AIDRL_TEST_FMU_DIR "test_fmus"
#endif
#ifndef AIDRL_SOURCE_DIR
#define AIDRL_SOURCE_DIR "."
#endif

using clock_type = std::chrono::steady_clock;

static double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

// The PPO figures: training throughput, one control step, one plant step.
static void run_ppo_benchmarks(const std::string &manifest_path, bool quick) {
  const long long train_steps = quick ? 2000 : 20000;
  const int repeats = quick ? 1 : 3;
  std::printf("aidrl benchmark (%s), manifest %s\n",
              quick ? "quick smoke run, figures not meaningful" : "full", manifest_path.c_str());
  // The plugins choose their path the same way from the same CPU and
  // environment (AIDRL_KERNEL); tests/ppo/ppo_bench times every path.
  std::printf("GEMM kernel path %s\n", aidrl::nn::kernel_path_reason().c_str());

  // Training: the trainer as `aidrl train` runs it, without a run folder.
  double best_total = 0, best_train = 0, update_ms = 0;
  for (int rep = 0; rep < repeats; ++rep) {
    aidrl::Manifest m = aidrl::Manifest::load(manifest_path);
    m.set_override("training", "total_steps", std::to_string(train_steps));
    m.set_override("training", "eval_every", "5000");
    aidrl::Session session(std::move(m));
    aidrl::Trainer trainer(session, "");
    const auto t0 = clock_type::now();
    const aidrl::TrainOutcome out = trainer.run();
    const double wall = seconds_since(t0);
    const double steps = static_cast<double>(out.progress.steps);
    best_total = std::max(best_total, steps / wall);
    best_train = std::max(best_train, steps / out.progress.train_seconds);
  }
  std::printf("training, env steps per second incl. evaluations every 5000 steps: %.0f\n", best_total);
  std::printf("training, env steps per second excl. evaluations (rollouts + updates): %.0f\n", best_train);
  (void)update_ms;

  // One control step of a caller-owned loop: prior + policy mean.
  aidrl::Session session(aidrl::Manifest::load(manifest_path));
  aidrl::ClosedLoop &loop = session.loop();
  loop.reset_control();
  const int n = quick ? 2000 : 200000;
  std::vector<double> x{3.0, 4.0}, y{4.0}, r{5.0}, u(1);
  double best_control = 1e9;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = clock_type::now();
    for (int i = 0; i < n; ++i) {
      x[1] = 4.0 + 1e-6 * (i % 100);
      y[0] = x[1];
      loop.control_at(x.data(), y.data(), r.data(), u.data());
    }
    best_control = std::min(best_control, seconds_since(t0) / n * 1e6);
  }
  std::printf("control step (prior + policy mean, through the C++ core): %.3f us\n", best_control);

  // One plant step.
  aidrl::Plant &plant = session.plant();
  std::vector<double> x0{1.0, 1.0}, xs(2), ys(1), ua(1), uin{2.2};
  plant.reset(1, x0.data(), xs.data(), ys.data());
  double best_plant = 1e9;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = clock_type::now();
    for (int i = 0; i < n; ++i) plant.step(uin.data(), xs.data(), ys.data(), ua.data());
    best_plant = std::min(best_plant, seconds_since(t0) / n * 1e6);
  }
  std::printf("plant step (double_tank, RK4 with 10 substeps): %.3f us\n", best_plant);
}

int main(int argc, char **argv) {
  bool quick = false, offpolicy_only = false;
  std::string manifest_path = std::string(AIDRL_SOURCE_DIR) + "/examples/residual_ppo.toml";
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    if (std::strcmp(argv[i], "--offpolicy-only") == 0) offpolicy_only = true;
    if (std::strcmp(argv[i], "--manifest") == 0 && i + 1 < argc) manifest_path = argv[++i];
  }
  try {
    if (!offpolicy_only) run_ppo_benchmarks(manifest_path, quick);
    if (!offpolicy_only) aidrl_bench::run_export_benchmark(manifest_path, quick);
    if (!offpolicy_only) aidrl_bench::run_fmu_benchmark(AIDRL_TEST_FMU_DIR, quick);
    aidrl_bench::run_offpolicy_benchmarks(AIDRL_SOURCE_DIR, quick);
  } catch (const std::exception &e) {
    std::fprintf(stderr, "aidrl_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
