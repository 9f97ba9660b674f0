// Reading run and baseline folders, and finding them under some folders:
// the report's only view of what training wrote (training_log.cpp: the CSV
// logs; run_folder.cpp: run.json and baseline.json).
#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/manifest.hpp>
#include <aidrl/core/report.hpp>
#include <aidrl/core/session.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace aidrl {

std::string RunFolder::manifest_path() const { return (fs::path(dir) / "manifest.toml").string(); }
std::string RunFolder::final_checkpoint() const { return (fs::path(dir) / "final.ckpt").string(); }
bool RunFolder::finished() const { return has_final_checkpoint && (status.empty() || status == "finished"); }
std::string BaselineFolder::manifest_path() const { return (fs::path(dir) / "manifest.toml").string(); }

namespace {

std::vector<std::string> split(const std::string &line, char sep) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, sep)) cells.push_back(cell);
  if (!line.empty() && line.back() == sep) cells.emplace_back();
  return cells;
}

double parse_number(const std::string &cell, const std::string &where) {
  char *end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || end == nullptr || *end != '\0' || std::isnan(v))
    throw DataError(where + ": '" + cell + "' is not a number");
  return v;
}

nlohmann::json read_json(const std::string &path) {
  try {
    return nlohmann::json::parse(read_file(path));
  } catch (const nlohmann::json::exception &e) {
    throw DataError(path + ": not valid JSON: " + e.what());
  }
}

template <class T>
T json_field(const nlohmann::json &j, const char *key, const std::string &path, T fallback) {
  if (!j.contains(key) || j[key].is_null()) return fallback;
  try {
    return j[key].get<T>();
  } catch (const nlohmann::json::exception &) {
    throw DataError(path + ": '" + key + "' has the wrong type");
  }
}

// The original manifest a resolved manifest.toml was written from: its
// first line reads "# Resolved from <path> by aidrl: ...".
std::string original_manifest_of(const std::string &resolved_path) {
  std::istringstream in(read_file(resolved_path));
  std::string first;
  std::getline(in, first);
  const std::string head = "# Resolved from ", tail = " by aidrl";
  if (first.rfind(head, 0) != 0) return "";
  const auto end = first.find(tail, head.size());
  return end == std::string::npos ? "" : first.substr(head.size(), end - head.size());
}

// A plain `aidrl train` folder: runs/<method>/seed_3 names its method in the
// parent; runs/ppo-seed1 (the default) through the manifest it came from.
std::string method_of_plain_run(const fs::path &dir) {
  const std::string name = dir.filename().string();
  if (name.rfind("seed", 0) == 0 && dir.has_parent_path() && !dir.parent_path().filename().empty())
    return dir.parent_path().filename().string();
  const std::string original = original_manifest_of((dir / "manifest.toml").string());
  if (!original.empty()) return fs::path(original).stem().string();
  return name;
}

bool is_dir(const fs::path &p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}
bool is_file(const fs::path &p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// Which of two folders of the same (method, seed) to keep.
bool better_run(const RunFolder &a, const RunFolder &b) {
  if (a.evaluations.size() != b.evaluations.size()) return a.evaluations.size() > b.evaluations.size();
  return a.finished() && !b.finished();
}

struct Walker {
  FoundFolders found;
  std::set<fs::path> visited;
  std::map<std::pair<std::string, uint64_t>, std::size_t> run_index;
  std::map<std::string, std::size_t> baseline_index;

  void add_run(const fs::path &dir) {
    RunFolder r;
    try {
      r = read_run_folder(dir.string());
    } catch (const Error &e) {
      found.warnings.push_back("skipped run folder " + dir.string() + ": " + e.what());
      return;
    }
    const auto key = std::make_pair(r.method, r.seed);
    const auto it = run_index.find(key);
    if (it == run_index.end()) {
      run_index[key] = found.runs.size();
      found.runs.push_back(std::move(r));
      return;
    }
    RunFolder &kept = found.runs[it->second];
    const bool replace = better_run(r, kept);
    found.warnings.push_back("method " + r.method + " seed " + std::to_string(r.seed) +
                             " is in two folders, " + kept.dir + " and " + r.dir + "; kept " +
                             (replace ? r.dir : kept.dir) + " (more evaluations, or finished)");
    if (replace) kept = std::move(r);
  }

  void add_baseline(const fs::path &dir) {
    BaselineFolder b;
    try {
      b = read_baseline_folder(dir.string());
    } catch (const Error &e) {
      found.warnings.push_back("skipped baseline folder " + dir.string() + ": " + e.what());
      return;
    }
    const auto it = baseline_index.find(b.id);
    if (it == baseline_index.end()) {
      baseline_index[b.id] = found.baselines.size();
      found.baselines.push_back(std::move(b));
      return;
    }
    // Every shard 0 writes the baselines; identical copies are expected.
    const BaselineFolder &kept = found.baselines[it->second];
    if (kept.mean_abs_error != b.mean_abs_error || kept.mean_return != b.mean_return)
      found.warnings.push_back("baseline " + b.id + " is in " + kept.dir + " and " + b.dir +
                               " with different figures; kept " + kept.dir);
  }

  void walk(const fs::path &dir) {
    std::error_code ec;
    const fs::path canonical = fs::canonical(dir, ec);
    if (ec || !visited.insert(canonical).second) return;  // unreadable, or a link seen already
    if (is_file(dir / "evaluations.csv") && is_file(dir / "manifest.toml")) return add_run(dir);
    if (is_file(dir / "baseline.json")) return add_baseline(dir);
    std::vector<fs::path> children;
    for (fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end;
         !ec && it != end; it.increment(ec))
      if (is_dir(it->path())) children.push_back(it->path());
    std::sort(children.begin(), children.end());
    for (const fs::path &c : children) walk(c);
  }
};

}  // namespace

