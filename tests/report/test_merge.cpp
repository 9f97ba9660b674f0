// Merging run folders: shards in several folders become one table per
// method; across-seed mean and std and the samples to the prior's level are
// checked against hand computations on synthetic evaluations.csv files.
#include "report_test_support.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/report.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace report_test;

namespace {

const aidrl::MethodRuns &method(const std::vector<aidrl::MethodRuns> &m, const std::string &id) {
  for (const auto &x : m)
    if (x.method == id) return x;
  FAIL("no method " << id);
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("two shards in two folders merge into one table per method", "[merge]") {
  TempDir tmp;
  // A job array of two tasks, each writing its own folder (units k % 2).
  write_run(tmp.at("shard0/PPO/seed_1"), "PPO", 1, {{0, 9.0}, {1000, 3.0}, {2000, 2.0}});
  write_run(tmp.at("shard0/PPO/seed_3"), "PPO", 3, {{0, 7.0}, {1000, 1.0}, {2000, 1.2}});
  write_run(tmp.at("shard0/ResidualPPO/seed_2"), "ResidualPPO", 2, {{0, 1.9}, {1000, 1.7}, {2000, 1.5}});
  write_baseline(tmp.at("shard0/baselines/P_prior"), "P_prior", 1.9);
  write_run(tmp.at("shard1/PPO/seed_2"), "PPO", 2, {{0, 8.0}, {1000, 2.0}, {2000, 1.6}});
  write_run(tmp.at("shard1/ResidualPPO/seed_1"), "ResidualPPO", 1, {{0, 1.9}, {1000, 1.8}, {2000, 1.4}});

  const aidrl::FoundFolders found = aidrl::find_run_folders({tmp.at("shard1"), tmp.at("shard0")});
  CHECK(found.warnings.empty());
  REQUIRE(found.runs.size() == 5);
  REQUIRE(found.baselines.size() == 1);
  CHECK(found.baselines[0].mean_abs_error == 1.9);

  const auto methods = aidrl::group_by_method(found.runs, {"PPO", "ResidualPPO"});
  REQUIRE(methods.size() == 2);
  CHECK(methods[0].method == "PPO");  // the wanted order, not the order found
  const auto &ppo = method(methods, "PPO");
  REQUIRE(ppo.runs.size() == 3);
  CHECK(ppo.runs[0].seed == 1);
  CHECK(ppo.runs[1].seed == 2);
  CHECK(ppo.runs[2].seed == 3);
  REQUIRE(ppo.curve.size() == 3);

  // Step 1000: seeds give 3, 2, 1: mean 2, population std sqrt(2/3).
  const aidrl::CurvePoint &p = ppo.curve[1];
  CHECK(p.steps == 1000);
  CHECK(p.seeds == 3);
  CHECK(p.mean_abs_error.mean == Approx(2.0));
  CHECK(p.mean_abs_error.std == Approx(std::sqrt(2.0 / 3.0)));
  CHECK(p.mean_return.mean == Approx(-400.0));
  CHECK(p.mean_return.std == Approx(200.0 * std::sqrt(2.0 / 3.0)));
  // Step 2000: 2.0, 1.6, 1.2: mean 1.6, std sqrt((0.16 + 0 + 0.16) / 3).
  CHECK(ppo.curve[2].mean_abs_error.mean == Approx(1.6));
  CHECK(ppo.curve[2].mean_abs_error.std == Approx(std::sqrt(0.32 / 3.0)));

  const auto &rp = method(methods, "ResidualPPO");
  REQUIRE(rp.runs.size() == 2);
  CHECK(rp.curve[2].mean_abs_error.mean == Approx(1.45));
  CHECK(rp.curve[2].mean_abs_error.std == Approx(0.05));
}

TEST_CASE("samples to the prior's level: of the mean curve and per seed", "[merge]") {
  TempDir tmp;
  write_run(tmp.at("a/seed_1"), "PPO", 1, {{0, 9.0}, {5000, 1.8}, {10000, 1.5}});
  write_run(tmp.at("a/seed_2"), "PPO", 2, {{0, 8.0}, {5000, 2.4}, {10000, 1.7}});
  write_run(tmp.at("a/seed_3"), "PPO", 3, {{0, 7.0}, {5000, 2.1}, {10000, 2.0}});
  const auto methods = aidrl::group_by_method(aidrl::find_run_folders({tmp.path()}).runs);
  REQUIRE(methods.size() == 1);

  // Level 1.9: the mean curve is 8, 2.1, 1.733: first at or below at 10000.
  // Per seed: 5000, 10000, never: mean 7500 over 2 of 3 seeds.
  const aidrl::SamplesToLevel s = aidrl::samples_to_level(methods[0], 1.9);
  REQUIRE(s.of_mean);
  CHECK(*s.of_mean == 10000);
  REQUIRE(s.per_seed.size() == 3);
  CHECK(s.per_seed[0] == std::make_pair(uint64_t{1}, std::optional<uint64_t>(5000)));
  CHECK(s.per_seed[1] == std::make_pair(uint64_t{2}, std::optional<uint64_t>(10000)));
  CHECK(s.per_seed[2] == std::make_pair(uint64_t{3}, std::optional<uint64_t>()));
  CHECK(s.seeds_reached == 2);
  CHECK(*s.mean_over_seeds == Approx(7500.0));

  // A level nobody reaches.
  const aidrl::SamplesToLevel never = aidrl::samples_to_level(methods[0], 1.0);
  CHECK_FALSE(never.of_mean);
  CHECK(never.seeds_reached == 0);
  CHECK_FALSE(never.mean_over_seeds);

  // At the level exactly: "at or below" counts it, "below" does not.
  const aidrl::SamplesToLevel at = aidrl::samples_to_level(methods[0], 1.8);
  CHECK(at.per_seed[0].second == std::optional<uint64_t>(5000));
  const aidrl::SamplesToLevel below = aidrl::samples_to_level(methods[0], 1.8, true);
  CHECK(below.per_seed[0].second == std::optional<uint64_t>(10000));
}

TEST_CASE("the same run in two shards is kept once, with a warning", "[merge]") {
  TempDir tmp;
  write_run(tmp.at("x/PPO/seed_1"), "PPO", 1, {{0, 9.0}, {1000, 3.0}}, false);
  write_run(tmp.at("y/PPO/seed_1"), "PPO", 1, {{0, 9.0}, {1000, 3.0}, {2000, 2.0}});
  write_baseline(tmp.at("x/baselines/P_prior"), "P_prior", 1.9);
  write_baseline(tmp.at("y/baselines/P_prior"), "P_prior", 1.9);
  const aidrl::FoundFolders found = aidrl::find_run_folders({tmp.path()});
  REQUIRE(found.runs.size() == 1);
  CHECK(found.runs[0].evaluations.size() == 3);
  CHECK(found.runs[0].finished());
  REQUIRE(found.warnings.size() == 1);  // identical baselines are expected: no warning
  CHECK(found.warnings[0].find("two folders") != std::string::npos);
  CHECK(found.baselines.size() == 1);
}

TEST_CASE("a run folder of plain aidrl train is named by its folder or its manifest", "[merge]") {
  TempDir tmp;
  const std::string csv =
      "steps,updates,mean_return,std_return,mean_abs_error,std_abs_error\n0,0,-400,1,2,0.1\n";
  // runs/ppo-seed7: the default --out of `aidrl train examples/ppo.toml --seed 7`.
  write_text(tmp.at("runs/ppo-seed7/evaluations.csv"), csv);
  write_text(
      tmp.at("runs/ppo-seed7/manifest.toml"),
      "# Resolved from /somewhere/examples/ppo.toml by aidrl: every value that ran, defaults included.\n"
      "[training]\nseed = 7\ntotal_steps = 1000\n");
  // runs/mine/seed_4: the method is the parent folder.
  write_text(tmp.at("runs/mine/seed_4/evaluations.csv"), csv);
  write_text(tmp.at("runs/mine/seed_4/manifest.toml"), "[training]\nseed = 4\n");
  const aidrl::FoundFolders found = aidrl::find_run_folders({tmp.at("runs")});
  REQUIRE(found.runs.size() == 2);
  CHECK(found.runs[0].method == "mine");  // names sorted: "mine" < "ppo-seed7"
  CHECK(found.runs[0].seed == 4);
  CHECK(found.runs[0].status.empty());
  CHECK(found.runs[1].method == "ppo");
  CHECK(found.runs[1].seed == 7);
  CHECK(found.runs[1].total_steps == 1000);
  CHECK_FALSE(found.runs[1].finished());  // no final.ckpt
}

TEST_CASE("evaluations.csv problems name the file and line", "[merge]") {
  TempDir tmp;
  write_text(tmp.at("e.csv"),
             "steps,updates,mean_return,std_return,mean_abs_error,std_abs_error\n0,0,-1,0,x,0\n");
  try {
    aidrl::read_evaluations_csv(tmp.at("e.csv"));
    FAIL("no error");
  } catch (const aidrl::DataError &e) {
    CHECK(std::string(e.what()).find("e.csv:2") != std::string::npos);
    CHECK(std::string(e.what()).find("'x'") != std::string::npos);
  }
  write_text(tmp.at("f.csv"), "steps,mean_return\n0,-1\n");
  CHECK_THROWS_AS(aidrl::read_evaluations_csv(tmp.at("f.csv")), aidrl::DataError);
  // Steps must increase (a corrupt merge of two logs).
  write_text(tmp.at("g.csv"), "steps,mean_return,mean_abs_error\n1000,-1,1\n0,-1,1\n");
  CHECK_THROWS_AS(aidrl::read_evaluations_csv(tmp.at("g.csv")), aidrl::DataError);
}

TEST_CASE("a report of folders without runs fails clearly", "[merge]") {
  TempDir tmp;
  aidrl::ReportOptions o;
  o.sources = {tmp.path()};
  o.plots = false;
  try {
    aidrl::collect_report(o);
    FAIL("no error");
  } catch (const aidrl::Error &e) {
    CHECK(std::string(e.what()).find("no run folders") != std::string::npos);
  }
  o.sources = {tmp.at("missing")};
  CHECK_THROWS_AS(aidrl::collect_report(o), aidrl::IoError);
}

TEST_CASE("a missing gnuplot is named with its Debian package", "[merge]") {
  TempDir tmp;
  write_run(tmp.at("PPO/seed_1"), "PPO", 1, {{0, 9.0}});
  aidrl::ReportOptions o;
  o.sources = {tmp.path()};
  o.gnuplot = tmp.at("no-such-gnuplot");
  try {
    aidrl::make_report(o);
    FAIL("no error");
  } catch (const aidrl::Error &e) {
    CHECK(std::string(e.what()).find("gnuplot-nox") != std::string::npos);
  }
  CHECK_FALSE(exists(tmp.at("report")));  // failed before writing anything
}

TEST_CASE("a report from the logs alone: tables without closed-loop runs", "[merge]") {
  TempDir tmp;
  write_run(tmp.at("PPO/seed_1"), "PPO", 1, {{0, 9.0}, {1000, 1.5}});
  write_run(tmp.at("PPO/seed_2"), "PPO", 2, {{0, 8.0}, {1000, 2.5}}, false);
  write_baseline(tmp.at("baselines/P_prior"), "P_prior", 1.9);
  aidrl::ReportOptions o;
  o.sources = {tmp.path()};
  o.plots = false;
  o.closed_loop = false;
  const aidrl::ReportResult r = aidrl::make_report(o);
  CHECK(r.out_dir == tmp.at("report"));
  for (const char *f : {"summary.csv", "summary_methods.csv", "summary.json", "report.md"})
    CHECK(exists(tmp.at(std::string("report/") + f)));
  REQUIRE(r.data.methods.size() == 1);
  CHECK(r.data.methods[0].final.mean_abs_error.mean == Approx(2.0));
  REQUIRE(r.data.methods[0].to_prior_level);
  CHECK_FALSE(r.data.methods[0].to_prior_level->of_mean);  // the mean at 1000 is 2.0, above 1.9
  CHECK(r.data.methods[0].to_prior_level->per_seed[0].second == std::optional<uint64_t>(1000));
  bool warned = false;  // seed 2 is still running
  for (const std::string &w : r.data.warnings) warned |= w.find("not finished") != std::string::npos;
  CHECK(warned);
  const std::string csv = read_text(tmp.at("report/summary.csv"));
  CHECK(csv.find("PPO,PPO,1000,2,-400,100,2,0.5\n") != std::string::npos);
}
