/**
 * @file rig_config.cpp
 * Parameter schema of the serial_rig plant and its checks. Every default
 * fits the rig emulator's defaults and the paper's process (docs/canonical-task.md).
 */
#include "rig_config.hpp"

#include <aidrl/plugin_support.hpp>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace aidrl::serial_rig {
namespace {

using aidrl::plugin::Error;

constexpr double kInf = std::numeric_limits<double>::infinity();

constexpr aidrl_param_info real(const char *name, double def, double lo, double hi, const char *unit,
                                const char *doc) {
  return {sizeof(aidrl_param_info), AIDRL_PARAM_REAL, name, def, nullptr, lo, hi, unit, doc, nullptr, 0, 0};
}
constexpr aidrl_param_info integer(const char *name, double def, double lo, double hi, const char *unit,
                                   const char *doc) {
  return {sizeof(aidrl_param_info), AIDRL_PARAM_INT, name, def, nullptr, lo, hi, unit, doc, nullptr, 0, 0};
}
constexpr aidrl_param_info boolean(const char *name, bool def, const char *doc) {
  return {sizeof(aidrl_param_info), AIDRL_PARAM_BOOL, name, def ? 1.0 : 0.0, nullptr, 0.0, 1.0, "", doc, nullptr, 0, 0};
}
constexpr aidrl_param_info text(const char *name, const char *def, const char *doc, const char *choices = nullptr) {
  return {sizeof(aidrl_param_info), AIDRL_PARAM_STRING, name, 0.0, def, 0.0, 0.0, "", doc, choices, 0, 0};
}

// clang-format off
constexpr aidrl_param_info kSchema[] = {
    // The line.
    text("device", "/dev/ttyUSB0",
         "Serial device of the rig. Prefer a stable name such as /dev/serial/by-id/...: a USB adapter may come "
         "back under another ttyUSB number after a glitch."),
    integer("baud", 115200, 1200, 4000000, "1/s", "Baud rate of the line (a termios rate: 9600, 115200, ...)."),
    integer("data_bits", 8, 5, 8, "", "Data bits per character."),
    text("parity", "none", "Parity of each character.", "none|even|odd"),
    integer("stop_bits", 1, 1, 2, "", "Stop bits per character."),
    text("flow_control", "none", "Flow control: none, or RTS/CTS hardware handshake.", "none|rtscts"),
    boolean("exclusive", true,
            "Claim the line with TIOCEXCL so that a second program cannot open the rig and fight over its pump."),
    real("connect_delay", 0.0, 0.0, 60.0, "s",
         "Pause after opening the line before the first request: about 2 s for Arduino boards, which reset "
         "when the port opens."),
    // The protocol.
    text("dialect", "aidrl",
         "Wire format: 'aidrl' (sequence numbers and CRC-8, docs/rig-protocol.md) or 'plain' (the same commands "
         "as bare lines, for firmware without checksums).",
         "aidrl|plain"),
    text("expected_identity", "AIDRL-TANK-RIG",
         "Product name the rig must report to ID at connect; a device that reports another is refused. \"\" "
         "accepts any."),
    text("cmd_id", "", "Request template of the identify command; \"\" keeps the dialect's, \"-\" means none."),
    text("reply_id", "", "Reply template of the identify command ({id} {fw} {channels}); \"\" keeps the dialect's, \"-\" means none."),
    text("cmd_set", "", "Request template of the pump command ({u} in V or {u_mv} in mV); \"\" keeps the dialect's, \"-\" means none."),
    text("reply_set", "", "Reply template of the pump command ({u}: the voltage the rig applied); \"\" keeps the dialect's, \"-\" means none."),
    text("cmd_get", "", "Request template of the sensor read; 'a;b' for two exchanges; \"\" keeps the dialect's, \"-\" means none."),
    text("reply_get", "", "Reply template of the sensor read ({v1} {v2} readings, {status} hex word); \"\" keeps the dialect's, \"-\" means none."),
    text("cmd_stop", "", "Request template of the pump-off command; \"\" keeps the dialect's, \"-\" means none."),
    text("reply_stop", "", "Reply template of the pump-off command; \"\" keeps the dialect's, \"-\" means none."),
    text("cmd_wdt", "", "Request template of the watchdog command ({ms}); \"\" keeps the dialect's, \"-\" means none."),
    text("reply_wdt", "", "Reply template of the watchdog command ({ms}); \"\" keeps the dialect's, \"-\" means none."),
    real("reply_timeout", 0.25, 0.001, 60.0, "s",
         "How long to wait for each reply before the request is sent again."),
    integer("max_retries", 3, 0, 100, "",
            "Attempts after the first before a command fails (timeouts, corrupt or out-of-sequence replies)."),
    real("reopen_timeout", 5.0, 0.0, 3600.0, "s",
         "How long to keep reopening the device after it went away (USB glitch) before failing with an I/O "
         "error."),
    real("watchdog_timeout", 5.0, 0.0, 600.0, "s",
         "Rig-side watchdog set at connect: the rig stops the pump when no command arrives for this long. Must "
         "exceed sample_time; 0 disables it (not recommended)."),
    // Timing.
    real("sample_time", 2.0, 1e-3, 3600.0, "s", "Sample period: each step holds the input for this long."),
    boolean("lockstep", false,
            "Do not pace in real time: for aidrl-rig-emulator --lockstep, whose time advances one sample per "
            "SET/GET cycle. Never for a real rig."),
    // Calibration: level = gain * reading + offset.
    real("x1_gain", 2.5, -kInf, kInf, "cm/V", "Calibration of the upper tank's sensor: level per unit of reading."),
    real("x1_offset", -1.25, -kInf, kInf, "cm", "Calibration of the upper tank's sensor: level at a zero reading."),
    real("x2_gain", 2.5, -kInf, kInf, "cm/V", "Calibration of the lower tank's sensor: level per unit of reading."),
    real("x2_offset", -1.25, -kInf, kInf, "cm", "Calibration of the lower tank's sensor: level at a zero reading."),
    // Input and ranges.
    real("u_min", 0.0, -kInf, kInf, "V", "Lowest pump voltage; inputs are saturated to [u_min, u_max]."),
    real("u_max", 10.0, -kInf, kInf, "V", "Highest pump voltage; inputs are saturated to [u_min, u_max]."),
    real("safe_input", 0.0, -kInf, kInf, "V",
         "Pump voltage that leaves the rig safe, applied on every exit path; 0 is sent as STOP."),
    real("level_max_nominal", 10.0, 1e-6, kInf, "cm",
         "Upper end of the nominal level range [0, level_max_nominal] used to normalise observations."),
    // Physical ranges: a measured level outside them is a fault, not a sample.
    real("x1_level_min", 0.0, -kInf, kInf, "cm",
         "Lowest level the upper tank can have (empty). A measured level below x1_level_min - level_tolerance "
         "fails the step (AIDRL_E_IO) and stops the pump: a faulty sensor, calibration or line."),
    real("x1_level_max", 10.0, -kInf, kInf, "cm",
         "Highest level the upper tank can have (its rim, where it overflows). A measured level above "
         "x1_level_max + level_tolerance fails the step and stops the pump."),
    real("x2_level_min", 0.0, -kInf, kInf, "cm",
         "Lowest level the lower tank can have (empty). A measured level below x2_level_min - level_tolerance "
         "fails the step (AIDRL_E_IO) and stops the pump."),
    real("x2_level_max", 10.0, -kInf, kInf, "cm",
         "Highest level the lower tank can have (its rim). A measured level above x2_level_max + "
         "level_tolerance fails the step and stops the pump."),
    real("level_tolerance", 1.0, 0.0, kInf, "cm",
         "Margin beyond the physical level ranges still accepted as a measurement: sensor noise and "
         "calibration error of a tank that is empty or at its rim."),
    // Draining at reset.
    boolean("drain_on_reset", false,
            "At every reset, keep the pump off until both levels are below drain_level, so that episodes start "
            "near empty tanks."),
    real("drain_level", 1.0, 0.0, kInf, "cm", "Draining ends when both levels are below this."),
    real("drain_timeout", 600.0, 0.0, 86400.0, "s", "Draining that takes longer fails with a timeout."),
};
// clang-format on

constexpr std::size_t kCount = sizeof kSchema / sizeof kSchema[0];

template <std::size_t N>
constexpr std::array<const aidrl_param_info *, N> pointers_to(const aidrl_param_info (&entries)[N]) {
  std::array<const aidrl_param_info *, N> p{};
  for (std::size_t i = 0; i < N; ++i) p[i] = &entries[i];
  return p;
}
constexpr auto kPointers = pointers_to(kSchema);

const aidrl_param_info &entry(const char *name) {
  for (const aidrl_param_info &p : kSchema)
    if (std::strcmp(p.name, name) == 0) return p;
  throw std::logic_error(std::string("serial_rig: no schema entry '") + name + "'");
}

[[noreturn]] void reject(const std::string &message) { throw Error(AIDRL_E_INVALID_ARG, "serial_rig: " + message); }

/** A number for a message: "2", "0.25", "-inf". */
std::string num(double v) {
  std::string s = format_fixed(v, 6);
  if (s.find('.') == std::string::npos) return s;  // inf, nan
  s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  return s;
}

/** A number checked against its own schema entry, so that a host that
 *  skipped validation still gets a message naming the key. */
double number(const aidrl::plugin::Params &params, const char *name) {
  const aidrl_param_info &p = entry(name);
  const double v = params.real(name);
  if (!std::isfinite(v)) reject("parameter '" + std::string(name) + "' must be finite");
  if (v < p.min_value || v > p.max_value)
    reject("parameter '" + std::string(name) + "' = " + num(v) + " is outside [" + num(p.min_value) + ", " +
           num(p.max_value) + "] " + p.unit);
  if (p.type == AIDRL_PARAM_INT && v != std::floor(v))
    reject("parameter '" + std::string(name) + "' must be an integer");
  return v;
}

std::string choice(const aidrl::plugin::Params &params, const char *name) {
  const aidrl_param_info &p = entry(name);
  const std::string v = params.text(name);
  const std::string options = std::string("|") + p.choices + "|";
  if (options.find("|" + v + "|") == std::string::npos)
    reject("parameter '" + std::string(name) + "' = \"" + v + "\" is not one of " + p.choices);
  return v;
}

/** The physical level range of each tank, checked for order and against
 *  the nominal range (which must lie inside it: set points are drawn there). */
void read_level_ranges(const aidrl::plugin::Params &params, PlantSettings &plant) {
  const double tolerance = number(params, "level_tolerance");
  for (std::size_t i = 0; i < plant.level_range.size(); ++i) {
    const std::string x = "x" + std::to_string(i + 1);
    const std::string min_key = x + "_level_min";
    const std::string max_key = x + "_level_max";
    PhysicalRange &r = plant.level_range[i];
    r.min = number(params, min_key.c_str());
    r.max = number(params, max_key.c_str());
    r.tolerance = tolerance;
    if (!(r.min < r.max))
      reject(min_key + " (" + num(r.min) + " cm) must be below " + max_key + " (" + num(r.max) + " cm)");
    if (plant.level_max_nominal > r.max)
      reject("level_max_nominal (" + num(plant.level_max_nominal) + " cm) exceeds " + max_key + " (" +
             num(r.max) + " cm): the nominal range must lie within the tank's physical range");
  }
}

}  // namespace

