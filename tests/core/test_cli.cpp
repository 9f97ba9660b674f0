// The `aidrl` program as a user runs it: figures on stdout (one JSON object
// with --json), files where --csv/--out say, exit status 0 only on success.
#include "test_support.hpp"

#include <aidrl/core/io.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <map>

using namespace aidrl_test;

namespace {

std::string aidrl_command(const std::string &args) { return shell_quote(cli_path()) + " " + args; }

std::string p_prior_manifest() { return shell_quote(source_dir() + "/examples/p_prior.toml"); }

}  // namespace

TEST_CASE("aidrl evaluate --json prints the reference figure and exits 0", "[cli]") {
  TempDir dir;
  const std::string csv = dir.file("per_episode.csv");
  const CommandResult r = run_command(
      aidrl_command("evaluate " + p_prior_manifest() + " --json --csv " + shell_quote(csv)), false);
  REQUIRE(r.exit_status == 0);
  const nlohmann::json j = nlohmann::json::parse(r.output);
  CHECK(j.at("mean_return").get<double>() == Approx(-371.6515).margin(0.01));
  CHECK(j.at("mean_abs_error").get<double>() == Approx(1.858258).margin(1e-5));
  CHECK(j.at("output_unit") == "cm");
  CHECK(j.at("input_unit") == "V");
  CHECK_FALSE(j.contains("outputs"));  // one output: the summed figure is its figure
  CHECK(j.at("episodes").get<int>() == 100);
  CHECK(j.at("steps_per_episode").get<int>() == 200);
  CHECK(j.at("csv").get<std::string>() == csv);
  const auto rows = lines_of(read_text(csv));
  REQUIRE(rows.size() == 101);
  CHECK(rows[0] == "episode,return,mean_abs_error");
}

TEST_CASE("aidrl simulate writes one row per sample plus the header", "[cli]") {
  TempDir dir;
  const std::string out = dir.file("track.csv");
  const CommandResult r = run_command(
      aidrl_command("simulate " + p_prior_manifest() + " --setpoints 2,6,9,4,1 --steps-each 200 --out " +
                    shell_quote(out) + " --json"),
      false);
  REQUIRE(r.exit_status == 0);
  const nlohmann::json j = nlohmann::json::parse(r.output);
  CHECK(j.at("steps").get<int>() == 1000);
  const auto rows = lines_of(read_text(out));
  REQUIRE(rows.size() == 1002);  // header + steps 0..1000
  CHECK(rows[0].rfind("time_s,step,setpoint_", 0) == 0);
  CHECK(rows[1].rfind("0,0,2,0,0,", 0) == 0);       // empty tanks, first set point
  CHECK(rows[1001].rfind("2000,1000,1,", 0) == 0);  // t = 1000 * 2 s, last set point
  CHECK(rows[201].rfind("400,200,2,", 0) == 0);     // the first set point is held 200 steps
  CHECK(rows[202].rfind("402,201,6,", 0) == 0);
}

namespace {

// A manifest in dir of the fixture twin_lag: two outputs, left in cm and
// right in degC, no declared start state (the middle: 5 cm, 20 degC).
std::string twin_lag_manifest(const TempDir &dir, const std::string &extra = "") {
  const std::string manifest = dir.file("twin.toml");
  write_text(manifest, "[plant]\nplugin = \"twin_lag\"\n" + extra);
  return shell_quote(manifest) + " --plugin-path " + shell_quote(fixture_dir());
}

CommandResult simulate(const std::string &args) {
  return run_command(aidrl_command("simulate " + args), true);
}

}  // namespace

