// `aidrl check` passes on every shipped plugin: found by name on the
// search path, and the serial rig against the emulator on a pty.
#include "check_cli.hpp"

#include "support/child_process.hpp"

#include <catch2/catch.hpp>

using Catch::Matchers::Contains;
using check_test::run_check;

namespace {

void require_conforms(const std::string &plugin, const std::vector<std::string> &extra = {}) {
  std::vector<std::string> args = {plugin, "--plugin-path", AIDRL_TEST_BUILD_PLUGIN_DIR};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto run = run_check(args);
  INFO(run.text());
  CHECK(run.failed().empty());
  CHECK(run.order == check_test::kRows);
  CHECK(run.results.at("create") == "PASS");
  CHECK(run.exit_code == 0);
}

}  // namespace

TEST_CASE("the double_tank plant conforms", "[check][shipped]") { require_conforms("double_tank"); }
TEST_CASE("the p_controller prior conforms", "[check][shipped]") { require_conforms("p_controller"); }
TEST_CASE("the pi_controller prior conforms", "[check][shipped]") { require_conforms("pi_controller"); }
TEST_CASE("the ppo learner conforms", "[check][shipped]") { require_conforms("ppo"); }
TEST_CASE("the heater plant conforms", "[check][shipped]") { require_conforms("heater"); }
TEST_CASE("the quadruple_tank plant conforms", "[check][shipped]") { require_conforms("quadruple_tank"); }

#ifdef AIDRL_RIG_EMULATOR
TEST_CASE("the serial_rig plant conforms against the emulator, its device given with --set",
          "[check][shipped]") {
  aidrl_test::SpawnOptions o;
  o.program = AIDRL_RIG_EMULATOR;
  o.args = {"--lockstep", "--seed", "7"};
  o.out = aidrl_test::Stream::pipe();
  aidrl_test::ChildProcess emulator(o);
  const auto line = emulator.read_line(5.0);
  REQUIRE(line.has_value());
  require_conforms("serial_rig", {"--set", "device=" + *line, "--set", "lockstep=true"});
  // The device is a real-time plant: the rows that seed or time a simulator SKIP.
  const auto run = run_check({"serial_rig", "--plugin-path", AIDRL_TEST_BUILD_PLUGIN_DIR, "--set",
                              "device=" + *line, "--set", "lockstep=true"});
  INFO(run.text());
  CHECK_THAT(run.details.at("plant_info"), Contains("real-time"));
  CHECK(run.results.at("determinism") == "SKIP");
  CHECK(run.results.at("step_budget") == "SKIP");
  CHECK(run.results.at("bounds") == "PASS");
}
#endif