namespace {

constexpr const char *kMeanAbsError = "mean_abs_error";
constexpr const char *kStdAbsError = "std_abs_error";
// The names an older aidrl wrote, with the double tank's unit in them.
constexpr const char *kLegacyMeanAbsError = "mean_abs_error_cm";
constexpr const char *kLegacyStdAbsError = "std_abs_error_cm";

// The header of an evaluations.csv: where each column is, which name the
// error figures have (this aidrl's or an older one's), and the outputs of
// the per-output columns mean_abs_error_<output>.
struct EvaluationHeader {
  std::map<std::string, std::size_t> column;
  std::string mean_key = kMeanAbsError, std_key = kStdAbsError;
  std::vector<std::string> outputs;
  std::vector<std::size_t> output_columns;

  EvaluationHeader(const std::vector<std::string> &cells, const std::string &path) {
    for (std::size_t c = 0; c < cells.size(); ++c) column[cells[c]] = c;
    if (!column.count(kMeanAbsError) && column.count(kLegacyMeanAbsError)) {
      mean_key = kLegacyMeanAbsError;
      std_key = kLegacyStdAbsError;
    }
    for (const std::string &need : {std::string("steps"), std::string("mean_return"), mean_key})
      if (!column.count(need))
        throw DataError(path + ":1: no column '" + need +
                        "' (expected steps,updates,mean_return,std_return,mean_abs_error,std_abs_error, then "
                        "mean_abs_error_<output>,std_abs_error_<output> per output of a plant with several; "
                        "an older aidrl's mean_abs_error_cm,std_abs_error_cm are read too)");
    if (mean_key != kMeanAbsError) return;  // an older log has no per-output columns
    const std::string prefix = std::string(kMeanAbsError) + "_";
    for (std::size_t c = 0; c < cells.size(); ++c)
      if (cells[c].rfind(prefix, 0) == 0 && cells[c].size() > prefix.size()) {
        outputs.push_back(cells[c].substr(prefix.size()));
        output_columns.push_back(c);
      }
  }

  const std::string *cell(const std::vector<std::string> &cells, const std::string &name) const {
    const auto it = column.find(name);
    return it == column.end() ? nullptr : &cells[it->second];
  }

  EvaluationRow row(const std::vector<std::string> &cells, const std::string &where) const {
    if (cells.size() != column.size())
      throw DataError(where + ": " + std::to_string(cells.size()) + " columns, the header has " +
                      std::to_string(column.size()));
    EvaluationRow r;
    r.steps = static_cast<uint64_t>(parse_number(*cell(cells, "steps"), where));
    if (const std::string *c = cell(cells, "updates"))
      r.updates = static_cast<uint64_t>(parse_number(*c, where));
    r.mean_return = parse_number(*cell(cells, "mean_return"), where);
    r.mean_abs_error = parse_number(*cell(cells, mean_key), where);
    if (const std::string *c = cell(cells, "std_return")) r.std_return = parse_number(*c, where);
    if (const std::string *c = cell(cells, std_key)) r.std_abs_error = parse_number(*c, where);
    for (std::size_t c : output_columns) r.output_mean_abs_errors.push_back(parse_number(cells[c], where));
    return r;
  }
};

}  // namespace

EvaluationLog read_evaluation_log(const std::string &path) {
  std::istringstream in(read_file(path));
  std::string line;
  int line_no = 0;
  std::optional<EvaluationHeader> header;
  EvaluationLog log;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line, ',');
    if (!header) {
      header.emplace(cells, path);
      log.output_names = header->outputs;
      continue;
    }
    const std::string where = path + ":" + std::to_string(line_no);
    EvaluationRow r = header->row(cells, where);
    if (!log.rows.empty() && r.steps <= log.rows.back().steps)
      throw DataError(where + ": steps " + std::to_string(r.steps) + " after " +
                      std::to_string(log.rows.back().steps) + "; evaluations must be in increasing steps");
    log.rows.push_back(std::move(r));
  }
  if (!header) throw DataError(path + ": empty file (no header)");
  return log;
}

