/// @file evaluation.hpp
/// The fixed evaluation set (docs/evaluation-set.md): episodes of set points
/// and initial state, read from a CSV or drawn from the task's distributions,
/// and the evaluator that runs them with the deterministic policy.
#pragma once

#include <aidrl/core/closed_loop.hpp>
#include <aidrl/core/params.hpp>
#include <aidrl/core/task.hpp>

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

/// The header of a plant's evaluation CSV, column by column: "episode",
/// "setpoint_<output>" per output, then "<state>_0" per state.
std::vector<std::string> eval_set_columns(const PlantInfo &plant);

/// Reads an evaluation CSV: a header of 1 + n_output + n_state columns whose
/// first is "episode", and one row per episode. Throws DataError naming the
/// file, line and column of any problem. The file must be a regular file
/// of text (a FIFO, a device, a NUL byte are refused without blocking).
/// Without a plant the header's other names are not checked (the fuzzer).
std::vector<EvalEpisode> load_eval_episodes(const std::string &path, uint32_t n_output, uint32_t n_state);
/// The same for plant: the header must be eval_set_columns(plant), each name
/// optionally followed by "_<unit>" of its signal, and a single output's set
/// point may be "setpoint" (so earlier versions' "setpoint_cm,x1_0_cm,..."
/// still reads); a wrong or missing column is a DataError naming the file,
/// line 1, the column and the expected header. Every set point and initial
/// state must also be one the plant admits (admissible_limits() in task.hpp).
std::vector<EvalEpisode> load_eval_episodes(const std::string &path, const PlantInfo &plant);

/// A drawn evaluation set: episode i (i = 0 .. count-1) has each output's
/// set point uniform in [task.setpoint_min, task.setpoint_max], then each
/// state's initial value uniform in [task.initial_min, task.initial_max],
/// drawn in that order from one Random seeded with draw_seed's own stream.
/// The same count, seed, task and plant give the same numbers on every
/// machine (the draws use the fixed transform of docs/evaluation-set.md).
std::vector<EvalEpisode> draw_eval_episodes(const Task &task, const PlantInfo &plant, int count,
                                            uint64_t draw_seed);

/// The CSV text of an evaluation set in the canonical format: the header
/// eval_set_columns(plant), then one row per episode with every number in
/// its shortest form that reads back to the same double.
std::string eval_set_csv(const std::vector<EvalEpisode> &episodes, const PlantInfo &plant);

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
  std::vector<double> mean_abs_errors;  ///< per episode: mean of sum_i |r_i - y_i| per step
  Spread return_spread;                 ///< over episodes
  Spread abs_error_spread;              ///< over episodes
  int steps_per_episode = 0;
  std::vector<std::vector<double>> output_abs_errors;  ///< [output][episode]: mean |r_i - y_i| per step
  std::vector<Spread> output_abs_error_spread;         ///< [output]: over episodes
};

/// Runs every episode with the deterministic policy. Plant noise seeds are
/// seed + episode index, so an evaluation is the same every time. With a
/// stop flag, a stop request ends it before the next sample with
/// StopRequested (stop_request.hpp); nullptr runs every episode to its end.
EvalResult evaluate(ClosedLoop &loop, const std::vector<EvalEpisode> &episodes, int steps, uint64_t seed,
                    const StopFlag *stop = nullptr);

}  // namespace aidrl
