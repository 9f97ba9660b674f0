// The serial_rig plugin through its C table, loaded by the one plugin host
// (aidrl::PluginHost) the way the core loads it, against a lock-step emulator: descriptor and schema, info
// flags, reset without a state, step, safe_stop, destroy, and the status
// codes and messages of the failures a manifest user meets first.
#include "emulator_process.hpp"
#include "support/descriptor_checks.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/plugin_host.hpp>
#include <aidrl/plugin.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <string>

using aidrl::PluginHost;
using rig_test::EmulatorProcess;

namespace {

const aidrl_plant_api &api_of(const aidrl_plugin_descriptor &d) {
  return *static_cast<const aidrl_plant_api *>(d.api);
}

/** The plugin in a host, its parameters at the schema's defaults but for
 *  short timeouts, and the instance create() made. */
struct AbiFixture {
  AbiFixture() : host(AIDRL_SERIAL_RIG_PLUGIN), api(host.plant_api()) {
    host.set("lockstep", 1.0);
    host.set("reply_timeout", 0.05);
    host.set("reopen_timeout", 0.2);
  }
  /** create() with the host's parameters; plant and err hold the outcome. */
  aidrl_status create() {
    instance.emplace(host.create_plant());
    plant = instance->get();
    err = instance->error();
    return instance->status();
  }
  /** destroy() now, as the core does at the end of a session. */
  void destroy() {
    instance->destroy();
    plant = nullptr;
  }

  PluginHost host;
  const aidrl_plant_api &api;
  std::optional<aidrl::PlantInstance> instance;
  aidrl_plant *plant = nullptr;
  std::string err;
};

}  // namespace

TEST_CASE("serial_rig abi: descriptor and parameter schema", "[serial_rig][abi]") {
  PluginHost host(AIDRL_SERIAL_RIG_PLUGIN);
  const aidrl_plugin_descriptor *d = &host.descriptor();
  aidrl_test::check_descriptor(d, AIDRL_KIND_PLANT, "serial_rig");
  const aidrl_plant_api &api = api_of(*d);
  CHECK(api.struct_size == sizeof(aidrl_plant_api));
  CHECK(api.safe_stop != nullptr);  // a real device must offer it
  CHECK(api.set_param == nullptr);  // nothing to vary on hardware
  for (const char *key :
       {"device", "baud", "parity", "stop_bits", "dialect", "lockstep", "sample_time", "x1_gain", "x1_offset",
        "x2_gain", "x2_offset", "u_min", "u_max", "safe_input", "drain_on_reset", "watchdog_timeout",
        "reply_timeout", "max_retries", "reopen_timeout"})
    CHECK(aidrl_test::find_param(*d, key) != nullptr);
  const aidrl_param_info *device = aidrl_test::find_param(*d, "device");
  REQUIRE(device != nullptr);
  CHECK(device->type == AIDRL_PARAM_STRING);
  const aidrl_param_info *dialect = aidrl_test::find_param(*d, "dialect");
  REQUIRE(dialect != nullptr);
  CHECK(std::string(dialect->choices) == "aidrl|plain");
}

