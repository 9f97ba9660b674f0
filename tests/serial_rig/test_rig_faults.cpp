// Every injected fault is either survived (the step still returns the
// emulator's levels, and the counters say what happened) or fails cleanly
// with the right status code and a message, and the pump is off at the end
// either way. Reply timeout 50 ms, 3 retries (fixture).
#include "rig_fixture.hpp"
#include "support/files.hpp"

#include <chrono>
#include <thread>

using rig_test::check_matches;
using rig_test::check_pump_off;
using rig_test::error_of;
using rig_test::RigFixture;

TEST_CASE("serial_rig faults: dropped replies are retried", "[serial_rig][faults]") {
  RigFixture f;
  auto plant = f.connect();
  plant->reset();
  f.emu.fault("drop 2");  // the first two answers to SET
  const auto r = plant->step(4.0);
  check_matches(r.measurement, f.emu);
  CHECK(f.emu.state().at("pump") == 4.0);
  CHECK(plant->link_counters().timeouts == 2);
  CHECK(plant->link_counters().retries == 2);
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig faults: a rig that stops answering gives a timeout, pump off", "[serial_rig][faults]") {
  RigFixture f;
  f.host.set("max_retries", 1.0);
  auto plant = f.connect();
  plant->reset();
  f.emu.fault("drop 2");  // both attempts at SET; the emergency STOP gets through
  const auto e = error_of([&] { plant->step(4.0); });
  CHECK(e.code() == AIDRL_E_TIMEOUT);
  CHECK_THAT(e.what(),
             Catch::Contains("no valid reply from '" + f.emu.device() + "' to SET after 2 attempt(s)") &&
                 Catch::Contains("2 timed out") && Catch::Contains("pump was set to the safe input"));
  const auto s = f.emu.state();
  CHECK(s.at("pump") == 0.0);
  CHECK(s.at("cmd") == 0.0);  // by the driver's STOP, not by a watchdog
  CHECK(f.host.logged("ERROR: no valid reply"));
  // The instance is usable after a successful reset (the ABI's promise).
  check_matches(plant->reset(), f.emu);
  check_matches(plant->step(1.0).measurement, f.emu);
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig faults: a corrupted reply is discarded and the request resent",
          "[serial_rig][faults]") {
  RigFixture f;
  auto plant = f.connect();
  plant->reset();
  f.emu.fault("corrupt 1");
  check_matches(plant->step(3.0).measurement, f.emu);
  CHECK(plant->link_counters().corrupt_replies == 1);
  CHECK(plant->link_counters().timeouts == 0);  // resent at once, no waiting
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig faults: a line that only delivers garbage is an I/O error", "[serial_rig][faults]") {
  RigFixture f;
  auto plant = f.connect();
  plant->reset();
  f.emu.fault("corrupt 6");  // four for SET, two for the emergency STOP
  const auto e = error_of([&] { plant->step(3.0); });
  CHECK(e.code() == AIDRL_E_IO);
  CHECK_THAT(e.what(), Catch::Contains("4 corrupt") && Catch::Contains("checksum mismatch"));
  check_pump_off(f.emu);
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig faults: replies in fragments are reassembled", "[serial_rig][faults]") {
  RigFixture f;
  auto plant = f.connect();
  plant->reset();
  f.emu.fault("split 4");
  for (int k = 0; k < 2; ++k) check_matches(plant->step(2.0).measurement, f.emu);
  CHECK(plant->link_counters().retries == 0);
  CHECK(plant->link_counters().corrupt_replies == 0);
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig faults: a reply with a wrong sequence number is discarded", "[serial_rig][faults]") {
  RigFixture f;
  auto plant = f.connect();
  plant->reset();
  f.emu.fault("wrongseq 1");
  check_matches(plant->step(2.0).measurement, f.emu);
  CHECK(plant->link_counters().out_of_sequence == 1);
  CHECK(plant->link_counters().timeouts == 1);  // its own reply never came
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig faults: a stale reply ahead of the right one is skipped", "[serial_rig][faults]") {
  RigFixture f;
  auto plant = f.connect();
  plant->reset();
  f.emu.fault("stale 1");
  check_matches(plant->step(2.0).measurement, f.emu);
  CHECK(plant->link_counters().out_of_sequence == 1);
  CHECK(plant->link_counters().timeouts == 0);
  CHECK(plant->link_counters().retries == 0);
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig faults: line noise before a reply", "[serial_rig][faults]") {
  RigFixture f;
  auto plant = f.connect();
  plant->reset();
  f.emu.fault("garbage 1");
  check_matches(plant->step(2.0).measurement, f.emu);
  CHECK(plant->link_counters().corrupt_replies == 1);
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig faults: a request the rig received damaged is resent", "[serial_rig][faults]") {
  RigFixture f;
  auto plant = f.connect();
  plant->reset();
  f.emu.fault("badcrc 1");
  check_matches(plant->step(2.0).measurement, f.emu);
  CHECK(plant->link_counters().rig_checksum_errors == 1);
  CHECK(plant->link_counters().timeouts == 0);
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig faults: a late reply is not taken for the next one", "[serial_rig][faults]") {
  RigFixture f;
  auto plant = f.connect();
  plant->reset();
  f.emu.fault("delay 70 1");  // later than the 50 ms reply timeout
  check_matches(plant->step(2.0).measurement, f.emu);
  const auto &c = plant->link_counters();
  CHECK(c.timeouts == 1);
  // The late reply arrived while the retry waited (FIFO line): discarded
  // by its seq, or dropped as stale input before the next request.
  CHECK(c.out_of_sequence + c.stale_bytes > 0);
  check_matches(plant->step(2.0).measurement, f.emu);
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig faults: the device goes away and comes back", "[serial_rig][faults][reconnect]") {
  aidrl_test::TempDir dir("rig");
  RigFixture f(rig_test::lockstep_args({"--link", dir.file("rig")}));
  REQUIRE(f.emu.device() == dir.file("rig"));
  auto plant = f.connect();
  plant->reset();
  const double commands_before = f.emu.state().at("commands");
  f.emu.fault("hangup 0 50");  // the next request pulls the cable for 50 ms
  const auto r = plant->step(3.0);
  check_matches(r.measurement, f.emu);
  CHECK(plant->link_counters().disconnects == 1);
  CHECK(plant->link_counters().reconnects == 1);
  CHECK(f.host.logged("reconnected to '" + dir.file("rig") + "'"));
  // After reopening, the driver identified the rig again before resending.
  CHECK(f.emu.state().at("commands") == commands_before + 4);  // ID, WDT, SET, GET
  CHECK(f.emu.state().at("pump") == 3.0);
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig faults: the device goes away for good", "[serial_rig][faults][reconnect]") {
  aidrl_test::TempDir dir("rig");
  RigFixture f(rig_test::lockstep_args({"--link", dir.file("rig")}));
  f.host.set("watchdog_timeout", 0.04).set("reopen_timeout", 0.1);
  auto plant = f.connect();
  plant->reset();
  plant->step(6.0);
  f.emu.fault("hangup 0 -1");
  const auto e = error_of([&] { plant->step(6.0); });
  CHECK(e.code() == AIDRL_E_IO);
  CHECK_THAT(e.what(), Catch::Contains("lost '" + dir.file("rig") + "'") &&
                           Catch::Contains("could not reopen") &&
                           Catch::Contains("pump could not be set to the safe input") &&
                           Catch::Contains("watchdog stops the pump 40 ms after the last command"));
  // The driver could not stop the pump; the rig's watchdog did.
  const auto s = f.emu.state();
  CHECK(s.at("pump") == 0.0);
  CHECK(s.at("wdt_trips") == 1);
  CHECK(s.at("cmd") == 6.0);
  // A later safe_stop reports that it could not confirm the pump is off.
  const auto stop = error_of([&] { plant->safe_stop(); });
  CHECK(stop.code() == AIDRL_E_IO);
  CHECK_THAT(stop.what(), Catch::Contains("could not confirm that the pump is off"));
  plant.reset();
  CHECK(f.host.logged("at shutdown, could not confirm that the pump is off"));
}

