// Fuzz target: the evaluation-set reader (load_eval_episodes). The input
// is the CSV file's bytes. It is read as the double tank's set (1 set point,
// 2 initial levels) and as a plant of 2 outputs and 1 state, so both the
// accepted and the wrong-width paths run. What the reader returns must be
// what it promises: rows of the plant's width, finite numbers, episode
// numbers that are non-negative integers.
#include "fuzz_target.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/evaluation.hpp>

#include <cmath>

namespace {

void read_as(const std::string &path, std::uint32_t n_output, std::uint32_t n_state) {
  std::vector<aidrl::EvalEpisode> episodes;
  try {
    episodes = aidrl::load_eval_episodes(path, n_output, n_state);
  } catch (const aidrl::Error &) {
    return;  // a reported error is the right answer to a bad file
  }
  FUZZ_CHECK(!episodes.empty());
  for (const aidrl::EvalEpisode &e : episodes) {
    FUZZ_CHECK(e.index >= 0);
    FUZZ_CHECK(e.setpoint.size() == n_output);
    FUZZ_CHECK(e.initial.size() == n_state);
    for (double v : e.setpoint) FUZZ_CHECK(std::isfinite(v));
    for (double v : e.initial) FUZZ_CHECK(std::isfinite(v));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
  static aidrl::fuzz::ScratchFile file("eval_csv");
  file.write(data, size);
  read_as(file.path(), 1, 2);
  read_as(file.path(), 2, 1);
  return 0;
}
