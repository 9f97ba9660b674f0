// Algorithm 1 as the Trainer runs it, watched by test_learner: the number of
// updates, exploring acts, observes and truncations, the evaluation schedule,
// and the run folder it leaves behind.
#include "trainer_support.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/trainer.hpp>

#include <catch2/catch.hpp>

#include <filesystem>

namespace fs = std::filesystem;
using namespace aidrl;
using namespace aidrl_test;
using Catch::Contains;

namespace {

// Everything after the first comment block: the resolved values themselves.
std::string without_header(const std::string &resolved) {
  const auto pos = resolved.find("\n[");
  return pos == std::string::npos ? resolved : resolved.substr(pos);
}

}  // namespace

TEST_CASE("3000 steps of 5 episodes x 200 steps: 3 updates, 3000 transitions, 15 truncations", "[trainer]") {
  TempDir dir;
  TrainingSetup setup(dir, training_manifest(7, 3000, 2000));
  Trainer trainer(*setup.session, "");
  CHECK(trainer.steps_per_update() == 1000);
  RecordingObserver obs;
  const TrainOutcome outcome = trainer.run(&obs);

  CHECK(outcome.completed);
  CHECK_FALSE(outcome.stopped);
  CHECK(outcome.progress.steps == 3000);
  CHECK(outcome.progress.updates == 3);
  CHECK(obs.update_steps == std::vector<uint64_t>{1000, 2000, 3000});
  // At step 0 (the starting point), every eval_every steps, and at the end.
  CHECK(obs.eval_steps == std::vector<uint64_t>{0, 2000, 3000});
  CHECK(obs.checkpoints.empty());  // no run folder, no checkpoints

  const LearnerStats &s = obs.last_stats;
  CHECK(stat(s, "updates") == 3);
  CHECK(stat(s, "explore_acts") == 3000);
  CHECK(stat(s, "observes") == 3000);
  CHECK(stat(s, "truncated") == 15);
  CHECK(stat(s, "terminated") == 0);  // time limit only (docs/canonical-task.md)
  CHECK(stat(s, "batch_size") == 1000);
  // Deterministic acts of the evaluations at 0 and 2000 (5 episodes x 200),
  // before the third update reported.
  CHECK(stat(s, "acts") == 3000 + 2 * 1000);
  // What the core must never do: observe without an exploring act, explore
  // twice without observing, hand the learner an observation other than the
  // last next_obs, or cut an episode short.
  CHECK(stat(s, "order_errors") == 0);
  CHECK(stat(s, "obs_mismatches") == 0);
  CHECK(stat(s, "episode_length_errors") == 0);
  // The learner learned something from the data.
  CHECK(stat(s, "weight_norm") > 0.0);
}

TEST_CASE("eval_every 0 evaluates only at the start and the end, a trainer can run in slices", "[trainer]") {
  TempDir dir;
  TrainingSetup setup(dir, training_manifest(7, 3000, 0));
  Trainer trainer(*setup.session, "");
  RecordingObserver obs;
  TrainOutcome first = trainer.run(&obs, 1);
  CHECK_FALSE(first.completed);
  CHECK(first.progress.updates == 1);
  TrainOutcome rest = trainer.run(&obs);
  CHECK(rest.completed);
  CHECK(obs.update_steps == std::vector<uint64_t>{1000, 2000, 3000});
  CHECK(obs.eval_steps == std::vector<uint64_t>{0, 3000});
}

TEST_CASE("set_total_steps overrides [training] total_steps", "[trainer]") {
  TempDir dir;
  TrainingSetup setup(dir, training_manifest(7, 50000, 0));
  Trainer trainer(*setup.session, "");
  trainer.set_total_steps(2000);
  CHECK(trainer.run().progress.updates == 2);
}