TEST_CASE("serial_rig faults: the rig powers off", "[serial_rig][faults][reconnect]") {
  // Through a link that goes with the emulator: reopening its /dev/pts/N
  // by number could reach another test's emulator that got the number
  // (TIOCEXCL does not stop root), and drive that one.
  aidrl_test::TempDir dir("rig");
  RigFixture f(rig_test::lockstep_args({"--link", dir.file("rig")}));
  f.host.set("reopen_timeout", 0.05);
  auto plant = f.connect();
  plant->reset();
  plant->step(5.0);
  f.emu.fault("exit 0");
  const auto e = error_of([&] { plant->step(5.0); });
  CHECK(e.code() == AIDRL_E_IO);
  CHECK_THAT(e.what(), Catch::Contains(f.emu.device()));
  const std::string exit_line = f.emu.wait_exit(2000);
  CHECK_THAT(exit_line, Catch::Contains("reason=fault") && Catch::Contains("pump=0.0000"));
  plant.reset();
}

// Readings outside the physical range. The emulator forges the values of a
// reply and frames them with a valid CRC, as a broken sensor or firmware
// would: the line is intact, what it says is impossible. Default ranges:
// 0..10 cm per tank, 1 cm tolerance, so levels in [-1, 11] cm are accepted;
// calibration 2.5 cm/V - 1.25 cm.

