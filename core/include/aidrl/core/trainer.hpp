/// @file trainer.hpp
/// Algorithm 1 of the paper: per update, M episodes each with its own set
/// point and initial state, the learner acting (exploring) on top of the
/// prior; then one learner update. Evaluates on the fixed set on a schedule,
/// writes logs and checkpoints to a run folder, and resumes bit-identically.
#pragma once

#include <aidrl/core/evaluation.hpp>
#include <aidrl/core/random.hpp>
#include <aidrl/core/run_lock.hpp>
#include <aidrl/core/session.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aidrl {

/// Where the trainer stands, for progress displays.
struct TrainProgress {
  uint64_t steps = 0;        ///< environment steps done
  uint64_t total_steps = 0;  ///< target
  uint64_t updates = 0;      ///< learner updates done
  double train_seconds = 0;  ///< wall time in rollouts and updates (not evaluation)
  bool has_eval = false;     ///< an evaluation has been made
  EvalResult last_eval;      ///< the most recent evaluation
};

/// Receives the trainer's events (all optional).
class TrainObserver {
 public:
  virtual ~TrainObserver() = default;
  /// After each learner update.
  virtual void on_update(const TrainProgress &, const LearnerStats &) {}
  /// After each evaluation.
  virtual void on_evaluation(const TrainProgress &, const EvalResult &) {}
  /// After a checkpoint was written.
  virtual void on_checkpoint(const TrainProgress &, const std::string &) {}
};

/// How a training run ended.
struct TrainOutcome {
  bool completed = false;        ///< reached total_steps
  bool stopped = false;          ///< stopped on request (checkpoint written)
  TrainProgress progress;        ///< where it ended
  std::string final_checkpoint;  ///< path of the last checkpoint written
};

/// How strictly resume() holds a checkpoint to the session's manifest.
enum class ResumeMode {
  Strict,  ///< another learner setup or other settings are an error
  Force,   ///< they are logged as warnings and the run continues
};

/// Runs Algorithm 1 on a session that has a learner.
class Trainer {
 public:
  /// out_dir: the run folder ("" writes nothing: for tests and the C API).
  Trainer(Session &session, std::string out_dir);

  /// Total steps to reach (default: [training] total_steps).
  void set_total_steps(uint64_t steps) { progress_.total_steps = steps; }
  /// Also write checkpoints/latest.ckpt after every update, so an interrupted
  /// run loses at most one update (experiments use this).
  void set_checkpoint_every_update(bool on) { latest_every_update_ = on; }
  /// Continues from a checkpoint written by this trainer. Throws DataError
  /// (corrupt, other format version, a learner of another setup, or, unless
  /// forced, other settings) or IoError (cannot read). Everything is read and
  /// checked before anything changes: on error the session and the trainer
  /// are as they were.
  void resume(const std::string &checkpoint_path, ResumeMode mode = ResumeMode::Strict);
  /// Trains until total_steps or a stop request. `max_updates` bounds the
  /// updates done by this call (0: no bound), so a caller can train in slices.
  /// A simulated plant stops at the next update boundary; a real-time plant
  /// at the next sample: the plant is stopped safely, the partial rollout is
  /// dropped and the learner and generator are those of the last boundary.
  TrainOutcome run(TrainObserver *observer = nullptr, uint64_t max_updates = 0);
  /// Writes a checkpoint (trainer state, logs, learner state) to path.
  void save_checkpoint(const std::string &path) const;
  /// Where the trainer stands.
  const TrainProgress &progress() const { return progress_; }
  /// Steps per update (M * T).
  uint64_t steps_per_update() const { return steps_per_update_; }

 private:
  // What a rollout changes, kept to go back to when it is abandoned.
  struct UpdateBoundary {
    std::vector<uint8_t> learner_state;
    Random rng;
  };
  bool collect_rollout();  // false: a stop cut it short (real-time plants only)
  UpdateBoundary update_boundary() const;
  void abandon_rollout(const UpdateBoundary &boundary);
  bool finish_update(TrainObserver *observer, TrainOutcome &outcome);  // false: its evaluation was stopped
  void train_updates(TrainObserver *observer, uint64_t max_updates, TrainOutcome &outcome);
  void evaluate_at_end();  // the figures of a run that made no evaluation in this call
  void write_end_checkpoints(TrainObserver *observer,
                             TrainOutcome &outcome);  // final.ckpt or interrupted.ckpt
  void log_update(const LearnerStats &stats);
  void write_checkpoint(const std::string &path, TrainObserver *observer, TrainOutcome &outcome) const;
  bool evaluation_owed() const;
  void advance_eval_schedule();
  bool evaluate_unless_stopped(TrainObserver *observer);
  void run_evaluation(TrainObserver *observer);
  void write_logs() const;
  std::string checkpoint_path(uint64_t steps) const;

  Session &session_;
  std::string out_dir_;
  Random rng_;
  TrainProgress progress_;
  uint64_t steps_per_update_;
  uint64_t eval_every_, checkpoint_every_;
  uint64_t next_eval_ = 0, next_checkpoint_ = 0;
  std::string training_log_, eval_log_;  // CSV text so far (kept in checkpoints)
  bool latest_every_update_ = false;
  std::optional<RunLock> run_lock_;  // held while this trainer may write out_dir_ (run_lock.hpp)
};

/// The newest checkpoint in a run folder (checkpoints/latest.ckpt, else the
/// step_*.ckpt with the most steps), or "" if there is none.
std::string find_latest_checkpoint(const std::string &run_dir);

/// Loads only the learner state from a checkpoint into a session (for
/// `evaluate --checkpoint`, `simulate --checkpoint` and `export`). Returns
/// the number of samples the learner had trained on. Throws DataError.
uint64_t load_learner_from_checkpoint(Session &session, const std::string &path);

}  // namespace aidrl
