#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/stop_request.hpp>
#include <aidrl/core/trainer.hpp>

#include "checkpoint_format.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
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

// A stopped run's resume point, in the run folder.
const char *const kInterruptedName = "interrupted.ckpt";

// ---- What a learner state means -------------------------------------------

// The setup a learner state was trained in. A state used in another setup
// runs without error and computes nonsense (a residual policy without its
// prior, another scaling of its observation), so checkpoints record this
// and every load checks it.
struct SetupRecord {
  std::string learner_plugin, learner_version;
  std::string prior_plugin;  // "": a plain learner (no prior)
  std::string plant_plugin;
  uint32_t n_obs = 0, n_action = 0;
  uint64_t meaning_hash = 0;  // FNV-1a of meaning
  std::string meaning;        // one "[section] key = value" a line; names a difference
};

std::string exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string exact_list(const std::vector<double> &values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + exact(values[i]);
  return out + "]";
}

// The resolved values the learner's numbers depend on: how the plant's state
// and set point are scaled into its observation, how its action is scaled
// into the plant's input, and its own section (network shape and the values
// it was created with). Resolved values, so a default spelled out or left
// out is the same.
std::string learner_meaning(Session &session) {
  const Task &t = session.task();
  std::string m;
  auto line = [&m](const std::string &key, const std::string &value) { m += key + " = " + value + "\n"; };
  // The plant's declared state range scales the state (no manifest key).
  line("[plant] state_min (observation scaling)", exact_list(t.obs_state_min));
  line("[plant] state_max (observation scaling)", exact_list(t.obs_state_max));
  line("[task] setpoint_min", exact_list(t.setpoint_min));
  line("[task] setpoint_max", exact_list(t.setpoint_max));
  line("[task] integral_error", t.integral_error ? "true" : "false");
  if (t.integral_error) {
    line("[task] integral_scale", exact(t.integral_scale));
    line("[task] integral_clip", exact(t.integral_clip));
  }
  line("[task] action_scale", exact(t.action_scale));
  line("[task] action_offset", exact(t.action_offset));
  if (const ParamSet *learner = session.learner_params())
    for (const auto &[name, value] : learner->values()) line("[learner] " + name, format_value(value));
  return m;
}

uint64_t fnv1a64(const std::string &text) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char ch : text) h = (h ^ ch) * 0x100000001b3ull;
  return h;
}

SetupRecord setup_record_of(Session &session) {
  const Learner &learner = *session.learner();
  SetupRecord r;
  r.learner_plugin = learner.library().name();
  r.learner_version = learner.library().descriptor().version;
  r.prior_plugin = session.prior() ? session.prior()->library().name() : "";
  r.plant_plugin = session.plant().library().name();
  r.n_obs = learner.n_obs();
  r.n_action = learner.n_action();
  r.meaning = learner_meaning(session);
  r.meaning_hash = fnv1a64(r.meaning);
  return r;
}

void write_setup_record(detail::ByteWriter &w, const SetupRecord &r) {
  w.str(r.learner_plugin);
  w.str(r.learner_version);
  w.str(r.prior_plugin);
  w.str(r.plant_plugin);
  w.u32(r.n_obs);
  w.u32(r.n_action);
  w.u64(r.meaning_hash);
  w.str(r.meaning);
}

SetupRecord read_setup_record(detail::ByteReader &in) {
  SetupRecord r;
  r.learner_plugin = in.str();
  r.learner_version = in.str();
  r.prior_plugin = in.str();
  r.plant_plugin = in.str();
  r.n_obs = in.u32();
  r.n_action = in.u32();
  r.meaning_hash = in.u64();
  r.meaning = in.str();
  if (fnv1a64(r.meaning) != r.meaning_hash) in.corrupt("setup record");
  return r;
}

std::vector<std::string> lines_of(const std::string &text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The first line where two resolved manifests (or setup meanings) differ, as
// "[section] a there, b here" ("" when they agree). Comments are skipped:
// the header names the manifest's path, which may be spelled another way in
// another folder; so is [training] total_steps.
std::string first_difference(const std::string &there, const std::string &here) {
  auto settings = [](const std::string &text) {
    std::vector<std::pair<std::string, std::string>> out;  // (section, line without its unit comment)
    std::string section;
    for (std::string line : lines_of(text)) {
      if (line.empty() || line[0] == '#') continue;
      if (line[0] == '[' && line.find(" = ") == std::string::npos) {  // a section header
        section = line;
        continue;
      }
      const std::size_t comment = line.find("  # ");
      if (comment != std::string::npos) line.erase(comment);
      // The target may be raised (train on with --steps): it does not
      // change what the steps so far mean.
      if (section == "[training]" && line.rfind("total_steps = ", 0) == 0) continue;
      out.emplace_back(section, line);
    }
    return out;
  };
  const auto a = settings(there), b = settings(here);
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    if (i < a.size() && i < b.size() && a[i] == b[i]) continue;
    auto shown = [](const std::vector<std::pair<std::string, std::string>> &v, std::size_t k) {
      if (k >= v.size()) return std::string("nothing");
      return v[k].first.empty() ? v[k].second : v[k].first + " " + v[k].second;
    };
    const std::string was = shown(a, i), now = shown(b, i);
    return was + " there, " + now + " here";
  }
  return "";
}

