// The logger of a C API session: a bounded queue that callers drain by
// polling (aidrl_log_pop), or a C callback when one is registered. Polling
// keeps MATLAB out of library threads; the bound keeps a caller that never
// polls from growing memory without limit.
#pragma once

#include "export.hpp"

#include <aidrl/aidrl_callbacks.h>
#include <aidrl/core/logging.hpp>

#include <atomic>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>

namespace aidrl::capi {

/// A thread-safe bounded log queue.
class LogQueue : public Logger {
 public:
  /// Messages kept; older ones are dropped (and counted) beyond this.
  static constexpr std::size_t kCapacity = 256;

  void log(int level, const std::string &source, const std::string &message) override;
  /// Takes the oldest message (a note on dropped messages first). False when empty.
  bool pop(int32_t &level, std::string &text);
  /// Queues only messages at min_level and above.
  void set_min_level(int32_t level) { min_level_.store(level); }
  /// Sends messages to fn instead of the queue (fn nullptr: back to the queue).
  void set_callback(aidrl_log_fn fn, void *user);

 private:
  struct Entry {
    int32_t level;
    std::string text;
  };
  std::mutex mutex_;
  std::deque<Entry> queue_;
  uint64_t dropped_ = 0;
  std::atomic<int32_t> min_level_{AIDRL_LOG_INFO};
  aidrl_log_fn callback_ = nullptr;
  void *callback_user_ = nullptr;
};

}  // namespace aidrl::capi
