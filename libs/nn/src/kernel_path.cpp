// The choice of kernel path: the CPU's features, AIDRL_KERNEL, and the
// switch the tests and the benchmark use.
#include "nn/kernel_path.hpp"

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "kernel_dispatch.hpp"

namespace aidrl::nn {
namespace {

struct Choice {
  KernelPath path = KernelPath::kGeneric;
  std::string reason;
  bool refused = false;
};

/** The path AIDRL_KERNEL asks for, if it names one. */
bool parse_path(const char *text, KernelPath &out) {
  for (const KernelPath p : kKernelPaths)
    if (std::strcmp(text, kernel_path_name(p)) == 0) {
      out = p;
      return true;
    }
  return false;
}

Choice choose_from_environment() {
  Choice c;
  const KernelPath best = best_kernel_path();
  const char *env = std::getenv("AIDRL_KERNEL");
  const std::string best_name = kernel_path_name(best);
  if (env == nullptr || *env == '\0' || std::strcmp(env, "auto") == 0) {
    c.path = best;
    c.reason = best_name + ": the widest path this CPU supports";
    return c;
  }
  KernelPath asked{};
  if (!parse_path(env, asked)) {
    c.path = best;
    c.refused = true;
    c.reason =
        best_name + ": AIDRL_KERNEL=" + env +
        " is not a kernel path (use avx512, avx2, generic or auto), so the widest this CPU supports is used";
  } else if (!cpu_supports(asked)) {
    c.path = best;
    c.refused = true;
    c.reason = best_name + ": AIDRL_KERNEL=" + env +
               " asks for a path this CPU lacks, so the widest it supports is used";
  } else {
    c.path = asked;
    c.reason = best_name == env
                   ? best_name + ": AIDRL_KERNEL=" + env
                   : std::string(env) + ": forced by AIDRL_KERNEL (this CPU supports " + best_name + ")";
  }
  return c;
}

std::mutex choice_mutex;
Choice &choice() {
  static Choice c = choose_from_environment();
  return c;
}

std::atomic<const kernels::KernelTable *> active{nullptr};
std::once_flag initialised;

const kernels::KernelTable *table_of(KernelPath path) {
  switch (path) {
    case KernelPath::kAvx512: return &kernels::avx512_table();
    case KernelPath::kAvx2: return &kernels::avx2_table();
    case KernelPath::kGeneric: break;
  }
  return nullptr;
}

}  // namespace

const char *kernel_path_name(KernelPath path) {
  switch (path) {
    case KernelPath::kAvx512: return "avx512";
    case KernelPath::kAvx2: return "avx2";
    case KernelPath::kGeneric: break;
  }
  return "generic";
}

bool cpu_supports(KernelPath path) {
  // __builtin_cpu_supports also checks that the OS saves the wide registers
  // (XGETBV), which is what valgrind, for one, does not do for AVX-512.
  switch (path) {
    case KernelPath::kAvx512: return __builtin_cpu_supports("avx512f");
    case KernelPath::kAvx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case KernelPath::kGeneric: break;
  }
  return true;
}

KernelPath best_kernel_path() {
  if (cpu_supports(KernelPath::kAvx512)) return KernelPath::kAvx512;
  if (cpu_supports(KernelPath::kAvx2)) return KernelPath::kAvx2;
  return KernelPath::kGeneric;
}

const kernels::KernelTable *active_kernels() {
  std::call_once(initialised, [] {
    const std::lock_guard<std::mutex> lock(choice_mutex);
    active.store(table_of(choice().path), std::memory_order_release);
  });
  return active.load(std::memory_order_acquire);
}

KernelPath kernel_path() {
  active_kernels();
  const std::lock_guard<std::mutex> lock(choice_mutex);
  return choice().path;
}

std::string kernel_path_reason() {
  active_kernels();
  const std::lock_guard<std::mutex> lock(choice_mutex);
  return choice().reason;
}

bool kernel_path_request_refused() {
  active_kernels();
  const std::lock_guard<std::mutex> lock(choice_mutex);
  return choice().refused;
}

bool use_kernel_path(KernelPath path) {
  if (!cpu_supports(path)) return false;
  active_kernels();
  const std::lock_guard<std::mutex> lock(choice_mutex);
  choice() = Choice{path, std::string(kernel_path_name(path)) + ": set by the program", false};
  active.store(table_of(path), std::memory_order_release);
  return true;
}

}  // namespace aidrl::nn
