// One open session of the C API: the core session and its trainer, plus
// what the C boundary adds (the last error, the log queue, the stop flag,
// a progress snapshot other threads may read).
#pragma once

#include "log_queue.hpp"

#include <aidrl/core/session.hpp>
#include <aidrl/core/trainer.hpp>

#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace aidrl::capi {

/// What aidrl_progress reports; copied under a mutex so any thread may read it.
struct ProgressSnapshot {
  uint64_t steps = 0, total_steps = 0, updates = 0;
  bool has_eval = false;
  double mean_return = 0.0, mean_abs_error = 0.0;
};

/// An open session. Declaration order matters: the session holds pointers
/// to the logger and the stop flag, and the trainer a reference to the
/// session, so each is destroyed before what it points to.
struct Handle : TrainObserver {
  LogQueue logger;
  StopFlag stop{false};

  /// Serialises the calls on this handle (all but the any-thread ones).
  std::mutex call_mutex;
  std::unique_ptr<Session> session;
  std::unique_ptr<Trainer> trainer;  ///< only with a [learner]
  std::optional<EvalResult> last_eval;
  /// Samples done in the aidrl_env_* episode; -1 when there is none, or
  /// when training, evaluation or the caller-owned loop has since used the
  /// closed loop the episode lived in.
  int64_t env_step = -1;
  /// Set after NOMEM, INTERNAL or FATAL: the instances may only be destroyed.
  std::string broken;

  /// The last call's status and message (its own mutex: errmsg may race a call).
  std::mutex error_mutex;
  int32_t last_status = AIDRL_OK;
  std::string last_message;

  std::mutex progress_mutex;
  ProgressSnapshot progress;
  aidrl_progress_fn progress_fn = nullptr;
  void *progress_user = nullptr;

  /// Copies the trainer's progress into the snapshot and tells the callback.
  void publish(const TrainProgress &p);
  /// After a checkpoint was loaded: its counts, and no evaluation yet.
  void restart_progress(const TrainProgress &p);
  /// Records an evaluation made outside training.
  void publish_evaluation(const EvalResult &e);

  void on_update(const TrainProgress &p, const LearnerStats &) override { publish(p); }
  void on_evaluation(const TrainProgress &p, const EvalResult &e) override;
};

}  // namespace aidrl::capi
