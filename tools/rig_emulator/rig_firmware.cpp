/**
 * @file rig_firmware.cpp
 * Command handling, watchdog and the lock-step rule of the emulated rig.
 */
#include "rig_firmware.hpp"

#include <utility>

namespace aidrl::serial_rig::emulator {
namespace {

constexpr std::int64_t kMaxWatchdogMs = 600'000;

FirmwareReply error(int code, std::string text) {
  FirmwareReply r;
  r.ok = false;
  r.code = code;
  r.text = std::move(text);
  return r;
}

FirmwareReply ok(std::string body) {
  FirmwareReply r;
  r.body = std::move(body);
  return r;
}

std::string hex4(std::uint32_t v) {
  return hex2(static_cast<std::uint8_t>((v >> 8) & 0xFF)) + hex2(static_cast<std::uint8_t>(v & 0xFF));
}

}  // namespace

RigFirmware::RigFirmware(FirmwareSettings settings, RigPhysics &physics, std::int64_t start_ns)
    : settings_(std::move(settings)),
      physics_(physics),
      start_ns_(start_ns),
      watchdog_ms_(settings_.watchdog_ms) {}

void RigFirmware::advance(std::int64_t now_ns) {
  if (settings_.lockstep) return;
  physics_.advance_to(static_cast<double>(now_ns - start_ns_) * 1e-9, pump_v_);
}

std::optional<std::int64_t> RigFirmware::watchdog_deadline() const noexcept {
  if (watchdog_ms_ <= 0 || !last_command_ns_ || watchdog_tripped_) return std::nullopt;
  return *last_command_ns_ + watchdog_ms_ * 1'000'000;
}

bool RigFirmware::poll(std::int64_t now_ns) {
  bool tripped = false;
  if (const auto deadline = watchdog_deadline(); deadline && now_ns >= *deadline) {
    // The pump stopped at the deadline, not when we noticed: integrate up
    // to it with the old voltage first. A pump that is already off has
    // nothing to stop, and reporting a trip then would only raise alarms.
    advance(*deadline);
    watchdog_tripped_ = true;
    if (pump_v_ > 0.0) {
      pump_v_ = 0.0;
      watchdog_latched_ = true;
      ++watchdog_trips_;
      tripped = true;
    }
  }
  advance(now_ns);
  return tripped;
}

void RigFirmware::power_off(std::int64_t now_ns) {
  poll(now_ns);
  pump_v_ = 0.0;
}

FirmwareReply RigFirmware::handle(std::string_view line, std::int64_t now_ns, bool corrupted_in_transit) {
  poll(now_ns);
  const RequestLine rq = parse_request(settings_.framing, line);
  FirmwareReply r;
  if (corrupted_in_transit) {
    r = error(rig_error::checksum, "checksum mismatch");
  } else if (!rq.valid) {
    r = error(rq.error_code, rq.problem);
  } else {
    // Only an intact command feeds the watchdog: line noise must not keep
    // a pump running for a host that has died.
    ++commands_;
    last_command_ns_ = now_ns;
    watchdog_tripped_ = false;
    r = execute(rq.tokens, now_ns);
    r.command = rq.tokens[0];
  }
  r.seq = rq.seq;
  return r;
}

FirmwareReply RigFirmware::execute(const std::vector<std::string> &tokens, std::int64_t now_ns) {
  (void)now_ns;
  const std::string &cmd = tokens[0];
  const std::size_t args = tokens.size() - 1;
  auto wrong_args = [&](const char *usage) {
    return error(rig_error::syntax, std::string("usage: ") + usage);
  };
  if (cmd == "ID") {
    if (args != 0) return wrong_args("ID");
    return ok(settings_.identity + " " + settings_.firmware + " " + std::to_string(settings_.channels));
  }
  if (cmd == "SET") {
    if (args != 1) return wrong_args("SET <volts>");
    double v = 0.0;
    if (!parse_real(tokens[1], v)) return error(rig_error::syntax, "'" + tokens[1] + "' is not a voltage");
    commanded_v_ = v;
    pump_v_ = physics_.saturate(v);  // the rig's own clamp, whatever the host sends
    set_since_get_ = true;
    return ok(format_fixed(pump_v_, 4));
  }
  if (cmd == "GET") {
    if (args != 0) return wrong_args("GET");
    if (settings_.lockstep && set_since_get_) physics_.advance_sample(pump_v_);
    set_since_get_ = false;
    const SensorReading s = physics_.read_sensors();
    std::uint32_t status = physics_.take_overflow_flags();
    if (watchdog_latched_) status |= status_bit::watchdog;
    watchdog_latched_ = false;
    if (s.saturated[0]) status |= status_bit::saturated1;
    if (s.saturated[1]) status |= status_bit::saturated2;
    if (pump_v_ > 0.0) status |= status_bit::pump_on;
    if (settings_.lockstep) status |= status_bit::lockstep;
    return ok(format_fixed(s.volts[0], 4) + " " + format_fixed(s.volts[1], 4) + " " + hex4(status));
  }
  if (cmd == "STOP") {
    if (args != 0) return wrong_args("STOP");
    pump_v_ = 0.0;
    commanded_v_ = 0.0;
    return ok("");
  }
  if (cmd == "WDT") {
    if (args != 1) return wrong_args("WDT <ms>");
    std::int64_t ms = 0;
    if (!parse_integer(tokens[1], ms))
      return error(rig_error::syntax, "'" + tokens[1] + "' is not a whole number of ms");
    if (ms < 0 || ms > kMaxWatchdogMs)
      return error(rig_error::range, "watchdog timeout must be 0..600000 ms");
    watchdog_ms_ = ms;
    return ok(std::to_string(ms));
  }
  return error(rig_error::unknown_command, "unknown command '" + cmd + "'");
}

}  // namespace aidrl::serial_rig::emulator
