/**
 * @file fmu_log.hpp
 * Where an FMU's log messages go: the host log, with the FMU's category,
 * and a memory of the last message of warning level or worse, so that an
 * error from an fmi* call can quote what the FMU said about it.
 */
#ifndef AIDRL_FMU_FMU_LOG_HPP
#define AIDRL_FMU_FMU_LOG_HPP

#include <aidrl/plugin.h>

#include <string>

namespace aidrl::fmu {

/** The host log as an FMU instance and the plugin write to it. Lives as
 *  long as the instance: its address is the FMU's environment pointer. */
class FmuLog {
 public:
  /** Logs through host (may be NULL: then nothing is logged, the last
   *  message is still kept). */
  explicit FmuLog(const aidrl_host *host) : host_(host) {}

  /** The plugin's own message at level (AIDRL_LOG_*). */
  void write(int level, const std::string &message) const;

  /** A message the FMU logged: level from its status, the category in
   *  brackets in front ("[logStatusError] tank: ..."). Never throws. */
  void from_fmu(int level, const char *category, const char *instance, const char *message) noexcept;

  /** The FMU's last message at warning level or worse ("" if none), with
   *  its category; cleared by take_last(). */
  std::string take_last();

 private:
  const aidrl_host *host_;
  std::string last_;
};

/** " (the FMU logged: [cat] msg)" for an error message, or "" if the FMU
 *  logged nothing since the last call. */
std::string quoted_fmu_log(FmuLog &log);

}  // namespace aidrl::fmu

#endif  // AIDRL_FMU_FMU_LOG_HPP
