// The allocation functions of a test binary that counts allocations
// (allocation_counter.hpp): malloc, calloc, realloc and the aligned ones.
// calloc matters as much as malloc: GCC turns a malloc followed by a
// memset to zero (an Eigen matrix's setZero(), say) into one calloc.
// glibc exports its own allocator as __libc_malloc and friends, so the
// wrappers need no dlsym. free is not replaced: it allocates nothing.
#include "support/allocation_counter.hpp"

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>

extern "C" void *__libc_malloc(std::size_t);
extern "C" void *__libc_calloc(std::size_t, std::size_t);
extern "C" void *__libc_realloc(void *, std::size_t);
extern "C" void *__libc_memalign(std::size_t, std::size_t);

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void count() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
}
}  // namespace

extern "C" void *malloc(std::size_t n) {
  count();
  return __libc_malloc(n);
}

extern "C" void *calloc(std::size_t count_of, std::size_t n) {
  count();
  return __libc_calloc(count_of, n);
}

extern "C" void *realloc(void *p, std::size_t n) {
  count();
  return __libc_realloc(p, n);
}

extern "C" void *aligned_alloc(std::size_t alignment, std::size_t n) {
  count();
  return __libc_memalign(alignment, n);
}

extern "C" void *memalign(std::size_t alignment, std::size_t n) {
  count();
  return __libc_memalign(alignment, n);
}

extern "C" int posix_memalign(void **out, std::size_t alignment, std::size_t n) {
  count();
  // POSIX: a power of two that is a multiple of sizeof(void *).
  if (alignment % sizeof(void *) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
  void *p = __libc_memalign(alignment, n);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}

namespace aidrl_test {

void start_counting_allocations() {
  g_allocations = 0;
  g_counting = true;
}

long stop_counting_allocations() {
  g_counting = false;
  return g_allocations.load();
}

bool allocation_counter_works() {
  void *(*volatile alloc)(std::size_t) = std::malloc;
  return allocations_in([&] { std::free(alloc(16)); }) == 1;
}

}  // namespace aidrl_test
