// The shipped heater manifest through the CLI: with no [task] and no
// evaluation file it evaluates on the set drawn from the plant's ranges, in
// the plant's units, and its tracking run starts at ambient temperature with
// the heater off (the plant's declared start state), not from zeros.
#include "support/child_process.hpp"
#include "support/files.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <map>
#include <sstream>
#include <string>
#include <vector>

using Catch::Matchers::Contains;

namespace {

const std::string kManifest = std::string(AIDRL_SOURCE_DIR) + "/examples/heater_p_prior.toml";

/** `aidrl ARGS --json` run to its end in dir: its exit code and the JSON it printed. */
nlohmann::json run_json(const aidrl_test::TempDir &dir, std::vector<std::string> args) {
  args.push_back("--json");
  aidrl_test::ChildProcess child(AIDRL_TEST_CLI, args, dir.file("out"), dir.file("err"), dir.path());
  const auto status = child.wait_for(120.0);
  REQUIRE(status.has_value());
  INFO("stderr: " << aidrl_test::read_text(dir.file("err")));
  REQUIRE(status->exited);
  REQUIRE(status->code == 0);
  return nlohmann::json::parse(aidrl_test::read_text(dir.file("out")));
}

std::vector<std::string> split(const std::string &line) {
  std::vector<std::string> cells;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

/** The first data row of a CSV (the start, step 0), by column name. */
std::map<std::string, std::string> first_row(const std::string &path) {
  std::istringstream in(aidrl_test::read_text(path));
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  const std::vector<std::string> names = split(header), cells = split(row);
  std::map<std::string, std::string> out;
  for (std::size_t c = 0; c < names.size() && c < cells.size(); ++c) out[names[c]] = cells[c];
  return out;
}

}  // namespace

TEST_CASE("examples/heater_p_prior.toml evaluates on the drawn set, in °C and %", "[heater][cli]") {
  aidrl_test::TempDir dir("heater");
  const nlohmann::json out = run_json(dir, {"evaluate", kManifest, "--csv", dir.file("eval.csv")});
  CHECK(out.at("episodes") == 100);
  CHECK(out.at("steps_per_episode") == 200);
  CHECK(out.at("output_unit") == "°C");
  CHECK(out.at("input_unit") == "%");
  // The figure of docs/heater.md: the P prior on the 100 episodes drawn
  // from the plant's ranges (the same set on every machine).
  CHECK(out.at("mean_abs_error").get<double>() == Approx(5.745964).margin(1e-6));
}

TEST_CASE("the heater's tracking run starts at ambient temperature with the heater off", "[heater][cli]") {
  aidrl_test::TempDir dir("heater");
  const nlohmann::json out = run_json(dir, {"simulate", kManifest, "--out", dir.file("track.csv")});
  CHECK_THAT(
      out.at("start").get<std::string>(),
      Contains("T = 20 °C, u_delayed_1 = 0 %, u_delayed_2 = 0 %, u_delayed_3 = 0 %, u_delayed_4 = 0 %"));
  // Set points at 0.2, 0.6, 0.9, 0.4, 0.1 of the nominal range [20, 80] °C.
  const std::vector<std::vector<double>> setpoints = {{32.0}, {56.0}, {74.0}, {44.0}, {26.0}};
  CHECK(out.at("setpoints").get<std::vector<std::vector<double>>>() == setpoints);
  const std::map<std::string, std::string> start = first_row(dir.file("track.csv"));
  CHECK(start.at("step") == "0");
  CHECK(start.at("T") == "20");
  for (int j = 1; j <= 4; ++j) CHECK(start.at("u_delayed_" + std::to_string(j)) == "0");
  CHECK(start.at("setpoint_T") == "32");
}
