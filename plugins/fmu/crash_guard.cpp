/**
 * @file crash_guard.cpp
 * The crash guard around calls into an FMU.
 *
 * Why: an FMU is foreign code loaded into the host's process. When it
 * dereferences a bad pointer, the host (a training run of hours, a test
 * suite) would die with it. The guard installs handlers for the signals a
 * faulting instruction raises; a handler that finds a guard active on its
 * thread jumps back (siglongjmp) to run_guarded(), which reports the signal.
 * The plugin then marks the FMU instance dead: it is never called again,
 * not even fmi2FreeInstance (its memory and any lock it held are lost,
 * deliberately), and every later call on the plant answers AIDRL_E_FATAL
 * naming the crash. That is acceptable for a simulator: nothing outside the
 * FMU was running in the frames that were abandoned (the calls are thin C
 * calls, no C++ object lives across the jump), and the instance is
 * discarded. It is not safe in general: an FMU that corrupted the heap
 * before faulting may still break the host later, which is why the message
 * tells the user to fix or replace the FMU rather than to go on.
 *
 * Not covered: a stack overflow inside the FMU (no alternate signal stack
 * is set up per thread), a crash in another thread the FMU started, and an
 * FMU that calls abort() or exit().
 *
 * Signals outside a guard go to whatever handler was installed before ours
 * (or the default action), so `aidrl check` and debuggers still see a crash
 * of the host itself as a crash. Test frameworks that swap handlers per
 * test (Catch2) are why arm_crash_guard() reinstalls ours when it finds
 * another one in place.
 */
#include "crash_guard.hpp"

#include <csetjmp>
#include <csignal>
#include <cstring>
#include <mutex>

namespace aidrl::fmu {
namespace {

constexpr int kSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL};
constexpr int kSignalCount = sizeof kSignals / sizeof kSignals[0];

/** The jump target of the guard active on this thread, or NULL.
 *  initial-exec: in static TLS, not in the dynamic TLS a dlopen()ed
 *  module gets by default. The signal handler reads it, and a first
 *  access to dynamic TLS on a thread goes through __tls_get_addr, which
 *  may allocate: not async-signal-safe. LeakSanitizer (GCC 12 with glibc
 *  2.36) also crashes scanning the dynamic TLS of a module that has been
 *  dlclose()d. One pointer fits glibc's static TLS surplus for dlopen. */
__attribute__((tls_model("initial-exec"))) thread_local sigjmp_buf *active_guard = nullptr;

/** The handlers found before ours, per signal, to pass unguarded signals on. */
struct sigaction previous[kSignalCount];
std::mutex install_mutex;

int index_of(int sig) {
  for (int i = 0; i < kSignalCount; ++i)
    if (kSignals[i] == sig) return i;
  return -1;
}

void on_fault(int sig, siginfo_t *info, void *ucontext) {
  if (active_guard != nullptr) {
    sigjmp_buf *target = active_guard;
    active_guard = nullptr;
    // SA_NODEFER left the signal unblocked, so no mask needs restoring.
    siglongjmp(*target, sig);
  }
  // Not ours: hand it on as if the guard were not there.
  const int i = index_of(sig);
  const struct sigaction &old = previous[i < 0 ? 0 : i];
  if ((old.sa_flags & SA_SIGINFO) != 0 && old.sa_sigaction != nullptr) {
    old.sa_sigaction(sig, info, ucontext);
    return;
  }
  if (old.sa_handler != SIG_DFL && old.sa_handler != SIG_IGN && old.sa_handler != nullptr) {
    old.sa_handler(sig);
    return;
  }
  // Default action: restore it and let the faulting instruction (or the
  // raise below, for a signal sent with kill) run into it.
  signal(sig, SIG_DFL);
  raise(sig);
}

bool ours_installed(int sig) {
  struct sigaction current;
  if (sigaction(sig, nullptr, &current) != 0) return false;
  return (current.sa_flags & SA_SIGINFO) != 0 && current.sa_sigaction == &on_fault;
}

}  // namespace

void arm_crash_guard() {
  const std::lock_guard<std::mutex> lock(install_mutex);
  for (int i = 0; i < kSignalCount; ++i) {
    if (ours_installed(kSignals[i])) continue;
    struct sigaction action;
    std::memset(&action, 0, sizeof action);
    action.sa_sigaction = &on_fault;
    // SA_NODEFER: the jump out of the handler then needs no saved signal
    // mask, so run_guarded() can use the cheap sigsetjmp(..., 0).
    action.sa_flags = SA_SIGINFO | SA_NODEFER | SA_ONSTACK;
    sigemptyset(&action.sa_mask);
    sigaction(kSignals[i], &action, &previous[i]);
  }
}

int run_guarded(void (*fn)(void *context), void *context) noexcept {
  sigjmp_buf here;
  sigjmp_buf *const outer = active_guard;
  const int sig = sigsetjmp(here, 0);
  if (sig != 0) {
    active_guard = outer;
    return sig;
  }
  active_guard = &here;
  fn(context);
  active_guard = outer;
  return 0;
}

const char *signal_description(int signal_number) {
  switch (signal_number) {
    case SIGSEGV: return "SIGSEGV (invalid memory access)";
    case SIGBUS: return "SIGBUS (bus error)";
    case SIGFPE: return "SIGFPE (arithmetic fault)";
    case SIGILL: return "SIGILL (illegal instruction)";
    default: return "a fatal signal";
  }
}

}  // namespace aidrl::fmu
