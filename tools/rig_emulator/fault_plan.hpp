/**
 * @file fault_plan.hpp
 * Faults the emulator injects on request, from `--fault SPEC` options or a
 * `fault SPEC` control command (the same words):
 *
 *     drop N          the next N replies are not sent (commands still run)
 *     delay MS [N]    the next N (1) replies leave MS ms late, in order
 *     corrupt N       one byte of each of the next N replies is changed
 *     split N         the next N replies go out in 3 fragments, gaps apart
 *     wrongseq N      the next N replies carry seq + 1 instead of seq
 *     stale N         the next N replies are preceded by the previous reply
 *     garbage N       the next N replies are preceded by a line of noise
 *     badcrc N        the next N requests count as damaged (ERR 1)
 *     forge CMD N BODY  the next N OK replies to CMD carry BODY instead of
 *                     the firmware's values, with a valid checksum (the
 *                     command still runs): "forge GET 1 1e300 -1e300 0020"
 *     hangup N MS     after N more requests, the next one closes the line;
 *                     a new line appears MS ms later (MS < 0: never)
 *     exit N          after N more requests, the next one powers the rig
 *                     off (pump stopped) and ends the emulator
 *     clear           cancels everything pending
 */
#ifndef AIDRL_SERIAL_RIG_EMULATOR_FAULT_PLAN_HPP
#define AIDRL_SERIAL_RIG_EMULATOR_FAULT_PLAN_HPP

#include <cstdint>
#include <string>
#include <string_view>

namespace aidrl::serial_rig::emulator {

/** Pending faults, as counters that injections use up. */
struct FaultPlan {
  int drop = 0;                ///< replies still to drop
  int delay = 0;               ///< replies still to delay
  std::int64_t delay_ms = 0;   ///< by how much
  int corrupt = 0;             ///< replies still to corrupt
  int split = 0;               ///< replies still to fragment
  int wrong_seq = 0;           ///< replies still to give a wrong seq
  int stale = 0;               ///< replies still to precede by the previous one
  int garbage = 0;             ///< replies still to precede by noise
  int bad_crc = 0;             ///< requests still to treat as damaged
  int forge = 0;               ///< replies to forge_command still to forge
  std::string forge_command;   ///< command word whose replies are forged ("GET")
  std::string forge_body;      ///< what the forged replies carry after OK <seq>
  int hangup_after = -1;       ///< requests before a hang-up, -1 none
  std::int64_t hangup_ms = 0;  ///< outage length, < 0 for ever
  int exit_after = -1;         ///< requests before power-off, -1 none

  /** Applies one spec ("drop 3"). Returns "" or what is wrong with it. */
  std::string apply(std::string_view spec);

  /** If counter > 0, uses one up and returns true. */
  static bool take(int &counter) noexcept;

  /** Counts one request against a "hangup/exit after N" trigger; true when
   *  it fires (once). */
  static bool countdown(int &after) noexcept;
};

}  // namespace aidrl::serial_rig::emulator

#endif  // AIDRL_SERIAL_RIG_EMULATOR_FAULT_PLAN_HPP
