// The `aidrl` program as a user runs it: figures on stdout (one JSON object
// with --json), files where --csv/--out say, exit status 0 only on success.
#include "test_support.hpp"

#include <aidrl/core/io.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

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
  CHECK(j.at("mean_abs_error_cm").get<double>() == Approx(1.858258).margin(1e-5));
  CHECK(j.at("episodes").get<int>() == 100);
  CHECK(j.at("steps_per_episode").get<int>() == 200);
  CHECK(j.at("csv").get<std::string>() == csv);
  const auto rows = lines_of(read_text(csv));
  REQUIRE(rows.size() == 101);
  CHECK(rows[0] == "episode,return,mean_abs_error_cm");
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