// What a comparison of setups found: errors refuse the load, notes are
// logged (level, text).
struct SetupCheck {
  std::vector<std::string> errors;
  std::vector<std::pair<int32_t, std::string>> notes;
};

std::string learner_kind(const SetupRecord &r) {
  return r.prior_plugin.empty() ? "a plain '" + r.learner_plugin + "' learner (no prior)"
                                : "a residual '" + r.learner_plugin + "' learner on prior '" + r.prior_plugin + "'";
}

// The checks a version-1 checkpoint allows: learner, prior, plant.
SetupCheck compare_setup_partially(const SetupRecord &was, const SetupRecord &now, const std::string &path) {
  SetupCheck check;
  const std::string ckpt = "checkpoint '" + path + "'";
  if (was.learner_plugin != now.learner_plugin)
    check.errors.push_back(ckpt + " holds a '" + was.learner_plugin + "' learner, but the manifest's learner is '" +
                           now.learner_plugin + "'");
  if (was.prior_plugin != now.prior_plugin)
    check.errors.push_back(ckpt + " was written for " + learner_kind(was) + "; this manifest has " +
                           (now.prior_plugin.empty() ? "no prior (plain)"
                                                     : "prior '" + now.prior_plugin + "' (residual)"));
  // Training in simulation and deploying on the rig is the point: the
  // plant may differ, but it is worth a line in the log.
  if (!was.plant_plugin.empty() && was.plant_plugin != now.plant_plugin)
    check.notes.push_back({AIDRL_LOG_INFO, ckpt + " was trained on plant '" + was.plant_plugin +
                                               "'; this manifest's plant is '" + now.plant_plugin + "'"});
  return check;
}

SetupCheck compare_setup(const SetupRecord &was, const SetupRecord &now, const std::string &path) {
  SetupCheck check = compare_setup_partially(was, now, path);
  const std::string ckpt = "checkpoint '" + path + "'";
  if (was.n_obs != now.n_obs || was.n_action != now.n_action)
    check.errors.push_back(ckpt + " was written for observation size " + std::to_string(was.n_obs) +
                           " and action size " + std::to_string(was.n_action) + "; this manifest gives " +
                           std::to_string(now.n_obs) + " and " + std::to_string(now.n_action) +
                           " (the plant's sizes and [task] integral_error decide them)");
  if (was.meaning_hash != now.meaning_hash)
    check.errors.push_back(ckpt + " was written with other learner settings (" +
                           first_difference(was.meaning, now.meaning) + ")");
  // The plugin's state format has its own version: it decides what loads.
  if (was.learner_plugin == now.learner_plugin && was.learner_version != now.learner_version)
    check.notes.push_back({AIDRL_LOG_WARNING, ckpt + " was written by learner '" + was.learner_plugin + "' " +
                                                  was.learner_version + "; this is " + now.learner_version});
  return check;
}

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
    for (uint32_t j = 0; j < info.n_output; ++j) r[j] = rng_.uniform(task.setpoint_min[j], task.setpoint_max[j]);
    for (uint32_t i = 0; i < info.n_state; ++i) x0[i] = rng_.uniform(task.initial_min[i], task.initial_max[i]);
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

Trainer::UpdateBoundary Trainer::update_boundary() const {
  return {session_.learner()->save(), rng_};
}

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
  const std::size_t last_row = eval_log_.rfind('\n', eval_log_.size() - 2);
  const std::string row_start = std::to_string(progress_.steps) + ",";
  return eval_log_.compare(last_row + 1, row_start.size(), row_start) != 0;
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