TEST_CASE("serial_rig faults: a reading far outside the physical range fails the step, pump off",
          "[serial_rig][faults][range]") {
  RigFixture f;
  auto plant = f.connect();
  plant->reset();
  f.emu.fault("forge GET 1 1e300 -1e300 0020");  // the finding: OK n 1e300 -1e300
  const auto e = error_of([&] { plant->step(4.0); });
  CHECK(e.code() == AIDRL_E_IO);
  CHECK_THAT(e.what(), Catch::Contains("implausible reading from '" + f.emu.device() + "'") &&
                           Catch::Contains("sensor 1 reads 1e+300, that is x1 = 2.5e+300 cm") &&
                           Catch::Contains("outside the physical range [-1, 11] cm") &&
                           Catch::Contains("x1_level_min = 0, x1_level_max = 10, level_tolerance = 1 cm") &&
                           Catch::Contains("pump was set to the safe input"));
  const auto s = f.emu.state();
  CHECK(s.at("pump") == 0.0);
  CHECK(s.at("cmd") == 0.0);  // by the driver's STOP, not by a watchdog
  CHECK(f.host.logged("ERROR: implausible reading"));
  // Usable again after a successful reset, as after any I/O fault.
  check_matches(plant->reset(), f.emu);
  check_matches(plant->step(1.0).measurement, f.emu);
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig faults: the lower sensor is checked too", "[serial_rig][faults][range]") {
  RigFixture f;
  auto plant = f.connect();
  plant->reset();
  f.emu.fault("forge GET 1 2.3039 -1e300 0020");  // x1 = 4.5 cm is fine
  const auto e = error_of([&] { plant->step(4.0); });
  CHECK(e.code() == AIDRL_E_IO);
  CHECK_THAT(e.what(), Catch::Contains("sensor 2 reads -1e+300, that is x2 = -2.5e+300 cm") &&
                           Catch::Contains("x2_level_min = 0, x2_level_max = 10"));
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig faults: the tolerance admits noise at the rim, not beyond",
          "[serial_rig][faults][range]") {
  RigFixture f;
  auto plant = f.connect();
  plant->reset();
  // 4.88 V -> 10.95 cm and 0.12 V -> -0.95 cm: inside [-1, 11].
  f.emu.fault("forge GET 1 4.88 0.12 0020");
  const auto inside = plant->step(4.0);
  CHECK(inside.measurement.x1 == Approx(10.95).margin(1e-9));
  CHECK(inside.measurement.x2 == Approx(-0.95).margin(1e-9));
  CHECK(f.emu.state().at("pump") == 4.0);
  // 4.92 V -> 11.05 cm: beyond the tolerance.
  f.emu.fault("forge GET 1 4.92 1.0 0020");
  const auto e = error_of([&] { plant->step(4.0); });
  CHECK(e.code() == AIDRL_E_IO);
  CHECK_THAT(e.what(), Catch::Contains("that is x1 = 11.05 cm, outside the physical range [-1, 11] cm"));
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig faults: the physical range follows the parameters", "[serial_rig][faults][range]") {
  RigFixture f;
  f.host.set("x1_level_max", 20.0).set("level_tolerance", 0.5);
  auto plant = f.connect();
  plant->reset();
  f.emu.fault("forge GET 1 8.0 1.0 0020");  // x1 = 18.75 cm: a taller upper tank
  CHECK(plant->step(2.0).measurement.x1 == Approx(18.75).margin(1e-9));
  f.emu.fault("forge GET 1 2.3 0.2 0020");  // x2 = -0.75 cm: below -0.5
  const auto e = error_of([&] { plant->step(2.0); });
  CHECK_THAT(e.what(), Catch::Contains("x2 = -0.75 cm, outside the physical range [-0.5, 10.5] cm"));
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig faults: reset refuses an implausible initial state", "[serial_rig][faults][range]") {
  RigFixture f;
  auto plant = f.connect();
  f.emu.fault("forge GET 1 2.3039 1e9 0000");
  const auto e = error_of([&] { plant->reset(); });
  CHECK(e.code() == AIDRL_E_IO);
  CHECK_THAT(e.what(), Catch::Contains("that is x2 = 2499999998.75 cm") &&
                           Catch::Contains("pump was set to the safe input"));
  check_pump_off(f.emu);
  check_matches(plant->reset(), f.emu);
}

