// The drawn evaluation set (docs/evaluation-set.md): without [evaluation]
// episodes, `count` episodes drawn with `draw_seed` from the task's ranges,
// the same numbers for the same manifest on every run and machine; the
// canonical CSV that `aidrl eval-set` writes, which reads back exactly; and
// the per-output figures of an evaluation.
#include "test_support.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/evaluation.hpp>
#include <aidrl/core/random.hpp>
#include <aidrl/core/session.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>

using namespace aidrl;
using namespace aidrl_test;
using Catch::Contains;

namespace {

// A plant of one output (y, in K) and two states (a, b).
PlantInfo plant_info() {
  PlantInfo p;
  p.simulator = true;
  p.n_state = 2;
  p.n_output = p.n_input = 1;
  p.state_names = {"a", "b"};
  p.state_units = {"K", "K"};
  p.output_names = {"y"};
  p.output_units = {"K"};
  p.state_min = {0.0, 0.0};
  p.state_max = {10.0, 10.0};
  p.output_min = {0.0};
  p.output_max = {10.0};
  return p;
}

// A task with a different range for each state.
Task task_for_draws() {
  Task t;
  t.setpoint_min = {1.0};
  t.setpoint_max = {4.0};
  t.initial_min = {0.0, 2.0};
  t.initial_max = {10.0, 2.5};
  return t;
}

bool same_episodes(const std::vector<EvalEpisode> &a, const std::vector<EvalEpisode> &b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].index != b[i].index || a[i].setpoint != b[i].setpoint || a[i].initial != b[i].initial)
      return false;
  return true;
}

std::string aidrl_command(const std::string &args) { return shell_quote(cli_path()) + " " + args; }

// A plant with no [task] and no [evaluation]: everything from the plant.
constexpr const char *kBareManifest =
    "[plant]\nplugin = \"double_tank\"\n\n[prior]\nplugin = \"p_controller\"\n";

}  // namespace

TEST_CASE("a drawn set has count episodes numbered from 0, each value inside its task range",
          "[evaluation][draw]") {
  const Task t = task_for_draws();
  const std::vector<EvalEpisode> set = draw_eval_episodes(t, plant_info(), 500, 7);
  REQUIRE(set.size() == 500);
  double lowest_b = 10.0, highest_b = 0.0;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const EvalEpisode &e = set[i];
    CHECK(e.index == static_cast<int>(i));
    REQUIRE(e.setpoint.size() == 1);
    REQUIRE(e.initial.size() == 2);
    CHECK((e.setpoint[0] >= 1.0 && e.setpoint[0] <= 4.0));
    CHECK((e.initial[0] >= 0.0 && e.initial[0] <= 10.0));
    CHECK((e.initial[1] >= 2.0 && e.initial[1] <= 2.5));
    lowest_b = std::min(lowest_b, e.initial[1]);
    highest_b = std::max(highest_b, e.initial[1]);
  }
  // The draws spread over each range (500 uniform draws leave no gap of 5 %
  // at either end but with probability 2 * 0.95^500, about 1e-11).
  CHECK(lowest_b < 2.025);
  CHECK(highest_b > 2.475);
}

TEST_CASE("a drawn set is the same for the same seed and another for another seed", "[evaluation][draw]") {
  const Task t = task_for_draws();
  CHECK(
      same_episodes(draw_eval_episodes(t, plant_info(), 50, 3), draw_eval_episodes(t, plant_info(), 50, 3)));
  CHECK_FALSE(
      same_episodes(draw_eval_episodes(t, plant_info(), 50, 3), draw_eval_episodes(t, plant_info(), 50, 4)));
  // A longer set begins with the shorter one: count only says where to stop.
  const auto ten = draw_eval_episodes(t, plant_info(), 10, 3);
  auto fifty = draw_eval_episodes(t, plant_info(), 50, 3);
  fifty.resize(10);
  CHECK(same_episodes(ten, fifty));
  // Its own stream: with draw_seed equal to the training seed, the set is not
  // the first training episodes (a Random seeded with the seed itself).
  Random training(3);
  CHECK(ten[0].setpoint[0] != training.uniform(1.0, 4.0));
}