std::vector<EvaluationRow> read_evaluations_csv(const std::string &path) {
  return read_evaluation_log(path).rows;
}

namespace {

// run.json's "outputs" or "inputs": [{"name": .., "unit": ..}, ...].
std::vector<SignalLabel> signals_of(const nlohmann::json &j, const char *key, const std::string &path) {
  std::vector<SignalLabel> out;
  if (!j.contains(key)) return out;
  if (!j[key].is_array()) throw DataError(path + ": '" + key + "' must be a list of {name, unit}");
  for (const nlohmann::json &s : j[key]) {
    if (!s.is_object()) throw DataError(path + ": '" + key + "' must be a list of {name, unit}");
    out.push_back(
        {json_field<std::string>(s, "name", path, ""), json_field<std::string>(s, "unit", path, "")});
  }
  return out;
}

void read_run_info(const std::string &info_path, RunFolder &r) {
  const nlohmann::json j = read_json(info_path);
  r.method = json_field<std::string>(j, "method", info_path, "");
  if (r.method.empty()) throw DataError(info_path + ": no 'method'");
  r.label = json_field<std::string>(j, "label", info_path, r.method);
  r.seed = json_field<uint64_t>(j, "seed", info_path, 0);
  r.status = json_field<std::string>(j, "status", info_path, "");
  r.experiment = json_field<std::string>(j, "experiment", info_path, "");
  r.experiment_file = json_field<std::string>(j, "experiment_file", info_path, "");
  r.total_steps = json_field<uint64_t>(j, "total_steps", info_path, 0);
  r.outputs = signals_of(j, "outputs", info_path);
  r.inputs = signals_of(j, "inputs", info_path);
}

}  // namespace

RunFolder read_run_folder(const std::string &dir_text) {
  const fs::path dir(dir_text);
  RunFolder r;
  r.dir = dir.string();
  EvaluationLog log = read_evaluation_log((dir / "evaluations.csv").string());
  r.evaluations = std::move(log.rows);
  r.has_final_checkpoint = is_file(dir / "final.ckpt");
  const std::string info_path = (dir / "run.json").string();
  if (is_file(info_path)) {
    read_run_info(info_path, r);
  } else {
    // A plain `aidrl train` folder: the seed and target from the resolved manifest.
    try {
      const ParamSet training = Manifest::load(r.manifest_path()).resolve("training", training_schema());
      r.seed = static_cast<uint64_t>(training.integer("seed"));
      r.total_steps = static_cast<uint64_t>(training.integer("total_steps"));
    } catch (const Error &e) {
      throw DataError(r.manifest_path() + ": cannot read [training] seed: " + e.what());
    }
    r.method = method_of_plain_run(dir);
    r.label = r.method;
  }
  if (r.outputs.empty())
    for (const std::string &name : log.output_names) r.outputs.push_back({name, ""});
  return r;
}

BaselineFolder read_baseline_folder(const std::string &dir_text) {
  const fs::path dir(dir_text);
  const std::string path = (dir / "baseline.json").string();
  const nlohmann::json j = read_json(path);
  BaselineFolder b;
  b.dir = dir.string();
  b.id = json_field<std::string>(j, "name", path, dir.filename().string());
  b.label = json_field<std::string>(j, "label", path, b.id);
  b.episodes = json_field<std::size_t>(j, "episodes", path, 0);
  // An older aidrl wrote the figures with the double tank's unit in the key.
  const bool legacy = !j.contains(kMeanAbsError) && j.contains(kLegacyMeanAbsError);
  const char *mean_key = legacy ? kLegacyMeanAbsError : kMeanAbsError;
  const char *std_key = legacy ? kLegacyStdAbsError : kStdAbsError;
  if (!j.contains(mean_key) || !j.contains("mean_return"))
    throw DataError(path + ": needs mean_return and mean_abs_error (or an older aidrl's mean_abs_error_cm)");
  b.mean_return = json_field<double>(j, "mean_return", path, 0.0);
  b.std_return = json_field<double>(j, "std_return", path, 0.0);
  b.mean_abs_error = json_field<double>(j, mean_key, path, 0.0);
  b.std_abs_error = json_field<double>(j, std_key, path, 0.0);
  return b;
}

FoundFolders find_run_folders(const std::vector<std::string> &roots) {
  Walker w;
  for (const std::string &root : roots) {
    if (!is_dir(root))
      throw IoError("'" + root + "' is not a folder (give the --out folder of aidrl experiment or train)");
    w.walk(root);
  }
  return std::move(w.found);
}

}  // namespace aidrl
