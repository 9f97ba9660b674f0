/**
 * @file emulator_main.cpp
 * aidrl-rig-emulator: a double-tank rig on a pseudo-terminal, for trying
 * the serial_rig driver without hardware and for its tests.
 *
 *     aidrl-rig-emulator --lockstep --link /tmp/aidrl-rig
 *
 * prints the device to open on its first line and serves the rig protocol
 * (docs/rig-protocol.md) until Ctrl-C.
 */
#include "emulator_loop.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>

namespace {

using aidrl::serial_rig::emulator::EmulatorOptions;

void add_line_options(CLI::App &app, EmulatorOptions &o, std::string &dialect) {
  app.add_flag("--lockstep", o.firmware.lockstep,
               "Time advances one sample period per SET/GET cycle instead of with the wall clock "
               "(the driver needs lockstep = true)");
  app.add_option("--dialect", dialect, "Wire format")
      ->check(CLI::IsMember({"aidrl", "plain"}))
      ->capture_default_str();
  app.add_option("--link", o.link,
                 "Keep a symlink at this path pointing at the current pty (stable name across "
                 "hang-ups, like /dev/serial/by-id)");
  app.add_flag("--control", o.control,
               "Read control commands on stdin (state | fault SPEC | quit) and exit at its end");
  app.add_flag("-v,--verbose", o.verbose, "Log every request and reply on stderr");
  app.add_option("--fault", o.faults,
                 "Fault to inject (repeatable): drop N | delay MS [N] | corrupt N | split N | "
                 "wrongseq N | stale N | garbage N | badcrc N | forge CMD N BODY | hangup N MS | "
                 "exit N");
  app.add_option("--split-gap-ms", o.split_gap_ms, "Gap between the fragments of a split reply")
      ->capture_default_str();
}

void add_process_options(CLI::App &app, EmulatorOptions &o) {
  auto &m = o.physics.model;
  auto *process = "Process (docs/canonical-task.md, may differ from the simulator's)";
  app.add_option("--x1", o.physics.initial.x1, "Initial level of the upper tank (cm)")
      ->group(process)
      ->capture_default_str();
  app.add_option("--x2", o.physics.initial.x2, "Initial level of the lower tank (cm)")
      ->group(process)
      ->capture_default_str();
  app.add_option("--c1", m.c1, "Outlet area over cross-section, upper tank")
      ->group(process)
      ->capture_default_str();
  app.add_option("--c2", m.c2, "Outlet area over cross-section, lower tank")
      ->group(process)
      ->capture_default_str();
  app.add_option("--g", m.g, "Gravitational acceleration (cm/s^2)")->group(process)->capture_default_str();
  app.add_option("--k", m.k, "Pump constant over cross-section (cm/(V*s))")
      ->group(process)
      ->capture_default_str();
  app.add_option("--u-max", m.u_max, "Highest pump voltage (V); SET is clamped to [0, u-max]")
      ->group(process)
      ->capture_default_str();
  app.add_option("--height", m.overflow_level, "Tank height (cm): a tank spills above it; 0 = no overflow")
      ->group(process)
      ->capture_default_str();
  app.add_option("--spill-to-lower", m.overflow_to_lower,
                 "Fraction of the upper tank's spill that falls into the lower tank")
      ->group(process)
      ->capture_default_str();
  app.add_option("--sample-time", m.sample_time, "Sample period of lock-step mode (s)")
      ->group(process)
      ->capture_default_str();
  app.add_option("--substeps", m.substeps, "RK4 substeps per sample in lock-step mode")
      ->group(process)
      ->capture_default_str();
  app.add_option("--process-noise", m.process_noise_std, "Std of the level noise added per sample (cm)")
      ->group(process)
      ->capture_default_str();
  app.add_option("--tick", o.physics.tick_s, "Integration step in real-time mode (s)")
      ->group(process)
      ->capture_default_str();
}

void add_sensor_options(CLI::App &app, EmulatorOptions &o) {
  auto &s = o.physics.sensors;
  auto *sensors = "Sensors: volts = offset + gain * level + noise, clipped to [0, sensor-max]";
  app.add_option("--sensor-gain1", s.gain_v_per_cm[0], "Sensor 1 gain (V/cm)")
      ->group(sensors)
      ->capture_default_str();
  app.add_option("--sensor-offset1", s.offset_v[0], "Sensor 1 offset (V)")
      ->group(sensors)
      ->capture_default_str();
  app.add_option("--sensor-gain2", s.gain_v_per_cm[1], "Sensor 2 gain (V/cm)")
      ->group(sensors)
      ->capture_default_str();
  app.add_option("--sensor-offset2", s.offset_v[1], "Sensor 2 offset (V)")
      ->group(sensors)
      ->capture_default_str();
  app.add_option("--sensor-noise", s.noise_v, "Sensor noise standard deviation (V)")
      ->group(sensors)
      ->capture_default_str();
  app.add_option("--sensor-max", s.max_v, "Top of the sensor range (V)")
      ->group(sensors)
      ->capture_default_str();
  app.add_option("--seed", o.physics.seed, "Seed of all noise")->group(sensors)->capture_default_str();
}

void add_firmware_options(CLI::App &app, EmulatorOptions &o) {
  auto *firmware = "Firmware";
  app.add_option("--identity", o.firmware.identity, "Product name reported by ID")
      ->group(firmware)
      ->capture_default_str();
  app.add_option("--firmware", o.firmware.firmware, "Firmware version reported by ID")
      ->group(firmware)
      ->capture_default_str();
  app.add_option("--channels", o.firmware.channels, "Sensor channels reported by ID")
      ->group(firmware)
      ->capture_default_str();
  app.add_option("--watchdog-ms", o.firmware.watchdog_ms, "Watchdog timeout at power-on (0 = off until WDT)")
      ->group(firmware)
      ->capture_default_str();
}

}  // namespace

int main(int argc, char **argv) {
  EmulatorOptions o;
  std::string dialect = "aidrl";
  CLI::App app{
      "aidrl-rig-emulator: an emulated double-tank rig on a pseudo-terminal. Prints the device path on "
      "its first line of output, then answers the rig protocol (docs/rig-protocol.md)."};
  add_line_options(app, o, dialect);
  add_process_options(app, o);
  add_sensor_options(app, o);
  add_firmware_options(app, o);

  CLI11_PARSE(app, argc, argv);
  o.firmware.framing =
      dialect == "plain" ? aidrl::serial_rig::Framing::plain : aidrl::serial_rig::Framing::sequenced;
  try {
    return aidrl::serial_rig::emulator::run_emulator(o);
  } catch (const std::exception &e) {
    // The one place the program's name goes in front of a setup failure.
    std::fprintf(stderr, "aidrl-rig-emulator: %s\n", e.what());
    return 2;
  }
}