TEST_CASE("aidrl simulate without options runs the plant's tracking plan, in its units", "[cli][tracking]") {
  TempDir dir;
  const std::string out = dir.file("track.csv"), given = dir.file("given.csv");
  const CommandResult r = simulate(p_prior_manifest() + " --out " + shell_quote(out));
  REQUIRE(r.exit_status == 0);
  CHECK_THAT(r.output, Catch::Contains("tracking run of 1000 steps over set points 2, 6, 9, 4, 1 cm, 200 "
                                       "samples each, from the plant's nominal start state (x1 = 0 cm, x2 = "
                                       "0 cm): mean |e| 1.838583 cm per step, IAE 3677.166 cm*s"));
  // The same as the paper's run spelled out (the defaults are exactly it).
  REQUIRE(simulate(p_prior_manifest() + " --setpoints 2,6,9,4,1 --steps-each 200 --initial 0,0 --out " +
                   shell_quote(given))
              .exit_status == 0);
  CHECK(read_text(out) == read_text(given));
  const auto rows = lines_of(read_text(out));
  CHECK(rows[0] == "time_s,step,setpoint_x2,x1,x2,x2_measured,u_applied,u_prior,reward");
}

TEST_CASE("aidrl simulate follows the manifest's [tracking], its options replace parts of it",
          "[cli][tracking]") {
  TempDir dir;
  const std::string manifest = dir.file("m.toml");
  write_text(manifest, read_text(source_dir() + "/examples/p_prior.toml") +
                           "\n[tracking]\nsetpoints = [3, 7]\nsteps_each = 10\nstart_state = [1, 2]\n");
  const std::string out = dir.file("t.csv");
  const CommandResult r = simulate(shell_quote(manifest) + " --json --out " + shell_quote(out));
  REQUIRE(r.exit_status == 0);
  const nlohmann::json j = nlohmann::json::parse(r.output);
  CHECK(j.at("steps") == 20);
  CHECK(j.at("setpoints") == nlohmann::json::parse("[[3.0], [7.0]]"));
  CHECK(j.at("start") == "the start state of [tracking] (x1 = 1 cm, x2 = 2 cm)");
  auto rows = lines_of(read_text(out));
  REQUIRE(rows.size() == 22);
  CHECK(rows[1].rfind("0,0,3,1,2,", 0) == 0);
  CHECK(rows[12].rfind("22,11,7,", 0) == 0);

  const CommandResult o = simulate(shell_quote(manifest) +
                                   " --json --setpoints 5 --steps-each 4 --x0 3,3 --out " + shell_quote(out));
  REQUIRE(o.exit_status == 0);
  CHECK(nlohmann::json::parse(o.output).at("steps") == 4);
  rows = lines_of(read_text(out));
  REQUIRE(rows.size() == 6);
  CHECK(rows[1].rfind("0,0,5,3,3,", 0) == 0);
  // A bad [tracking] is the manifest's error, with file, line and key.
  write_text(manifest,
             read_text(source_dir() + "/examples/p_prior.toml") + "\n[tracking]\nsetpoints = [3, 70]\n");
  const CommandResult bad = simulate(shell_quote(manifest) + " --out " + shell_quote(out));
  CHECK(bad.exit_status == 1);
  CHECK_THAT(bad.output,
             Catch::Contains("m.toml:") && Catch::Contains(": [tracking] setpoints: set point 70 cm of "
                                                           "output x2 is outside [-10, 20] cm"));
}

