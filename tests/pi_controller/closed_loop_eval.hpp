// The evaluation protocol of docs/canonical-task.md for a prior alone: each episode
// starts from its initial levels, runs `steps` steps with u from the prior's
// compute() (through the C table) and scores |r - y| after every step.
#ifndef AIDRL_TESTS_CLOSED_LOOP_EVAL_HPP
#define AIDRL_TESTS_CLOSED_LOOP_EVAL_HPP

#include "episodes.hpp"
#include "prior_instance.hpp"

#include <cstdint>
#include <vector>

namespace pi_test {

/** Figures of a prior over a set of episodes. */
struct ClosedLoopFigures {
  /** Mean |r - y| per step (cm), averaged over episodes. */
  double mean_abs_error = 0.0;
  /** Mean |u_k - u_{k-1}| of the applied input per step (V). */
  double input_variation = 0.0;
  /** Mean over episodes of the largest excursion past the set point in the
   *  direction the output started towards it (cm). */
  double overshoot = 0.0;
};

/** Runs the prior on the noise-free double tank. Throws std::runtime_error
 *  if a prior call fails. */
ClosedLoopFigures evaluate(PriorInstance &prior, const std::vector<Episode> &episodes, uint32_t steps = 200);

/** evaluate(...).mean_abs_error: the task's "mean |e| per step". */
double mean_abs_error(PriorInstance &prior, const std::vector<Episode> &episodes, uint32_t steps = 200);

}  // namespace pi_test

#endif  // AIDRL_TESTS_CLOSED_LOOP_EVAL_HPP