TEST_CASE("serial_rig abi: a session against the emulator", "[serial_rig][abi]") {
  EmulatorProcess emu({"--lockstep", "--x1", "4.5", "--x2", "2.5"});
  AbiFixture f;
  f.host.set("device", emu.device());
  REQUIRE(f.create() == AIDRL_OK);
  const aidrl_plant_info *info = f.api.info(f.plant);
  REQUIRE(info != nullptr);
  CHECK(info->flags == AIDRL_PLANT_FLAG_REALTIME);  // not a simulator
  CHECK(info->n_state == 2);
  CHECK(info->n_output == 1);
  CHECK(info->n_input == 1);
  CHECK(info->sample_time_s == 2.0);
  CHECK(info->input_min[0] == 0.0);
  CHECK(info->input_max[0] == 10.0);
  CHECK(info->input_safe[0] == 0.0);
  CHECK(std::string(info->state_units[0]) == "cm");
  CHECK(std::string(info->input_units[0]) == "V");

  double x[2] = {-1, -1}, y[1] = {-1}, ua[1] = {-1};
  const double x0[2] = {1.0, 1.0};
  CHECK(f.api.reset(f.plant, 1, x0, 2, x, y) == AIDRL_E_INVALID_ARG);
  CHECK_THAT(f.api.last_error(f.plant), Catch::Contains("x0 must be NULL"));
  REQUIRE(f.api.reset(f.plant, 1, nullptr, 0, x, y) == AIDRL_OK);
  CHECK(std::string(f.api.last_error(f.plant)).empty());
  CHECK(std::abs(x[0] - 4.5) < 0.06);
  CHECK(std::abs(x[1] - 2.5) < 0.06);
  CHECK(y[0] == x[1]);

  const double u[1] = {12.0};
  REQUIRE(f.api.step(f.plant, u, 1, x, y, ua) == AIDRL_OK);
  CHECK(ua[0] == 10.0);
  CHECK(emu.state().at("pump") == 10.0);
  CHECK(f.api.step(f.plant, u, 2, x, y, ua) == AIDRL_E_INVALID_ARG);
  const double bad[1] = {NAN};
  CHECK(f.api.step(f.plant, bad, 1, x, y, ua) == AIDRL_E_INVALID_ARG);
  CHECK(emu.state().at("pump") == 10.0);  // nothing was sent

  CHECK(f.api.safe_stop(f.plant) == AIDRL_OK);
  CHECK(emu.state().at("pump") == 0.0);
  const double u2[1] = {3.0};
  REQUIRE(f.api.step(f.plant, u2, 1, x, y, ua) == AIDRL_OK);
  CHECK(emu.state().at("pump") == 3.0);
  f.destroy();
  const auto s = emu.state();
  CHECK(s.at("pump") == 0.0);
  CHECK(s.at("cmd") == 0.0);
}

TEST_CASE("serial_rig abi: a missing device is an I/O error naming the path", "[serial_rig][abi]") {
  AbiFixture f;
  f.host.set("device", "/dev/aidrl-missing-rig");
  CHECK(f.create() == AIDRL_E_IO);
  CHECK(f.plant == nullptr);
  CHECK_THAT(std::string(f.err),
             Catch::Contains("'/dev/aidrl-missing-rig'") && Catch::Contains("No such file"));
}

TEST_CASE("serial_rig abi: a wrong identity is refused", "[serial_rig][abi]") {
  EmulatorProcess emu({"--lockstep", "--identity", "SOMETHING-ELSE"});
  AbiFixture f;
  f.host.set("device", emu.device());
  CHECK(f.create() == AIDRL_E_VERSION);
  CHECK_THAT(std::string(f.err), Catch::Contains("SOMETHING-ELSE") && Catch::Contains("expected_identity"));
  const auto s = emu.state();
  CHECK(s.at("commands") == 1);  // only ID: nothing else to a device we do not know
  CHECK(s.at("pump") == 0.0);
}

TEST_CASE("serial_rig abi: a timeout mid-episode, then recovery after reset", "[serial_rig][abi]") {
  EmulatorProcess emu({"--lockstep"});
  AbiFixture f;
  f.host.set("device", emu.device());
  f.host.set("max_retries", 1.0);
  REQUIRE(f.create() == AIDRL_OK);
  double x[2], y[1], ua[1];
  REQUIRE(f.api.reset(f.plant, 0, nullptr, 0, x, y) == AIDRL_OK);
  const double u[1] = {5.0};
  emu.fault("drop 2");  // both attempts at SET
  CHECK(f.api.step(f.plant, u, 1, x, y, ua) == AIDRL_E_TIMEOUT);
  const std::string message = f.api.last_error(f.plant);
  CHECK_THAT(message, Catch::Contains("no valid reply") && Catch::Contains("to SET") &&
                          Catch::Contains("pump was set to the safe input"));
  CHECK(emu.state().at("pump") == 0.0);
  CHECK(f.api.reset(f.plant, 0, nullptr, 0, x, y) == AIDRL_OK);
  CHECK(f.api.step(f.plant, u, 1, x, y, ua) == AIDRL_OK);
  CHECK(emu.state().at("pump") == 5.0);
  f.destroy();
  CHECK(emu.state().at("pump") == 0.0);
}

