// aidrl-rig-emulator as a child process of a test: started with --control,
// its device path read from the first line of its stdout, then driven
// through its control channel (state, fault, quit). Closing its stdin ends
// it, so a failing test cannot leave it behind.
#ifndef AIDRL_TESTS_SERIAL_RIG_EMULATOR_PROCESS_HPP
#define AIDRL_TESTS_SERIAL_RIG_EMULATOR_PROCESS_HPP

#include "support/child_process.hpp"

#include <map>
#include <string>
#include <vector>

namespace rig_test {

/** A running emulator. */
class EmulatorProcess {
 public:
  /** Starts AIDRL_RIG_EMULATOR with args (plus --control); its stderr goes
   *  to stderr_path ("" = this process's stderr). Throws std::runtime_error
   *  if it does not print a device within 5 s. */
  explicit EmulatorProcess(const std::vector<std::string> &args, const std::string &stderr_path = "");
  EmulatorProcess(const EmulatorProcess &) = delete;
  EmulatorProcess &operator=(const EmulatorProcess &) = delete;

  /** The device path it printed. */
  const std::string &device() const { return device_; }

  /** Sends one control line and returns its one-line answer. */
  std::string command(const std::string &line);

  /** `state` as numbers: t, x1, x2, pump, cmd, wdt_ms, wdt_trips,
   *  commands, samples (line= is left out). */
  std::map<std::string, double> state();

  /** Applies a fault spec; throws unless the emulator answers ok. */
  void fault(const std::string &spec);

  /** Ends the emulator with `quit` and returns its exit line. */
  std::string quit();

  /** Waits (up to timeout_ms) for the emulator to end by itself and
   *  returns its exit line ("" if it did not end). */
  std::string wait_exit(int timeout_ms);

 private:
  aidrl_test::ChildProcess child_;
  std::string device_;
};

/** Parses "key=value key=value" words into numbers (non-numbers skipped). */
std::map<std::string, double> parse_key_values(const std::string &line);

}  // namespace rig_test

#endif  // AIDRL_TESTS_SERIAL_RIG_EMULATOR_PROCESS_HPP
