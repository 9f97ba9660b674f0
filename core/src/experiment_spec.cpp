// Reading an experiment file: the [experiment] settings, the [[method]]
// tables (their grids expanded by experiment_grid.cpp) and the [[baseline]]
// tables. Every error names the file, the line and the key.
#include <aidrl/core/errors.hpp>
#include <aidrl/core/experiment.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/params.hpp>
#include <aidrl/core/quote.hpp>
#include <aidrl/core/task.hpp>

#include "experiment_grid.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace aidrl {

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
                        (hint.empty() ? "" : "; did you mean '" + hint + "'?") + " Known keys: " + list +
                        ".");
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

std::string require_string(const std::string &path, const toml::table &t, const char *key,
                           const std::string &where) {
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
  if (fs::is_directory(p, ec))
    throw ManifestError(at(file, *t.get("manifest")) + ": " + where + " manifest '" + rel +
                        "' is a directory, not a manifest file (looked at " + p.string() + ")");
  if (!fs::is_regular_file(p, ec))
    throw ManifestError(at(file, *t.get("manifest")) + ": " + where + " manifest '" + rel +
                        "' does not exist (looked at " + p.string() + ")");
  return p.string();
}

// Read as every input is (read_regular_file: a folder or a FIFO is refused
// by name before it is opened), then parsed.
toml::table parse_experiment_file(const std::string &path) {
  const FileContents file = read_regular_file(path, kMaxTextFileBytes);
  if (!file.ok)
    throw IoError("cannot read experiment " + quoted(path, kQuotePathMaxBytes) + ": " + file.problem);
  try {
    return toml::parse(file.data, path);
  } catch (const toml::parse_error &e) {
    throw ManifestError(path + ":" + std::to_string(e.source().begin.line) + ":" +
                        std::to_string(e.source().begin.column) +
                        ": TOML syntax error: " + std::string(e.description()));
  }
}

// ---- [experiment] ----------------------------------------------------------

void read_count(const std::string &path, const toml::table &e, const char *key, uint64_t &out) {
  const toml::node *n = e.get(key);
  if (n == nullptr) return;
  if (!n->is_integer() || n->as_integer()->get() < 0)
    throw ManifestError(at(path, *n) + ": [experiment] " + key + " must be a non-negative integer");
  out = static_cast<uint64_t>(n->as_integer()->get());
}

std::vector<uint64_t> read_seeds(const std::string &path, const toml::node &n) {
  const toml::array *a = n.as_array();
  if (a == nullptr || a->empty())
    throw ManifestError(at(path, n) +
                        ": [experiment] seeds must be a non-empty list of integers, e.g. [1, 2, 3]");
  std::vector<uint64_t> seeds;
  for (const toml::node &s : *a) {
    if (!s.is_integer() || s.as_integer()->get() < 0)
      throw ManifestError(at(path, s) + ": [experiment] seeds: each seed must be a non-negative integer");
    seeds.push_back(static_cast<uint64_t>(s.as_integer()->get()));
  }
  return seeds;
}

std::vector<double> read_tracking_setpoints(const std::string &path, const toml::node &n) {
  const toml::array *a = n.as_array();
  if (a == nullptr || a->empty())
    throw ManifestError(at(path, n) +
                        ": [experiment] tracking_setpoints must be a non-empty list of numbers");
  std::vector<double> setpoints;
  for (const toml::node &s : *a) {
    auto v = s.value<double>();
    if (!v) throw ManifestError(at(path, s) + ": [experiment] tracking_setpoints: numbers only");
    setpoints.push_back(*v);
  }
  return setpoints;
}

int read_tracking_steps_each(const std::string &path, const toml::node &n) {
  if (!n.is_integer() || n.as_integer()->get() < 1 || n.as_integer()->get() > 1000000000)
    throw ManifestError(at(path, n) + ": [experiment] tracking_steps_each must be a positive integer");
  return static_cast<int>(n.as_integer()->get());
}

void read_experiment_table(const std::string &path, const toml::table &e, ExperimentSpec &spec) {
  check_keys(path, e, "[experiment]",
             {"name", "seeds", "total_steps", "eval_every", "tracking_setpoints", "tracking_steps_each"});
  if (auto v = e["name"].value<std::string>()) spec.name = *v;
  read_count(path, e, "total_steps", spec.total_steps);
  read_count(path, e, "eval_every", spec.eval_every);
  if (const toml::node *n = e.get("seeds")) spec.seeds = read_seeds(path, *n);
  if (const toml::node *n = e.get("tracking_setpoints")) {
    spec.tracking_setpoints = read_tracking_setpoints(path, *n);
    spec.tracking_setpoints_line = static_cast<int>(n->source().begin.line);
  }
  if (const toml::node *n = e.get("tracking_steps_each")) {
    spec.tracking_steps_each = read_tracking_steps_each(path, *n);
    spec.tracking_steps_each_line = static_cast<int>(n->source().begin.line);
  }
}

