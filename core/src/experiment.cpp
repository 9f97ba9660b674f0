#include <aidrl/core/errors.hpp>
#include <aidrl/core/experiment.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/run_lock.hpp>
#include <aidrl/core/session.hpp>
#include <aidrl/core/trainer.hpp>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;

namespace aidrl {

std::string folder_safe(const std::string &text) {
  std::string out;
  for (char c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                    c == '_' || c == '.' || c == '=' || c == '+';
    out += ok ? c : '_';
  }
  return out.empty() ? "_" : out;
}

namespace {

std::string at(const std::string &path, const toml::node &n) {
  return path + ":" + std::to_string(n.source().begin.line);
}

void check_keys(const std::string &path, const toml::table &t, const std::string &where,
                const std::vector<std::string> &known) {
  for (auto &&[k, v] : t) {
    const std::string key(k.str());
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    const std::string hint = closest_match(key, known);
    std::string list;
    for (const auto &n : known) list += (list.empty() ? "" : ", ") + n;
    throw ManifestError(at(path, v) + ": " + where + " unknown key '" + key + "'" +
                        (hint.empty() ? "" : "; did you mean '" + hint + "'?") + " Known keys: " + list + ".");
  }
}

std::string value_text(const toml::node &n) {
  // Reals in their shortest exact form (toml++ prints 17 digits), so method
  // names read "log_std_init=-0.5", not "-0.50000000000000000".
  if (const auto *f = n.as_floating_point()) {
    ParamValue v;
    v.type = AIDRL_PARAM_REAL;
    v.number = f->get();
    return format_value(v);
  }
  std::ostringstream s;
  n.visit([&](auto &&v) { s << v; });
  return s.str();
}

std::string plain_value(const toml::node &n) {
  if (const auto *str = n.as_string()) return str->get();
  return value_text(n);
}

std::string short_key(const std::string &dotted) {
  const auto dot = dotted.rfind('.');
  return dot == std::string::npos ? dotted : dotted.substr(dot + 1);
}

std::string require_string(const std::string &path, const toml::table &t, const char *key, const std::string &where) {
  const toml::node *n = t.get(key);
  if (n == nullptr) throw ManifestError(at(path, t) + ": " + where + " needs '" + key + "'");
  if (!n->is_string()) throw ManifestError(at(path, *n) + ": " + where + " " + key + " must be a string");
  return n->as_string()->get();
}

std::string manifest_path(const std::string &file, const toml::table &t, const std::string &where) {
  const std::string rel = require_string(file, t, "manifest", where);
  fs::path p(rel);
  if (p.is_relative()) p = fs::absolute(fs::path(file)).parent_path() / p;
  p = p.lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(p, ec))
    throw ManifestError(at(file, *t.get("manifest")) + ": " + where + " manifest '" + rel + "' does not exist (looked at " +
                        p.string() + ")");
  return p.string();
}

}  // namespace