TEST_CASE("serial_rig faults: an applied voltage outside [u_min, u_max] fails the step, pump off",
          "[serial_rig][faults][range]") {
  RigFixture f;
  auto plant = f.connect();
  plant->reset();
  f.emu.fault("forge SET 1 1e300");
  const auto e = error_of([&] { plant->step(4.0); });
  CHECK(e.code() == AIDRL_E_IO);
  CHECK_THAT(e.what(),
             Catch::Contains("implausible reply from '" + f.emu.device() + "' to SET 4.0000 V") &&
                 Catch::Contains("the rig reports applying 1e+300 V, outside [u_min, u_max] = [0, 10] V") &&
                 Catch::Contains("pump was set to the safe input"));
  const auto s = f.emu.state();
  CHECK(s.at("pump") == 0.0);
  CHECK(s.at("cmd") == 0.0);
  // Its rounding is no fault: 10.0005 V for u_max = 10 V.
  plant->reset();
  f.emu.fault("forge SET 1 10.0005");
  CHECK(plant->step(12.0).u_applied == Approx(10.0005).margin(1e-12));
  plant.reset();
  check_pump_off(f.emu);
}

// Line noise in front of intact replies. The intact reply behind the noise
// is the answer: it must be taken, not dropped with the rest of the input
// when the request is resent.