TEST_CASE("aidrl simulate on a plant with two outputs: per-output figures, lists per output, units beside",
          "[cli][tracking]") {
  TempDir dir;
  const std::string out = dir.file("twin.csv");
  const CommandResult r =
      simulate(twin_lag_manifest(dir) + " --json --steps-each 3 --out " + shell_quote(out));
  REQUIRE(r.exit_status == 0);
  const nlohmann::json j = nlohmann::json::parse(r.output);
  CHECK(j.at("steps") == 15);
  CHECK(j.at("output_unit") == "mixed");
  CHECK(j.at("input_unit") == "mixed");
  CHECK(j.at("setpoints").at(0) == nlohmann::json::parse("[2.0, 8.0]"));
  REQUIRE(j.at("outputs").size() == 2);
  CHECK(j.at("outputs").at(0).at("name") == "left");
  CHECK(j.at("outputs").at(1).at("unit") == "degC");
  CHECK(j.at("outputs").at(0).at("iae").get<double>() + j.at("outputs").at(1).at("iae").get<double>() ==
        Approx(j.at("iae").get<double>()));
  CHECK_FALSE(r.output.find("_cm") != std::string::npos);
  const auto rows = lines_of(read_text(out));
  CHECK(rows[0] ==
        "time_s,step,setpoint_left,setpoint_right,left,right,left_measured,right_measured,u_left_applied,"
        "u_left_prior,u_right_applied,u_right_prior,reward");
  CHECK(rows[1].rfind("0,0,2,8,5,20,5,20,", 0) == 0);  // the middle of each range, not zeros

  const CommandResult text =
      simulate(twin_lag_manifest(dir) + " --setpoints '1,2;10,20' --steps-each 2 --out " + shell_quote(out));
  REQUIRE(text.exit_status == 0);
  CHECK_THAT(text.output,
             Catch::Contains("over set points left: 1, 2 cm; right: 10, 20 degC, 2 samples each"));
  CHECK_THAT(text.output,
             Catch::Contains(": mean |e| 8.500000 per step, IAE 34.000 (sums over outputs in mixed "
                             "units)\n  left: mean |e| 3.500000 cm per step, IAE 14.000 cm*s\n  right: "
                             "mean |e| 5.000000 degC per step, IAE 20.000 degC*s\n"));
  CHECK(lines_of(read_text(out))[3].rfind("2,2,1,10,", 0) == 0);
  CHECK(lines_of(read_text(out))[4].rfind("3,3,2,20,", 0) == 0);

  const CommandResult one_list =
      simulate(twin_lag_manifest(dir) + " --setpoints 1,2 --out " + shell_quote(out));
  CHECK(one_list.exit_status == 1);
  CHECK_THAT(one_list.output,
             Catch::Contains("--setpoints: 1 list of set points, but the plant has 2 outputs (left, right); "
                             "give one comma-separated list per output, separated by ';', e.g. --setpoints "
                             "'1,2;3,4'"));
  const CommandResult uneven =
      simulate(twin_lag_manifest(dir) + " --setpoints '1,2;3' --out " + shell_quote(out));
  CHECK(uneven.exit_status == 1);
  CHECK_THAT(uneven.output, Catch::Contains("--setpoints: output right has 1 set points, the first output "
                                            "2; give every output the same number"));
  const CommandResult outside =
      simulate(twin_lag_manifest(dir) + " --setpoints '1;90' --out " + shell_quote(out));
  CHECK(outside.exit_status == 1);
  CHECK_THAT(outside.output,
             Catch::Contains("--setpoints: set point 90 degC of output right is outside [-40, 80] degC"));
}

TEST_CASE("aidrl simulate refuses a start state for a real-time plant before driving it", "[cli][tracking]") {
  TempDir dir;
  const std::string manifest = dir.file("rig.toml");
  write_text(manifest, "[plant]\nplugin = \"lag_plant\"\nrealtime = true\nsample_time_s = 0.001\n");
  const CommandResult r = simulate(shell_quote(manifest) + " --plugin-path " + shell_quote(fixture_dir()) +
                                   " --initial 0,0 --out " + shell_quote(dir.file("rig.csv")));
  CHECK(r.exit_status == 1);
  CHECK_THAT(r.output,
             Catch::Contains("--initial: the plant is a real-time device: it starts from the state it is "
                             "in; leave --initial out"));
  CHECK_FALSE(std::ifstream(dir.file("rig.csv")).good());
}

TEST_CASE("aidrl reports a manifest error with file, line and hint, and exits 1", "[cli]") {
  TempDir dir;
  const std::string manifest = dir.file("typo.toml");
  write_text(manifest,
             "[plant]\nplugin = \"double_tank\"\n\n[prior]\nplugin = \"p_controller\"\nkpp = 2.0\n");
  const CommandResult r = run_command(aidrl_command("evaluate " + shell_quote(manifest) + " --csv ''"), true);
  CHECK(r.exit_status == 1);
  CHECK_THAT(r.output, Catch::Contains("aidrl: error:"));
  CHECK_THAT(r.output, Catch::Contains("typo.toml:6"));
  CHECK_THAT(r.output, Catch::Contains("did you mean 'kp'"));
}

