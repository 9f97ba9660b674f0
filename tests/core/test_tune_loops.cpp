// `aidrl tune` on a prior with one loop per input: every loop's gains in one
// search on the cost summed over outputs, the values reported per loop (the
// core's TuneReport, the text and --json output of the CLI), the tuned
// manifest written with lists, and a plant failure during tune() named once.
#include "test_support.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/session.hpp>
#include <aidrl/core/tuning.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

using namespace aidrl;
using namespace aidrl_test;
using Catch::Contains;

namespace {

// The fixture plant twin_lag (outputs left in cm, right in degC; inputs
// u_left in V, u_right in %) under a PI prior that starts as a P law with
// one gain for both loops.
const char *const kTwinManifest = R"(
[plant]
plugin = "twin_lag"
[prior]
plugin = "pi_controller"
kp = 0.5
ki = 0.0
u0 = 0.0
kp_max = 20.0
ki_max = 2.0
tune_max_evaluations = 60
[task]
episode_steps = 30
[tuning]
episodes = 4
[evaluation]
count = 4
)";

}  // namespace

TEST_CASE("tune: a two-loop PI prior is tuned on the summed cost and reported per loop", "[tuning][loops]") {
  TempDir dir;
  CapturingLogger log;
  Session s(parse_manifest(kTwinManifest, dir.path()), fixture_options(&log));
  REQUIRE(s.plant().info().n_input == 2);
  const TuneReport r = tune_prior(s);
  // The single kp of the manifest is both loops'.
  CHECK(r.before.at("kp") == std::vector<double>{0.5, 0.5});
  CHECK(r.before.at("ki") == std::vector<double>{0.0, 0.0});
  CHECK(r.before.at("tracking_gain") == std::vector<double>{0.01});
  REQUIRE(r.after.at("kp").size() == 2);
  REQUIRE(r.after.at("ki").size() == 2);
  CHECK(r.after.at("kp")[1] == s.prior()->get_param("kp[1]"));
  CHECK(r.after.at("ki")[0] == s.prior()->get_param("ki"));
  CHECK(r.after.at("ki") != r.before.at("ki"));
  CHECK(r.cost_after < 0.8 * r.cost_before);
  // Per output, and summed.
  REQUIRE(r.output_cost_before.size() == 2);
  REQUIRE(r.output_cost_after.size() == 2);
  CHECK(r.output_cost_before[0] + r.output_cost_before[1] == Approx(r.cost_before).epsilon(1e-12));
  CHECK(r.output_cost_after[0] + r.output_cost_after[1] == Approx(r.cost_after).epsilon(1e-12));
  // The tuned manifest spells out every loop, and reading it back gives the
  // tuned prior.
  const std::string tuned = s.resolved_manifest_with_prior(r.after);
  CHECK_THAT(tuned,
             Contains("kp = [" + format_value(ParamValue{AIDRL_PARAM_REAL, r.after.at("kp")[0], {}, {}, 0})));
  write_text(dir.file("tuned.toml"), tuned);
  Session again(Manifest::load(dir.file("tuned.toml")), fixture_options(&log));
  CHECK(again.prior()->get_param("kp[1]") == r.after.at("kp")[1]);
  CHECK(again.evaluate().returns == s.evaluate().returns);
}

TEST_CASE("tune: the same manifest tunes both loops to the same gains", "[tuning][loops]") {
  TempDir dir;
  CapturingLogger log;
  const auto tuned_gains = [&] {
    Session s(parse_manifest(kTwinManifest, dir.path()), fixture_options(&log));
    return tune_prior(s).after;
  };
  CHECK(tuned_gains() == tuned_gains());
}

TEST_CASE("tune: a plant failure during tune() names the plant once", "[tuning][loops]") {
  TempDir dir;
  CapturingLogger log;
  Session s(parse_manifest(R"(
[plant]
plugin = "lag_plant"
fail_after_total_steps = 45  # the host's own 40 steps before tune() pass
[prior]
plugin = "pi_controller"
[task]
episode_steps = 10
[tuning]
episodes = 2
[evaluation]
count = 2
)",
                           dir.path()),
            fixture_options(&log));
  try {
    tune_prior(s);
    FAIL("no error");
  } catch (const PluginCallError &e) {
    const std::string what = e.what();
    CHECK(e.status() == AIDRL_E_IO);
    CHECK_THAT(what, Contains("prior 'pi_controller': tune"));
    CHECK_THAT(what, Contains("the tuning plant's step failed with status"));
    CHECK_THAT(what, Contains("(caused by plant 'lag_plant': step"));
    CHECK_THAT(what, !Contains("plant: plant"));
    CHECK(what.find("plant 'lag_plant'") == what.rfind("plant 'lag_plant'"));  // once
  }
}