TEST_CASE("serial_rig faults: noise in front of several replies in a row does not abort the step",
          "[serial_rig][faults][noise]") {
  RigFixture f;
  auto plant = f.connect();
  plant->reset();
  // Four: as many as the attempts of one exchange (1 + max_retries 3).
  f.emu.fault("garbage 4");
  const auto r = plant->step(3.0);
  check_matches(r.measurement, f.emu);
  CHECK(f.emu.state().at("pump") == 3.0);
  CHECK(plant->link_counters().timeouts == 0);
  CHECK(plant->link_counters().corrupt_replies >= 1);
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig faults: noise in front of every reply for a whole episode",
          "[serial_rig][faults][noise]") {
  RigFixture f;
  auto plant = f.connect();
  f.emu.fault("garbage 1000000");
  check_matches(plant->reset(), f.emu);
  for (int k = 0; k < 30; ++k) {
    const double u = 2.0 + 0.2 * k;
    const auto r = plant->step(u);
    check_matches(r.measurement, f.emu);
    CHECK(r.u_applied == Approx(u).margin(1e-4));
  }
  const auto &c = plant->link_counters();
  CHECK(c.timeouts == 0);
  CHECK(c.corrupt_replies >= 30);
  // One resend per exchange at most: the reply behind the noise is taken.
  CHECK(c.retries <= c.exchanges);
  CHECK(f.emu.state().at("samples") == 30);
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig faults: a reply still arriving behind noise is taken by the resend",
          "[serial_rig][faults][noise]") {
  // The noise line comes at once, the intact reply behind it in three
  // fragments 15 ms apart: when the driver resends, that reply is not here
  // yet. It must not be dropped as stale input before the resend, and its
  // seq (the first attempt's) must be accepted for the resent request.
  RigFixture f(rig_test::lockstep_args({"--split-gap-ms", "15"}));
  auto plant = f.connect();
  plant->reset();
  f.emu.fault("garbage 1");
  f.emu.fault("split 1");
  const auto r = plant->step(3.0);
  check_matches(r.measurement, f.emu);
  CHECK(r.u_applied == 3.0);
  const auto &c = plant->link_counters();
  CHECK(c.corrupt_replies == 1);  // the noise, nothing else
  CHECK(c.retries == 1);
  CHECK(c.timeouts == 0);
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig faults: a reply a few ms behind noise is waited for rather than resent",
          "[serial_rig][faults][noise]") {
  // The reply arrives in fragments 2 ms apart right behind the noise, as
  // from a USB adapter that passes data on every few ms. With a 0.5 s reply
  // timeout the driver waits up to 50 ms behind an unreadable line, so the
  // reply is taken without a resend.
  RigFixture f(rig_test::lockstep_args({"--split-gap-ms", "2"}));
  f.host.set("reply_timeout", 0.5);
  auto plant = f.connect();
  plant->reset();
  f.emu.fault("garbage 1");
  f.emu.fault("split 1");
  const auto r = plant->step(3.0);
  check_matches(r.measurement, f.emu);
  const auto &c = plant->link_counters();
  CHECK(c.corrupt_replies == 1);  // the noise
  CHECK(c.retries == 0);
  CHECK(c.timeouts == 0);
  plant.reset();
  check_pump_off(f.emu);
}

TEST_CASE("serial_rig emulator: forged replies are checked when asked for",
          "[serial_rig][faults][emulator]") {
  RigFixture f;
  CHECK_THAT(f.emu.command("fault forge GET"), Catch::StartsWith("error usage: forge CMD N [BODY...]"));
  CHECK_THAT(f.emu.command("fault forge GET x 1.0"), Catch::StartsWith("error usage: forge CMD N"));
  // Only replies to the named command are forged, and only N of them.
  f.emu.fault("forge SET 1 7.5000");
  auto plant = f.connect();  // ID, WDT and STOP are answered truly
  plant->reset();
  CHECK(plant->step(2.0).u_applied == 7.5);
  CHECK(f.emu.state().at("pump") == 2.0);  // the command itself ran as sent
  CHECK(plant->step(2.0).u_applied == 2.0);
  plant.reset();
  check_pump_off(f.emu);
}
