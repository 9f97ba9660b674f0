// Counting heap allocations in a test binary. allocation_counter.cpp
// replaces malloc, calloc, realloc and the aligned allocators (operator new
// and Eigen's aligned_malloc end there) with counting wrappers around
// glibc's allocator, so a binary that links the aidrl_allocation_counter
// object library counts every allocation of its process: it must be its
// own test binary.
#ifndef AIDRL_TESTS_SUPPORT_ALLOCATION_COUNTER_HPP
#define AIDRL_TESTS_SUPPORT_ALLOCATION_COUNTER_HPP

namespace aidrl_test {

/** Starts counting from zero. */
void start_counting_allocations();

/** Stops counting; the allocations since start_counting_allocations(). */
long stop_counting_allocations();

/** The allocations made by f(). */
template <class F>
long allocations_in(F &&f) {
  start_counting_allocations();
  f();
  return stop_counting_allocations();
}

/** Lets p escape, so that the compiler cannot drop an allocation whose
 *  pointer is otherwise never used (a malloc/free pair it can see whole). */
inline void escape(const void *p) { asm volatile("" : : "g"(p) : "memory"); }

/** Whether the counter sees an allocation: one malloc through a volatile
 *  pointer (a plain new/delete pair may be elided) must count as one. */
bool allocation_counter_works();

}  // namespace aidrl_test

#endif
