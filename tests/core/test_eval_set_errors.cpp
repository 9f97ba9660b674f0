// The evaluation CSV: a missing or malformed file is a DataError that names
// the file and the line (and column) at fault, found when the set is first
// used, and never a crash or a silently shorter evaluation.
#include "test_support.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/evaluation.hpp>
#include <aidrl/core/session.hpp>

#include <catch2/catch.hpp>

using namespace aidrl;
using namespace aidrl_test;
using Catch::Contains;

namespace {

// Loads csv_text as the double tank's evaluation set (1 set point, 2 states).
std::vector<EvalEpisode> load_text(const TempDir &dir, const std::string &csv_text) {
  const std::string path = dir.file("set.csv");
  write_text(path, csv_text);
  return load_eval_episodes(path, 1, 2);
}

}  // namespace

TEST_CASE("a well-formed evaluation CSV is read with its episode numbers", "[evaluation]") {
  TempDir dir;
  const auto e = load_text(dir, "episode,setpoint_cm,x1_0_cm,x2_0_cm\r\n7,1.5,2,3\n\n8,4,5e-1,6\n");
  REQUIRE(e.size() == 2);
  CHECK(e[0].index == 7);
  CHECK(e[0].setpoint == std::vector<double>{1.5});
  CHECK(e[0].initial == std::vector<double>{2.0, 3.0});
  CHECK(e[1].index == 8);
  CHECK(e[1].initial == std::vector<double>{0.5, 6.0});
  // The shipped set has the 100 episodes of docs/canonical-task.md.
  CHECK(load_eval_episodes(eval_episodes_csv(), 1, 2).size() == 100);
}

TEST_CASE("a missing evaluation CSV is a DataError from evaluate(), naming the file", "[evaluation]") {
  TempDir dir;
  CapturingLogger log;
  const std::string text = "[plant]\nplugin = \"double_tank\"\n\n[evaluation]\nepisodes = \"absent.csv\"\n";
  Session s(parse_manifest(text, dir.path()), fixture_options(&log));  // validated, not read yet
  REQUIRE_THROWS_AS(s.evaluate(), DataError);
  REQUIRE_THROWS_WITH(s.evaluate(), Contains(dir.file("absent.csv")) && Contains("no such file") &&
                                        Contains("[evaluation] episodes"));
}

TEST_CASE("a malformed evaluation CSV names the file and the line", "[evaluation]") {
  TempDir dir;
  const std::string path = dir.file("set.csv");
  SECTION("wrong header") {
    REQUIRE_THROWS_AS(load_text(dir, "index,setpoint_cm,x1_0_cm,x2_0_cm\n0,1,2,3\n"), DataError);
    REQUIRE_THROWS_WITH(load_text(dir, "index,setpoint_cm,x1_0_cm,x2_0_cm\n0,1,2,3\n"),
                        Contains(path + ":1:") && Contains("must start with 'episode'"));
  }
  SECTION("header with the wrong number of columns for the plant") {
    REQUIRE_THROWS_WITH(load_text(dir, "episode,setpoint_cm,x1_0_cm\n0,1,2\n"),
                        Contains(path + ":1:") && Contains("3 columns, the plant needs 4"));
  }
  SECTION("a row with the wrong number of columns") {
    REQUIRE_THROWS_AS(load_text(dir, "episode,setpoint_cm,x1_0_cm,x2_0_cm\n0,1,2,3\n1,1,2\n"), DataError);
    REQUIRE_THROWS_WITH(load_text(dir, "episode,setpoint_cm,x1_0_cm,x2_0_cm\n0,1,2,3\n1,1,2\n"),
                        Contains(path + ":3:") && Contains("3 columns, expected 4"));
  }
  SECTION("a trailing comma is an extra, empty column") {
    REQUIRE_THROWS_WITH(load_text(dir, "episode,setpoint_cm,x1_0_cm,x2_0_cm\n0,1,2,3,\n"),
                        Contains(path + ":2:") && Contains("5 columns, expected 4"));
  }
  SECTION("a cell that is not a number") {
    REQUIRE_THROWS_AS(load_text(dir, "episode,setpoint_cm,x1_0_cm,x2_0_cm\n0,1,2,3\n1,1,abc,3\n"), DataError);
    REQUIRE_THROWS_WITH(load_text(dir, "episode,setpoint_cm,x1_0_cm,x2_0_cm\n0,1,2,3\n1,1,abc,3\n"),
                        Contains(path + ":3:") && Contains("column 3") && Contains("'abc'"));
  }
  SECTION("a number with trailing junk, an empty cell, a non-finite value") {
    REQUIRE_THROWS_WITH(load_text(dir, "episode,setpoint_cm,x1_0_cm,x2_0_cm\n0,1cm,2,3\n"),
                        Contains(path + ":2:") && Contains("column 2"));
    REQUIRE_THROWS_WITH(load_text(dir, "episode,setpoint_cm,x1_0_cm,x2_0_cm\n0,,2,3\n"),
                        Contains(path + ":2:") && Contains("column 2"));
    REQUIRE_THROWS_WITH(load_text(dir, "episode,setpoint_cm,x1_0_cm,x2_0_cm\n0,1,inf,3\n"),
                        Contains(path + ":2:") && Contains("not a finite number"));
  }
  SECTION("an empty file, and a header without episodes") {
    REQUIRE_THROWS_AS(load_text(dir, ""), DataError);
    REQUIRE_THROWS_WITH(load_text(dir, ""), Contains(path) && Contains("is empty"));
    REQUIRE_THROWS_WITH(load_text(dir, "episode,setpoint_cm,x1_0_cm,x2_0_cm\n"),
                        Contains(path) && Contains("no episodes"));
  }
}

TEST_CASE("an episode number that is not a non-negative integer is a DataError", "[evaluation]") {
  TempDir dir;
  const std::string path = dir.file("set.csv");
  // The number seeds the episode's plant noise (seed + episode), so it must
  // be an integer; casting 1e10 to int is undefined behaviour.
  REQUIRE_THROWS_AS(load_text(dir, "episode,setpoint_cm,x1_0_cm,x2_0_cm\n0.5,1,2,3\n"), DataError);
  REQUIRE_THROWS_WITH(load_text(dir, "episode,setpoint_cm,x1_0_cm,x2_0_cm\n0.5,1,2,3\n"),
                      Contains(path + ":2:") && Contains("episode"));
  REQUIRE_THROWS_AS(load_text(dir, "episode,setpoint_cm,x1_0_cm,x2_0_cm\n1e10,1,2,3\n"), DataError);
  REQUIRE_THROWS_AS(load_text(dir, "episode,setpoint_cm,x1_0_cm,x2_0_cm\n-1,1,2,3\n"), DataError);
}
