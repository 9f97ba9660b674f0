/**
 * @file emulator_loop.hpp
 * The emulator's event loop: the pty line, the control channel on
 * stdin/stdout, the output queue (delays, fragments) and fault injection
 * around the firmware.
 *
 * stdout carries, in this order: the device path (first line, flushed),
 * one answer line per control command, and an exit line
 * (`exit reason=... pump=... cmd=...`). Diagnostics go to stderr.
 */
#ifndef AIDRL_SERIAL_RIG_EMULATOR_EMULATOR_LOOP_HPP
#define AIDRL_SERIAL_RIG_EMULATOR_EMULATOR_LOOP_HPP

#include "rig_firmware.hpp"
#include "rig_physics.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace aidrl::serial_rig::emulator {

/** Everything the command line sets. */
struct EmulatorOptions {
  /** The process and its sensors. */
  PhysicsSettings physics;
  /** Identity, framing, watchdog, lock-step. */
  FirmwareSettings firmware;
  /** Fault specs to apply at start (fault_plan.hpp). */
  std::vector<std::string> faults;
  /** Symlink to keep pointing at the current pty ("" for none). */
  std::string link;
  /** Read control commands on stdin; end at its EOF. */
  bool control = false;
  /** Log every request and reply on stderr. */
  bool verbose = false;
  /** Gap between the fragments of a split reply (ms). */
  std::int64_t split_gap_ms = 3;
};

/** Runs the emulator until quit, stdin EOF (with control), a signal, or
 *  an exit fault. Returns the process exit status. Throws
 *  std::runtime_error or std::invalid_argument for a setup failure. */
int run_emulator(const EmulatorOptions &options);

}  // namespace aidrl::serial_rig::emulator

#endif  // AIDRL_SERIAL_RIG_EMULATOR_EMULATOR_LOOP_HPP
