#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>

#include "training_log.hpp"

#include <filesystem>

namespace fs = std::filesystem;

namespace aidrl::detail {

void append_update_row(std::string &log, uint64_t updates, uint64_t steps, const LearnerStats &stats) {
  if (log.empty()) {
    log = "update,steps";
    for (const std::string &n : stats.names) log += "," + n;
    log += "\n";
  }
  log += std::to_string(updates) + "," + std::to_string(steps);
  for (double v : stats.values) log += "," + csv_number(v);
  log += "\n";
}

std::string evaluation_log_header(const PlantInfo &plant) {
  std::string header = kEvaluationLogColumns;
  if (plant.n_output > 1)
    for (const std::string &name : plant.output_names)
      header += ",mean_abs_error_" + name + ",std_abs_error_" + name;
  return header + "\n";
}

void append_evaluation_row(std::string &log, const TrainProgress &p, const EvalResult &e) {
  log += std::to_string(p.steps) + "," + std::to_string(p.updates) + "," + csv_number(e.return_spread.mean) +
         "," + csv_number(e.return_spread.std) + "," + csv_number(e.abs_error_spread.mean) + "," +
         csv_number(e.abs_error_spread.std);
  if (e.output_abs_error_spread.size() > 1)
    for (const Spread &s : e.output_abs_error_spread)
      log += "," + csv_number(s.mean) + "," + csv_number(s.std);
  log += "\n";
}

bool last_evaluation_is_at(const std::string &log, uint64_t steps) {
  // The header alone has no row: npos + 1 compares the header's start.
  const std::size_t last_row = log.rfind('\n', log.size() - 2);
  const std::string row_start = std::to_string(steps) + ",";
  return log.compare(last_row + 1, row_start.size(), row_start) == 0;
}

void write_training_logs(const std::string &out_dir, const std::string &training_log,
                         const std::string &eval_log) {
  write_file_atomic((fs::path(out_dir) / "evaluations.csv").string(), eval_log);
  if (!training_log.empty()) write_file_atomic((fs::path(out_dir) / "training.csv").string(), training_log);
}

namespace {

bool starts_with(const std::string &text, const std::string &start) {
  return text.compare(0, start.size(), start) == 0;
}

void expect_log_shape(bool header_ok, const std::string &log, const char *what, const std::string &path) {
  if (!header_ok || (!log.empty() && log.back() != '\n'))
    throw DataError("checkpoint '" + path + "' is corrupt (" + what + "); use another checkpoint or retrain");
}

// The evaluation header of this aidrl (then a newline, or the per-output
// columns) or of an older one, whose error columns carried the unit.
bool evaluation_header_ok(const std::string &log) {
  const std::string columns = kEvaluationLogColumns;
  if (starts_with(log, columns) && log.size() > columns.size())
    return log[columns.size()] == '\n' || log[columns.size()] == ',';
  return starts_with(log, "steps,updates,mean_return,std_return,mean_abs_error_cm,std_abs_error_cm\n");
}

}  // namespace

void check_log_shapes(const std::string &training_log, const std::string &eval_log, const std::string &path) {
  if (!training_log.empty())
    expect_log_shape(starts_with(training_log, "update,steps"), training_log, "training log", path);
  expect_log_shape(evaluation_header_ok(eval_log), eval_log, "evaluation log", path);
}

}  // namespace aidrl::detail
