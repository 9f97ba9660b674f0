// The training loop (Algorithm 1): rollouts, learner updates, the
// evaluation and checkpoint schedules, stops and resumes. The CSV logs are
// training_log.cpp's, the checkpoint file checkpoint_file.cpp's and what a
// learner state means checkpoint_setup.cpp's.
#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/stop_request.hpp>
#include <aidrl/core/trainer.hpp>

#include "checkpoint_file.hpp"
#include "checkpoint_setup.hpp"
#include "training_log.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

namespace fs = std::filesystem;

namespace aidrl {

Trainer::Trainer(Session &session, std::string out_dir)
    : session_(session), out_dir_(std::move(out_dir)), rng_(session.seed()) {
  if (session_.learner() == nullptr)
    throw ManifestError(session_.manifest().path() +
                        ": training needs a [learner] section (e.g. plugin = \"ppo\")");
  const ParamSet &t = session_.training();
  progress_.total_steps = static_cast<uint64_t>(t.integer("total_steps"));
  steps_per_update_ = static_cast<uint64_t>(t.integer("episodes_per_update")) *
                      static_cast<uint64_t>(session_.task().episode_steps);
  eval_every_ = static_cast<uint64_t>(t.integer("eval_every"));
  checkpoint_every_ = static_cast<uint64_t>(t.integer("checkpoint_every"));
  if (checkpoint_every_ == 0) checkpoint_every_ = eval_every_;
  next_eval_ = 0;
  next_checkpoint_ = checkpoint_every_;
  eval_log_ = detail::evaluation_log_header(session_.plant().info());
  if (!out_dir_.empty()) {
    run_lock_.emplace(out_dir_);  // one writer per run folder: fails at once if another holds it
    make_dirs(out_dir_);
    make_dirs((fs::path(out_dir_) / "checkpoints").string());
    // A run folder holding a manifest is one to resume: its manifest is
    // replaced only once run() starts, so a refused resume leaves it (the
    // one to resume with) as it was.
    const std::string manifest_path = (fs::path(out_dir_) / "manifest.toml").string();
    std::error_code ec;
    if (!fs::exists(manifest_path, ec)) write_file_atomic(manifest_path, session_.resolved_manifest());
  }
}

bool Trainer::collect_rollout() {
  ClosedLoop &loop = session_.loop();
  const Task &task = session_.task();
  const PlantInfo &info = session_.plant().info();
  // A simulated update takes milliseconds: a stop waits for its boundary,
  // which keeps the run exact. A real-time sample can take seconds (2 s on
  // the rig, 1000 samples an update): a stop is honoured at the next sample.
  const StopFlag *stop = info.realtime ? session_.stop_flag() : nullptr;
  auto stop_requested = [stop] { return stop != nullptr && stop->load(); };
  const uint64_t episodes = steps_per_update_ / static_cast<uint64_t>(task.episode_steps);
  std::vector<double> r(info.n_output), x0(info.n_state);
  for (uint64_t m = 0; m < episodes; ++m) {
    for (uint32_t j = 0; j < info.n_output; ++j)
      r[j] = rng_.uniform(task.setpoint_min[j], task.setpoint_max[j]);
    for (uint32_t i = 0; i < info.n_state; ++i)
      x0[i] = rng_.uniform(task.initial_min[i], task.initial_max[i]);
    const uint64_t plant_seed = rng_.bits();
    // A model ensemble: this episode's plant parameters, drawn after the
    // episode's other draws so a manifest without one draws the same.
    for (const EnsembleRange &e : task.ensemble) session_.plant().set_param(e.name, rng_.uniform(e.lo, e.hi));
    if (stop_requested()) return false;
    loop.start(plant_seed, info.simulator ? x0.data() : nullptr, r.data());
    for (int t = 0; t < task.episode_steps; ++t) {
      if (stop_requested()) return false;
      loop.step(true, true, t == task.episode_steps - 1);
    }
  }
  progress_.steps += steps_per_update_;
  return true;
}

Trainer::UpdateBoundary Trainer::update_boundary() const { return {session_.learner()->save(), rng_}; }

void Trainer::abandon_rollout(const UpdateBoundary &boundary) {
  // The device first: it must not stay driven while the state is restored.
  session_.plant().safe_stop();
  // The partial rollout's transitions cannot be resumed (a real plant
  // cannot be put back where it was), so the learner and the generator go
  // back to the boundary: a checkpoint written now resumes exactly there.
  session_.learner()->load(boundary.learner_state);
  rng_ = boundary.rng;
}

bool Trainer::evaluation_owed() const {
  if (progress_.steps >= next_eval_) return true;  // on the schedule (step 0 included)
  // The end of the run is always evaluated: owed if its row is missing.
  if (progress_.steps < progress_.total_steps) return false;
  return !detail::last_evaluation_is_at(eval_log_, progress_.steps);
}

void Trainer::advance_eval_schedule() {
  while (next_eval_ <= progress_.steps) next_eval_ += eval_every_ > 0 ? eval_every_ : UINT64_MAX;
}

bool Trainer::evaluate_unless_stopped(TrainObserver *observer) {
  try {
    run_evaluation(observer);
    return true;
  } catch (const StopRequested &) {
    // Only a real-time plant's evaluation stops midway (Session::evaluate).
    session_.plant().safe_stop();
    return false;
  }
}

void Trainer::run_evaluation(TrainObserver *observer) {
  EvalResult e = session_.evaluate();
  progress_.last_eval = e;
  progress_.has_eval = true;
  detail::append_evaluation_row(eval_log_, progress_, e);
  if (observer) observer->on_evaluation(progress_, e);
}

void Trainer::write_logs() const {
  if (!out_dir_.empty()) detail::write_training_logs(out_dir_, training_log_, eval_log_);
}

std::string Trainer::checkpoint_path(uint64_t steps) const {
  char name[64];
  std::snprintf(name, sizeof name, "step_%010llu.ckpt", static_cast<unsigned long long>(steps));
  return (fs::path(out_dir_) / "checkpoints" / name).string();
}

void Trainer::write_checkpoint(const std::string &path, TrainObserver *observer,
                               TrainOutcome &outcome) const {
  save_checkpoint(path);
  outcome.final_checkpoint = path;
  if (observer) observer->on_checkpoint(progress_, path);
}

bool Trainer::finish_update(TrainObserver *observer, TrainOutcome &outcome) {
  if (evaluation_owed()) {
    if (!evaluate_unless_stopped(observer)) {
      // The update stays (on a rig it took an hour); its evaluation stays
      // owed, and the run resumed makes it first, then this bookkeeping.
      write_logs();
      return false;
    }
    advance_eval_schedule();
  }
  write_logs();
  if (progress_.updates == 0) return true;  // the starting point: nothing to checkpoint
  // The schedule advances before anything is saved, so a run resumed from
  // either file below keeps the schedule of an uninterrupted one. The step
  // file goes first: resumed from an older latest.ckpt, the run writes it
  // again (same bytes); the other order could skip it.
  const bool finished = progress_.steps >= progress_.total_steps;
  const bool scheduled = !finished && checkpoint_every_ > 0 && progress_.steps >= next_checkpoint_;
  if (scheduled)
    while (next_checkpoint_ <= progress_.steps) next_checkpoint_ += checkpoint_every_;
  if (out_dir_.empty()) return true;
  if (scheduled) write_checkpoint(checkpoint_path(progress_.steps), observer, outcome);
  if (latest_every_update_) save_checkpoint((fs::path(out_dir_) / "checkpoints" / "latest.ckpt").string());
  return true;
}

void Trainer::train_updates(TrainObserver *observer, uint64_t max_updates, TrainOutcome &outcome) {
  using clock = std::chrono::steady_clock;
  const StopFlag *stop = session_.stop_flag();
  auto stop_requested = [&] { return stop != nullptr && stop->load(); };
  uint64_t updates_this_call = 0;
  while (!outcome.stopped && progress_.steps < progress_.total_steps) {
    if (stop_requested()) {
      outcome.stopped = true;
      break;
    }
    if (max_updates != 0 && updates_this_call >= max_updates) break;
    const auto t0 = clock::now();
    std::optional<UpdateBoundary> boundary;
    if (session_.plant().info().realtime) boundary = update_boundary();
    if (!collect_rollout()) {
      abandon_rollout(*boundary);
      outcome.stopped = true;
      break;
    }
    LearnerStats stats = session_.learner()->update();
    progress_.train_seconds += std::chrono::duration<double>(clock::now() - t0).count();
    ++progress_.updates;
    ++updates_this_call;
    log_update(stats);
    if (observer) observer->on_update(progress_, stats);
    if (!finish_update(observer, outcome)) outcome.stopped = true;
  }
}

void Trainer::evaluate_at_end() {
  // A resumed run that trained nothing since: the evaluation is
  // deterministic, so this equals the last row logged (not logged again).
  try {
    progress_.last_eval = session_.evaluate();
    progress_.has_eval = true;
  } catch (const StopRequested &) {
    session_.plant().safe_stop();  // a real-time plant, stopped again: no figures
  }
}

void Trainer::write_end_checkpoints(TrainObserver *observer, TrainOutcome &outcome) {
  if (out_dir_.empty()) return;
  const std::string interrupted_path = (fs::path(out_dir_) / detail::kInterruptedCheckpoint).string();
  if (outcome.completed) {
    write_checkpoint(checkpoint_path(progress_.steps), observer, outcome);
    const std::string final_path = (fs::path(out_dir_) / "final.ckpt").string();
    save_checkpoint(final_path);
    outcome.final_checkpoint = final_path;
    // A resumed run is finished: the point it was resumed from is history.
    std::error_code ignored;
    fs::remove(interrupted_path, ignored);
  } else if (outcome.stopped) {
    // Not a step file: the stop may fall off the schedule, and a resumed
    // run must end with the files of an uninterrupted one.
    write_checkpoint(interrupted_path, observer, outcome);
  }
}

TrainOutcome Trainer::run(TrainObserver *observer, uint64_t max_updates) {
  TrainOutcome outcome;
  // The manifest that runs from here on (a forced resume may change it).
  if (!out_dir_.empty())
    write_file_atomic((fs::path(out_dir_) / "manifest.toml").string(), session_.resolved_manifest());
  // The learner's starting point, or the evaluation of an update that a
  // stop cut off.
  if (evaluation_owed() && !finish_update(observer, outcome)) outcome.stopped = true;
  train_updates(observer, max_updates, outcome);
  outcome.completed = !outcome.stopped && progress_.steps >= progress_.total_steps;
  if (!progress_.has_eval && (outcome.completed || outcome.stopped)) evaluate_at_end();
  write_end_checkpoints(observer, outcome);
  outcome.progress = progress_;
  return outcome;
}

void Trainer::log_update(const LearnerStats &stats) {
  detail::append_update_row(training_log_, progress_.updates, progress_.steps, stats);
}

void Trainer::save_checkpoint(const std::string &path) const {
  detail::CheckpointContents c;
  c.learner_name = session_.learner()->library().name();
  c.manifest = session_.resolved_manifest();
  c.steps = progress_.steps;
  c.updates = progress_.updates;
  c.train_seconds = progress_.train_seconds;
  c.next_eval = next_eval_;
  c.next_checkpoint = next_checkpoint_;
  std::ostringstream rng_state;
  rng_state << const_cast<Random &>(rng_).engine();
  c.rng_state = rng_state.str();
  c.training_log = training_log_;
  c.eval_log = eval_log_;
  const std::vector<uint8_t> blob = session_.learner()->save();
  c.learner_blob.assign(blob.begin(), blob.end());
  c.setup = detail::setup_record_of(session_);
  detail::write_checkpoint_file(path, c);
}

namespace {

// Everything of a checkpoint that can fail, checked before anything changes.
struct ParsedResume {
  detail::CheckpointContents contents;
  Random rng{0};
  detail::SetupCheck setup;
  std::string other_settings;  // "" when the run's settings are the session's
};

ParsedResume parse_for_resume(Session &session, const std::string &path) {
  ParsedResume p;
  p.contents = detail::read_checkpoint_file(path);
  const detail::CheckpointContents &c = p.contents;
  std::istringstream in(c.rng_state);
  in >> p.rng.engine();
  if (!in || !(in >> std::ws).eof())
    throw DataError("checkpoint '" + path +
                    "' is corrupt (generator state); use another checkpoint or retrain");
  detail::check_log_shapes(c.training_log, c.eval_log, path);
  if (c.updates > c.steps)  // every update takes at least one step
    throw DataError("checkpoint '" + path + "' is corrupt (" + std::to_string(c.updates) + " updates in " +
                    std::to_string(c.steps) + " steps); use another checkpoint or retrain");
  p.setup = detail::check_checkpoint_setup(session, c, path);
  p.other_settings = detail::first_difference(c.manifest, session.resolved_manifest());
  return p;
}

}  // namespace

void Trainer::resume(const std::string &path, ResumeMode mode) {
  Learner &learner = detail::learner_of(session_);
  ParsedResume p = parse_for_resume(session_, path);
  const bool force = mode == ResumeMode::Force;
  if (!p.setup.errors.empty() && !force)
    throw DataError(p.setup.errors.front() +
                    "; use the manifest it was trained with (its run folder's manifest.toml), "
                    "or force the resume (aidrl train --resume --force)");
  if (!p.other_settings.empty() && !force)
    throw DataError(
        "checkpoint '" + path + "' was written by a run with other settings (" + p.other_settings +
        "); resume with that run's manifest (its run folder's manifest.toml), or force the resume "
        "(aidrl train --resume --force) to continue under this manifest");
  // The last step that can fail; the plugin keeps its state when it does.
  detail::load_blob(learner, p.contents.learner_blob, path);

  // Commit: nothing below throws, so on any error above nothing changed.
  const detail::CheckpointContents &c = p.contents;
  progress_.steps = c.steps;
  progress_.updates = c.updates;
  progress_.train_seconds = c.train_seconds;
  next_eval_ = c.next_eval;
  next_checkpoint_ = c.next_checkpoint;
  rng_ = p.rng;
  training_log_ = c.training_log;
  eval_log_ = c.eval_log;

  Logger &log = *session_.logger();
  for (const std::string &e : p.setup.errors)
    log.log(AIDRL_LOG_WARNING, "trainer", e + "; resumed anyway (--force)");
  if (!p.other_settings.empty())
    log.log(AIDRL_LOG_WARNING, "trainer",
            "checkpoint '" + path + "' was written by a run with other settings (" + p.other_settings +
                "); continuing with the current manifest (--force)");
  for (const auto &[level, note] : p.setup.notes) log.log(level, "trainer", note);
}

}  // namespace aidrl
