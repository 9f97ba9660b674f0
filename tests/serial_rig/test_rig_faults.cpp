// Every injected fault is either survived (the step still returns the
// emulator's levels, and the counters say what happened) or fails cleanly
// with the right status code and a message, and the pump is off at the end
// either way. Reply timeout 50 ms, 3 retries (fixture).
#include "rig_fixture.hpp"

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
  CHECK_THAT(e.what(), Catch::Contains("no valid reply from '" + f.emu.device() + "' to SET after 2 attempt(s)") &&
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

TEST_CASE("serial_rig faults: a corrupted reply is discarded and the request resent", "[serial_rig][faults]") {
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
  rig_test::TempDir dir;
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
  rig_test::TempDir dir;
  RigFixture f(rig_test::lockstep_args({"--link", dir.file("rig")}));
  f.host.set("watchdog_timeout", 0.04).set("reopen_timeout", 0.1);
  auto plant = f.connect();
  plant->reset();
  plant->step(6.0);
  f.emu.fault("hangup 0 -1");
  const auto e = error_of([&] { plant->step(6.0); });
  CHECK(e.code() == AIDRL_E_IO);
  CHECK_THAT(e.what(), Catch::Contains("lost '" + dir.file("rig") + "'") && Catch::Contains("could not reopen") &&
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
  RigFixture f;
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
