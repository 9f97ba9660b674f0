#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/trainer.hpp>

#include "checkpoint_format.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;

namespace aidrl {

namespace {

std::string eval_row(const TrainProgress &p, const EvalResult &e) {
  return std::to_string(p.steps) + "," + std::to_string(p.updates) + "," + csv_number(e.return_spread.mean) + "," +
         csv_number(e.return_spread.std) + "," + csv_number(e.abs_error_spread.mean) + "," +
         csv_number(e.abs_error_spread.std) + "\n";
}

const char *const kEvalHeader = "steps,updates,mean_return,std_return,mean_abs_error_cm,std_abs_error_cm\n";

}  // namespace

Trainer::Trainer(Session &session, std::string out_dir)
    : session_(session), out_dir_(std::move(out_dir)), rng_(session.seed()) {
  if (session_.learner() == nullptr)
    throw ManifestError(session_.manifest().path() + ": training needs a [learner] section (e.g. plugin = \"ppo\")");
  const ParamSet &t = session_.training();
  progress_.total_steps = static_cast<uint64_t>(t.integer("total_steps"));
  steps_per_update_ = static_cast<uint64_t>(t.integer("episodes_per_update")) *
                      static_cast<uint64_t>(session_.task().episode_steps);
  eval_every_ = static_cast<uint64_t>(t.integer("eval_every"));
  checkpoint_every_ = static_cast<uint64_t>(t.integer("checkpoint_every"));
  if (checkpoint_every_ == 0) checkpoint_every_ = eval_every_;
  next_eval_ = 0;
  next_checkpoint_ = checkpoint_every_;
  eval_log_ = kEvalHeader;
  if (!out_dir_.empty()) {
    make_dirs(out_dir_);
    make_dirs((fs::path(out_dir_) / "checkpoints").string());
    write_file_atomic((fs::path(out_dir_) / "manifest.toml").string(), session_.resolved_manifest());
  }
}

void Trainer::collect_rollout() {
  ClosedLoop &loop = session_.loop();
  const Task &task = session_.task();
  const PlantInfo &info = session_.plant().info();
  const uint64_t episodes = steps_per_update_ / static_cast<uint64_t>(task.episode_steps);
  std::vector<double> r(info.n_output), x0(info.n_state);
  for (uint64_t m = 0; m < episodes; ++m) {
    for (uint32_t j = 0; j < info.n_output; ++j) r[j] = rng_.uniform(task.setpoint_min[j], task.setpoint_max[j]);
    for (uint32_t i = 0; i < info.n_state; ++i) x0[i] = rng_.uniform(task.initial_min[i], task.initial_max[i]);
    const uint64_t plant_seed = rng_.bits();
    // A model ensemble: this episode's plant parameters, drawn after the
    // episode's other draws so a manifest without one draws the same.
    for (const EnsembleRange &e : task.ensemble) session_.plant().set_param(e.name, rng_.uniform(e.lo, e.hi));
    loop.start(plant_seed, info.simulator ? x0.data() : nullptr, r.data());
    for (int t = 0; t < task.episode_steps; ++t) loop.step(true, true, t == task.episode_steps - 1);
  }
  progress_.steps += steps_per_update_;
}

void Trainer::run_evaluation(TrainObserver *observer) {
  EvalResult e = session_.evaluate();
  progress_.last_eval = e;
  progress_.has_eval = true;
  eval_log_ += eval_row(progress_, e);
  if (observer) observer->on_evaluation(progress_, e);
}

void Trainer::write_logs() const {
  if (out_dir_.empty()) return;
  write_file_atomic((fs::path(out_dir_) / "evaluations.csv").string(), eval_log_);
  if (!training_log_.empty()) write_file_atomic((fs::path(out_dir_) / "training.csv").string(), training_log_);
}

std::string Trainer::checkpoint_path(uint64_t steps) const {
  char name[64];
  std::snprintf(name, sizeof name, "step_%010llu.ckpt", static_cast<unsigned long long>(steps));
  return (fs::path(out_dir_) / "checkpoints" / name).string();
}

TrainOutcome Trainer::run(TrainObserver *observer, uint64_t max_updates) {
  using clock = std::chrono::steady_clock;
  TrainOutcome outcome;
  const StopFlag *stop = session_.stop_flag();
  auto stop_requested = [&] { return stop != nullptr && stop->load(); };
  auto checkpoint = [&](const std::string &path) {
    save_checkpoint(path);
    outcome.final_checkpoint = path;
    if (observer) observer->on_checkpoint(progress_, path);
  };

  if (!started_ && progress_.steps == 0 && next_eval_ == 0) {
    run_evaluation(observer);  // the learner's starting point
    next_eval_ = eval_every_ > 0 ? eval_every_ : UINT64_MAX;
    write_logs();
  }
  started_ = true;

  uint64_t updates_this_call = 0;
  while (progress_.steps < progress_.total_steps) {
    if (stop_requested()) {
      outcome.stopped = true;
      break;
    }
    if (max_updates != 0 && updates_this_call >= max_updates) break;
    const auto t0 = clock::now();
    collect_rollout();
    LearnerStats stats = session_.learner()->update();
    progress_.train_seconds += std::chrono::duration<double>(clock::now() - t0).count();
    ++progress_.updates;
    ++updates_this_call;
    if (training_log_.empty()) {
      training_log_ = "update,steps";
      for (const std::string &n : stats.names) training_log_ += "," + n;
      training_log_ += "\n";
    }
    training_log_ += std::to_string(progress_.updates) + "," + std::to_string(progress_.steps);
    for (double v : stats.values) training_log_ += "," + csv_number(v);
    training_log_ += "\n";
    if (observer) observer->on_update(progress_, stats);

    const bool finished = progress_.steps >= progress_.total_steps;
    if (progress_.steps >= next_eval_ || finished) {
      run_evaluation(observer);
      while (next_eval_ <= progress_.steps) next_eval_ += eval_every_ > 0 ? eval_every_ : UINT64_MAX;
    }
    write_logs();
    if (!out_dir_.empty() && latest_every_update_) save_checkpoint((fs::path(out_dir_) / "checkpoints" / "latest.ckpt").string());
    if (!out_dir_.empty() && !finished && checkpoint_every_ > 0 && progress_.steps >= next_checkpoint_) {
      checkpoint(checkpoint_path(progress_.steps));
      while (next_checkpoint_ <= progress_.steps) next_checkpoint_ += checkpoint_every_;
    }
  }
  outcome.completed = progress_.steps >= progress_.total_steps;
  if (!progress_.has_eval && (outcome.completed || outcome.stopped)) {
    // A resumed run that trained nothing since: the evaluation is
    // deterministic, so this equals the last row logged (not logged again).
    progress_.last_eval = session_.evaluate();
    progress_.has_eval = true;
  }
  if (!out_dir_.empty() && (outcome.completed || outcome.stopped)) {
    checkpoint(checkpoint_path(progress_.steps));
    const std::string final_path = (fs::path(out_dir_) / (outcome.completed ? "final.ckpt" : "interrupted.ckpt")).string();
    save_checkpoint(final_path);
    outcome.final_checkpoint = final_path;
  }
  outcome.progress = progress_;
  return outcome;
}

void Trainer::save_checkpoint(const std::string &path) const {
  detail::ByteWriter w;
  w.raw(detail::kCheckpointMagic, sizeof detail::kCheckpointMagic);
  w.u32(detail::kCheckpointVersion);
  w.str(session_.learner()->library().name());
  w.str(session_.resolved_manifest());
  w.u64(progress_.steps);
  w.u64(progress_.updates);
  w.f64(progress_.train_seconds);
  w.u64(next_eval_);
  w.u64(next_checkpoint_);
  std::ostringstream rng_state;
  rng_state << const_cast<Random &>(rng_).engine();
  w.str(rng_state.str());
  w.str(training_log_);
  w.str(eval_log_);
  const std::vector<uint8_t> blob = session_.learner()->save();
  w.str(std::string(blob.begin(), blob.end()));
  write_file_atomic(path, w.finish());
}

namespace {

struct CheckpointContents {
  std::string learner_name, manifest;
  uint64_t steps = 0, updates = 0, next_eval = 0, next_checkpoint = 0;
  double train_seconds = 0;
  std::string rng_state, training_log, eval_log, learner_blob;
};

CheckpointContents read_checkpoint(const std::string &path) {
  const std::string data = read_file(path);
  const std::string payload = detail::checked_payload(data, path);
  detail::ByteReader r(payload, path);
  CheckpointContents c;
  c.learner_name = r.str();
  c.manifest = r.str();
  c.steps = r.u64();
  c.updates = r.u64();
  c.train_seconds = r.f64();
  c.next_eval = r.u64();
  c.next_checkpoint = r.u64();
  c.rng_state = r.str();
  c.training_log = r.str();
  c.eval_log = r.str();
  c.learner_blob = r.str();
  r.expect_end();
  return c;
}

void load_blob(Session &session, const CheckpointContents &c, const std::string &path) {
  Learner *learner = session.learner();
  if (learner == nullptr)
    throw ManifestError(session.manifest().path() + ": a checkpoint needs a [learner] section to load into");
  if (c.learner_name != learner->library().name())
    throw DataError("checkpoint '" + path + "' holds a '" + c.learner_name + "' learner, but the manifest's learner is '" +
                    learner->library().name() + "'");
  try {
    learner->load(std::vector<uint8_t>(c.learner_blob.begin(), c.learner_blob.end()));
  } catch (const PluginCallError &e) {
    throw DataError("checkpoint '" + path + "': " + e.what());
  }
}

}  // namespace

void Trainer::resume(const std::string &path) {
  CheckpointContents c = read_checkpoint(path);
  load_blob(session_, c, path);
  if (c.manifest != session_.resolved_manifest())
    session_.logger()->log(AIDRL_LOG_WARNING, "trainer",
                           "checkpoint '" + path + "' was written by a run with other settings; continuing with the "
                           "current manifest");
  progress_.steps = c.steps;
  progress_.updates = c.updates;
  progress_.train_seconds = c.train_seconds;
  next_eval_ = c.next_eval;
  next_checkpoint_ = c.next_checkpoint;
  std::istringstream in(c.rng_state);
  in >> rng_.engine();
  if (!in) throw DataError("checkpoint '" + path + "' is corrupt (generator state)");
  training_log_ = c.training_log;
  eval_log_ = c.eval_log;
  started_ = true;
}

std::string find_latest_checkpoint(const std::string &dir) {
  const fs::path latest = fs::path(dir) / "checkpoints" / "latest.ckpt";
  std::error_code ec;
  if (fs::is_regular_file(latest, ec)) return latest.string();
  std::string best;
  for (fs::directory_iterator it(fs::path(dir) / "checkpoints", ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    // Step files carry zero-padded step counts, so the names sort by steps.
    if (name.rfind("step_", 0) == 0 && it->path().extension() == ".ckpt" &&
        (best.empty() || name > fs::path(best).filename().string()))
      best = it->path().string();
  }
  return best;
}

void load_learner_from_checkpoint(Session &session, const std::string &path) {
  load_blob(session, read_checkpoint(path), path);
}

}  // namespace aidrl
