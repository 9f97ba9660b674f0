// The FMU plant in the core: the reference figure of the P prior
// (-371.6515 on the canonical evaluation set) with each double-tank FMU,
// ResidualPPO training on the CS2 FMU (step for step the run on the native
// plant, and its time per step), the steps per second of the FMU plant
// against the native double_tank, and `aidrl check fmu` passing on every
// working FMU.
#include "test_fmu_support.hpp"

#include "support/child_process.hpp"

#include <aidrl/core/manifest.hpp>
#include <aidrl/core/session.hpp>
#include <aidrl/core/trainer.hpp>

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <string>

using Catch::Matchers::Contains;

namespace {

aidrl::SessionOptions options(aidrl::Logger *log) {
  aidrl::SessionOptions o;
  o.logger = log;
  o.plugin_dirs = {fmu_test::plugin_dir()};
  return o;
}

std::string replaced(std::string text, const std::string &from, const std::string &to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

/** Trains for 2000 steps; returns the final evaluation's mean return and
 *  the wall time per step in *seconds_per_step. */
double train_2000(aidrl::Manifest m, const std::string &eval_csv, double *seconds_per_step) {
  m.set_override("training", "total_steps", "2000");
  m.set_override("training", "eval_every", "2000");
  m.set_override("evaluation", "episodes", "\"" + eval_csv + "\"");
  aidrl::LogRecorder log;
  aidrl::Session s(std::move(m), options(&log));
  aidrl::Trainer t(s, "");
  const auto start = std::chrono::steady_clock::now();
  const aidrl::TrainOutcome out = t.run();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  REQUIRE(out.completed);
  REQUIRE(out.progress.has_eval);
  *seconds_per_step = seconds / 2000.0;
  return out.progress.last_eval.return_spread.mean;
}

}  // namespace

TEST_CASE("the P prior on each double-tank FMU gives the reference figure -371.6515", "[fmu][reference]") {
  const struct {
    const char *name;
    double tolerance;
  } cases[] = {{"double_tank_cs2", 1e-9}, {"double_tank_cs3", 1e-9}, {"double_tank_me2", 1e-3}};
  for (const auto &c : cases) {
    INFO(c.name);
    aidrl_test::TempDir cache("fmu-cache");
    aidrl::LogRecorder log;
    aidrl::Session s(aidrl::Manifest::parse(fmu_test::p_prior_manifest(fmu_test::fmu(c.name), cache.path()),
                                            "p_prior_fmu.toml", cache.path()),
                     options(&log));
    const aidrl::EvalResult r = s.evaluate();
    std::printf("fmu: P prior on %s: mean return %.10f, mean |e| %.9f cm\n", c.name, r.return_spread.mean,
                r.abs_error_spread.mean);
    CHECK(r.returns.size() == 100);
    // The native double_tank's figure to 10 digits: -371.651506397402.
    CHECK(r.return_spread.mean == Approx(-371.651506397402).margin(c.tolerance));
  }
}

TEST_CASE("ResidualPPO trains on the CS2 FMU exactly as on the native plant", "[fmu][learning]") {
  aidrl_test::TempDir dir("fmu-train");
  const std::string eval = fmu_test::small_eval_set(dir.path(), 5);
  const std::string source = fmu_test::source_dir();
  double native_step = 0.0, fmu_step = 0.0;
  const double native =
      train_2000(aidrl::Manifest::load(source + "/examples/residual_ppo.toml"), eval, &native_step);
  std::string text = fmu_test::p_prior_manifest(fmu_test::fmu("double_tank_cs2"), dir.path());
  text = replaced(text, "episode_steps = 200\n", "episode_steps = 200\naction_scale = 5.0\n");
  text +=
      "\n[learner]\nplugin = \"ppo\"\n\n[training]\nseed = 1\ntotal_steps = 50000\nepisodes_per_update = 5\n";
  const double fmu =
      train_2000(aidrl::Manifest::parse(text, "residual_ppo_fmu.toml", dir.path()), eval, &fmu_step);
  std::printf(
      "fmu: ResidualPPO 2000 steps: mean return %.6f on the CS2 FMU, %.6f native; %.2f us vs %.2f us per "
      "training step\n",
      fmu, native, fmu_step * 1e6, native_step * 1e6);
  // The CS2 FMU is DoubleTankModel bit for bit, so the runs agree.
  CHECK(fmu == Approx(native).margin(1e-9));
}

TEST_CASE("aidrl check fmu passes with every working FMU", "[fmu][check]") {
  const struct {
    const char *name, *inputs, *outputs, *states;
  } cases[] = {{"double_tank_cs2", "u", "x2", "x1,x2"},
               {"double_tank_me2", "u", "x2", "x1,x2"},
               {"double_tank_cs3", "u", "x2", "x1,x2"},
               {"overflow_tank_me2", "q_in", "y", "h"},
               {"time_event_me2", "u", "y,a", "x"}};
  for (const auto &c : cases) {
    INFO(c.name);
    aidrl_test::TempDir dir("fmu-check");
    const std::string out = dir.file("out.txt"), err = dir.file("err.txt");
    aidrl_test::ChildProcess cli(
        fmu_test::cli_path(),
        {"check", fmu_test::plugin_path(), "--set", "path=" + fmu_test::fmu(c.name), "--set",
         std::string("inputs=") + c.inputs, "--set", std::string("outputs=") + c.outputs, "--set",
         std::string("states=") + c.states, "--set", "cache_dir=" + dir.path()},
        out, err);
    const auto status = cli.wait_for(120.0);
    REQUIRE(status);
    const std::string text = aidrl_test::read_text(out) + aidrl_test::read_text(err);
    INFO(text);
    CHECK(status->exited);
    CHECK(status->code == 0);
    CHECK_THAT(text, Contains(" 0 failed"));
    CHECK_THAT(text, Contains("determinism        PASS"));
  }
}
