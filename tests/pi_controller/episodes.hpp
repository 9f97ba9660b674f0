// Episodes of the double-tank task: the fixed evaluation set of shared
// docs/canonical-task.md (examples/data/double_tank_eval_episodes.csv) or a seeded draw
// like the training task's.
#ifndef AIDRL_TESTS_EPISODES_HPP
#define AIDRL_TESTS_EPISODES_HPP

#include <cstdint>
#include <string>
#include <vector>

namespace pi_test {

/** Set point and initial levels of one episode (cm). */
struct Episode {
  /** Set point r (cm). */
  double setpoint = 0.0;
  /** Initial upper-tank level x1 (cm). */
  double x1 = 0.0;
  /** Initial lower-tank level x2 (cm). */
  double x2 = 0.0;
};

/** The episodes of the evaluation CSV in file order. Throws
 *  std::runtime_error on a wrong header, a malformed row or an episode
 *  index out of order. */
std::vector<Episode> read_eval_episodes(const std::string &path);

/** n episodes with r, x1, x2 drawn from U(0, 10) cm in that order, from
 *  std::mt19937_64(seed) with 53-bit uniforms (portable across libraries). */
std::vector<Episode> draw_episodes(uint32_t n, uint64_t seed);

}  // namespace pi_test

#endif  // AIDRL_TESTS_EPISODES_HPP
