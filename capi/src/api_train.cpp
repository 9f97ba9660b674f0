// Training in slices, the stop request, progress, evaluation, checkpoints.
#include "guard.hpp"

#include <vector>

namespace aidrl::capi {

namespace {

Trainer &trainer_of(Handle &h, const char *what) {
  if (!h.trainer)
    throw ApiError(AIDRL_E_UNSUPPORTED,
                   std::string("the manifest has no [learner] section, so there is nothing to ") + what +
                       " (add one, e.g. plugin = \"ppo\")");
  return *h.trainer;
}

const char *path_arg(const char *path) {
  if (path == nullptr || *path == '\0') throw ApiError(AIDRL_E_INVALID_ARG, "path is NULL or empty");
  return path;
}

}  // namespace

}  // namespace aidrl::capi

using namespace aidrl::capi;

extern "C" {

int32_t aidrl_train(uint64_t handle, uint64_t max_steps, uint64_t *steps_done) {
  if (steps_done != nullptr) *steps_done = 0;
  return with_handle("aidrl_train", handle, [&](Handle &h) {
    aidrl::Trainer &trainer = trainer_of(h, "train");
    h.env_step = -1;  // the rollouts restart the closed loop
    const uint64_t per_update = trainer.steps_per_update();
    // Whole updates only: an update needs its full batch of episodes.
    const uint64_t updates = max_steps == 0 ? 1 : (max_steps + per_update - 1) / per_update;
    const uint64_t before = trainer.progress().steps;
    // The request is consumed by this call however it ends; one made while no
    // call runs waits for the next call.
    struct ConsumeStop {
      aidrl::StopFlag &flag;
      ~ConsumeStop() { flag.store(false); }
    } consume{h.stop};
    const aidrl::TrainOutcome outcome = trainer.run(&h, updates);
    h.publish(outcome.progress);
    if (steps_done != nullptr) *steps_done = outcome.progress.steps - before;
    if (outcome.stopped) {
      h.logger.log(AIDRL_LOG_INFO, "trainer",
                   "stopped on request at step " + std::to_string(outcome.progress.steps));
      return AIDRL_STOPPED;
    }
    return outcome.completed ? AIDRL_DONE : AIDRL_OK;
  });
}

int32_t aidrl_request_stop(uint64_t handle) {
  return with_handle_nolock("aidrl_request_stop", handle, [](Handle &h) {
    h.stop.store(true);
    return AIDRL_OK;
  });
}

int32_t aidrl_progress(uint64_t handle, uint64_t *steps, uint64_t *total_steps, uint64_t *updates,
                       int32_t *has_evaluation, double *last_mean_return, double *last_mean_abs_error) {
  return with_handle_nolock("aidrl_progress", handle, [&](Handle &h) {
    ProgressSnapshot p;
    {
      std::lock_guard<std::mutex> lock(h.progress_mutex);
      p = h.progress;
    }
    if (steps != nullptr) *steps = p.steps;
    if (total_steps != nullptr) *total_steps = p.total_steps;
    if (updates != nullptr) *updates = p.updates;
    if (has_evaluation != nullptr) *has_evaluation = p.has_eval ? 1 : 0;
    if (last_mean_return != nullptr) *last_mean_return = p.mean_return;
    if (last_mean_abs_error != nullptr) *last_mean_abs_error = p.mean_abs_error;
    return AIDRL_OK;
  });
}

int32_t aidrl_evaluate(uint64_t handle, double *mean_return, double *std_return, double *mean_abs_error,
                       double *std_abs_error) {
  return with_handle("aidrl_evaluate", handle, [&](Handle &h) {
    h.env_step = -1;  // the episodes restart the closed loop
    const aidrl::EvalResult e = h.session->evaluate();
    h.publish_evaluation(e);
    if (mean_return != nullptr) *mean_return = e.return_spread.mean;
    if (std_return != nullptr) *std_return = e.return_spread.std;
    if (mean_abs_error != nullptr) *mean_abs_error = e.abs_error_spread.mean;
    if (std_abs_error != nullptr) *std_abs_error = e.abs_error_spread.std;
    return AIDRL_OK;
  });
}

int32_t aidrl_evaluation_episodes(uint64_t handle, double *returns, double *mean_abs_errors, uint32_t cap,
                                  uint32_t *n_episodes) {
  return with_handle("aidrl_evaluation_episodes", handle, [&](Handle &h) {
    if (!h.last_eval)
      throw ApiError(AIDRL_E_BAD_STATE, "no evaluation yet (call aidrl_evaluate or aidrl_train first)");
    const aidrl::EvalResult &e = *h.last_eval;
    const std::size_t n = e.returns.size();
    if (cap > 0 && (returns == nullptr || mean_abs_errors == nullptr))
      throw ApiError(AIDRL_E_INVALID_ARG, "returns and mean_abs_errors must not be NULL when cap > 0");
    if (n_episodes != nullptr) *n_episodes = static_cast<uint32_t>(n);
    const std::size_t k = n < cap ? n : cap;
    for (std::size_t i = 0; i < k; ++i) {
      returns[i] = e.returns[i];
      mean_abs_errors[i] = e.mean_abs_errors[i];
    }
    return k < n ? AIDRL_INCOMPLETE : AIDRL_OK;
  });
}

int32_t aidrl_evaluation_outputs(uint64_t handle, double *mean_abs_error, double *std_abs_error, uint32_t cap,
                                 uint32_t *n_output) {
  return with_handle("aidrl_evaluation_outputs", handle, [&](Handle &h) {
    if (!h.last_eval)
      throw ApiError(AIDRL_E_BAD_STATE, "no evaluation yet (call aidrl_evaluate or aidrl_train first)");
    const std::vector<aidrl::Spread> &per_output = h.last_eval->output_abs_error_spread;
    if (cap > 0 && (mean_abs_error == nullptr || std_abs_error == nullptr))
      throw ApiError(AIDRL_E_INVALID_ARG, "mean_abs_error and std_abs_error must not be NULL when cap > 0");
    const std::size_t n = per_output.size();
    if (n_output != nullptr) *n_output = static_cast<uint32_t>(n);
    const std::size_t k = n < cap ? n : cap;
    for (std::size_t i = 0; i < k; ++i) {
      mean_abs_error[i] = per_output[i].mean;
      std_abs_error[i] = per_output[i].std;
    }
    return k < n ? AIDRL_INCOMPLETE : AIDRL_OK;
  });
}

int32_t aidrl_save(uint64_t handle, const char *path) {
  return with_handle("aidrl_save", handle, [&](Handle &h) {
    trainer_of(h, "save").save_checkpoint(path_arg(path));
    return AIDRL_OK;
  });
}

int32_t aidrl_load(uint64_t handle, const char *path) {
  return with_handle("aidrl_load", handle, [&](Handle &h) {
    trainer_of(h, "load").resume(path_arg(path));
    h.restart_progress(h.trainer->progress());
    return AIDRL_OK;
  });
}

}  // extern "C"
