/// @file logging.hpp
/// Where log messages of the core and of plugins go. The CLI writes them to
/// stderr; the C API queues them for polling.
#pragma once

#include <atomic>
#include <mutex>
#include <string>

namespace aidrl {

/// A sink for log messages. Implementations must be thread-safe.
class Logger {
 public:
  virtual ~Logger() = default;
  /// One message at level AIDRL_LOG_* from source (e.g. "double_tank").
  virtual void log(int level, const std::string &source, const std::string &message) = 0;
};

/// Writes messages at or above a level to stderr, one line each.
class StderrLogger : public Logger {
 public:
  /// Shows messages at min_level (AIDRL_LOG_*) and above.
  explicit StderrLogger(int min_level) : min_level_(min_level) {}
  void log(int level, const std::string &source, const std::string &message) override;
  /// Changes the threshold.
  void set_min_level(int level) { min_level_ = level; }

 private:
  std::atomic<int> min_level_;
  std::mutex mutex_;
};

/// The process-wide default logger (stderr, warnings and above).
StderrLogger &default_logger();

/// A request to stop, shared between the thread that runs and any other
/// (a signal handler, the C API's stop call).
using StopFlag = std::atomic<bool>;

}  // namespace aidrl
