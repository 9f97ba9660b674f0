// No heap allocation in the hot paths once the buffers are sized: act(),
// observe() and update() after the first update. This executable replaces
// malloc and realloc (every allocation of this process ends there:
// operator new and Eigen's aligned_malloc both call malloc) with counting
// wrappers around glibc's allocator, so it is its own test binary.
#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <cstdlib>

#include "ppo.hpp"

extern "C" void *__libc_malloc(std::size_t);
extern "C" void *__libc_realloc(void *, std::size_t);

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

extern "C" void *malloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_malloc(n);
}

extern "C" void *realloc(void *p, std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_realloc(p, n);
}

namespace {

/** Allocations made by f. */
template <class F>
long allocations_in(F &&f) {
  g_allocations = 0;
  g_counting = true;
  f();
  g_counting = false;
  return g_allocations.load();
}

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
  // The counter works (through a volatile pointer: new/delete pairs may be elided).
  void *(*volatile alloc)(std::size_t) = std::malloc;
  CHECK(allocations_in([&] { std::free(alloc(16)); }) == 1);
  CHECK(allocations_in([] {
          aidrl::nn::Matrix<float> m(64, 64);
          m.setZero();
        }) == 1);
  collect(learner, env);
  learner.update();  // sizes the per-update scratch once

  CHECK(allocations_in([&] { collect(learner, env); }) == 0);
  CHECK(allocations_in([&] { learner.update(); }) == 0);
  const double obs[3] = {0.1, 0.2, 0.3};
  double action = 0;
  CHECK(allocations_in([&] { learner.act(obs, false, &action); }) == 0);
}