TEST_CASE("aidrl --set with a value of the wrong type fails naming the override", "[cli]") {
  const CommandResult r = run_command(
      aidrl_command("evaluate " + p_prior_manifest() + " --csv '' --set 'prior.kp=\"two\"'"), true);
  CHECK(r.exit_status == 1);
  CHECK_THAT(r.output, Catch::Contains("command-line override"));
  CHECK_THAT(r.output, Catch::Contains("kp"));
  CHECK_THAT(r.output, Catch::Contains("wrong type"));
}

TEST_CASE("aidrl plugins lists broken plugins with their error instead of failing", "[cli]") {
  const CommandResult r =
      run_command(aidrl_command("plugins --json --plugin-path " + shell_quote(fixture_dir())), false);
  REQUIRE(r.exit_status == 0);
  const nlohmann::json j = nlohmann::json::parse(r.output);
  std::map<std::string, nlohmann::json> by_file;
  for (const auto &p : j.at("plugins")) by_file[p.at("path").get<std::string>()] = p;
  for (const char *broken : {"abi2_plant", "bad_descriptor", "short_descriptor", "not_a_plugin"}) {
    const std::string file = fixture_dir() + "/aidrl_" + broken + ".so";
    INFO(file);
    REQUIRE(by_file.count(file) == 1);
    CHECK(by_file[file].contains("error"));
  }
  CHECK(by_file[fixture_dir() + "/aidrl_test_learner.so"].at("kind") == "learner");
  CHECK(by_file[build_plugin_dir() + "/aidrl_double_tank.so"].at("kind") == "plant");
  CHECK(j.at("search_path").at(0).get<std::string>() == fixture_dir());
}

namespace {

// A finished two-update training run through the CLI, in dir/run.
struct CliTraining {
  explicit CliTraining(const TempDir &dir) : out(dir.file("run")) {
    write_small_eval_set(dir.path());
    const std::string manifest = dir.file("train.toml");
    write_text(manifest, training_manifest(3, 2000, 1000));
    command =
        aidrl_command("train " + shell_quote(manifest) + " --plugin-path " + shell_quote(fixture_dir()) +
                      " --out " + shell_quote(out) + " --json --no-progress");
    first = run_command(command, false);
  }
  std::string out, command;
  CommandResult first;
};

}  // namespace

TEST_CASE("aidrl train runs to the end and refuses to overwrite a run", "[cli]") {
  TempDir dir;
  CliTraining run(dir);
  REQUIRE(run.first.exit_status == 0);
  const nlohmann::json j = nlohmann::json::parse(run.first.output);
  CHECK(j.at("completed").get<bool>());
  CHECK(j.at("steps").get<int>() == 2000);
  CHECK(j.at("updates").get<int>() == 2);
  CHECK(j.at("episodes").get<int>() == 5);
  CHECK(j.at("checkpoint").get<std::string>() == run.out + "/final.ckpt");
  CHECK(j.at("prior").at("episodes").get<int>() == 5);
  // The figures printed are those of the last evaluation logged.
  const auto evals = lines_of(read_text(run.out + "/evaluations.csv"));
  REQUIRE(evals.size() == 4);
  CHECK(evals.back().rfind("2000,2," + aidrl::csv_number(j.at("mean_return").get<double>()) + ",", 0) == 0);

  const CommandResult again = run_command(run.command, true);
  CHECK(again.exit_status == 1);
  CHECK_THAT(again.output, Catch::Contains("already holds checkpoints") && Catch::Contains("--resume"));
}

TEST_CASE("aidrl train --resume of a finished run reports the figures of its last evaluation", "[cli]") {
  TempDir dir;
  CliTraining run(dir);
  REQUIRE(run.first.exit_status == 0);
  const nlohmann::json j = nlohmann::json::parse(run.first.output);
  const CommandResult resumed = run_command(run.command + " --resume", false);
  REQUIRE(resumed.exit_status == 0);
  const nlohmann::json k = nlohmann::json::parse(resumed.output);
  CHECK(k.at("completed").get<bool>());
  CHECK(k.at("updates").get<int>() == 2);
  CHECK(lines_of(read_text(run.out + "/evaluations.csv")).size() == 4);  // nothing trained or logged twice
  CHECK(k.at("episodes").get<int>() == 5);
  CHECK(k.at("mean_return").get<double>() == j.at("mean_return").get<double>());
}
