/// @file evaluation.hpp
/// The fixed evaluation set (docs/canonical-task.md: 100 episodes of set point and initial
/// state) and the evaluator that runs it with the deterministic policy.
#pragma once

#include <aidrl/core/closed_loop.hpp>
#include <aidrl/core/params.hpp>

#include <string>
#include <vector>

namespace aidrl {

/// The schema of the [evaluation] section.
const Schema &evaluation_schema();

/// One evaluation episode.
struct EvalEpisode {
  int index = 0;                 ///< the file's episode number
  std::vector<double> setpoint;  ///< n_output
  std::vector<double> initial;   ///< n_state
};

/// Reads an evaluation CSV: a header "episode,<n_output set points>,<n_state
/// initial states>" and one row per episode. Throws DataError naming the
/// file, line and column of any problem. The file must be a regular file
/// of text (a FIFO, a device, a NUL byte are refused without blocking).
std::vector<EvalEpisode> load_eval_episodes(const std::string &path, uint32_t n_output, uint32_t n_state);
/// The same for plant, and every set point and initial state must also be
/// one the plant admits (admissible_limits() in task.hpp): a value outside
/// is a DataError naming the file, line and column.
std::vector<EvalEpisode> load_eval_episodes(const std::string &path, const PlantInfo &plant);

/// Mean and standard deviation (population, n) of a sample.
struct Spread {
  double mean = 0.0;
  double std = 0.0;
};
/// The mean and standard deviation of values.
Spread spread_of(const std::vector<double> &values);

/// What one evaluation gives.
struct EvalResult {
  std::vector<double> returns;          ///< per episode: sum of rewards
  std::vector<double> mean_abs_errors;  ///< per episode: mean |r - y| per step
  Spread return_spread;                 ///< over episodes
  Spread abs_error_spread;              ///< over episodes
  int steps_per_episode = 0;
};

/// Runs every episode with the deterministic policy. Plant noise seeds are
/// seed + episode index, so an evaluation is the same every time. With a
/// stop flag, a stop request ends it before the next sample with
/// StopRequested (stop_request.hpp); nullptr runs every episode to its end.
EvalResult evaluate(ClosedLoop &loop, const std::vector<EvalEpisode> &episodes, int steps, uint64_t seed,
                    const StopFlag *stop = nullptr);

}  // namespace aidrl
