// A driver connected to a lock-step emulator, set up as a manifest would
// (parameters by name through the one plugin host), with short timeouts so
// that fault tests take milliseconds.
#ifndef AIDRL_TESTS_SERIAL_RIG_RIG_FIXTURE_HPP
#define AIDRL_TESTS_SERIAL_RIG_RIG_FIXTURE_HPP

#include "driver_host.hpp"
#include "emulator_process.hpp"
#include "rig_config.hpp"
#include "rig_plant.hpp"

#include <aidrl/plugin_support.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace rig_test {

/** Initial levels every fixture emulator starts from (cm). */
constexpr double kX1 = 4.5;
constexpr double kX2 = 2.5;
/** Level noise of the default sensors: 2.5 cm/V * 0.004 V. */
constexpr double kLevelNoise = 0.01;
/** Agreement of a measured with a true level: 5 sigma of the noise plus
 *  the 4-decimal voltage quantisation (2.5 cm/V * 0.00005 V). */
constexpr double kLevelTolerance = 5 * kLevelNoise + 1.25e-4;

/** Emulator arguments for a lock-step rig at (kX1, kX2), plus extra. */
inline std::vector<std::string> lockstep_args(std::vector<std::string> extra = {}) {
  std::vector<std::string> a = {"--lockstep", "--x1", "4.5", "--x2", "2.5", "--seed", "7"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

/** An emulator and a host whose parameters point the driver at it. */
struct RigFixture {
  explicit RigFixture(const std::vector<std::string> &emulator_args = lockstep_args()) : emu(emulator_args) {
    host.set("device", emu.device());
    host.set("lockstep", 1.0);
    host.set("reply_timeout", 0.05);
    host.set("reopen_timeout", 0.5);
  }

  /** A driver from the host's parameters (connects in its constructor). */
  std::unique_ptr<aidrl::serial_rig::RigPlant> connect() {
    return std::make_unique<aidrl::serial_rig::RigPlant>(aidrl::serial_rig::read_config(host.services()),
                                                         aidrl::serial_rig::HostHooks(host.services()));
  }

  EmulatorProcess emu;
  DriverHost host;
};

/** The aidrl::plugin::Error that body throws; fails the test if none. */
template <class Body>
aidrl::plugin::Error error_of(Body &&body) {
  try {
    body();
  } catch (const aidrl::plugin::Error &e) {
    return e;
  }
  FAIL("expected an aidrl::plugin::Error");
  throw std::logic_error("unreachable");
}

/** The measured levels agree with the emulator's true levels. */
inline void check_matches(const aidrl::serial_rig::Measurement &m, EmulatorProcess &emu) {
  const auto s = emu.state();
  CHECK(std::abs(m.x1 - s.at("x1")) <= kLevelTolerance);
  CHECK(std::abs(m.x2 - s.at("x2")) <= kLevelTolerance);
}

/** The emulated pump is off (applied and commanded). */
inline void check_pump_off(EmulatorProcess &emu) {
  const auto s = emu.state();
  CHECK(s.at("pump") == 0.0);
}

}  // namespace rig_test

#endif  // AIDRL_TESTS_SERIAL_RIG_RIG_FIXTURE_HPP