TEST_CASE("the run folder holds the resolved manifest, the logs and the checkpoints", "[trainer]") {
  TempDir dir;
  const std::string text = training_manifest(7, 3000, 2000);
  TrainingSetup setup(dir, text);
  const std::string out = dir.file("run");
  Trainer trainer(*setup.session, out);
  RecordingObserver obs;
  const TrainOutcome outcome = trainer.run(&obs);
  REQUIRE(outcome.completed);

  CHECK(fs::is_regular_file(out + "/manifest.toml"));
  CHECK(fs::is_directory(out + "/checkpoints"));
  CHECK(fs::is_regular_file(out + "/checkpoints/step_0000002000.ckpt"));
  CHECK(fs::is_regular_file(out + "/checkpoints/step_0000003000.ckpt"));
  CHECK(outcome.final_checkpoint == out + "/final.ckpt");
  CHECK(fs::is_regular_file(out + "/final.ckpt"));
  CHECK(obs.checkpoints == std::vector<std::string>{out + "/checkpoints/step_0000002000.ckpt",
                                                    out + "/checkpoints/step_0000003000.ckpt"});
  for (const auto &entry : fs::directory_iterator(out))  // atomic writes leave no temporary behind
    CHECK(entry.path().filename().string().find(".tmp.") == std::string::npos);

  const auto evals = lines_of(read_text(out + "/evaluations.csv"));
  REQUIRE(evals.size() == 4);
  CHECK(evals[0] == "steps,updates,mean_return,std_return,mean_abs_error,std_abs_error");
  CHECK(evals[1].rfind("0,0,", 0) == 0);
  CHECK(evals[2].rfind("2000,2,", 0) == 0);
  CHECK(evals[3].rfind("3000,3,", 0) == 0);

  const auto training = lines_of(read_text(out + "/training.csv"));
  REQUIRE(training.size() == 4);
  CHECK(training[0].rfind("update,steps,updates,acts,explore_acts,observes,truncated,", 0) == 0);
  CHECK(training[1].rfind("1,1000,1,", 0) == 0);
  CHECK(training[3].rfind("3,3000,3,", 0) == 0);

  // The resolved manifest records every value, defaults included.
  const std::string resolved = read_text(out + "/manifest.toml");
  CHECK_THAT(resolved, Contains("plugin = \"test_learner\""));
  CHECK_THAT(resolved, Contains("total_steps = 3000"));
  CHECK_THAT(resolved, Contains("c1 = 0.0019"));  // a double_tank default
  CHECK_THAT(resolved, Contains("kp = [2.0]"));   // a p_controller default: one gain for every loop
}

TEST_CASE("the run folder's manifest.toml reads back into the same session", "[trainer]") {
  TempDir dir;
  const std::string text = training_manifest(7, 2000, 0);
  const std::string out = dir.file("run");
  {
    TrainingSetup setup(dir, text);
    Trainer trainer(*setup.session, out);  // writes manifest.toml
  }
  CapturingLogger log;
  const Manifest reloaded = Manifest::load(out + "/manifest.toml");
  Session again(reloaded, fixture_options(&log));
  TrainingSetup original(dir, text);
  CHECK(without_header(again.resolved_manifest()) == without_header(original.session->resolved_manifest()));
  // The same session: the same evaluation (its set must be found from the
  // run folder too) and the same training.
  EvalResult again_eval;
  REQUIRE_NOTHROW(again_eval = again.evaluate());
  CHECK(again_eval.returns == original.session->evaluate().returns);
  Trainer a(again, ""), b(*original.session, "");
  a.run();
  b.run();
  CHECK(again.learner()->save() == original.session->learner()->save());
}

TEST_CASE("a learner's failing update reaches the caller with its message", "[trainer]") {
  TempDir dir;
  TrainingSetup setup(dir, training_manifest(7, 3000, 0, 5, "fail_on_update = 2\n"));
  Trainer trainer(*setup.session, "");
  try {
    trainer.run();
    FAIL("no exception");
  } catch (const PluginCallError &e) {
    CHECK(e.status() == AIDRL_E_INTERNAL);
    CHECK_THAT(e.what(), Contains("learner 'test_learner': update failed with AIDRL_E_INTERNAL") &&
                             Contains("): update 2 failed on purpose"));
  }
  CHECK(trainer.progress().updates == 1);
}

TEST_CASE("training needs a learner", "[trainer]") {
  TempDir dir;
  CapturingLogger log;
  write_small_eval_set(dir.path());
  Session s(parse_manifest("[plant]\nplugin = \"double_tank\"\n", dir.path()), fixture_options(&log));
  REQUIRE_THROWS_AS(Trainer(s, ""), ManifestError);
  REQUIRE_THROWS_WITH(Trainer(s, ""), Contains("training needs a [learner] section"));
}
