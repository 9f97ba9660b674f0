/**
 * @file rig_firmware.hpp
 * What the rig's microcontroller does: parse a request, act on the pump
 * and the sensors, answer; run the watchdog; advance time in real time or
 * in lock-step. No I/O and no fault injection (emulator_loop.hpp).
 */
#ifndef AIDRL_SERIAL_RIG_EMULATOR_RIG_FIRMWARE_HPP
#define AIDRL_SERIAL_RIG_EMULATOR_RIG_FIRMWARE_HPP

#include "rig_physics.hpp"
#include "rig_protocol.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace aidrl::serial_rig::emulator {

/** Firmware behaviour. */
struct FirmwareSettings {
  /** Line framing of the dialect it speaks. */
  Framing framing = Framing::sequenced;
  /** Product name reported by ID. */
  std::string identity = "AIDRL-TANK-RIG";
  /** Firmware version reported by ID. */
  std::string firmware = "1.0.0";
  /** Sensor channels reported by ID. */
  int channels = 2;
  /** Watchdog timeout at power-on (ms, 0 = off until WDT sets one). */
  std::int64_t watchdog_ms = 0;
  /** Lock-step: a GET advances one sample period if a SET came since the
   *  previous GET; otherwise time is the wall clock. */
  bool lockstep = false;
};

/** The answer to one request, before framing. */
struct FirmwareReply {
  /** Whether to answer at all (always, for this firmware). */
  bool send = true;
  /** OK or ERR. */
  bool ok = true;
  /** Sequence number to echo (sequenced framing). */
  std::uint16_t seq = 0;
  /** Values after OK (and seq). */
  std::string body;
  /** rig_error code of an ERR. */
  int code = 0;
  /** Text of an ERR. */
  std::string text;
  /** The command word answered ("GET"); empty for a damaged request. */
  std::string command;
};

/** The firmware, driving a RigPhysics it borrows. */
class RigFirmware {
 public:
  /** Power-on at start_ns (pump off). */
  RigFirmware(FirmwareSettings settings, RigPhysics &physics, std::int64_t start_ns);

  /** Handles one request line received at now_ns. corrupted_in_transit
   *  makes the request count as damaged (ERR 1), for fault injection. */
  FirmwareReply handle(std::string_view line, std::int64_t now_ns, bool corrupted_in_transit);

  /** Brings the process up to now_ns and runs the watchdog: when no
   *  command came for the timeout, a running pump is stopped (a trip) and
   *  the next GET reports it. Returns true if it tripped in this call. */
  bool poll(std::int64_t now_ns);

  /** When the watchdog will trip if no command comes (ns), if armed. */
  std::optional<std::int64_t> watchdog_deadline() const noexcept;

  /** Power loss: the pump stops. */
  void power_off(std::int64_t now_ns);

  /** The voltage the pump has now (V). */
  double pump_v() const noexcept { return pump_v_; }
  /** The voltage last commanded by SET (0 after STOP) (V). */
  double commanded_v() const noexcept { return commanded_v_; }
  /** Watchdog trips since power-on. */
  std::uint64_t watchdog_trips() const noexcept { return watchdog_trips_; }
  /** Valid requests handled since power-on. */
  std::uint64_t commands() const noexcept { return commands_; }
  /** Current watchdog timeout (ms). */
  std::int64_t watchdog_ms() const noexcept { return watchdog_ms_; }
  /** The settings. */
  const FirmwareSettings &settings() const noexcept { return settings_; }

 private:
  void advance(std::int64_t now_ns);
  FirmwareReply execute(const std::vector<std::string> &tokens, std::int64_t now_ns);

  FirmwareSettings settings_;
  RigPhysics &physics_;
  std::int64_t start_ns_;
  double pump_v_ = 0.0;
  double commanded_v_ = 0.0;
  std::int64_t watchdog_ms_;
  std::optional<std::int64_t> last_command_ns_;
  bool watchdog_latched_ = false;  // reported by the next GET
  bool watchdog_tripped_ = false;  // since the last command
  bool set_since_get_ = false;
  std::uint64_t watchdog_trips_ = 0;
  std::uint64_t commands_ = 0;
};

}  // namespace aidrl::serial_rig::emulator

#endif  // AIDRL_SERIAL_RIG_EMULATOR_RIG_FIRMWARE_HPP