ExperimentSpec ExperimentSpec::load(const std::string &path) {
  ExperimentSpec spec;
  spec.path = path;
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error &e) {
    if (!fs::exists(path)) throw IoError("cannot read experiment '" + path + "': no such file");
    throw ManifestError(path + ":" + std::to_string(e.source().begin.line) + ":" + std::to_string(e.source().begin.column) +
                        ": TOML syntax error: " + std::string(e.description()));
  }
  check_keys(path, root, "", {"experiment", "method", "baseline"});
  spec.name = fs::path(path).stem().string();
  for (uint64_t s = 1; s <= 10; ++s) spec.seeds.push_back(s);
  if (const toml::table *e = root["experiment"].as_table()) {
    check_keys(path, *e, "[experiment]",
               {"name", "seeds", "total_steps", "eval_every", "tracking_setpoints", "tracking_steps_each"});
    if (auto v = (*e)["name"].value<std::string>()) spec.name = *v;
    auto positive = [&](const char *key, uint64_t &out) {
      const toml::node *n = e->get(key);
      if (n == nullptr) return;
      if (!n->is_integer() || n->as_integer()->get() < 0)
        throw ManifestError(at(path, *n) + ": [experiment] " + key + " must be a non-negative integer");
      out = static_cast<uint64_t>(n->as_integer()->get());
    };
    positive("total_steps", spec.total_steps);
    positive("eval_every", spec.eval_every);
    if (const toml::node *n = e->get("seeds")) {
      const toml::array *a = n->as_array();
      if (a == nullptr || a->empty())
        throw ManifestError(at(path, *n) + ": [experiment] seeds must be a non-empty list of integers, e.g. [1, 2, 3]");
      spec.seeds.clear();
      for (const toml::node &s : *a) {
        if (!s.is_integer() || s.as_integer()->get() < 0)
          throw ManifestError(at(path, s) + ": [experiment] seeds: each seed must be a non-negative integer");
        spec.seeds.push_back(static_cast<uint64_t>(s.as_integer()->get()));
      }
    }
    if (const toml::node *n = e->get("tracking_setpoints")) {
      const toml::array *a = n->as_array();
      if (a == nullptr || a->empty()) throw ManifestError(at(path, *n) + ": [experiment] tracking_setpoints must be a list");
      spec.tracking_setpoints.clear();
      for (const toml::node &s : *a) {
        auto v = s.value<double>();
        if (!v) throw ManifestError(at(path, s) + ": [experiment] tracking_setpoints: numbers only");
        spec.tracking_setpoints.push_back(*v);
      }
    }
    if (const toml::node *n = e->get("tracking_steps_each")) {
      if (!n->is_integer() || n->as_integer()->get() < 1 || n->as_integer()->get() > 1000000000)
        throw ManifestError(at(path, *n) + ": [experiment] tracking_steps_each must be a positive integer");
      spec.tracking_steps_each = static_cast<int>(n->as_integer()->get());
    }
  }

  const toml::array *methods = root["method"].as_array();
  if (methods == nullptr || methods->empty())
    throw ManifestError(path + ": an experiment needs at least one [[method]] with name and manifest");
  std::map<std::string, int> ids;
  for (const toml::node &mn : *methods) {
    const toml::table *m = mn.as_table();
    if (m == nullptr) throw ManifestError(at(path, mn) + ": [[method]] must be a table");
    check_keys(path, *m, "[[method]]", {"name", "manifest", "set", "grid"});
    const std::string name = require_string(path, *m, "name", "[[method]]");
    const std::string manifest = manifest_path(path, *m, "[[method]] '" + name + "'");
    std::vector<std::pair<std::string, std::string>> fixed;
    if (const toml::node *sn = m->get("set")) {
      const toml::table *st = sn->as_table();
      if (st == nullptr) throw ManifestError(at(path, *sn) + ": [[method]] set must be a table of \"section.key\" = value");
      for (auto &&[k, v] : *st) fixed.emplace_back(std::string(k.str()), value_text(v));
    }
    // The grid: the cross product of every key's values, in key order.
    std::vector<std::pair<std::string, std::vector<const toml::node *>>> axes;
    if (const toml::node *gn = m->get("grid")) {
      const toml::table *gt = gn->as_table();
      if (gt == nullptr) throw ManifestError(at(path, *gn) + ": [[method]] grid must be a table of \"section.key\" = [values]");
      for (auto &&[k, v] : *gt) {
        const toml::array *a = v.as_array();
        if (a == nullptr || a->empty())
          throw ManifestError(at(path, v) + ": [[method]] grid." + std::string(k.str()) + " must be a non-empty list of values");
        std::vector<const toml::node *> values;
        for (const toml::node &x : *a) values.push_back(&x);
        axes.emplace_back(std::string(k.str()), values);
      }
    }
    for (const auto &[key, unused] : axes)
      if (key.find('.') == std::string::npos)
        throw ManifestError(path + ": [[method]] '" + name + "' grid key '" + key + "' must be section.key");
    std::vector<std::size_t> index(axes.size(), 0);
    while (true) {
      ExperimentMethod em;
      em.manifest = manifest;
      em.overrides = fixed;
      em.id = name;
      em.label = name;
      std::string suffix;
      for (std::size_t a = 0; a < axes.size(); ++a) {
        const toml::node &v = *axes[a].second[index[a]];
        em.overrides.emplace_back(axes[a].first, value_text(v));
        em.id += "__" + short_key(axes[a].first) + "=" + plain_value(v);
        suffix += (suffix.empty() ? "" : ", ") + short_key(axes[a].first) + "=" + plain_value(v);
      }
      if (!suffix.empty()) em.label += " (" + suffix + ")";
      em.id = folder_safe(em.id);
      if (ids[em.id]++ > 0) throw ManifestError(path + ": two methods are both called '" + em.id + "'; give them other names");
      spec.methods.push_back(std::move(em));
      std::size_t a = 0;
      for (; a < axes.size(); ++a) {
        if (++index[a] < axes[a].second.size()) break;
        index[a] = 0;
      }
      if (a == axes.size()) break;
    }
  }
  if (const toml::array *bases = root["baseline"].as_array()) {
    for (const toml::node &bn : *bases) {
      const toml::table *b = bn.as_table();
      if (b == nullptr) throw ManifestError(at(path, bn) + ": [[baseline]] must be a table");
      check_keys(path, *b, "[[baseline]]", {"name", "manifest"});
      ExperimentBaseline eb;
      eb.label = require_string(path, *b, "name", "[[baseline]]");
      eb.id = folder_safe(eb.label);
      eb.manifest = manifest_path(path, *b, "[[baseline]] '" + eb.label + "'");
      spec.baselines.push_back(std::move(eb));
    }
  }
  return spec;
}

