// Experiments: grids expand into methods, shards split the units, finished
// runs are skipped, an interrupted experiment resumes to the same result,
// and a run folder made with other settings is refused.
#include <aidrl/core/errors.hpp>
#include <aidrl/core/experiment.hpp>

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <set>
#include <thread>

#include "test_support.hpp"
#include "trainer_support.hpp"

namespace fs = std::filesystem;
using namespace aidrl;
using aidrl_test::TempDir;

namespace {

// A method manifest with the fixture learner (fast, deterministic) and a
// five-episode evaluation set, and an experiment file over it.
std::string write_experiment(const TempDir &dir, const std::string &experiment_body) {
  const std::string eval = aidrl_test::write_small_eval_set(dir.path());
  aidrl_test::write_text(dir.file("method.toml"),
                         "[plant]\nplugin = \"double_tank\"\n[prior]\nplugin = \"p_controller\"\n"
                         "[learner]\nplugin = \"test_learner\"\n[evaluation]\nepisodes = \"" +
                             eval + "\"\n");
  aidrl_test::write_text(dir.file("experiment.toml"), experiment_body);
  return dir.file("experiment.toml");
}

ExperimentOptions quiet_options(const std::string &out, aidrl::Logger *log) {
  ExperimentOptions o;
  o.out_dir = out;
  o.jobs = 2;
  o.logger = log;
  return o;
}

}  // namespace

TEST_CASE("experiment: a grid is crossed into one method per point, named by its values", "[experiment]") {
  TempDir dir;
  const std::string file = write_experiment(dir, R"(
[experiment]
seeds = [1, 2]
[[method]]
name = "M"
manifest = "method.toml"
set = { "task.action_scale" = 2.0 }
grid = { "learner.noise_std" = [0.1, 0.2], "learner.update_rule" = ["reinforce", "none"] }
)");
  const ExperimentSpec spec = ExperimentSpec::load(file);
  REQUIRE(spec.methods.size() == 4);
  std::set<std::string> ids;
  for (const ExperimentMethod &m : spec.methods) {
    ids.insert(m.id);
    CHECK(m.overrides.front() == std::make_pair(std::string("task.action_scale"), std::string("2.0")));
    CHECK(m.overrides.size() == 3);
  }
  CHECK(ids.count("M__noise_std=0.1__update_rule=reinforce") == 1);
  CHECK(ids.count("M__noise_std=0.2__update_rule=none") == 1);
  CHECK(spec.methods[0].label == "M (noise_std=0.1, update_rule=reinforce)");
  // Shards split the 8 units without overlap or gaps.
  std::set<std::string> seen;
  std::size_t total = 0;
  for (unsigned i = 0; i < 3; ++i)
    for (const ExperimentUnit &u : experiment_units(spec, "/out", i, 3)) {
      seen.insert(u.dir);
      ++total;
    }
  CHECK(total == 8);
  CHECK(seen.size() == 8);
}

TEST_CASE("experiment: bad files name the line and the key", "[experiment]") {
  TempDir dir;
  const std::string typo = write_experiment(
      dir, "[experiment]\nseedz = [1]\n[[method]]\nname = \"M\"\nmanifest = \"method.toml\"\n");
  try {
    ExperimentSpec::load(typo);
    FAIL("no error");
  } catch (const ManifestError &e) {
    CHECK(std::string(e.what()).find("experiment.toml:2") != std::string::npos);
    CHECK(std::string(e.what()).find("'seeds'") != std::string::npos);
  }
  const std::string missing =
      write_experiment(dir, "[[method]]\nname = \"M\"\nmanifest = \"nowhere.toml\"\n");
  CHECK_THROWS_AS(ExperimentSpec::load(missing), ManifestError);
  const std::string empty = write_experiment(dir, "[experiment]\nname = \"x\"\n");
  CHECK_THROWS_AS(ExperimentSpec::load(empty), ManifestError);
}

