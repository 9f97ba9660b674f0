// The evaluation CSV (docs/evaluation-set.md): its header is named from the
// plant and checked by name; a missing or malformed file is a DataError that
// names the file, the line and the column at fault, found when the set is
// first used, and never a crash or a silently shorter evaluation.
#include "test_support.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/evaluation.hpp>
#include <aidrl/core/session.hpp>

#include <catch2/catch.hpp>

using namespace aidrl;
using namespace aidrl_test;
using Catch::Contains;

namespace {

// The double tank's info as the host sees it: states x1, x2, output x2, in
// cm, nominal range [0, 10] cm.
PlantInfo tank_info() {
  PlantInfo p;
  p.simulator = true;
  p.n_state = 2;
  p.n_output = 1;
  p.n_input = 1;
  p.state_names = {"x1", "x2"};
  p.state_units = {"cm", "cm"};
  p.output_names = {"x2"};
  p.output_units = {"cm"};
  p.input_names = {"u"};
  p.input_units = {"V"};
  p.state_min = {0.0, 0.0};
  p.state_max = {10.0, 10.0};
  p.output_min = {0.0};
  p.output_max = {10.0};
  return p;
}

// A plant of two outputs (left cm, right degC), one state each.
PlantInfo twin_info() {
  PlantInfo p;
  p.simulator = true;
  p.n_state = p.n_output = p.n_input = 2;
  p.state_names = p.output_names = {"left", "right"};
  p.state_units = p.output_units = {"cm", "degC"};
  p.state_min = p.output_min = {0.0, 0.0};
  p.state_max = p.output_max = {10.0, 40.0};
  return p;
}

constexpr const char *kHeader = "episode,setpoint_x2,x1_0,x2_0\n";
constexpr const char *kExpected = "the header must be: episode,setpoint_x2,x1_0,x2_0";

// Loads csv_text as an evaluation set of plant (the double tank's by default).
std::vector<EvalEpisode> load_text(const TempDir &dir, const std::string &csv_text,
                                   const PlantInfo &plant = tank_info()) {
  const std::string path = dir.file("set.csv");
  write_text(path, csv_text);
  return load_eval_episodes(path, plant);
}

std::string error_of(const TempDir &dir, const std::string &csv_text, const PlantInfo &plant = tank_info()) {
  try {
    load_text(dir, csv_text, plant);
  } catch (const DataError &e) {
    return e.what();
  }
  FAIL("no DataError for: " << csv_text);
  return {};
}

}  // namespace

TEST_CASE("the header is named from the plant", "[evaluation]") {
  CHECK(eval_set_columns(tank_info()) == std::vector<std::string>{"episode", "setpoint_x2", "x1_0", "x2_0"});
  CHECK(eval_set_columns(twin_info()) ==
        std::vector<std::string>{"episode", "setpoint_left", "setpoint_right", "left_0", "right_0"});
}

TEST_CASE("a well-formed evaluation CSV is read with its episode numbers", "[evaluation]") {
  TempDir dir;
  const auto e = load_text(dir, "episode,setpoint_x2,x1_0,x2_0\r\n7,1.5,2,3\n\n8,4,5e-1,6\n");
  REQUIRE(e.size() == 2);
  CHECK(e[0].index == 7);
  CHECK(e[0].setpoint == std::vector<double>{1.5});
  CHECK(e[0].initial == std::vector<double>{2.0, 3.0});
  CHECK(e[1].index == 8);
  CHECK(e[1].initial == std::vector<double>{0.5, 6.0});
  // The shipped set has the 100 episodes of docs/canonical-task.md under the
  // plant's names.
  const auto shipped = load_eval_episodes(eval_episodes_csv(), tank_info());
  REQUIRE(shipped.size() == 100);
  CHECK(shipped[0].setpoint == std::vector<double>{3.797369});
  CHECK(shipped[0].initial == std::vector<double>{8.276772, 0.767284});
  CHECK(lines_of(read_text(eval_episodes_csv())).at(0) == "episode,setpoint_x2,x1_0,x2_0");
}

