// The driver (RigPlant, linked directly) against aidrl-rig-emulator in
// lock-step: connect and identity, reset, a 20-step run checked against the
// emulator's true levels and an independent run of the double-tank model,
// dialects, draining, the watchdog, real-time pacing, and the pump being
// off at the end of every test.
#include "double_tank_model.hpp"
#include "rig_fixture.hpp"

#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <climits>
#include <cmath>
#include <thread>

using aidrl::serial_rig::RigPlant;
using rig_test::check_matches;
using rig_test::check_pump_off;
using rig_test::error_of;
using rig_test::RigFixture;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST_CASE("serial_rig driver: identifies the rig at connect and stops its pump", "[serial_rig][driver]") {
  RigFixture f;
  auto plant = f.connect();
  CHECK(plant->identity().id == "AIDRL-TANK-RIG");
  CHECK(plant->identity().firmware == "1.0.0");
  CHECK(plant->identity().channels == 2);
  CHECK(f.host.log().contains("connected to AIDRL-TANK-RIG firmware 1.0.0 (2 channels)"));
  const auto s = f.emu.state();
  CHECK(s.at("commands") == 3);   // ID, WDT, STOP
  CHECK(s.at("wdt_ms") == 5000);  // watchdog_timeout's default
  CHECK(s.at("pump") == 0.0);
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig driver: reset reports the emulator's initial state", "[serial_rig][driver]") {
  RigFixture f;
  auto plant = f.connect();
  const auto m = plant->reset();
  CHECK(std::abs(m.x1 - rig_test::kX1) <= rig_test::kLevelTolerance);
  CHECK(std::abs(m.x2 - rig_test::kX2) <= rig_test::kLevelTolerance);
  CHECK((m.status & aidrl::serial_rig::status_bit::lockstep) != 0);
  CHECK(f.emu.state().at("samples") == 0);  // measuring did not advance time
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig driver: 20 steps follow the emulator within the sensor noise", "[serial_rig][driver]") {
  RigFixture f;
  auto plant = f.connect();
  plant->reset();
  // The emulator's physics is the double-tank model with a 10 cm rim and
  // half of the spill reaching the lower tank; run it here independently.
  aidrl::double_tank::Parameters p;
  p.overflow_level = 10.0;
  p.overflow_to_lower = 0.5;
  const aidrl::double_tank::DoubleTankModel model(p);
  aidrl::sdk::SeededRandom unused(0);
  aidrl::double_tank::Levels x{rig_test::kX1, rig_test::kX2};
  for (int k = 0; k < 20; ++k) {
    // Full pump until the upper tank overflows, then out-of-range inputs
    // (saturated by driver and rig), then a moderate voltage.
    const double u = k < 8 ? 10.0 : k == 8 ? 12.0 : k == 9 ? -1.0 : 3.0;
    const auto r = plant->step(u);
    x = model.step(x, u, unused).levels;
    INFO("step " << k << ", u = " << u);
    CHECK(r.u_applied == Approx(std::min(std::max(u, 0.0), 10.0)));
    const auto s = f.emu.state();
    CHECK(s.at("x1") == Approx(x.x1).margin(1e-6));
    CHECK(s.at("x2") == Approx(x.x2).margin(1e-6));
    CHECK(std::abs(r.measurement.x1 - s.at("x1")) <= rig_test::kLevelTolerance);
    CHECK(std::abs(r.measurement.x2 - s.at("x2")) <= rig_test::kLevelTolerance);
    CHECK(s.at("samples") == k + 1);
  }
  CHECK(plant->counters().steps == 20);
  CHECK(plant->counters().overflow_samples > 0);  // the upper tank reached its rim
  CHECK(f.host.log().contains("upper tank at its rim"));
  CHECK(plant->link_counters().retries == 0);
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig driver: destroying the plant stops the pump", "[serial_rig][driver][safety]") {
  RigFixture f;
  auto plant = f.connect();
  plant->reset();
  plant->step(7.0);
  CHECK(f.emu.state().at("pump") == 7.0);
  plant.reset();
  const auto s = f.emu.state();
  CHECK(s.at("pump") == 0.0);
  CHECK(s.at("cmd") == 0.0);
  CHECK(f.host.log().contains("1 steps, 1 resets, 0 overruns"));
  CHECK_THAT(f.emu.quit(), Catch::Contains("pump=0.0000"));
}