TEST_CASE("the drawn numbers are pinned: the same on every machine", "[evaluation][draw]") {
  // The generator (std::mt19937_64), the seed derivation and the transform
  // (one fma) are all fully specified; this text changes only if one of
  // them does, which changes every drawn set users have.
  const std::string csv =
      eval_set_csv(draw_eval_episodes(task_for_draws(), plant_info(), 3, 0), plant_info());
  // The numbers were checked against an independent implementation of
  // docs/evaluation-set.md's specification (mt19937_64 and splitmix64 as
  // published, the fma in exact rational arithmetic).
  CHECK(csv ==
        "episode,setpoint_y,a_0,b_0\n"
        "0,1.7701347891101422,2.0553108994061153,2.026100235324733\n"
        "1,3.7007887203326417,0.30041870816099103,2.369585062120197\n"
        "2,1.9869795335720968,9.568270529263858,2.43374966498174\n");
}

TEST_CASE("the canonical CSV reads back to exactly the same set", "[evaluation][draw]") {
  TempDir dir;
  const PlantInfo p = plant_info();
  Task t = task_for_draws();
  const std::vector<EvalEpisode> set = draw_eval_episodes(t, p, 200, 11);
  const std::string csv = eval_set_csv(set, p);
  CHECK(lines_of(csv).at(0) == "episode,setpoint_y,a_0,b_0");
  write_text(dir.file("set.csv"), csv);
  CHECK(same_episodes(load_eval_episodes(dir.file("set.csv"), p), set));  // bit for bit
  // Values that need all 17 digits survive too.
  const std::vector<EvalEpisode> awkward{{4, {0.1 + 0.2}, {1.0 / 3.0, 2.0 / 3.0 * 1e-7}}};
  write_text(dir.file("awkward.csv"), eval_set_csv(awkward, p));
  CHECK(same_episodes(load_eval_episodes(dir.file("awkward.csv"), p), awkward));
}

TEST_CASE("a plant with no [task] and no [evaluation] evaluates on a drawn set, reproducibly",
          "[evaluation][draw]") {
  TempDir dir;
  CapturingLogger log;
  Session s(parse_manifest(kBareManifest, dir.path()), fixture_options(&log));
  const std::vector<EvalEpisode> set = s.eval_episodes();
  REQUIRE(set.size() == 100);  // the default count
  CHECK(same_episodes(set, draw_eval_episodes(s.task(), s.plant().info(), 100, 0)));
  for (const EvalEpisode &e : set) {  // the task's default ranges: the plant's nominal [0, 10] cm
    CHECK((e.setpoint[0] >= 0.0 && e.setpoint[0] <= 10.0));
    CHECK((e.initial[0] >= 0.0 && e.initial[0] <= 10.0));
    CHECK((e.initial[1] >= 0.0 && e.initial[1] <= 10.0));
  }
  const EvalResult first = s.evaluate();
  const EvalResult again = s.evaluate();
  Session other(parse_manifest(kBareManifest, dir.path()), fixture_options(&log));
  const EvalResult elsewhere = other.evaluate();
  REQUIRE(first.returns.size() == 100);
  CHECK(first.returns == again.returns);
  CHECK(first.returns == elsewhere.returns);
  CHECK(first.mean_abs_errors == elsewhere.mean_abs_errors);
  CHECK(first.return_spread.mean < 0.0);

  // count and draw_seed choose the set.
  Manifest m = parse_manifest(kBareManifest, dir.path());
  m.set_override("evaluation", "count", "7");
  m.set_override("evaluation", "draw_seed", "5");
  Session seeded(std::move(m), fixture_options(&log));
  CHECK(same_episodes(seeded.eval_episodes(), draw_eval_episodes(s.task(), s.plant().info(), 7, 5)));
  // The resolved manifest keeps the set reproducible from a run folder.
  CHECK_THAT(seeded.resolved_manifest(),
             Contains("episodes = \"\"") && Contains("count = 7") && Contains("draw_seed = 5"));
}

