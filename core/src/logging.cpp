#include <aidrl/core/logging.hpp>
#include <aidrl/plugin.h>

#include <cstdio>

namespace aidrl {

void StderrLogger::log(int level, const std::string &source, const std::string &message) {
  if (level < min_level_.load(std::memory_order_relaxed)) return;
  static const char *const names[] = {"debug", "info", "warning", "error"};
  const char *name = level >= AIDRL_LOG_DEBUG && level <= AIDRL_LOG_ERROR ? names[level] : "log";
  // Plugins often name themselves in their messages; say the name once.
  const bool named = !source.empty() && message.compare(0, source.size() + 2, source + ": ") == 0;
  const bool prefix = !source.empty() && !named;
  std::lock_guard<std::mutex> lock(mutex_);
  std::fprintf(stderr, "aidrl: %s: %s%s%s\n", name, prefix ? source.c_str() : "", prefix ? ": " : "",
               message.c_str());
}

StderrLogger &default_logger() {
  static StderrLogger logger(AIDRL_LOG_WARNING);
  return logger;
}

}  // namespace aidrl
