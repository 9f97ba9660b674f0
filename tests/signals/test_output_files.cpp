// Default output files are never replaced silently (issue 10, finding 10):
// `evaluate` and `simulate` refuse, before running anything, to replace a
// file at their default path (evaluation.csv, simulation.csv in the current
// folder); --force replaces it, and a path named with --csv / --out is
// replaced with a note in the summary.
#include <catch2/catch.hpp>

#include "support/child_process.hpp"
#include "support/files.hpp"

#include <fstream>
#include <string>
#include <vector>

using aidrl_test::ChildProcess;
using aidrl_test::read_text;
using aidrl_test::TempDir;

namespace {

const std::string kManifest = std::string(AIDRL_TEST_SOURCE_DIR) + "/examples/p_prior.toml";
const std::string kOld = "an older result\n";

struct Run {
  int code = -1;
  std::string out, err;
};

Run run_in(const TempDir &dir, const std::vector<std::string> &args) {
  ChildProcess p(AIDRL_TEST_CLI, args, dir.file("stdout.txt"), dir.file("stderr.txt"), dir.path());
  const auto st = p.wait_for(120.0);
  REQUIRE(st.has_value());
  REQUIRE(st->exited);
  return {st->code, read_text(dir.file("stdout.txt")), read_text(dir.file("stderr.txt"))};
}

}  // namespace

TEST_CASE("evaluate refuses to replace evaluation.csv at its default path", "[signals][output]") {
  TempDir dir;
  std::ofstream(dir.file("evaluation.csv")) << kOld;
  const Run r = run_in(dir, {"evaluate", kManifest});
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Catch::Contains("'evaluation.csv' already exists in " + dir.path()) &&
                        Catch::Contains("pass --force to replace it, or --csv PATH to write elsewhere"));
  CHECK(r.out.empty());  // refused before the evaluation ran
  CHECK(read_text(dir.file("evaluation.csv")) == kOld);
}

TEST_CASE("evaluate --force replaces evaluation.csv and says so", "[signals][output]") {
  TempDir dir;
  std::ofstream(dir.file("evaluation.csv")) << kOld;
  const Run r = run_in(dir, {"evaluate", kManifest, "--force"});
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("mean return -371.6515") &&
                        Catch::Contains("written to evaluation.csv (replaced the file that was there)"));
  CHECK(read_text(dir.file("evaluation.csv")).rfind("episode,return,mean_abs_error\n", 0) == 0);
}

TEST_CASE("evaluate writes a new default file and replaces a --csv file it was given", "[signals][output]") {
  TempDir dir;
  const Run first = run_in(dir, {"evaluate", kManifest});
  CHECK(first.code == 0);
  CHECK_THAT(first.out, Catch::EndsWith("per-episode figures written to evaluation.csv\n"));
  std::ofstream(dir.file("mine.csv")) << kOld;
  const Run named = run_in(dir, {"evaluate", kManifest, "--csv", "mine.csv"});
  CHECK(named.code == 0);
  CHECK_THAT(named.out, Catch::Contains("written to mine.csv (replaced the file that was there)"));
  CHECK(read_text(dir.file("mine.csv")) == read_text(dir.file("evaluation.csv")));
}

TEST_CASE("simulate refuses to replace simulation.csv at its default path unless --force",
          "[signals][output]") {
  TempDir dir;
  std::ofstream(dir.file("simulation.csv")) << kOld;
  const Run refused = run_in(dir, {"simulate", kManifest, "--steps-each", "5"});
  CHECK(refused.code == 1);
  CHECK_THAT(refused.err,
             Catch::Contains("'simulation.csv' already exists") &&
                 Catch::Contains("pass --force to replace it, or --out PATH to write elsewhere"));
  CHECK(read_text(dir.file("simulation.csv")) == kOld);
  const Run forced = run_in(dir, {"simulate", kManifest, "--steps-each", "5", "--force"});
  CHECK(forced.code == 0);
  CHECK_THAT(forced.out,
             Catch::Contains("trajectory written to simulation.csv (replaced the file that was there)"));
  CHECK(read_text(dir.file("simulation.csv")).rfind("time_s,step,", 0) == 0);
}
