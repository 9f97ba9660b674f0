// The schema of the [tuning] section: the episodes `aidrl tune` tunes a prior on
// (tuning.cpp).
#include <aidrl/core/session.hpp>

#include "schema_builder.hpp"

namespace aidrl {

const Schema &tuning_schema() {
  static const Schema schema =
      detail::SchemaBuilder("[tuning]")
          .integer("seed", 1, 0, 9.2e18, "",
                   "Seed of the tuning episodes (set points and initial states, drawn like "
                   "training episodes) and of a stochastic tuning algorithm.")
          .integer("episodes", 20, 1, 1e6, "episodes",
                   "Number of closed-loop episodes the tuning cost averages over.")
          .integer("episode_steps", 0, 0, 1e9, "steps",
                   "Steps per tuning episode (0: the task's episode_steps).")
          .build();
  return schema;
}

}  // namespace aidrl