void Trainer::write_checkpoint(const std::string &path, TrainObserver *observer, TrainOutcome &outcome) const {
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

TrainOutcome Trainer::run(TrainObserver *observer, uint64_t max_updates) {
  using clock = std::chrono::steady_clock;
  TrainOutcome outcome;
  const StopFlag *stop = session_.stop_flag();
  auto stop_requested = [&] { return stop != nullptr && stop->load(); };
  // The manifest that runs from here on (a forced resume may change it).
  if (!out_dir_.empty()) write_file_atomic((fs::path(out_dir_) / "manifest.toml").string(), session_.resolved_manifest());

  // The learner's starting point, or the evaluation of an update that a
  // stop cut off.
  if (evaluation_owed() && !finish_update(observer, outcome)) outcome.stopped = true;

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
  outcome.completed = !outcome.stopped && progress_.steps >= progress_.total_steps;
  if (!progress_.has_eval && (outcome.completed || outcome.stopped)) {
    // A resumed run that trained nothing since: the evaluation is
    // deterministic, so this equals the last row logged (not logged again).
    try {
      progress_.last_eval = session_.evaluate();
      progress_.has_eval = true;
    } catch (const StopRequested &) {
      session_.plant().safe_stop();  // a real-time plant, stopped again: no figures
    }
  }
  const std::string interrupted_path = (fs::path(out_dir_) / kInterruptedName).string();
  if (!out_dir_.empty() && outcome.completed) {
    write_checkpoint(checkpoint_path(progress_.steps), observer, outcome);
    const std::string final_path = (fs::path(out_dir_) / "final.ckpt").string();
    save_checkpoint(final_path);
    outcome.final_checkpoint = final_path;
    // A resumed run is finished: the point it was resumed from is history.
    std::error_code ignored;
    fs::remove(interrupted_path, ignored);
  } else if (!out_dir_.empty() && outcome.stopped) {
    // Not a step file: the stop may fall off the schedule, and a resumed
    // run must end with the files of an uninterrupted one.
    write_checkpoint(interrupted_path, observer, outcome);
  }
  outcome.progress = progress_;
  return outcome;
}

void Trainer::log_update(const LearnerStats &stats) {
  if (training_log_.empty()) {
    training_log_ = "update,steps";
    for (const std::string &n : stats.names) training_log_ += "," + n;
    training_log_ += "\n";
  }
  training_log_ += std::to_string(progress_.updates) + "," + std::to_string(progress_.steps);
  for (double v : stats.values) training_log_ += "," + csv_number(v);
  training_log_ += "\n";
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
  write_setup_record(w, setup_record_of(session_));
  write_file_atomic(path, w.finish());
}

namespace {

struct CheckpointContents {
  uint32_t version = 0;
  std::string learner_name, manifest;
  uint64_t steps = 0, updates = 0, next_eval = 0, next_checkpoint = 0;
  double train_seconds = 0;
  std::string rng_state, training_log, eval_log, learner_blob;
  std::optional<SetupRecord> setup;  // from version 2 on
};

CheckpointContents read_checkpoint(const std::string &path) {
  const std::string data = read_file(path);
  CheckpointContents c;
  const std::string payload = detail::checked_payload(data, path, &c.version);
  detail::ByteReader r(payload, path);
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
  if (c.version >= 2) c.setup = read_setup_record(r);
  r.expect_end();
  return c;
}

// The plugin a version-1 checkpoint's resolved manifest names for section
// ("" if the section is absent): all such a file can say of its setup.
std::string plugin_in_manifest(const std::string &manifest, const std::string &section) {
  const std::string head = "\n[" + section + "]\nplugin = \"";
  const std::size_t at = manifest.find(head);
  if (at == std::string::npos) return "";
  const std::size_t begin = at + head.size();
  const std::size_t end = manifest.find('"', begin);
  return end == std::string::npos ? "" : manifest.substr(begin, end - begin);
}

// Checks a checkpoint's learner against the session's. Version 1 files
// carry no setup record: only what their manifest text tells is checked,
// with a warning that says what was not.
SetupCheck check_checkpoint_setup(Session &session, const CheckpointContents &c, const std::string &path) {
  const SetupRecord now = setup_record_of(session);
  if (c.setup) return compare_setup(*c.setup, now, path);
  SetupRecord was;
  was.learner_plugin = c.learner_name;
  was.prior_plugin = plugin_in_manifest(c.manifest, "prior");
  was.plant_plugin = plugin_in_manifest(c.manifest, "plant");
  SetupCheck check = compare_setup_partially(was, now, path);
  check.notes.push_back({AIDRL_LOG_WARNING,
                         "checkpoint '" + path + "' has format version " + std::to_string(c.version) +
                             ", which records no learner setup: its observation and action sizes and the [task] and "
                             "[learner] values it was trained with were not checked; make sure this manifest is the "
                             "one it was trained with"});
  return check;
}

// Everything of a checkpoint that can fail, checked before anything changes.
struct ParsedResume {
  CheckpointContents contents;
  Random rng{0};
  SetupCheck setup;
  std::string other_settings;  // "" when the run's settings are the session's
};

void expect_log_shape(const std::string &log, const std::string &header_start, const char *what,
                      const std::string &path) {
  if (log.compare(0, header_start.size(), header_start) != 0 || (!log.empty() && log.back() != '\n'))
    throw DataError("checkpoint '" + path + "' is corrupt (" + what + "); use another checkpoint or retrain");
}

ParsedResume parse_for_resume(Session &session, const std::string &path) {
  ParsedResume p;
  p.contents = read_checkpoint(path);
  const CheckpointContents &c = p.contents;
  std::istringstream in(c.rng_state);
  in >> p.rng.engine();
  if (!in || !(in >> std::ws).eof())
    throw DataError("checkpoint '" + path + "' is corrupt (generator state); use another checkpoint or retrain");
  if (!c.training_log.empty()) expect_log_shape(c.training_log, "update,steps", "training log", path);
  expect_log_shape(c.eval_log, kEvalHeader, "evaluation log", path);
  if (c.updates > c.steps)  // every update takes at least one step
    throw DataError("checkpoint '" + path + "' is corrupt (" + std::to_string(c.updates) + " updates in " +
                    std::to_string(c.steps) + " steps); use another checkpoint or retrain");
  p.setup = check_checkpoint_setup(session, c, path);
  p.other_settings = first_difference(c.manifest, session.resolved_manifest());
  return p;
}

void load_blob(Learner &learner, const std::string &blob, const std::string &path) {
  try {
    learner.load(std::vector<uint8_t>(blob.begin(), blob.end()));
  } catch (const PluginCallError &e) {
    throw DataError("checkpoint '" + path + "': " + e.what());
  }
}

Learner &learner_of(Session &session) {
  if (session.learner() == nullptr)
    throw ManifestError(session.manifest().path() + ": a checkpoint needs a [learner] section to load into");
  return *session.learner();
}

}  // namespace

void Trainer::resume(const std::string &path, ResumeMode mode) {
  Learner &learner = learner_of(session_);
  ParsedResume p = parse_for_resume(session_, path);
  const bool force = mode == ResumeMode::Force;
  if (!p.setup.errors.empty() && !force)
    throw DataError(p.setup.errors.front() + "; use the manifest it was trained with (its run folder's manifest.toml), "
                                             "or force the resume (aidrl train --resume --force)");
  if (!p.other_settings.empty() && !force)
    throw DataError("checkpoint '" + path + "' was written by a run with other settings (" + p.other_settings +
                    "); resume with that run's manifest (its run folder's manifest.toml), or force the resume "
                    "(aidrl train --resume --force) to continue under this manifest");
  // The last step that can fail; the plugin keeps its state when it does.
  load_blob(learner, p.contents.learner_blob, path);

  // Commit: nothing below throws, so on any error above nothing changed.
  const CheckpointContents &c = p.contents;
  progress_.steps = c.steps;
  progress_.updates = c.updates;
  progress_.train_seconds = c.train_seconds;
  next_eval_ = c.next_eval;
  next_checkpoint_ = c.next_checkpoint;
  rng_ = p.rng;
  training_log_ = c.training_log;
  eval_log_ = c.eval_log;

  Logger &log = *session_.logger();
  for (const std::string &e : p.setup.errors) log.log(AIDRL_LOG_WARNING, "trainer", e + "; resumed anyway (--force)");
  if (!p.other_settings.empty())
    log.log(AIDRL_LOG_WARNING, "trainer",
            "checkpoint '" + path + "' was written by a run with other settings (" + p.other_settings +
                "); continuing with the current manifest (--force)");
  for (const auto &[level, note] : p.setup.notes) log.log(level, "trainer", note);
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
  // A stopped run's resume point, unless a later run from it got further.
  const fs::path interrupted = fs::path(dir) / kInterruptedName;
  if (!fs::is_regular_file(interrupted, ec)) return best;
  if (best.empty()) return interrupted.string();
  try {
    return read_checkpoint(interrupted.string()).steps >= read_checkpoint(best).steps ? interrupted.string() : best;
  } catch (const Error &) {
    return interrupted.string();  // damaged: resuming from it says so
  }
}

void load_learner_from_checkpoint(Session &session, const std::string &path) {
  Learner &learner = learner_of(session);
  const CheckpointContents c = read_checkpoint(path);
  const SetupCheck check = check_checkpoint_setup(session, c, path);
  if (!check.errors.empty())
    throw DataError(check.errors.front() + "; use the manifest it was trained with (its run folder's manifest.toml)");
  load_blob(learner, c.learner_blob, path);
  for (const auto &[level, note] : check.notes) session.logger()->log(level, "checkpoint", note);
}

}  // namespace aidrl
