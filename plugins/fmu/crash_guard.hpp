/**
 * @file crash_guard.hpp
 * Turns a crash inside an FMU's own code (SIGSEGV, SIGBUS, SIGFPE, SIGILL
 * raised by a call into the FMU on this thread) into an error of the call,
 * so that a broken FMU cannot take the host down. See crash_guard.cpp for
 * why this is acceptable for a simulator and what it does not cover.
 */
#ifndef AIDRL_FMU_CRASH_GUARD_HPP
#define AIDRL_FMU_CRASH_GUARD_HPP

namespace aidrl::fmu {

/** Makes sure the guard's signal handlers are installed (again, if someone
 *  replaced them since). Cheap enough to call at every instantiation and
 *  reset, not meant for every step. Thread-safe. */
void arm_crash_guard();

/** Runs fn(context) with the guard active on the calling thread. Returns 0,
 *  or the number of the signal that interrupted fn: fn was then abandoned
 *  in the middle, and whatever it was working on must never be touched
 *  again. fn must not own anything with a destructor (it is a thin C call
 *  into the FMU): the jump out of it runs none. */
int run_guarded(void (*fn)(void *context), void *context) noexcept;

/** run_guarded() for a callable, e.g. a lambda capturing references only. */
template <class F>
int guarded_call(F &f) noexcept {
  return run_guarded([](void *p) { (*static_cast<F *>(p))(); }, &f);
}

/** "SIGSEGV (segmentation fault)" and the like, for messages. */
const char *signal_description(int signal_number);

}  // namespace aidrl::fmu

#endif  // AIDRL_FMU_CRASH_GUARD_HPP
