/**
 * @file host_hooks.hpp
 * The few host services the driver uses (clock, log, stop flag), wrapped
 * so that the driver code neither repeats NULL checks nor depends on the
 * layout of aidrl_host beyond this file.
 */
#ifndef AIDRL_SERIAL_RIG_HOST_HOOKS_HPP
#define AIDRL_SERIAL_RIG_HOST_HOOKS_HPP

#include <aidrl/plugin.h>

#include <cstdint>
#include <string>

namespace aidrl::serial_rig {

/** Clock, log and stop flag of the host, with fallbacks for services a
 *  host leaves NULL (steady clock, no log, never stopped). */
class HostHooks {
 public:
  /** Hooks over host (may be NULL; must outlive this object). */
  explicit HostHooks(const aidrl_host *host) noexcept : host_(host) {}

  /** The host's monotonic clock (ns). */
  std::int64_t now_ns() const noexcept;

  /** Logs message at level (AIDRL_LOG_*). Never throws. */
  void log(std::int32_t level, const std::string &message) const noexcept;

  /** True once the host asked the run to stop. */
  bool stop_requested() const noexcept;

  /** Sleeps until now_ns() >= deadline_ns. With check_stop, wakes at least
   *  every 50 ms to look at the stop flag and returns false if it is set. */
  bool sleep_until(std::int64_t deadline_ns, bool check_stop) const noexcept;

 private:
  const aidrl_host *host_;
};

}  // namespace aidrl::serial_rig

#endif  // AIDRL_SERIAL_RIG_HOST_HOOKS_HPP
