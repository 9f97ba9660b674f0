/**
 * @file fmu_log.cpp
 * Forwarding of FMU log messages to the host log.
 */
#include "fmu_log.hpp"

#include <utility>

namespace aidrl::fmu {

void FmuLog::write(int level, const std::string &message) const {
  if (host_ != nullptr && host_->log != nullptr) host_->log(host_->ctx, level, message.c_str());
}

void FmuLog::from_fmu(int level, const char *category, const char *instance, const char *message) noexcept {
  try {
    std::string text;
    if (category != nullptr && *category != '\0') text += "[" + std::string(category) + "] ";
    if (instance != nullptr && *instance != '\0') text += std::string(instance) + ": ";
    text += message != nullptr ? message : "";
    write(level, "FMU: " + text);
    if (level >= AIDRL_LOG_WARNING) last_ = std::move(text);
  } catch (...) {  // called from inside the FMU's C code: nothing may escape
  }
}

std::string FmuLog::take_last() { return std::exchange(last_, std::string()); }

std::string quoted_fmu_log(FmuLog &log) {
  const std::string last = log.take_last();
  return last.empty() ? std::string() : " (the FMU logged: " + last + ")";
}

}  // namespace aidrl::fmu
