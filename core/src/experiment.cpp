// Running an experiment: the baselines, then every unit of this shard on a
// pool of threads, each unit trained (or resumed, or skipped) in its own run
// folder under its own lock, while the calling thread reports progress.
#include <aidrl/core/errors.hpp>
#include <aidrl/core/experiment.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/run_lock.hpp>
#include <aidrl/core/session.hpp>
#include <aidrl/core/trainer.hpp>

#include "run_folder.hpp"
#include "worker_pool.hpp"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

namespace fs = std::filesystem;

namespace aidrl {

namespace {

using Clock = std::chrono::steady_clock;

// Counts one unit's steps into the experiment's total.
class UnitObserver : public TrainObserver {
 public:
  UnitObserver(std::atomic<uint64_t> &steps, uint64_t start) : steps_(steps), last_(start) {}
  void on_update(const TrainProgress &p, const LearnerStats &) override {
    steps_ += p.steps - last_;
    last_ = p.steps;
  }

 private:
  std::atomic<uint64_t> &steps_;
  uint64_t last_;
};

SessionOptions session_options(const ExperimentOptions &o) {
  SessionOptions so;
  so.logger = o.logger;
  so.stop = o.stop;
  return so;
}

// Trains one unit; the caller holds the unit's RunLock. Returns run.json's
// status: "finished" or "interrupted".
std::string train_unit(const ExperimentSpec &spec, const ExperimentUnit &u, const ExperimentOptions &o,
                       std::atomic<uint64_t> &steps) {
  Manifest m = Manifest::load(u.method->manifest);
  for (const auto &[key, value] : u.method->overrides) {
    const auto dot = key.rfind('.');
    m.set_override(key.substr(0, dot), key.substr(dot + 1), value);
  }
  m.set_override("training", "seed", std::to_string(u.seed));
  m.set_override("training", "total_steps", std::to_string(spec.total_steps));
  m.set_override("training", "eval_every", std::to_string(spec.eval_every));
  Session session(std::move(m), session_options(o));
  // The run folder's manifest.toml records the tracking run its report shows.
  session.set_tracking(experiment_tracking_plan(spec, session.tracking(), session.plant().info()));
  detail::write_run_info(spec, u, "running", &session.plant().info());
  const std::string previous = find_latest_checkpoint(u.dir);
  Trainer trainer(session, u.dir);
  trainer.set_checkpoint_every_update(true);
  if (!previous.empty()) trainer.resume(previous);
  steps += trainer.progress().steps;
  UnitObserver observer(steps, trainer.progress().steps);
  const TrainOutcome outcome = trainer.run(&observer);
  return outcome.completed ? "finished" : "interrupted";
}

// Trains one unit and records how it ended in run.json: "finished",
// "interrupted", or "failed" with the error, so a failed run never keeps
// saying "running". Rethrows the error.
void run_unit(const ExperimentSpec &spec, const ExperimentUnit &u, const ExperimentOptions &o,
              std::atomic<uint64_t> &steps) {
  std::string status;
  try {
    status = train_unit(spec, u, o, steps);
  } catch (const std::exception &e) {
    try {
      detail::write_failed_run_info(spec, u, e.what());
    } catch (const std::exception &also) {
      // A full disk fails this write too; the training error stays the one reported.
      Logger &log = o.logger != nullptr ? *o.logger : default_logger();
      log.log(AIDRL_LOG_WARNING, "experiment",
              (fs::path(u.dir) / "run.json").string() + " could not record the failure: " + also.what());
    }
    throw;
  }
  detail::write_run_info(spec, u, status);
}

void run_baseline(const ExperimentSpec &spec, const ExperimentBaseline &b, const ExperimentOptions &o) {
  const fs::path dir = fs::path(o.out_dir) / "baselines" / b.id;
  const RunLock lock(dir.string(), kRunLockFile, {});
  Session session(Manifest::load(b.manifest), session_options(o));
  session.set_tracking(experiment_tracking_plan(spec, session.tracking(), session.plant().info()));
  const EvalResult r = session.evaluate();
  write_file_atomic((dir / "manifest.toml").string(), session.resolved_manifest());
  detail::write_baseline_result(dir.string(), b, r, &session.plant().info());
}

// Shard 0 evaluates the baselines; a failed one is a failure of the
// experiment, not the end of it.
void run_baselines(const ExperimentSpec &spec, const ExperimentOptions &o,
                   std::vector<std::string> &failures) {
  if (o.shard_index != 0) return;
  for (const ExperimentBaseline &b : spec.baselines) {
    try {
      run_baseline(spec, b, o);
    } catch (const std::exception &e) {
      failures.push_back("baseline " + b.label + ": " + e.what());
    }
  }
}

// The out folder's lock: one per shard, so the shards of a job array share
// the folder while two processes of one shard (or two unsharded runs) do
// not. Shards that overlap (another N) meet at the units' own locks.
std::string out_lock_file(const ExperimentOptions &o) {
  if (o.shard_count <= 1) return kRunLockFile;
  return ".aidrl.shard-" + std::to_string(o.shard_index) + "-of-" + std::to_string(o.shard_count) + ".lock";
}

// Counts a unit as running for the progress display while in scope.
class RunningUnit {
 public:
  explicit RunningUnit(std::atomic<std::size_t> &running) : running_(running) { ++running_; }
  ~RunningUnit() { --running_; }
  RunningUnit(const RunningUnit &) = delete;
  RunningUnit &operator=(const RunningUnit &) = delete;