std::vector<ExperimentUnit> experiment_units(const ExperimentSpec &spec, const std::string &out_dir, unsigned shard_index,
                                             unsigned shard_count) {
  std::vector<ExperimentUnit> all;
  for (const ExperimentMethod &m : spec.methods)
    for (uint64_t seed : spec.seeds)
      all.push_back({&m, seed, (fs::path(out_dir) / m.id / ("seed_" + std::to_string(seed))).string()});
  if (shard_count <= 1) return all;
  std::vector<ExperimentUnit> mine;
  for (std::size_t k = 0; k < all.size(); ++k)
    if (k % shard_count == shard_index) mine.push_back(all[k]);
  return mine;
}

namespace {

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

nlohmann::json run_info(const ExperimentSpec &spec, const ExperimentUnit &u, const std::string &status) {
  nlohmann::json overrides = nlohmann::json::object();
  for (const auto &[k, v] : u.method->overrides) overrides[k] = v;
  return {{"experiment", spec.name},  {"experiment_file", fs::absolute(spec.path).string()},
          {"method", u.method->id},   {"label", u.method->label},
          {"manifest", u.method->manifest}, {"seed", u.seed},
          {"total_steps", spec.total_steps}, {"eval_every", spec.eval_every},
          {"overrides", overrides},   {"status", status}};
}

// A run folder made with other settings (steps, overrides, manifest) is not
// this unit: skipping or resuming it would mix two experiments.
void check_same_settings(const ExperimentSpec &spec, const ExperimentUnit &u) {
  const fs::path info = fs::path(u.dir) / "run.json";
  std::error_code ec;
  if (!fs::is_regular_file(info, ec)) return;
  nlohmann::json old;
  try {
    old = nlohmann::json::parse(read_file(info.string()));
  } catch (const std::exception &e) {
    throw DataError(info.string() + " is not readable JSON (" + e.what() + "); remove the run folder to retrain it");
  }
  const nlohmann::json now = run_info(spec, u, "");
  for (const char *key : {"manifest", "seed", "total_steps", "eval_every", "overrides"}) {
    if (old.value(key, nlohmann::json()) != now[key])
      throw Error("run folder " + u.dir + " was made with another " + key + " (" + old.value(key, nlohmann::json()).dump() +
                  ", now " + now[key].dump() + "); remove it, or choose another --out, to train this experiment");
  }
}

// Trains one unit; the caller holds the unit's RunLock. Returns run.json's
// status: "finished" or "interrupted".
std::string train_unit(const ExperimentSpec &spec, const ExperimentUnit &u, const ExperimentOptions &o,
                       std::atomic<uint64_t> &steps, const std::string &info_path) {
  Manifest m = Manifest::load(u.method->manifest);
  for (const auto &[key, value] : u.method->overrides) {
    const auto dot = key.rfind('.');
    m.set_override(key.substr(0, dot), key.substr(dot + 1), value);
  }
  m.set_override("training", "seed", std::to_string(u.seed));
  m.set_override("training", "total_steps", std::to_string(spec.total_steps));
  m.set_override("training", "eval_every", std::to_string(spec.eval_every));
  SessionOptions so;
  so.logger = o.logger;
  so.stop = o.stop;
  Session session(std::move(m), so);
  write_file_atomic(info_path, run_info(spec, u, "running").dump(2) + "\n");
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
  const std::string info_path = (fs::path(u.dir) / "run.json").string();
  std::string status;
  try {
    status = train_unit(spec, u, o, steps, info_path);
  } catch (const std::exception &e) {
    nlohmann::json info = run_info(spec, u, "failed");
    info["error"] = e.what();
    try {
      write_file_atomic(info_path, info.dump(2) + "\n");
    } catch (const std::exception &also) {
      // A full disk fails this write too; the training error stays the one reported.
      Logger &log = o.logger != nullptr ? *o.logger : default_logger();
      log.log(AIDRL_LOG_WARNING, "experiment", info_path + " could not record the failure: " + also.what());
    }
    throw;
  }
  write_file_atomic(info_path, run_info(spec, u, status).dump(2) + "\n");
}

void run_baseline(const ExperimentBaseline &b, const std::string &out_dir, const ExperimentOptions &o) {
  const fs::path dir = fs::path(out_dir) / "baselines" / b.id;
  const RunLock lock(dir.string(), kRunLockFile, {});
  SessionOptions so;
  so.logger = o.logger;
  so.stop = o.stop;
  Session session(Manifest::load(b.manifest), so);
  const EvalResult r = session.evaluate();
  write_file_atomic((dir / "manifest.toml").string(), session.resolved_manifest());
  nlohmann::json j{{"name", b.id},
                   {"label", b.label},
                   {"manifest", b.manifest},
                   {"episodes", r.returns.size()},
                   {"mean_return", r.return_spread.mean},
                   {"std_return", r.return_spread.std},
                   {"mean_abs_error_cm", r.abs_error_spread.mean},
                   {"std_abs_error_cm", r.abs_error_spread.std},
                   {"returns", r.returns}};
  write_file_atomic((dir / "baseline.json").string(), j.dump(2) + "\n");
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

}  // namespace

ExperimentOutcome run_experiment(const ExperimentSpec &spec, const ExperimentOptions &o) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  ExperimentOutcome outcome;
  // Before anything is written: a second process on this folder stops here.
  const RunLock out_lock(o.out_dir, out_lock_file(o), {});  // covers no subfolder: units and baselines lock their own
  if (o.shard_index == 0)
    for (const ExperimentBaseline &b : spec.baselines) {
      try {
        run_baseline(b, o.out_dir, o);
      } catch (const std::exception &e) {
        outcome.failures.push_back("baseline " + b.label + ": " + e.what());
      }
    }

