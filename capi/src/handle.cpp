#include "handle.hpp"

#include <aidrl/core/units.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace aidrl::capi {

void Handle::publish(const TrainProgress &p) {
  aidrl_progress_fn fn = nullptr;
  void *user = nullptr;
  ProgressSnapshot copy;
  {
    std::lock_guard<std::mutex> lock(progress_mutex);
    progress.steps = p.steps;
    progress.total_steps = p.total_steps;
    progress.updates = p.updates;
    if (p.has_eval) {
      progress.has_eval = true;
      progress.mean_return = p.last_eval.return_spread.mean;
      progress.mean_abs_error = p.last_eval.abs_error_spread.mean;
    }
    copy = progress;
    fn = progress_fn;
    user = progress_user;
  }
  if (fn != nullptr)
    fn(user, copy.steps, copy.total_steps, copy.has_eval ? 1 : 0, copy.mean_return, copy.mean_abs_error);
}

void Handle::restart_progress(const TrainProgress &p) {
  last_eval.reset();
  std::lock_guard<std::mutex> lock(progress_mutex);
  progress = ProgressSnapshot{};
  progress.steps = p.steps;
  progress.total_steps = p.total_steps;
  progress.updates = p.updates;
}

void Handle::publish_evaluation(const EvalResult &e) {
  last_eval = e;
  std::lock_guard<std::mutex> lock(progress_mutex);
  progress.has_eval = true;
  progress.mean_return = e.return_spread.mean;
  progress.mean_abs_error = e.abs_error_spread.mean;
}

namespace {

/// What follows a figure summed over the outputs, as the CLI prints it.
std::string summed_unit_suffix(const std::vector<std::string> &units) {
  return unit_suffix(common_unit(units));
}

}  // namespace

void Handle::on_evaluation(const TrainProgress &p, const EvalResult &e) {
  last_eval = e;
  char line[200];
  std::snprintf(line, sizeof line, "step %llu (%llu updates): mean return %.4f, mean |e| %.6f",
                static_cast<unsigned long long>(p.steps), static_cast<unsigned long long>(p.updates),
                e.return_spread.mean, e.abs_error_spread.mean);
  // The unit is the plant's, of any length: appended, not formatted.
  logger.log(AIDRL_LOG_INFO, "evaluation",
             line + summed_unit_suffix(session->plant().info().output_units) + " per step");
  publish(p);
}

}  // namespace aidrl::capi