TEST_CASE("experiment: re-running skips finished runs, an interrupted one resumes to the same result",
          "[experiment]") {
  TempDir dir;
  aidrl_test::EnvGuard path("AIDRL_PLUGIN_PATH", aidrl_test::fixture_dir().c_str());
  aidrl_test::CapturingLogger log;
  const std::string file = write_experiment(dir, R"(
[experiment]
seeds = [3]
total_steps = 100000
eval_every = 50000
[[method]]
name = "M"
manifest = "method.toml"
)");
  const ExperimentSpec spec = ExperimentSpec::load(file);
  const std::string whole = dir.file("whole"), cut = dir.file("cut");
  ExperimentOutcome a = run_experiment(spec, quiet_options(whole, &log));
  REQUIRE(a.failures.empty());
  CHECK(a.progress.finished == 1);

  // Stop the second copy as soon as its first per-update checkpoint exists.
  StopFlag stop{false};
  ExperimentOptions o = quiet_options(cut, &log);
  o.stop = &stop;
  const fs::path latest = fs::path(cut) / "M" / "seed_3" / "checkpoints" / "latest.ckpt";
  std::thread watcher([&] {
    for (int i = 0; i < 20000 && !stop; ++i) {
      std::error_code ec;
      if (fs::exists(latest, ec)) stop = true;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  });
  ExperimentOutcome b = run_experiment(spec, o);
  stop = true;
  watcher.join();
  REQUIRE(b.failures.empty());
  REQUIRE(b.stopped);
  REQUIRE_FALSE(fs::exists(fs::path(cut) / "M" / "seed_3" / "final.ckpt"));
  ExperimentOutcome c = run_experiment(spec, quiet_options(cut, &log));
  REQUIRE(c.failures.empty());
  CHECK(c.progress.finished == 1);
  for (const char *f : {"evaluations.csv", "training.csv"})
    CHECK(aidrl_test::read_text((fs::path(whole) / "M" / "seed_3" / f).string()) ==
          aidrl_test::read_text((fs::path(cut) / "M" / "seed_3" / f).string()));

  ExperimentOutcome again = run_experiment(spec, quiet_options(whole, &log));
  CHECK(again.progress.skipped == 1);
  CHECK(again.progress.finished == 0);
}

TEST_CASE("experiment: a run folder made with other settings is refused, not mixed in", "[experiment]") {
  TempDir dir;
  aidrl_test::EnvGuard path("AIDRL_PLUGIN_PATH", aidrl_test::fixture_dir().c_str());
  aidrl_test::CapturingLogger log;
  const std::string body =
      "[experiment]\nseeds = [1]\ntotal_steps = 1000\neval_every = 0\n"
      "[[method]]\nname = \"M\"\nmanifest = \"method.toml\"\n";
  const ExperimentSpec first = ExperimentSpec::load(write_experiment(dir, body));
  REQUIRE(run_experiment(first, quiet_options(dir.file("out"), &log)).failures.empty());
  std::string longer = body;
  longer.replace(longer.find("1000"), 4, "2000");
  const ExperimentSpec second = ExperimentSpec::load(write_experiment(dir, longer));
  const ExperimentOutcome r = run_experiment(second, quiet_options(dir.file("out"), &log));
  REQUIRE(r.failures.size() == 1);
  CHECK(r.failures[0].find("total_steps") != std::string::npos);
  CHECK(r.progress.skipped == 0);
}

// ---- the tracking run of an experiment --------------------------------------

namespace {

const char *const kOneRun =
    "[experiment]\nseeds = [1]\ntotal_steps = 1000\neval_every = 0\n"
    "[[baseline]]\nname = \"P prior\"\nmanifest = \"method.toml\"\n"
    "[[method]]\nname = \"M\"\nmanifest = \"method.toml\"\n";

// The [tracking] section of a run or baseline folder's manifest.toml.
std::string tracking_section(const fs::path &manifest) {
  const std::string text = aidrl_test::read_text(manifest.string());
  const std::size_t at = text.find("\n[tracking]\n");
  if (at == std::string::npos) return "";
  const std::size_t end = text.find("\n[", at + 1);
  return text.substr(at + 1, end == std::string::npos ? std::string::npos : end - at);
}

// The plant info and tracking plan of a manifest (the fixtures found first).
struct Opened {
  explicit Opened(const std::string &text)
      : session(aidrl_test::parse_manifest(text, dir.path()), aidrl_test::fixture_options(&log)) {}
  TempDir dir;
  aidrl_test::CapturingLogger log;
  Session session;
};

}  // namespace

TEST_CASE("experiment: each run folder records its manifest's [tracking], which the report runs",
          "[experiment][tracking]") {
  TempDir dir;
  aidrl_test::EnvGuard path("AIDRL_PLUGIN_PATH", aidrl_test::fixture_dir().c_str());
  aidrl_test::CapturingLogger log;
  const std::string file = write_experiment(dir, kOneRun);
  aidrl_test::write_text(dir.file("method.toml"), aidrl_test::read_text(dir.file("method.toml")) +
                                                      "[tracking]\nsetpoints = [3, 7]\nsteps_each = 50\n");
  const ExperimentSpec spec = ExperimentSpec::load(file);
  CHECK(spec.tracking_setpoints.empty());  // not given: the manifests decide
  CHECK(spec.tracking_steps_each == 0);
  const std::string out = dir.file("out");
  REQUIRE(run_experiment(spec, quiet_options(out, &log)).failures.empty());
  const std::string expected =
      "[tracking]\nsetpoints = [3.0, 7.0]  # output unit\nsteps_each = 50  # samples\n"
      "start_state = [0.0, 0.0]  # state unit\n";
  CHECK(tracking_section(fs::path(out) / "M" / "seed_1" / "manifest.toml") == expected);
  CHECK(tracking_section(fs::path(out) / "baselines" / "P_prior" / "manifest.toml") == expected);
}

TEST_CASE("experiment: the older [experiment] tracking keys still set the tracking run of a one-output plant",
          "[experiment][tracking]") {
  TempDir dir;
  aidrl_test::EnvGuard path("AIDRL_PLUGIN_PATH", aidrl_test::fixture_dir().c_str());
  aidrl_test::CapturingLogger log;
  std::string body = kOneRun;
  body.replace(body.find("eval_every = 0\n"), 15,
               "eval_every = 0\ntracking_setpoints = [4, 8.5]\ntracking_steps_each = 30\n");
  const ExperimentSpec spec = ExperimentSpec::load(write_experiment(dir, body));
  CHECK(spec.tracking_setpoints == std::vector<double>{4.0, 8.5});
  CHECK(spec.tracking_setpoints_line == 5);
  CHECK(spec.tracking_steps_each == 30);
  CHECK(spec.tracking_steps_each_line == 6);
  const std::string out = dir.file("out");
  REQUIRE(run_experiment(spec, quiet_options(out, &log)).failures.empty());
  CHECK_THAT(tracking_section(fs::path(out) / "M" / "seed_1" / "manifest.toml"),
             Catch::Contains("setpoints = [4.0, 8.5]  # output unit\nsteps_each = 30  # samples\n"));
  CHECK_THAT(tracking_section(fs::path(out) / "baselines" / "P_prior" / "manifest.toml"),
             Catch::Contains("setpoints = [4.0, 8.5]"));

  // steps_each alone keeps the manifest's set points.
  ExperimentSpec steps_only = spec;
  steps_only.tracking_setpoints.clear();
  Opened tank("[plant]\nplugin = \"double_tank\"\n");
  const TrackingPlan plan =
      experiment_tracking_plan(steps_only, tank.session.tracking(), tank.session.plant().info());
  CHECK(plan.setpoints == tank.session.tracking().setpoints);
  CHECK(plan.steps_each == 30);
}

TEST_CASE("experiment: the older tracking keys are refused for several outputs and outside the range",
          "[experiment][tracking]") {
  TempDir dir;
  std::string body = kOneRun;
  body.replace(body.find("eval_every = 0\n"), 15, "eval_every = 0\ntracking_setpoints = [4, 25]\n");
  const std::string file = write_experiment(dir, body);
  const ExperimentSpec spec = ExperimentSpec::load(file);
  Opened tank("[plant]\nplugin = \"double_tank\"\n");
  CHECK_THROWS_WITH(
      experiment_tracking_plan(spec, tank.session.tracking(), tank.session.plant().info()),
      Catch::Contains(file + ":5: [experiment] tracking_setpoints: set point 25 cm of output x2 is "
                             "outside [-10, 20] cm"));
  Opened twin("[plant]\nplugin = \"twin_lag\"\n");
  CHECK_THROWS_WITH(
      experiment_tracking_plan(spec, twin.session.tracking(), twin.session.plant().info()),
      Catch::Contains(file +
                      ":5: [experiment] tracking_setpoints: this older form holds one set point per step, "
                      "for a plant with one output; the plant has 2 outputs: give the set points in "
                      "[tracking] setpoints of the methods' manifests, one list per output"));
  CHECK_THROWS_WITH(
      ExperimentSpec::load(write_experiment(dir, "[experiment]\ntracking_setpoints = 3\n")),
      Catch::Contains("experiment.toml:2: [experiment] tracking_setpoints must be a non-empty list "
                      "of numbers"));
  CHECK_THROWS_WITH(
      ExperimentSpec::load(write_experiment(dir, "[experiment]\ntracking_setpoints = [3, \"x\"]\n")),
      Catch::Contains("experiment.toml:2: [experiment] tracking_setpoints: numbers only"));
  CHECK_THROWS_WITH(ExperimentSpec::load(write_experiment(dir, "[experiment]\ntracking_steps_each = 0\n")),
                    Catch::Contains("experiment.toml:2: [experiment] tracking_steps_each must be a positive "
                                    "integer"));
}