  const std::vector<ExperimentUnit> units = experiment_units(spec, o.out_dir, o.shard_index, o.shard_count);
  std::atomic<std::size_t> next{0}, finished{0}, skipped{0}, failed{0}, running{0};
  std::atomic<uint64_t> steps{0};
  std::mutex failures_mutex;
  auto stop_requested = [&] { return o.stop != nullptr && o.stop->load(); };
  auto worker = [&] {
    for (;;) {
      const std::size_t k = next++;
      if (k >= units.size() || stop_requested()) return;
      const ExperimentUnit &u = units[k];
      auto fail = [&](const std::string &message) {
        ++failed;
        std::lock_guard<std::mutex> lock(failures_mutex);
        outcome.failures.push_back(message);
      };
      // Decided under the unit's lock: whether it is finished, and its settings.
      std::optional<RunLock> unit_lock;
      try {
        unit_lock.emplace(u.dir);
        check_same_settings(spec, u);
      } catch (const std::exception &e) {
        fail(e.what());  // names the folder
        continue;
      }
      std::error_code ec;
      if (fs::is_regular_file(fs::path(u.dir) / "final.ckpt", ec)) {
        ++skipped;
        steps += spec.total_steps;
        continue;
      }
      const RunningUnit counted(running);
      try {
        run_unit(spec, u, o, steps);
        if (!stop_requested()) ++finished;
      } catch (const std::exception &e) {
        fail(u.dir + ": " + e.what());
      }
    }
  };
  unsigned jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, std::max<std::size_t>(1, units.size())));
  std::vector<std::thread> pool;
  for (unsigned j = 0; j < jobs; ++j) pool.emplace_back(worker);

  auto snapshot = [&] {
    ExperimentProgress p;
    p.units = units.size();
    p.finished = finished;
    p.skipped = skipped;
    p.failed = failed;
    p.running = running;
    p.steps = steps;
    p.total_steps = spec.total_steps * units.size();
    p.elapsed_s = std::chrono::duration<double>(clock::now() - start).count();
    return p;
  };
  // The calling thread only reports progress; the pool does the work.
  auto last_report = clock::now() - std::chrono::seconds(1);
  while (finished + skipped + failed < units.size()) {
    if (o.on_progress && clock::now() - last_report >= std::chrono::milliseconds(500)) {
      o.on_progress(snapshot());
      last_report = clock::now();
    }
    if (stop_requested() && running == 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (std::thread &t : pool) t.join();
  outcome.progress = snapshot();
  if (o.on_progress) o.on_progress(outcome.progress);
  outcome.stopped = stop_requested();
  return outcome;
}

}  // namespace aidrl