TEST_CASE("serial_rig abi: parameter errors name the key", "[serial_rig][abi]") {
  AbiFixture f;
  f.host.set("device", "/dev/null");
  // A value outside the schema's choices: the host refuses it, as a manifest's.
  CHECK_THROWS_AS(f.host.set("dialect", "modbus"), aidrl::ManifestError);
  CHECK_THROWS_WITH(f.host.set("dialect", "modbus"), Catch::Contains("dialect") && Catch::Contains("modbus"));
  // A relation the schema cannot express: the plugin refuses it.
  f.host.set("u_min", 5.0);
  f.host.set("u_max", 1.0);
  CHECK(f.create() == AIDRL_E_INVALID_ARG);
  CHECK_THAT(std::string(f.err), Catch::Contains("u_min"));
}

// The SDK's function table around the driver: the wrapper refuses what the
// call order or the arguments' shape make wrong, before the rig hears of
// it, and messages carry no prefix of their own (the host adds one).

TEST_CASE("serial_rig abi: step before the first reset is refused and sends nothing", "[serial_rig][abi]") {
  EmulatorProcess emu({"--lockstep"});
  AbiFixture f;
  f.host.set("device", emu.device());
  REQUIRE(f.create() == AIDRL_OK);
  const double commands = emu.state().at("commands");  // ID, WDT, STOP
  double x[2], y[1], ua[1];
  const double u[1] = {5.0};
  CHECK(f.api.step(f.plant, u, 1, x, y, ua) == AIDRL_E_BAD_STATE);
  CHECK_THAT(f.api.last_error(f.plant), Catch::StartsWith("step before the first reset"));
  CHECK(emu.state().at("commands") == commands);
  CHECK(emu.state().at("pump") == 0.0);
  REQUIRE(f.api.reset(f.plant, 0, nullptr, 0, x, y) == AIDRL_OK);
  CHECK(f.api.step(f.plant, u, 1, x, y, ua) == AIDRL_OK);
  CHECK(emu.state().at("pump") == 5.0);
}

TEST_CASE("serial_rig abi: bad arguments are refused by the wrapper with the pump left alone",
          "[serial_rig][abi]") {
  EmulatorProcess emu({"--lockstep"});
  AbiFixture f;
  f.host.set("device", emu.device());
  REQUIRE(f.create() == AIDRL_OK);
  double x[2], y[1], ua[1];
  REQUIRE(f.api.reset(f.plant, 0, nullptr, 0, x, y) == AIDRL_OK);
  const double u[1] = {4.0};
  REQUIRE(f.api.step(f.plant, u, 1, x, y, ua) == AIDRL_OK);
  const double commands = emu.state().at("commands");
  CHECK(f.api.step(f.plant, nullptr, 1, x, y, ua) == AIDRL_E_INVALID_ARG);
  CHECK(std::string(f.api.last_error(f.plant)) == "u is NULL");
  CHECK(f.api.step(f.plant, u, 1, x, y, nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(std::string(f.api.last_error(f.plant)) == "u_applied is NULL");
  CHECK(f.api.reset(f.plant, 0, nullptr, 0, nullptr, y) == AIDRL_E_INVALID_ARG);
  CHECK(std::string(f.api.last_error(f.plant)) == "x is NULL");
  const double x0[2] = {1.0, 1.0};
  CHECK(f.api.reset(f.plant, 0, x0, 2, x, y) == AIDRL_E_INVALID_ARG);
  CHECK_THAT(f.api.last_error(f.plant), Catch::StartsWith("a real rig cannot be put into a given state"));
  CHECK(emu.state().at("commands") == commands);  // none of them reached the rig
  CHECK(emu.state().at("pump") == 4.0);
  f.destroy();  // destroy still stops the pump
  CHECK(emu.state().at("pump") == 0.0);
}

TEST_CASE("serial_rig abi: messages carry no prefix of the plugin's own", "[serial_rig][abi]") {
  AbiFixture f;
  f.host.set("device", "/dev/aidrl-missing-rig");
  CHECK(f.create() == AIDRL_E_IO);
  CHECK_THAT(std::string(f.err), Catch::StartsWith("cannot open serial device '/dev/aidrl-missing-rig'"));
  f.host.set("device", "/dev/null");
  f.host.set("u_min", 5.0);
  f.host.set("u_max", 1.0);
  CHECK(f.create() == AIDRL_E_INVALID_ARG);
  CHECK(std::string(f.err) == "u_min (5 V) must be below u_max (1 V)");
}