TEST_CASE("serial_rig driver: safe_stop stops the pump and may be repeated", "[serial_rig][driver][safety]") {
  RigFixture f;
  auto plant = f.connect();
  plant->reset();
  plant->step(6.0);
  plant->safe_stop();
  check_pump_off(f.emu);
  plant->safe_stop();
  check_pump_off(f.emu);
  // The rig is usable after a safe stop: the next step sets the pump again.
  plant->step(2.0);
  CHECK(f.emu.state().at("pump") == 2.0);
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig driver: a device that is not the rig is refused at connect",
          "[serial_rig][driver][identity]") {
  SECTION("another product") {
    RigFixture f(rig_test::lockstep_args({"--identity", "OTHER-DEVICE"}));
    const auto e = error_of([&] { f.connect(); });
    CHECK(e.code() == AIDRL_E_VERSION);
    CHECK_THAT(e.what(), Catch::Contains("identifies as 'OTHER-DEVICE 1.0.0 2'") &&
                             Catch::Contains("AIDRL-TANK-RIG") && Catch::Contains(f.emu.device()));
    // Nothing but ID went to it: no STOP to a device we do not know.
    const auto s = f.emu.state();
    CHECK(s.at("commands") == 1);
    CHECK(s.at("pump") == 0.0);
  }
  SECTION("too few sensor channels") {
    RigFixture f(rig_test::lockstep_args({"--channels", "1"}));
    const auto e = error_of([&] { f.connect(); });
    CHECK(e.code() == AIDRL_E_VERSION);
    CHECK_THAT(e.what(), Catch::Contains("1 sensor channel"));
    check_pump_off(f.emu);
  }
}

TEST_CASE("serial_rig driver: a missing device fails with an I/O error naming it", "[serial_rig][driver]") {
  rig_test::DriverHost host;
  host.set("device", "/dev/aidrl-missing-rig");
  const auto e = error_of([&] {
    RigPlant plant(aidrl::serial_rig::read_config(host.services()),
                   aidrl::serial_rig::HostHooks(host.services()));
  });
  CHECK(e.code() == AIDRL_E_IO);
  CHECK_THAT(e.what(), Catch::Contains("'/dev/aidrl-missing-rig'") && Catch::Contains("No such file") &&
                           Catch::Contains("'device'"));
}

TEST_CASE("serial_rig driver: a silent device times out at connect", "[serial_rig][driver]") {
  termios raw{};
  cfmakeraw(&raw);
  int master = -1;
  int slave = -1;
  char name[PATH_MAX] = "";
  REQUIRE(openpty(&master, &slave, name, &raw, nullptr) == 0);
  rig_test::DriverHost host;
  host.set("device", name).set("reply_timeout", 0.03).set("max_retries", 1.0);
  const auto e = error_of([&] {
    RigPlant plant(aidrl::serial_rig::read_config(host.services()),
                   aidrl::serial_rig::HostHooks(host.services()));
  });
  ::close(slave);
  ::close(master);
  CHECK(e.code() == AIDRL_E_TIMEOUT);
  CHECK_THAT(e.what(), Catch::Contains("to ID after 2 attempt(s)") && Catch::Contains(name));
}

