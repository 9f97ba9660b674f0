// Learning in seconds with the real PPO plugin: ResidualPPO improves on the
// P prior on a short run, and plain PPO learns a simpler set-point task.
// Margins come from measurement (seeds 1..3 and the 10-seed paper run; see
// the comments), not guesses.
#include <aidrl/core/session.hpp>
#include <aidrl/core/trainer.hpp>

#include <catch2/catch.hpp>

#include <cstdio>

#include "test_support.hpp"

using namespace aidrl;
using aidrl_test::TempDir;

TEST_CASE("learning: ResidualPPO beats the P prior after 5,000 samples", "[learning]") {
  aidrl_test::CapturingLogger log;
  Manifest m = Manifest::load(aidrl_test::source_dir() + "/examples/residual_ppo.toml");
  m.set_override("training", "total_steps", "5000");
  m.set_override("training", "eval_every", "5000");
  Session s(std::move(m), aidrl_test::fixture_options(&log));
  Trainer t(s, "");
  const TrainOutcome out = t.run();
  // Step 0 is the prior itself (zero mean head): 1.858258 cm. Measured at
  // 5,000 samples: seed 1 gives 1.369 cm; over seeds 1..10, 1.479 +- 0.084.
  CHECK(out.progress.last_eval.abs_error_spread.mean < 1.70);
}

TEST_CASE("learning: PPO without a prior learns a simpler set-point task", "[learning]") {
  TempDir dir;
  aidrl_test::CapturingLogger log;
  // Set points and initial levels in [4, 6] cm, 50-step episodes.
  std::string csv = "episode,setpoint_cm,x1_0_cm,x2_0_cm\n";
  for (int i = 0; i < 20; ++i) {
    char row[96];
    std::snprintf(row, sizeof row, "%d,%.3f,%.3f,%.3f\n", i, 4.0 + 0.1 * i, 6.0 - 0.1 * i,
                  4.0 + 0.1 * ((i * 7) % 20));
    csv += row;
  }
  aidrl_test::write_text(dir.file("simple.csv"), csv);
  Manifest m = Manifest::load(aidrl_test::source_dir() + "/examples/ppo.toml");
  for (const char *kv : {"setpoint_min=4.0", "setpoint_max=6.0", "initial_state_min=4.0",
                         "initial_state_max=6.0", "episode_steps=50"}) {
    const std::string s(kv);
    m.set_override("task", s.substr(0, s.find('=')), s.substr(s.find('=') + 1));
  }
  m.set_override("training", "total_steps", "10000");
  m.set_override("training", "eval_every", "10000");
  m.set_override("evaluation", "episodes", "\"" + dir.file("simple.csv") + "\"");
  Session s(std::move(m), aidrl_test::fixture_options(&log));
  Trainer t(s, "");
  const TrainOutcome out = t.run();
  // The constant 5 V of the untrained policy leaves about 4.7 cm of error
  // here; after 10,000 samples seeds 1..3 measured 1.32, 0.81 and 1.11 cm
  // (on a similar set), and 0.28-0.43 after 20,000.
  CHECK(out.progress.last_eval.abs_error_spread.mean < 2.0);
}