TEST_CASE("[evaluation] count is at least 1", "[evaluation][draw]") {
  TempDir dir;
  CapturingLogger log;
  REQUIRE_THROWS_AS(
      Session(parse_manifest(std::string(kBareManifest) + "\n[evaluation]\ncount = 0\n", dir.path()),
              fixture_options(&log)),
      ManifestError);
  REQUIRE_THROWS_WITH(
      Session(parse_manifest(std::string(kBareManifest) + "\n[evaluation]\ncount = 0\n", dir.path()),
              fixture_options(&log)),
      Contains("test.toml:8") && Contains("count"));
}

TEST_CASE("per-output figures of a two-output plant are the hand sums of each output's error",
          "[evaluation][outputs]") {
  TempDir dir;
  CapturingLogger log;
  Session s(parse_manifest("[plant]\nplugin = \"twin_lag\"\n\n[task]\nepisode_steps = 15\n\n"
                           "[evaluation]\ncount = 6\ndraw_seed = 2\n",
                           dir.path()),
            fixture_options(&log));
  REQUIRE(s.plant().info().n_output == 2);
  const EvalResult r = s.evaluate();
  REQUIRE(r.output_abs_errors.size() == 2);
  REQUIRE(r.output_abs_error_spread.size() == 2);
  const std::vector<EvalEpisode> &set = s.eval_episodes();
  REQUIRE(set.size() == 6);
  // The same episodes by hand, through the same loop: the policy is
  // deterministic and the plant noiseless, so every figure is exact.
  std::vector<double> left(set.size()), right(set.size());
  for (std::size_t e = 0; e < set.size(); ++e) {
    ClosedLoop &loop = s.loop();
    loop.start(static_cast<uint64_t>(set[e].index), set[e].initial.data(), set[e].setpoint.data());
    double sum_left = 0.0, sum_right = 0.0;
    for (int t = 0; t < 15; ++t) {
      loop.step(false, false, t == 14);
      sum_left += std::fabs(set[e].setpoint[0] - loop.y()[0]);
      sum_right += std::fabs(set[e].setpoint[1] - loop.y()[1]);
    }
    left[e] = sum_left / 15.0;
    right[e] = sum_right / 15.0;
    INFO("episode " << e);
    CHECK(r.output_abs_errors[0][e] == left[e]);
    CHECK(r.output_abs_errors[1][e] == right[e]);
    CHECK(r.mean_abs_errors[e] == Approx(left[e] + right[e]).epsilon(1e-14));
  }
  CHECK(r.output_abs_error_spread[0].mean == spread_of(left).mean);
  CHECK(r.output_abs_error_spread[0].std == spread_of(left).std);
  CHECK(r.output_abs_error_spread[1].mean == spread_of(right).mean);
  // Two outputs on two scales (cm and degC): the figures differ.
  CHECK(r.output_abs_error_spread[0].mean != r.output_abs_error_spread[1].mean);
  CHECK(r.abs_error_spread.mean ==
        Approx(r.output_abs_error_spread[0].mean + r.output_abs_error_spread[1].mean).epsilon(1e-14));
}

