/**
 * @file host_hooks.cpp
 * Host services with fallbacks.
 */
#include "host_hooks.hpp"

#include <time.h>

#include <algorithm>
#include <cerrno>
#include <chrono>

namespace aidrl::serial_rig {

std::int64_t HostHooks::now_ns() const noexcept {
  if (host_ != nullptr && host_->monotonic_ns != nullptr) return host_->monotonic_ns(host_->ctx);
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void HostHooks::log(std::int32_t level, const std::string &message) const noexcept {
  if (host_ != nullptr && host_->log != nullptr) host_->log(host_->ctx, level, message.c_str());
}

bool HostHooks::stop_requested() const noexcept {
  return host_ != nullptr && host_->stop_requested != nullptr && host_->stop_requested(host_->ctx) != 0;
}

bool HostHooks::sleep_until(std::int64_t deadline_ns, bool check_stop) const noexcept {
  constexpr std::int64_t kSlice = 50'000'000;
  for (;;) {
    if (check_stop && stop_requested()) return false;
    const std::int64_t remaining = deadline_ns - now_ns();
    if (remaining <= 0) return true;
    // Sleep relative to the host clock: the host's clock need not be
    // CLOCK_MONOTONIC, so clock_nanosleep(TIMER_ABSTIME) could not be used.
    const std::int64_t ns = check_stop ? std::min(remaining, kSlice) : remaining;
    timespec ts{static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
    while (nanosleep(&ts, &ts) != 0 && errno == EINTR) {
    }
  }
}

}  // namespace aidrl::serial_rig
