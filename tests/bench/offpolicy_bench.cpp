// Env steps per second are measured through the host, as `aidrl train`
// runs them (rollouts, the learner's act/observe and its gradient steps;
// evaluations excluded). The time of one gradient step is the difference
// between a run that trains and one that only collects (learning_starts
// beyond the run), over the number of gradient steps. The floor is the
// FLOP count of one gradient step over the best GEMM rate measured on the
// network's widest layer, i.e. what a perfect kernel would reach.
#include "offpolicy_bench.hpp"

#include <aidrl/core/session.hpp>
#include <aidrl/core/trainer.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "nn/gemm.hpp"

namespace aidrl_bench {
namespace {

using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

/** Multiply-adds per sample of one forward pass of an MLP. */
double macs_per_sample(int n_in, const std::vector<int> &hidden, int n_out) {
  double macs = 0;
  int in = n_in;
  for (const int h : hidden) {
    macs += double(in) * h;
    in = h;
  }
  return macs + double(in) * n_out;
}

/** Multiply-adds per sample of the layers after the first (where a backward
 *  pass forms the input gradient of a hidden layer). */
double macs_past_first(int n_in, const std::vector<int> &hidden, int n_out) {
  return macs_per_sample(n_in, hidden, n_out) - double(n_in) * (hidden.empty() ? n_out : hidden.front());
}

/** FLOPs of one gradient step at batch b, counted pass by pass: a forward
 *  pass and each backward product (parameter gradient, input gradient) of a
 *  layer cost 2 * in * out * b. n_obs observations, one action. */
double gradient_step_flops(const std::string &learner, const std::vector<int> &hidden, int n_obs, int b) {
  const double actor_f = macs_per_sample(n_obs, hidden, learner == "sac" ? 2 : 1);
  const double actor_h = macs_past_first(n_obs, hidden, learner == "sac" ? 2 : 1);
  const double critic_f = macs_per_sample(n_obs + 1, hidden, 1);
  const double critic_h = macs_past_first(n_obs + 1, hidden, 1);
  double macs = 0;
  if (learner == "sac") {
    // Target: actor at s', 2 target critics. Critics: 2 forward, 2 backward
    // (parameters, hidden inputs). Actor: forward, 2 critics forward and
    // backward to the action (every layer's input gradient), actor backward.
    macs = actor_f + 2 * critic_f + 2 * critic_f + 2 * (critic_f + critic_h) + actor_f + 2 * critic_f +
           2 * critic_f + (actor_f + actor_h);
  } else {
    // Target: target actor at s', 2 target critics. Critics: 2 forward, 2
    // backward. Every second step (policy_delay 2) the actor: forward, one
    // critic forward and backward to the action, actor backward.
    macs = actor_f + 2 * critic_f + 2 * critic_f + 2 * (critic_f + critic_h) +
           0.5 * (actor_f + critic_f + critic_f + actor_f + actor_h);
  }
  return 2 * macs * b;
}

/** Best GFLOP/s of the widest layer's forward product (w x w weights times
 *  w x b activations) on this machine, with the kernel the networks use. */
double measured_gemm_gflops(int w, int b, bool quick) {
  aidrl::nn::Matrix<float> a = aidrl::nn::Matrix<float>::Random(w, w);
  aidrl::nn::Matrix<float> x = aidrl::nn::Matrix<float>::Random(w, b), c(w, b);
  const int reps = quick ? 20 : 400;
  double best = 1e9;
  for (int trial = 0; trial < 5; ++trial) {
    const auto t0 = clock_type::now();
    for (int i = 0; i < reps; ++i) aidrl::nn::gemm<float>(c, a, x, aidrl::nn::Op::kNormal);
    best = std::min(best, seconds_since(t0) / reps);
  }
  return 2.0 * w * w * b / best / 1e9;
}

struct TrainRate {
  double steps_per_s = 0;  ///< env steps / (rollout + learner) seconds
  double train_s = 0;      ///< those seconds
  double steps = 0;        ///< env steps
  int n_obs = 0;           ///< observation size (the plant's states and set points)
};

/** Trains `steps` steps with the learner's example manifest; with
 *  collect_only, learning_starts lies beyond the run (no gradient step). */
TrainRate train_rate(const std::string &dir, const std::string &learner, const std::string &hidden,
                     long steps, bool collect_only) {
  aidrl::Manifest m = aidrl::Manifest::load(dir + "/examples/residual_" + learner + ".toml");
  m.set_override("training", "total_steps", std::to_string(steps));
  m.set_override("training", "eval_every", "0");
  m.set_override("training", "episodes_per_update", "1");
  m.set_override("learner", "hidden_sizes", hidden);
  m.set_override("learner", "batch_size", "256");
  m.set_override("learner", "train_freq", "\"step\"");
  m.set_override("learner", "gradient_steps", "1");
  m.set_override("learner", "learning_starts", collect_only ? std::to_string(steps + 1) : "200");
  aidrl::Session session(std::move(m));
  aidrl::Trainer trainer(session, "");
  const aidrl::TrainOutcome out = trainer.run();
  TrainRate r;
  r.steps = double(out.progress.steps);
  r.train_s = out.progress.train_seconds;
  r.steps_per_s = r.steps / r.train_s;
  const aidrl::PlantInfo &info = session.plant().info();
  r.n_obs = int(info.n_state + info.n_output);  // the examples have no integrated error
  return r;
}

void bench_one(const std::string &dir, const std::string &learner, const std::vector<int> &hidden,
               const std::string &hidden_text, bool quick) {
  const long steps = quick ? 300 : 3000;
  TrainRate train{}, collect{};
  for (int rep = 0; rep < (quick ? 1 : 2); ++rep) {
    const TrainRate t = train_rate(dir, learner, hidden_text, steps, false);
    if (t.steps_per_s > train.steps_per_s) train = t;
  }
  collect = train_rate(dir, learner, hidden_text, steps, true);
  const double gradient_steps = train.steps - 200;  // learning starts at 200
  const double step_ms = std::max(0.0, train.train_s - collect.train_s) / gradient_steps * 1e3;
  const double gflop = gradient_step_flops(learner, hidden, train.n_obs, 256) / 1e9;
  const double rate = measured_gemm_gflops(hidden.front(), 256, quick);
  const double floor_ms = gflop / rate * 1e3;
  std::printf(
      "%s %-8s env steps/s at 1 gradient step per env step: %7.0f   gradient step %.3f ms   "
      "floor %.3f ms (%.3f GFLOP at %.0f GFLOP/s) = %.0f steps/s\n",
      learner.c_str(), hidden_text.c_str(), train.steps_per_s, step_ms, floor_ms, gflop, rate,
      1e3 / floor_ms);
}

}  // namespace

void run_offpolicy_benchmarks(const std::string &source_dir, bool quick) {
  std::printf("off-policy learners (batch 256, one thread; floor = FLOPs / measured GEMM rate):\n");
  for (const char *learner : {"sac", "td3"}) {
    bench_one(source_dir, learner, {256, 256}, "[256, 256]", quick);
    bench_one(source_dir, learner, {64, 64}, "[64, 64]", quick);
  }
}

}  // namespace aidrl_bench