TEST_CASE("aidrl eval-set writes the drawn set, the same file on two runs", "[cli][evaluation][draw]") {
  TempDir dir;
  const std::string manifest = dir.file("bare.toml");
  write_text(manifest, kBareManifest);
  const std::string one = dir.file("one.csv"), two = dir.file("two.csv");
  const CommandResult a =
      run_command(aidrl_command("eval-set " + shell_quote(manifest) + " --out " + shell_quote(one)), true);
  const CommandResult b =
      run_command(aidrl_command("eval-set " + shell_quote(manifest) + " --out " + shell_quote(two)), true);
  INFO(a.output << b.output);
  REQUIRE(a.exit_status == 0);
  REQUIRE(b.exit_status == 0);
  CHECK_THAT(a.output, Contains("100 evaluation episodes (drawn: count 100, draw_seed 0) written to " + one));
  const std::string text = read_text(one);
  CHECK(text == read_text(two));
  const std::vector<std::string> rows = lines_of(text);
  REQUIRE(rows.size() == 101);
  CHECK(rows[0] == "episode,setpoint_x2,x1_0,x2_0");
  CHECK(rows[1].rfind("0,", 0) == 0);
  // What evaluate runs on is what was written.
  CapturingLogger log;
  Session s(parse_manifest(kBareManifest, dir.path()), fixture_options(&log));
  CHECK(text == eval_set_csv(s.eval_episodes(), s.plant().info()));
}

TEST_CASE("aidrl eval-set re-writes a CSV set in the canonical format, numbers unchanged",
          "[cli][evaluation]") {
  TempDir dir;
  const std::string out = dir.file("set.csv");
  // The header in the old unit-suffixed form: read, and written under the
  // plant's names.
  const std::string manifest = dir.file("m.toml");
  write_text(dir.file("old.csv"),
             "episode,setpoint_cm,x1_0_cm,x2_0_cm\n3,3.797369,8.276772,0.767284\n9,2.5,1,0\n");
  write_text(manifest, std::string(kBareManifest) + "\n[evaluation]\nepisodes = \"old.csv\"\n");
  const CommandResult r = run_command(
      aidrl_command("eval-set " + shell_quote(manifest) + " --out " + shell_quote(out) + " --json"), true);
  INFO(r.output);
  REQUIRE(r.exit_status == 0);
  const nlohmann::json j = nlohmann::json::parse(r.output);
  CHECK(j.at("episodes").get<int>() == 2);
  CHECK(j.at("source").get<std::string>() == dir.file("old.csv"));
  CHECK(j.at("csv").get<std::string>() == out);
  CHECK(j.at("columns") == nlohmann::json::array({"episode", "setpoint_x2", "x1_0", "x2_0"}));
  CHECK(read_text(out) == "episode,setpoint_x2,x1_0,x2_0\n3,3.797369,8.276772,0.767284\n9,2.5,1,0\n");

  // The shipped set: 100 episodes, every number read back the same.
  const CommandResult shipped =
      run_command(aidrl_command("eval-set " + shell_quote(source_dir() + "/examples/p_prior.toml") +
                                " --out " + shell_quote(out)),
                  true);
  REQUIRE(shipped.exit_status == 0);
  CapturingLogger log;
  Session s(Manifest::load(source_dir() + "/examples/p_prior.toml"), fixture_options(&log));
  CHECK(same_episodes(load_eval_episodes(out, s.plant().info()), s.eval_episodes()));
}

TEST_CASE("aidrl eval-set does not replace a file at its default path without --force", "[cli][evaluation]") {
  TempDir dir;
  write_text(dir.file("bare.toml"), kBareManifest);
  write_text(dir.file("eval_set.csv"), "keep me\n");
  const std::string in_dir = "cd " + shell_quote(dir.path()) + " && ";
  const CommandResult refused = run_command(in_dir + aidrl_command("eval-set bare.toml"), true);
  CHECK(refused.exit_status == 1);
  CHECK_THAT(refused.output, Contains("'eval_set.csv' already exists") && Contains("--force"));
  CHECK(read_text(dir.file("eval_set.csv")) == "keep me\n");
  const CommandResult forced = run_command(in_dir + aidrl_command("eval-set bare.toml --force"), true);
  INFO(forced.output);
  CHECK(forced.exit_status == 0);
  CHECK_THAT(forced.output, Contains("(replaced the file that was there)"));
  CHECK(lines_of(read_text(dir.file("eval_set.csv"))).size() == 101);
}