const aidrl_param_info *const *rig_schema() noexcept { return kPointers.data(); }

std::uint32_t rig_schema_size() noexcept { return static_cast<std::uint32_t>(kCount); }

RigConfig read_config(const aidrl_host *host) {
  const aidrl::plugin::Params params(host);
  RigConfig c;

  PortSettings &port = c.port;
  port.path = params.text("device");
  if (port.path.empty()) reject("parameter 'device' is empty: name the rig's serial device");
  port.baud = static_cast<int>(number(params, "baud"));
  if (!is_supported_baud(port.baud))
    reject("parameter 'baud' = " + std::to_string(port.baud) +
           " is not a termios baud rate (1200, 2400, ..., 9600, 19200, 38400, 57600, 115200, 230400, ...)");
  port.data_bits = static_cast<int>(number(params, "data_bits"));
  const std::string parity = choice(params, "parity");
  port.parity = parity == "even" ? Parity::even : parity == "odd" ? Parity::odd : Parity::none;
  port.stop_bits = static_cast<int>(number(params, "stop_bits"));
  port.rtscts = choice(params, "flow_control") == "rtscts";
  port.exclusive = number(params, "exclusive") != 0.0;

  std::array<TemplateText, kOpCount> templates;
  for (std::size_t i = 0; i < kOpCount; ++i) {
    const Op op = static_cast<Op>(i);
    templates[i].request = params.text(template_key(op, false).c_str());
    templates[i].reply = params.text(template_key(op, true).c_str());
  }
  try {
    c.dialect = make_dialect(choice(params, "dialect"), templates);
  } catch (const std::invalid_argument &e) {
    throw Error(AIDRL_E_INVALID_ARG, e.what());
  }

  ClientSettings &client = c.client;
  client.reply_timeout_ns = std::llround(number(params, "reply_timeout") * 1e9);
  client.max_retries = static_cast<int>(number(params, "max_retries"));
  client.reopen_timeout_ns = std::llround(number(params, "reopen_timeout") * 1e9);
  client.connect_delay_ns = std::llround(number(params, "connect_delay") * 1e9);
  client.expected_identity = params.text("expected_identity");
  const double watchdog = number(params, "watchdog_timeout");
  client.watchdog_ms = std::llround(watchdog * 1000.0);

  PlantSettings &plant = c.plant;
  plant.sample_time_s = number(params, "sample_time");
  plant.lockstep = number(params, "lockstep") != 0.0;
  // The driver sends one command per sample (SET right after the GET), so a
  // watchdog shorter than a sample would stop the pump in every period.
  if (watchdog > 0.0 && !plant.lockstep && watchdog <= plant.sample_time_s)
    reject("parameter 'watchdog_timeout' = " + num(watchdog) + " s must exceed sample_time = " +
           num(plant.sample_time_s) + " s: the driver commands the rig once per sample");
  const char *gains[2] = {"x1_gain", "x2_gain"};
  const char *offsets[2] = {"x1_offset", "x2_offset"};
  for (std::size_t i = 0; i < 2; ++i) {
    plant.calibration[i].gain = number(params, gains[i]);
    plant.calibration[i].offset = number(params, offsets[i]);
    if (plant.calibration[i].gain == 0.0)
      reject("parameter '" + std::string(gains[i]) + "' is 0: every reading would give the same level");
  }
  plant.u_min = number(params, "u_min");
  plant.u_max = number(params, "u_max");
  if (!(plant.u_min < plant.u_max))
    reject("u_min (" + num(plant.u_min) + " V) must be below u_max (" + num(plant.u_max) + " V)");
  plant.safe_input = number(params, "safe_input");
  if (plant.safe_input < plant.u_min || plant.safe_input > plant.u_max)
    reject("safe_input (" + num(plant.safe_input) + " V) must lie in [u_min, u_max] = [" + num(plant.u_min) + ", " +
           num(plant.u_max) + "] V");
  plant.level_max_nominal = number(params, "level_max_nominal");
  read_level_ranges(params, plant);
  plant.drain_on_reset = number(params, "drain_on_reset") != 0.0;
  plant.drain_level_cm = number(params, "drain_level");
  plant.drain_timeout_s = number(params, "drain_timeout");
  return c;
}

}  // namespace aidrl::serial_rig