// ---- [[method]] ------------------------------------------------------------

std::vector<std::pair<std::string, std::string>> read_set(const std::string &path, const toml::node &n) {
  const toml::table *st = n.as_table();
  if (st == nullptr)
    throw ManifestError(at(path, n) + ": [[method]] set must be a table of \"section.key\" = value");
  std::vector<std::pair<std::string, std::string>> fixed;
  for (auto &&[k, v] : *st) fixed.emplace_back(std::string(k.str()), value_text(v));
  return fixed;
}

std::vector<detail::GridAxis> read_grid(const std::string &path, const toml::node &n) {
  const toml::table *gt = n.as_table();
  if (gt == nullptr)
    throw ManifestError(at(path, n) + ": [[method]] grid must be a table of \"section.key\" = [values]");
  std::vector<detail::GridAxis> axes;
  for (auto &&[k, v] : *gt) {
    const toml::array *a = v.as_array();
    if (a == nullptr || a->empty())
      throw ManifestError(at(path, v) + ": [[method]] grid." + std::string(k.str()) +
                          " must be a non-empty list of values");
    detail::GridAxis axis{std::string(k.str()), {}};
    for (const toml::node &x : *a) axis.values.push_back({value_text(x), plain_value(x)});
    axes.push_back(std::move(axis));
  }
  return axes;
}

detail::MethodTemplate read_method(const std::string &path, const toml::node &mn) {
  const toml::table *m = mn.as_table();
  if (m == nullptr) throw ManifestError(at(path, mn) + ": [[method]] must be a table");
  check_keys(path, *m, "[[method]]", {"name", "manifest", "set", "grid"});
  detail::MethodTemplate t;
  t.name = require_string(path, *m, "name", "[[method]]");
  t.manifest = manifest_path(path, *m, "[[method]] '" + t.name + "'");
  if (const toml::node *sn = m->get("set")) t.fixed = read_set(path, *sn);
  if (const toml::node *gn = m->get("grid")) t.axes = read_grid(path, *gn);
  for (const detail::GridAxis &axis : t.axes)
    if (axis.key.find('.') == std::string::npos)
      throw ManifestError(path + ": [[method]] '" + t.name + "' grid key '" + axis.key +
                          "' must be section.key");
  return t;
}

void read_methods(const std::string &path, const toml::table &root, ExperimentSpec &spec) {
  const toml::array *methods = root["method"].as_array();
  if (methods == nullptr || methods->empty())
    throw ManifestError(path + ": an experiment needs at least one [[method]] with name and manifest");
  std::map<std::string, int> ids;  // across all methods: each id names a folder
  for (const toml::node &mn : *methods) {
    for (ExperimentMethod &em : detail::expand_grid(read_method(path, mn))) {
      if (ids[em.id]++ > 0)
        throw ManifestError(path + ": two methods are both called '" + em.id + "'; give them other names");
      spec.methods.push_back(std::move(em));
    }
  }
}

// ---- [[baseline]] ----------------------------------------------------------

void read_baselines(const std::string &path, const toml::table &root, ExperimentSpec &spec) {
  const toml::array *bases = root["baseline"].as_array();
  if (bases == nullptr) return;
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

}  // namespace

TrackingPlan experiment_tracking_plan(const ExperimentSpec &spec, const TrackingPlan &manifest_plan,
                                      const PlantInfo &plant) {
  TrackingPlan plan = manifest_plan;
  if (!spec.tracking_setpoints.empty()) {
    const std::string at = spec.path + ":" + std::to_string(spec.tracking_setpoints_line) +
                           ": [experiment] tracking_setpoints: ";
    if (plant.n_output != 1)
      throw ManifestError(
          at +
          "this older form holds one set point per step, for a plant with one output; the "
          "plant has " +
          std::to_string(plant.n_output) +
          " outputs: give the set points in [tracking] setpoints of the methods' manifests, one "
          "list per output (docs/experiments.md)");
    plan.setpoints.clear();
    for (double r : spec.tracking_setpoints) {
      const std::string problem = setpoint_problem(plant, 0, r);
      if (!problem.empty()) throw ManifestError(at + problem);
      plan.setpoints.push_back({r});
    }
  }
  if (spec.tracking_steps_each > 0) plan.steps_each = spec.tracking_steps_each;
  return plan;
}

ExperimentSpec ExperimentSpec::load(const std::string &path) {
  ExperimentSpec spec;
  spec.path = path;
  const toml::table root = parse_experiment_file(path);
  check_keys(path, root, "", {"experiment", "method", "baseline"});
  spec.name = fs::path(path).stem().string();
  for (uint64_t s = 1; s <= 10; ++s) spec.seeds.push_back(s);
  if (const toml::table *e = root["experiment"].as_table()) read_experiment_table(path, *e, spec);
  read_methods(path, root, spec);
  read_baselines(path, root, spec);
  return spec;
}

}  // namespace aidrl
