// The two CSV logs of a training run: training.csv (one row per learner
// update: its statistics) and evaluations.csv (one row per evaluation). The
// trainer keeps them as text, stores them in its checkpoints and rewrites
// the files after every update, so a resumed run's files equal those of an
// uninterrupted one.
#pragma once

#include <aidrl/core/trainer.hpp>

#include <cstdint>
#include <string>

namespace aidrl::detail {

/// The columns every evaluations.csv starts with (mean |e| summed over the
/// outputs, in the outputs' unit).
inline constexpr const char *kEvaluationLogColumns =
    "steps,updates,mean_return,std_return,mean_abs_error,std_abs_error";

/// The first line of evaluations.csv for plant: kEvaluationLogColumns and,
/// with several outputs, mean_abs_error_<output>,std_abs_error_<output> per
/// output.
std::string evaluation_log_header(const PlantInfo &plant);

/// Appends the row of one update to training.csv's text (and the header,
/// named by the learner's statistics, to an empty one).
void append_update_row(std::string &training_log, uint64_t updates, uint64_t steps,
                       const LearnerStats &stats);

/// Appends the row of one evaluation to evaluations.csv's text (with several
/// outputs, each output's figures after the summed ones).
void append_evaluation_row(std::string &eval_log, const TrainProgress &progress, const EvalResult &result);

/// Whether the last row of evaluations.csv's text is the evaluation at `steps`.
bool last_evaluation_is_at(const std::string &eval_log, uint64_t steps);

/// Writes evaluations.csv and (once an update is logged) training.csv into out_dir.
void write_training_logs(const std::string &out_dir, const std::string &training_log,
                         const std::string &eval_log);

/// Throws DataError naming the checkpoint at path unless both logs have the
/// shape this trainer writes (header first, whole lines); an older aidrl's
/// evaluation header (unit in its names) passes, so its checkpoints resume.
void check_log_shapes(const std::string &training_log, const std::string &eval_log, const std::string &path);

}  // namespace aidrl::detail
