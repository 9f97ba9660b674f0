/**
 * @file rig_schema.hpp
 * The serial_rig parameter schema: what a manifest's [plant] section may
 * set, with defaults that fit the rig emulator's defaults and the paper's
 * process (docs/canonical-task.md). The host checks every value against it
 * (type, range, choices) before create; rig_config.cpp reads the values and
 * checks what it cannot express. In a header, as inline constexpr data, so
 * that the plugin's descriptor is a constant like its schema.
 */
#ifndef AIDRL_SERIAL_RIG_RIG_SCHEMA_HPP
#define AIDRL_SERIAL_RIG_RIG_SCHEMA_HPP

#include <aidrl/plugin.h>
#include <aidrl/sdk/param_info.hpp>

namespace aidrl::serial_rig {

/** The parameters; a namespace of their own so that the SDK's
 *  constructors can be named briefly without leaking into the driver's. */
namespace schema {

using sdk::bool_param;
using sdk::int_param;
using sdk::kUnbounded;
using sdk::real_param;
using sdk::text_param;

// clang-format off
inline constexpr aidrl_param_info kParams[] = {
    // The line.
    text_param("device", "/dev/ttyUSB0",
               "Serial device of the rig. Prefer a stable name such as /dev/serial/by-id/...: a USB adapter "
               "may come back under another ttyUSB number after a glitch."),
    int_param("baud", 115200, 1200, 4000000, "1/s",
              "Baud rate of the line (a termios rate: 9600, 115200, ...)."),
    int_param("data_bits", 8, 5, 8, "", "Data bits per character."),
    text_param("parity", "none", "Parity of each character.", "none|even|odd"),
    int_param("stop_bits", 1, 1, 2, "", "Stop bits per character."),
    text_param("flow_control", "none", "Flow control: none, or RTS/CTS hardware handshake.", "none|rtscts"),
    bool_param("exclusive", true,
               "Claim the line with TIOCEXCL so that a second program cannot open the rig and fight over its "
               "pump."),
    real_param("connect_delay", 0.0, 0.0, 60.0, "s",
               "Pause after opening the line before the first request: about 2 s for Arduino boards, which "
               "reset when the port opens."),
    // The protocol.
    text_param("dialect", "aidrl",
               "Wire format: 'aidrl' (sequence numbers and CRC-8, docs/rig-protocol.md) or 'plain' (the same "
               "commands as bare lines, for firmware without checksums).", "aidrl|plain"),
    text_param("expected_identity", "AIDRL-TANK-RIG",
               "Product name the rig must report to ID at connect; a device that reports another is refused. "
               "\"\" accepts any."),
    text_param("cmd_id", "",
               "Request template of the identify command; \"\" keeps the dialect's, \"-\" means none."),
    text_param("reply_id", "",
               "Reply template of the identify command ({id} {fw} {channels}); \"\" keeps the dialect's, "
               "\"-\" means none."),
    text_param("cmd_set", "",
               "Request template of the pump command ({u} in V or {u_mv} in mV); \"\" keeps the dialect's, "
               "\"-\" means none."),
    text_param("reply_set", "",
               "Reply template of the pump command ({u}: the voltage the rig applied); \"\" keeps the "
               "dialect's, \"-\" means none."),
    text_param("cmd_get", "",
               "Request template of the sensor read; 'a;b' for two exchanges; \"\" keeps the dialect's, "
               "\"-\" means none."),
    text_param("reply_get", "",
               "Reply template of the sensor read ({v1} {v2} readings, {status} hex word); \"\" keeps the "
               "dialect's, \"-\" means none."),
    text_param("cmd_stop", "",
               "Request template of the pump-off command; \"\" keeps the dialect's, \"-\" means none."),
    text_param("reply_stop", "",
               "Reply template of the pump-off command; \"\" keeps the dialect's, \"-\" means none."),
    text_param("cmd_wdt", "",
               "Request template of the watchdog command ({ms}); \"\" keeps the dialect's, \"-\" means "
               "none."),
    text_param("reply_wdt", "",
               "Reply template of the watchdog command ({ms}); \"\" keeps the dialect's, \"-\" means none."),
    real_param("reply_timeout", 0.25, 0.001, 60.0, "s",
               "How long to wait for each reply before the request is sent again."),
    int_param("max_retries", 3, 0, 100, "",
              "Attempts after the first before a command fails (timeouts, corrupt or out-of-sequence "
              "replies)."),
    real_param("reopen_timeout", 5.0, 0.0, 3600.0, "s",
               "How long to keep reopening the device after it went away (USB glitch) before failing with an "
               "I/O error."),
    real_param("watchdog_timeout", 5.0, 0.0, 600.0, "s",
               "Rig-side watchdog set at connect: the rig stops the pump when no command arrives for this "
               "long. Must exceed sample_time; 0 disables it (not recommended)."),
    // Timing.
    real_param("sample_time", 2.0, 1e-3, 3600.0, "s",
               "Sample period: each step holds the input for this long."),
    bool_param("lockstep", false,
               "Do not pace in real time: for aidrl-rig-emulator --lockstep, whose time advances one sample "
               "per SET/GET cycle. Never for a real rig."),
    // Calibration: level = gain * reading + offset.
    real_param("x1_gain", 2.5, -kUnbounded, kUnbounded, "cm/V",
               "Calibration of the upper tank's sensor: level per unit of reading."),
    real_param("x1_offset", -1.25, -kUnbounded, kUnbounded, "cm",
               "Calibration of the upper tank's sensor: level at a zero reading."),
    real_param("x2_gain", 2.5, -kUnbounded, kUnbounded, "cm/V",
               "Calibration of the lower tank's sensor: level per unit of reading."),
    real_param("x2_offset", -1.25, -kUnbounded, kUnbounded, "cm",
               "Calibration of the lower tank's sensor: level at a zero reading."),
    // Input and ranges.
    real_param("u_min", 0.0, -kUnbounded, kUnbounded, "V",
               "Lowest pump voltage; inputs are saturated to [u_min, u_max]."),
    real_param("u_max", 10.0, -kUnbounded, kUnbounded, "V",
               "Highest pump voltage; inputs are saturated to [u_min, u_max]."),
    real_param("safe_input", 0.0, -kUnbounded, kUnbounded, "V",
               "Pump voltage that leaves the rig safe, applied on every exit path; 0 is sent as STOP."),
    real_param("level_max_nominal", 10.0, 1e-6, kUnbounded, "cm",
               "Upper end of the nominal level range [0, level_max_nominal] used to normalise observations."),
    // Physical ranges: a measured level outside them is a fault, not a sample.
    real_param("x1_level_min", 0.0, -kUnbounded, kUnbounded, "cm",
               "Lowest level the upper tank can have (empty). A measured level below x1_level_min - "
               "level_tolerance fails the step (AIDRL_E_IO) and stops the pump: a faulty sensor, calibration "
               "or line."),
    real_param("x1_level_max", 10.0, -kUnbounded, kUnbounded, "cm",
               "Highest level the upper tank can have (its rim, where it overflows). A measured level above "
               "x1_level_max + level_tolerance fails the step and stops the pump."),
    real_param("x2_level_min", 0.0, -kUnbounded, kUnbounded, "cm",
               "Lowest level the lower tank can have (empty). A measured level below x2_level_min - "
               "level_tolerance fails the step (AIDRL_E_IO) and stops the pump."),
    real_param("x2_level_max", 10.0, -kUnbounded, kUnbounded, "cm",
               "Highest level the lower tank can have (its rim). A measured level above x2_level_max + "
               "level_tolerance fails the step and stops the pump."),
    real_param("level_tolerance", 1.0, 0.0, kUnbounded, "cm",
               "Margin beyond the physical level ranges still accepted as a measurement: sensor noise and "
               "calibration error of a tank that is empty or at its rim."),
    // Draining at reset.
    bool_param("drain_on_reset", false,
               "At every reset, keep the pump off until both levels are below drain_level, so that episodes "
               "start near empty tanks."),
    real_param("drain_level", 1.0, 0.0, kUnbounded, "cm", "Draining ends when both levels are below this."),
    real_param("drain_timeout", 600.0, 0.0, 86400.0, "s", "Draining that takes longer fails with a timeout."),
};
// clang-format on

}  // namespace schema

/** Pointers to each entry of schema::kParams, as the descriptor holds them. */
inline constexpr auto kRigSchema = sdk::schema_of(schema::kParams);

}  // namespace aidrl::serial_rig

#endif  // AIDRL_SERIAL_RIG_RIG_SCHEMA_HPP