TEST_CASE("serial_rig driver: the plain dialect", "[serial_rig][driver][dialect]") {
  RigFixture f(rig_test::lockstep_args({"--dialect", "plain"}));
  f.host.set("dialect", "plain");
  auto plant = f.connect();
  CHECK(plant->identity().id == "AIDRL-TANK-RIG");
  check_matches(plant->reset(), f.emu);
  for (double u : {5.0, 2.0, 0.0}) {
    const auto r = plant->step(u);
    CHECK(r.u_applied == u);
    check_matches(r.measurement, f.emu);
  }
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig driver: templates from the manifest (two reads per sample)",
          "[serial_rig][driver][dialect]") {
  RigFixture f(rig_test::lockstep_args({"--dialect", "plain"}));
  f.host.set("dialect", "plain")
      .set("cmd_get", "GET;GET")
      .set("reply_get", "OK {v1} {*} {*};OK {*} {v2} {status}")
      .set("cmd_set", "SET {u}")
      .set("reply_set", "OK {*}");
  auto plant = f.connect();
  check_matches(plant->reset(), f.emu);
  for (double u : {4.0, 4.0}) {
    const auto r = plant->step(u);
    CHECK(r.u_applied == u);  // the template ignores the rig's echo
    check_matches(r.measurement, f.emu);
  }
  CHECK(f.emu.state().at("samples") == 2);  // the second GET did not advance time
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig driver: reset drains the tanks when asked", "[serial_rig][driver][drain]") {
  RigFixture f({"--lockstep", "--x1", "6", "--x2", "5"});
  f.host.set("drain_on_reset", 1.0).set("drain_level", 1.0);
  auto plant = f.connect();
  const auto m = plant->reset();
  CHECK(m.x1 < 1.0);
  CHECK(m.x2 < 1.0);
  const auto s = f.emu.state();
  CHECK(s.at("x2") < 1.0 + rig_test::kLevelTolerance);
  CHECK(s.at("samples") > 10);
  CHECK(s.at("pump") == 0.0);
  CHECK(f.host.log().contains("drained after"));
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig driver: draining is bounded in time and by the stop flag",
          "[serial_rig][driver][drain]") {
  RigFixture f({"--lockstep", "--x1", "6", "--x2", "5"});
  f.host.set("drain_on_reset", 1.0).set("drain_timeout", 4.0);  // two samples of 2 s
  auto plant = f.connect();
  const auto e = error_of([&] { plant->reset(); });
  CHECK(e.code() == AIDRL_E_TIMEOUT);
  CHECK_THAT(e.what(), Catch::Contains("did not drain below 1 cm within drain_timeout = 4 s"));
  CHECK(f.emu.state().at("samples") == 2);
  f.host.request_stop();
  const auto s = error_of([&] { plant->reset(); });
  CHECK(s.code() == AIDRL_E_DISCARD);
  CHECK_THAT(s.what(), Catch::Contains("stop request"));
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig driver: the rig's watchdog stops the pump when the driver goes silent",
          "[serial_rig][driver][safety]") {
  RigFixture f;
  f.host.set("watchdog_timeout", 0.04);
  auto plant = f.connect();
  plant->reset();
  plant->step(5.0);
  CHECK(f.emu.state().at("pump") == 5.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(90));  // the host hangs
  const auto s = f.emu.state();
  CHECK(s.at("pump") == 0.0);
  CHECK(s.at("wdt_trips") == 1);
  CHECK(s.at("cmd") == 5.0);  // the rig, not the driver, stopped it
  // The next sample reports the trip; the driver counts and warns.
  plant->step(5.0);
  CHECK(plant->counters().watchdog_trips == 1);
  CHECK(f.host.log().contains("watchdog stopped the pump during the last sample"));
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig driver: real-time pacing and overruns", "[serial_rig][driver][realtime]") {
  // A real-time emulator and a 60 ms sample period.
  RigFixture f({"--x1", "4.5", "--x2", "2.5"});
  f.host.set("lockstep", 0.0).set("sample_time", 0.06).set("watchdog_timeout", 0.5);
  auto plant = f.connect();
  plant->reset();
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < 2; ++k) plant->step(3.0);
  const double elapsed = seconds_since(t0);
  CHECK(elapsed >= 2 * 0.06 - 0.005);
  CHECK(elapsed < 2 * 0.06 + 0.15);
  CHECK(plant->counters().overruns == 0);
  CHECK(f.emu.state().at("t") >= 0.1);                          // the emulator's own clock agrees
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the controller is late
  plant->step(3.0);
  CHECK(plant->counters().overruns == 1);
  CHECK(f.host.log().contains("overrun: step() came"));
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig driver: a lock-step setting against a real-time rig is reported",
          "[serial_rig][driver]") {
  RigFixture f({"--x1", "1", "--x2", "1"});  // real time, the driver in lock-step
  auto plant = f.connect();
  plant->reset();
  CHECK(f.host.log().contains("lockstep = true but the rig runs in real time"));
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig driver: inconsistent parameters are refused before connecting",
          "[serial_rig][driver][config]") {
  rig_test::DriverHost host;
  auto code_and_text = [&](const char *needle) {
    const auto e = error_of([&] { aidrl::serial_rig::read_config(host.services()); });
    CHECK(e.code() == AIDRL_E_INVALID_ARG);
    CHECK_THAT(e.what(), Catch::Contains(needle));
  };
  host.set("baud", 12345.0);
  code_and_text("'baud' = 12345");
  host.set("baud", 115200.0).set("watchdog_timeout", 1.0);  // shorter than the 2 s sample
  code_and_text("'watchdog_timeout' = 1 s must exceed sample_time = 2 s");
  host.set("watchdog_timeout", 5.0).set("safe_input", 11.0);
  code_and_text("safe_input (11 V) must lie in [u_min, u_max]");
  host.set("safe_input", 0.0).set("reply_get", "{v1}");
  code_and_text("reply_get");
  host.set("reply_get", "").set("device", "");
  code_and_text("'device' is empty");
}

TEST_CASE("serial_rig driver: physical level ranges are checked before connecting",
          "[serial_rig][driver][config]") {
  rig_test::DriverHost host;
  auto code_and_text = [&](const char *needle) {
    const auto e = error_of([&] { aidrl::serial_rig::read_config(host.services()); });
    CHECK(e.code() == AIDRL_E_INVALID_ARG);
    CHECK_THAT(e.what(), Catch::Contains(needle));
  };
  SECTION("the defaults fit the rig: 0..10 cm per tank, 1 cm tolerance") {
    const auto c = aidrl::serial_rig::read_config(host.services());
    for (const auto &r : c.plant.level_range) {
      CHECK(r.min == 0.0);
      CHECK(r.max == 10.0);
      CHECK(r.tolerance == 1.0);
    }
  }
  SECTION("an empty or reversed range") {
    host.set("x1_level_min", 10.0);
    code_and_text("x1_level_min (10 cm) must be below x1_level_max (10 cm)");
  }
  SECTION("a nominal range beyond the tank") {
    host.set("level_max_nominal", 12.0).set("x1_level_max", 15.0);
    code_and_text("level_max_nominal (12 cm) exceeds x2_level_max (10 cm)");
  }
  SECTION("an infinite tolerance, which the schema's range [0, inf] admits") {
    host.set("level_tolerance", HUGE_VAL);
    code_and_text("parameter 'level_tolerance' must be finite, not inf");
  }
  SECTION("an infinite calibration or input limit") {
    host.set("x2_offset", -HUGE_VAL);
    code_and_text("parameter 'x2_offset' must be finite, not -inf");
    host.set("x2_offset", -1.25).set("u_max", HUGE_VAL);
    code_and_text("parameter 'u_max' must be finite, not inf");
  }
}
