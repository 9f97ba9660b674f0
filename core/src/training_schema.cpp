// The schema of the [training] section: how long the trainer trains, how it collects
// rollouts and when it evaluates and writes checkpoints (trainer.cpp).
#include <aidrl/core/session.hpp>

#include "schema_builder.hpp"

namespace aidrl {

const Schema &training_schema() {
  static const Schema schema =
      detail::SchemaBuilder("[training]")
          .integer("seed", 1, 0, 9.2e18, "",
                   "Seed of the run: set points, initial states, plant noise and the learner.")
          .integer("total_steps", 50000, 0, 1e12, "steps", "Environment steps (samples) to train for.")
          .integer(
              "episodes_per_update", 5, 1, 1e6, "episodes",
              "M: episodes, each with its own set point, collected per learner update (docs/canonical-task.md: 5).")
          .integer(
              "eval_every", 5000, 0, 1e12, "steps",
              "Evaluate on the fixed set every this many steps, and at step 0 and at the end (0: only then).")
          .integer("checkpoint_every", 0, 0, 1e12, "steps",
                   "Write a checkpoint every this many steps (0: at every evaluation). Always at the end.")
          .build();
  return schema;
}

}  // namespace aidrl