TEST_CASE("aidrl tune prints and writes each loop's gains", "[tuning][loops][cli]") {
  TempDir dir;
  const std::string manifest = dir.file("twin.toml"), out = dir.file("twin.tuned.toml");
  write_text(manifest, kTwinManifest);
  const std::string args = "tune " + shell_quote(manifest) + " --plugin-path " + shell_quote(fixture_dir()) +
                           " --out " + shell_quote(out);

  SECTION("--json: the values per loop, per output and summed") {
    const CommandResult r = run_command(shell_quote(cli_path()) + " " + args + " --json", false);
    REQUIRE(r.exit_status == 0);
    const nlohmann::json j = nlohmann::json::parse(r.output);
    CHECK(j.at("parameters_before").at("kp") == nlohmann::json({0.5, 0.5}));
    CHECK(j.at("parameters_before").at("tracking_gain") == 0.01);  // a REAL parameter stays a number
    REQUIRE(j.at("loops").size() == 2);
    CHECK(j.at("loops")[1].at("input") == "u_right");
    CHECK(j.at("loops")[1].at("parameters_before").at("kp") == 0.5);
    CHECK(j.at("loops")[1].at("parameters_after").at("kp") == j.at("parameters_after").at("kp")[1]);
    CHECK(j.at("output_unit") == "mixed");
    REQUIRE(j.at("outputs").size() == 2);
    CHECK(j.at("outputs")[0].at("name") == "left");
    const double before = j.at("tuning_cost_before").get<double>();
    CHECK(j.at("outputs")[0].at("tuning_cost_before").get<double>() +
              j.at("outputs")[1].at("tuning_cost_before").get<double>() ==
          Approx(before).epsilon(1e-12));
    CHECK(j.at("tuning_cost_after").get<double>() < before);
    CHECK(!j.contains("tuning_cost_before_cm"));
    CHECK_THAT(read_text(out), Contains("kp = [") && Contains("ki = ["));
  }
  SECTION("text: a block per loop, the cost per output") {
    const CommandResult r = run_command(shell_quote(cli_path()) + " " + args, false);
    REQUIRE(r.exit_status == 0);
    CHECK_THAT(r.output,
               Contains("  loop 0 (input u_left):\n    ki ") && Contains("  loop 1 (input u_right):\n"));
    CHECK_THAT(r.output,
               Contains("tuning cost (mean |e| per step on the tuning episodes, summed over outputs): "));
    CHECK_THAT(r.output, Contains("\n    left ") && Contains(" cm\n") && Contains("\n    right ") &&
                             Contains(" degC\n"));
    CHECK_THAT(r.output, !Contains("kp[0]"));
  }
}

TEST_CASE("tune: a plant to tune on is a simulator of the same sizes", "[tuning][loops]") {
  TempDir dir;
  CapturingLogger log;
  SECTION("a real-time plant without [prior.tuning_plant]") {
    Session s(parse_manifest("[plant]\nplugin = \"lag_plant\"\nrealtime = true\n[prior]\nplugin = "
                             "\"pi_controller\"\n[evaluation]\ncount = 1\n",
                             dir.path()),
              fixture_options(&log));
    CHECK_THROWS_WITH(tune_prior(s),
                      Contains("plant 'lag_plant' is a real-time device; name a simulation model "
                               "of it to tune on in [prior.tuning_plant]"));
  }
  SECTION("a tuning plant of other sizes") {
    Session s(parse_manifest("[plant]\nplugin = \"lag_plant\"\n[prior]\nplugin = \"pi_controller\"\n"
                             "[prior.tuning_plant]\nplugin = \"twin_lag\"\n[evaluation]\ncount = 1\n",
                             dir.path()),
              fixture_options(&log));
    CHECK_THROWS_WITH(tune_prior(s),
                      Contains("[prior.tuning_plant] 'twin_lag' has n_state = 2, n_output = 2, "
                               "n_input = 2, but [plant] 'lag_plant' has n_state = 2, "
                               "n_output = 1, n_input = 1; tune on a model of the same plant"));
  }
}