 private:
  std::atomic<std::size_t> &running_;
};

// The units of one shard being worked through, and the counts the progress
// display shows, shared by the pool's threads.
class UnitRun {
 public:
  UnitRun(const ExperimentSpec &spec, const ExperimentOptions &o, std::vector<std::string> &failures)
      : spec_(spec),
        o_(o),
        units_(experiment_units(spec, o.out_dir, o.shard_index, o.shard_count)),
        failures_(failures) {}

  std::size_t size() const { return units_.size(); }
  bool stop_requested() const { return o_.stop != nullptr && o_.stop->load(); }
  bool all_done() const { return finished_ + skipped_ + failed_ >= units_.size(); }
  bool none_running() const { return running_ == 0; }

  // One unit, from a pool thread: skipped when finished, else trained
  // (resumed when interrupted); a failure is recorded, never thrown.
  void run(std::size_t k) {
    const ExperimentUnit &u = units_[k];
    // Decided under the unit's lock: whether it is finished, and its settings.
    std::optional<RunLock> unit_lock;
    try {
      unit_lock.emplace(u.dir);
      detail::check_same_settings(spec_, u);
    } catch (const std::exception &e) {
      fail(e.what());  // names the folder
      return;
    }
    if (detail::unit_finished(u)) {
      ++skipped_;
      steps_ += spec_.total_steps;
      return;
    }
    const RunningUnit counted(running_);
    try {
      run_unit(spec_, u, o_, steps_);
      if (!stop_requested()) ++finished_;
    } catch (const std::exception &e) {
      fail(u.dir + ": " + e.what());
    }
  }

  ExperimentProgress snapshot(Clock::time_point start) const {
    ExperimentProgress p;
    p.units = units_.size();
    p.finished = finished_;
    p.skipped = skipped_;
    p.failed = failed_;
    p.running = running_;
    p.steps = steps_;
    p.total_steps = spec_.total_steps * units_.size();
    p.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
    return p;
  }

 private:
  void fail(const std::string &message) {
    ++failed_;
    std::lock_guard<std::mutex> lock(failures_mutex_);
    failures_.push_back(message);
  }

  const ExperimentSpec &spec_;
  const ExperimentOptions &o_;
  const std::vector<ExperimentUnit> units_;
  std::atomic<std::size_t> finished_{0}, skipped_{0}, failed_{0}, running_{0};
  std::atomic<uint64_t> steps_{0};
  std::mutex failures_mutex_;
  std::vector<std::string> &failures_;
};

// The calling thread only reports progress (about twice a second) while the
// pool does the work, until every unit is done, or a stop has let the
// running units end.
void report_until_done(const UnitRun &run, const ExperimentOptions &o, Clock::time_point start) {
  auto last_report = Clock::now() - std::chrono::seconds(1);
  while (!run.all_done()) {
    if (o.on_progress && Clock::now() - last_report >= std::chrono::milliseconds(500)) {
      o.on_progress(run.snapshot(start));
      last_report = Clock::now();
    }
    if (run.stop_requested() && run.none_running()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace

ExperimentOutcome run_experiment(const ExperimentSpec &spec, const ExperimentOptions &o) {
  const auto start = Clock::now();
  ExperimentOutcome outcome;
  // Before anything is written: a second process on this folder stops here.
  const RunLock out_lock(o.out_dir, out_lock_file(o),
                         {});  // covers no subfolder: units and baselines lock their own
  run_baselines(spec, o, outcome.failures);

  UnitRun run(spec, o, outcome.failures);
  detail::WorkerPool pool(
      detail::WorkerPool::threads_for(o.jobs, run.size()), run.size(), [&run](std::size_t k) { run.run(k); },
      [&run] { return run.stop_requested(); });
  report_until_done(run, o, start);
  pool.join();
  outcome.progress = run.snapshot(start);
  if (o.on_progress) o.on_progress(outcome.progress);
  outcome.stopped = run.stop_requested();
  return outcome;
}

}  // namespace aidrl