TEST_CASE("the unit-suffixed header of older files is still read", "[evaluation]") {
  TempDir dir;
  // The double tank's CSV before the names came from the plant: every name
  // with "_cm", and the only set point as "setpoint_cm".
  const auto old = load_text(dir, "episode,setpoint_cm,x1_0_cm,x2_0_cm\n0,3.5,1,2\n");
  REQUIRE(old.size() == 1);
  CHECK(old[0].setpoint == std::vector<double>{3.5});
  CHECK(old[0].initial == std::vector<double>{1.0, 2.0});
  // Each column on its own: a suffix only where it is the column's unit.
  CHECK(load_text(dir, "episode,setpoint,x1_0,x2_0_cm\n0,3.5,1,2\n").size() == 1);
  CHECK(load_text(dir, "episode,setpoint_x2_cm,x1_0_cm,x2_0\n0,3.5,1,2\n").size() == 1);
  CHECK(load_text(dir, "episode,setpoint_left_cm,setpoint_right_degC,left_0,right_0_degC\n0,1,2,3,4\n",
                  twin_info())
            .size() == 1);
  // A unit other than the column's own is not a suffix but a wrong name.
  CHECK_THAT(error_of(dir, "episode,setpoint_cm,x1_0_mm,x2_0_cm\n0,3.5,1,2\n"),
             Contains(dir.file("set.csv") + ":1: column 3 is 'x1_0_mm', expected 'x1_0'"));
  CHECK_THAT(
      error_of(dir, "episode,setpoint_left,setpoint_right,left_0,right_0_cm\n0,1,2,3,4\n", twin_info()),
      Contains(":1: column 5 is 'right_0_cm', expected 'right_0' (the initial value of state right)"));
  // A bare "setpoint" names nothing when there are two outputs.
  CHECK_THAT(error_of(dir, "episode,setpoint,setpoint_right,left_0,right_0\n0,1,2,3,4\n", twin_info()),
             Contains(":1: column 2 is 'setpoint', expected 'setpoint_left' (the set point of output left)"));
}

TEST_CASE("a file saved with a UTF-8 byte order mark is read", "[evaluation]") {
  TempDir dir;
  CHECK(load_text(dir, "\xEF\xBB\xBF" + std::string(kHeader) + "0,1,2,3\n").size() == 1);
}

TEST_CASE("a missing evaluation CSV is a DataError from evaluate(), naming the file", "[evaluation]") {
  TempDir dir;
  CapturingLogger log;
  const std::string text = "[plant]\nplugin = \"double_tank\"\n\n[evaluation]\nepisodes = \"absent.csv\"\n";
  Session s(parse_manifest(text, dir.path()), fixture_options(&log));  // validated, not read yet
  REQUIRE_THROWS_AS(s.evaluate(), DataError);
  REQUIRE_THROWS_WITH(s.evaluate(), Contains(dir.file("absent.csv")) && Contains("no such file") &&
                                        Contains("[evaluation] episodes") &&
                                        Contains("docs/evaluation-set.md"));
}

TEST_CASE("a wrong header names the file, line 1, the column and the expected header", "[evaluation]") {
  TempDir dir;
  const std::string path = dir.file("set.csv");
  SECTION("a first column other than episode") {
    CHECK_THAT(error_of(dir, "index,setpoint_x2,x1_0,x2_0\n0,1,2,3\n"),
               Contains(path + ":1:") && Contains("must start with 'episode'") && Contains(kExpected));
  }
  SECTION("a column of another name") {
    CHECK_THAT(
        error_of(dir, "episode,setpoint_x2,level_0,x2_0\n0,1,2,3\n"),
        Contains(path + ":1: column 3 is 'level_0', expected 'x1_0' (the initial value of state x1); " +
                 kExpected));
    CHECK_THAT(
        error_of(dir, "episode,setpoint_x1,x1_0,x2_0\n0,1,2,3\n"),
        Contains(path + ":1: column 2 is 'setpoint_x1', expected 'setpoint_x2' (the set point of output "
                        "x2)"));
  }
  SECTION("columns in another order") {
    CHECK_THAT(error_of(dir, "episode,setpoint_x2,x2_0,x1_0\n0,1,2,3\n"),
               Contains(path + ":1: column 3 is 'x2_0', expected 'x1_0'"));
  }
  SECTION("a missing column") {
    CHECK_THAT(error_of(dir, "episode,setpoint_x2,x1_0\n0,1,2\n"),
               Contains(path + ":1: column 4 is missing: expected 'x2_0' (the initial value of state x2); " +
                        kExpected));
  }
  SECTION("a column too many") {
    CHECK_THAT(
        error_of(dir, "episode,setpoint_x2,x1_0,x2_0,u_0\n0,1,2,3,4\n"),
        Contains(path + ":1: column 5 'u_0' is one too many: the plant has 1 output(s) and 2 state(s); " +
                 kExpected));
  }
}

