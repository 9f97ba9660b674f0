/**
 * @file rig_config.cpp
 * The serial_rig parameters read into a RigConfig, with the checks the
 * schema (rig_schema.hpp) cannot express.
 */
#include "rig_config.hpp"

#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/format.hpp>
#include <aidrl/sdk/params.hpp>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace aidrl::serial_rig {
namespace {

using sdk::Error;
using sdk::format_number;
using sdk::Params;

[[noreturn]] void reject(const std::string &message) { throw Error(AIDRL_E_INVALID_ARG, message); }

/** A REAL parameter that must be finite. The host has checked its range,
 *  but an unbounded range admits inf, which no calibration, limit or
 *  tolerance can be: an infinite tolerance would accept every reading. */
double finite(const Params &params, const char *name) {
  const double v = params.real(name);
  if (!std::isfinite(v))
    reject("parameter '" + std::string(name) + "' must be finite, not " + format_number(v));
  return v;
}

std::int64_t seconds_to_ns(double s) { return std::llround(s * 1e9); }

PortSettings read_port(const Params &params) {
  PortSettings port;
  port.path = params.text("device");
  if (port.path.empty()) reject("parameter 'device' is empty: name the rig's serial device");
  port.baud = static_cast<int>(params.integer("baud"));
  if (!is_supported_baud(port.baud))
    reject("parameter 'baud' = " + std::to_string(port.baud) +
           " is not a termios baud rate (1200, 2400, ..., 9600, 19200, 38400, 57600, 115200, 230400, ...)");
  port.data_bits = static_cast<int>(params.integer("data_bits"));
  const std::string parity = params.text("parity");
  port.parity = parity == "even" ? Parity::even : parity == "odd" ? Parity::odd : Parity::none;
  port.stop_bits = static_cast<int>(params.integer("stop_bits"));
  port.rtscts = params.text("flow_control") == "rtscts";
  port.exclusive = params.boolean("exclusive");
  return port;
}

/** The dialect with the manifest's template overrides; a template that
 *  does not parse is a parameter error naming its key. */
Dialect read_dialect(const Params &params) {
  std::array<TemplateText, kOpCount> templates;
  for (std::size_t i = 0; i < kOpCount; ++i) {
    const Op op = static_cast<Op>(i);
    templates[i].request = params.text(template_key(op, false).c_str());
    templates[i].reply = params.text(template_key(op, true).c_str());
  }
  try {
    return make_dialect(params.text("dialect"), templates);
  } catch (const std::invalid_argument &e) {
    throw Error(AIDRL_E_INVALID_ARG, e.what());
  }
}

ClientSettings read_client(const Params &params) {
  ClientSettings client;
  client.reply_timeout_ns = seconds_to_ns(params.real("reply_timeout"));
  client.max_retries = static_cast<int>(params.integer("max_retries"));
  client.reopen_timeout_ns = seconds_to_ns(params.real("reopen_timeout"));
  client.connect_delay_ns = seconds_to_ns(params.real("connect_delay"));
  client.expected_identity = params.text("expected_identity");
  client.watchdog_ms = std::llround(params.real("watchdog_timeout") * 1000.0);
  return client;
}

/** The driver sends one command per sample (SET right after the GET), so a
 *  watchdog shorter than a sample would stop the pump in every period. */
void check_watchdog(const Params &params, const PlantSettings &plant) {
  const double watchdog = params.real("watchdog_timeout");
  if (watchdog > 0.0 && !plant.lockstep && watchdog <= plant.sample_time_s)
    reject("parameter 'watchdog_timeout' = " + format_number(watchdog) + " s must exceed sample_time = " +
           format_number(plant.sample_time_s) + " s: the driver commands the rig once per sample");
}

void read_calibration(const Params &params, PlantSettings &plant) {
  const char *gains[2] = {"x1_gain", "x2_gain"};
  const char *offsets[2] = {"x1_offset", "x2_offset"};
  for (std::size_t i = 0; i < 2; ++i) {
    plant.calibration[i].gain = finite(params, gains[i]);
    plant.calibration[i].offset = finite(params, offsets[i]);
    if (plant.calibration[i].gain == 0.0)
      reject("parameter '" + std::string(gains[i]) + "' is 0: every reading would give the same level");
  }
}

/** [u_min, u_max] and the safe input inside it. */
void read_input_range(const Params &params, PlantSettings &plant) {
  plant.u_min = finite(params, "u_min");
  plant.u_max = finite(params, "u_max");
  if (!(plant.u_min < plant.u_max))
    reject("u_min (" + format_number(plant.u_min) + " V) must be below u_max (" + format_number(plant.u_max) +
           " V)");
  plant.safe_input = finite(params, "safe_input");
  if (plant.safe_input < plant.u_min || plant.safe_input > plant.u_max)
    reject("safe_input (" + format_number(plant.safe_input) + " V) must lie in [u_min, u_max] = [" +
           format_number(plant.u_min) + ", " + format_number(plant.u_max) + "] V");
}

/** The physical level range of each tank, checked for order and against
 *  the nominal range (which must lie inside it: set points are drawn there). */
void read_level_ranges(const Params &params, PlantSettings &plant) {
  const double tolerance = finite(params, "level_tolerance");
  for (std::size_t i = 0; i < plant.level_range.size(); ++i) {
    const std::string x = "x" + std::to_string(i + 1);
    const std::string min_key = x + "_level_min";
    const std::string max_key = x + "_level_max";
    PhysicalRange &r = plant.level_range[i];
    r.min = finite(params, min_key.c_str());
    r.max = finite(params, max_key.c_str());
    r.tolerance = tolerance;
    if (!(r.min < r.max))
      reject(min_key + " (" + format_number(r.min) + " cm) must be below " + max_key + " (" +
             format_number(r.max) + " cm)");
    if (plant.level_max_nominal > r.max)
      reject("level_max_nominal (" + format_number(plant.level_max_nominal) + " cm) exceeds " + max_key +
             " (" + format_number(r.max) +
             " cm): the nominal range must lie within the tank's physical "
             "range");
  }
}

PlantSettings read_plant(const Params &params) {
  PlantSettings plant;
  plant.sample_time_s = params.real("sample_time");
  plant.lockstep = params.boolean("lockstep");
  check_watchdog(params, plant);
  read_calibration(params, plant);
  read_input_range(params, plant);
  plant.level_max_nominal = finite(params, "level_max_nominal");
  read_level_ranges(params, plant);
  plant.drain_on_reset = params.boolean("drain_on_reset");
  plant.drain_level_cm = finite(params, "drain_level");
  plant.drain_timeout_s = params.real("drain_timeout");
  return plant;
}

}  // namespace

// Reads every parameter the host has checked against the schema (type,
// range, choices) and checks what the schema cannot say: relations between
// parameters, values a termios line cannot take, finiteness.
RigConfig read_config(const aidrl_host *host) {
  const Params params(host);
  RigConfig c;
  c.port = read_port(params);
  c.dialect = read_dialect(params);
  c.client = read_client(params);
  c.plant = read_plant(params);
  return c;
}

}  // namespace aidrl::serial_rig
