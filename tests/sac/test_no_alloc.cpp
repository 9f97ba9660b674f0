// No heap allocation in the hot paths once sized: a gradient step, and act()
// and observe() (with their gradient step) while the replay buffer's
// storage has room. This executable replaces malloc and realloc (operator
// new and Eigen's aligned_malloc both end there) with counting wrappers
// around glibc's allocator, so it is its own test binary.
#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <cstdlib>

#include "nn/kernel_path.hpp"
#include "sac.hpp"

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

template <class F>
long allocations_in(F &&f) {
  g_allocations = 0;
  g_counting = true;
  f();
  g_counting = false;
  return g_allocations.load();
}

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
  // The guarantee is the kernels': the generic path (Eigen's product, also
  // under AIDRL_KERNEL=generic) puts its packing blocks on the heap above
  // 128 KB. So the widest path the CPU has is used whatever AIDRL_KERNEL says.
  if (!aidrl::nn::use_kernel_path(aidrl::nn::best_kernel_path()) ||
      aidrl::nn::kernel_path() == aidrl::nn::KernelPath::kGeneric) {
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
  // The counter works (through a volatile pointer: new/delete pairs may be elided).
  void *(*volatile alloc)(std::size_t) = std::malloc;
  CHECK(allocations_in([&] { std::free(alloc(16)); }) == 1);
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