TEST_CASE("a malformed row names the file, the line and the column", "[evaluation]") {
  TempDir dir;
  const std::string path = dir.file("set.csv");
  const std::string h = kHeader;
  SECTION("a row with the wrong number of columns") {
    CHECK_THAT(error_of(dir, h + "0,1,2,3\n1,1,2\n"),
               Contains(path + ":3: 3 columns, expected 4 (episode,setpoint_x2,x1_0,x2_0)"));
  }
  SECTION("a trailing comma is an extra, empty column") {
    CHECK_THAT(error_of(dir, h + "0,1,2,3,\n"), Contains(path + ":2: 5 columns, expected 4"));
  }
  SECTION("a cell that is not a number") {
    CHECK_THAT(error_of(dir, h + "0,1,2,3\n1,1,abc,3\n"),
               Contains(path + ":3: column 3 (x1_0): 'abc' is not a finite number"));
  }
  SECTION("a number with trailing junk, an empty cell, a non-finite value") {
    CHECK_THAT(error_of(dir, h + "0,1cm,2,3\n"), Contains(path + ":2: column 2 (setpoint_x2): '1cm'"));
    CHECK_THAT(error_of(dir, h + "0,,2,3\n"), Contains(path + ":2: column 2 (setpoint_x2): ''"));
    CHECK_THAT(error_of(dir, h + "0,1,inf,3\n"),
               Contains(path + ":2: column 3 (x1_0): 'inf' is not a finite number"));
  }
  SECTION("a value the plant does not admit, under the file's own column name") {
    CHECK_THAT(error_of(dir, "episode,setpoint_cm,x1_0_cm,x2_0_cm\n0,1,2,3\n1,1,2,25\n"),
               Contains(path + ":3: column 4 (x2_0_cm): initial value 25 cm of state x2 is outside"));
  }
  SECTION("an empty file, and a header without episodes") {
    CHECK_THAT(error_of(dir, ""), Contains(path) && Contains("is empty"));
    CHECK_THAT(error_of(dir, h), Contains(path) && Contains("no episodes"));
  }
}

TEST_CASE("an episode number that is not a non-negative integer is a DataError", "[evaluation]") {
  TempDir dir;
  const std::string path = dir.file("set.csv");
  const std::string h = kHeader;
  // The number seeds the episode's plant noise (seed + episode), so it must
  // be an integer; casting 1e10 to int is undefined behaviour.
  CHECK_THAT(error_of(dir, h + "0.5,1,2,3\n"),
             Contains(path + ":2: column 1 (episode): episode number '0.5' must be a non-negative integer"));
  CHECK_THAT(error_of(dir, h + "1e10,1,2,3\n"), Contains(path + ":2: column 1 (episode)"));
  CHECK_THAT(error_of(dir, h + "-1,1,2,3\n"), Contains(path + ":2: column 1 (episode)"));
}

TEST_CASE("without a plant only the column count of the header is checked", "[evaluation]") {
  // The reader the fuzzer drives (no plant to take names from).
  TempDir dir;
  const std::string path = dir.file("set.csv");
  write_text(path, "episode,a,b,c\n0,1,2,3\n");
  CHECK(load_eval_episodes(path, 1, 2).size() == 1);
  write_text(path, "episode,a,b\n0,1,2\n");
  REQUIRE_THROWS_WITH(
      load_eval_episodes(path, 1, 2),
      Contains(path + ":1: the header has 3 columns, the plant needs 4 (episode, 1 set point(s), "
                      "2 initial state(s))"));
}
