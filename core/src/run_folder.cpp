#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/units.hpp>

#include "run_folder.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace fs = std::filesystem;

namespace aidrl::detail {

namespace {

std::string run_info_path(const ExperimentUnit &u) { return (fs::path(u.dir) / "run.json").string(); }

nlohmann::json signals_json(const std::vector<std::string> &names, const std::vector<std::string> &units) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < names.size(); ++i)
    out.push_back({{"name", names[i]}, {"unit", i < units.size() ? units[i] : ""}});
  return out;
}

// The plant's signals as run.json and baseline.json record them.
void add_plant_signals(const PlantInfo &plant, nlohmann::json &j) {
  j["output_unit"] = common_unit(plant.output_units);
  j["input_unit"] = common_unit(plant.input_units);
  j["outputs"] = signals_json(plant.output_names, plant.output_units);
  j["inputs"] = signals_json(plant.input_names, plant.input_units);
}

// Without the plant at hand (a status update), the signals already recorded.
void keep_plant_signals(const std::string &path, nlohmann::json &j) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return;
  try {
    const nlohmann::json old = nlohmann::json::parse(read_file(path));
    for (const char *key : {"output_unit", "input_unit", "outputs", "inputs"})
      if (old.contains(key)) j[key] = old[key];
  } catch (const std::exception &) {
    // An unreadable run.json is replaced; check_same_settings reports it where it matters.
  }
}

nlohmann::json run_info(const ExperimentSpec &spec, const ExperimentUnit &u, const std::string &status) {
  nlohmann::json overrides = nlohmann::json::object();
  for (const auto &[k, v] : u.method->overrides) overrides[k] = v;
  return {{"experiment", spec.name},         {"experiment_file", fs::absolute(spec.path).string()},
          {"method", u.method->id},          {"label", u.method->label},
          {"manifest", u.method->manifest},  {"seed", u.seed},
          {"total_steps", spec.total_steps}, {"eval_every", spec.eval_every},
          {"overrides", overrides},          {"status", status}};
}

}  // namespace

void write_run_info(const ExperimentSpec &spec, const ExperimentUnit &unit, const std::string &status,
                    const PlantInfo *plant) {
  nlohmann::json info = run_info(spec, unit, status);
  if (plant != nullptr)
    add_plant_signals(*plant, info);
  else
    keep_plant_signals(run_info_path(unit), info);
  write_file_atomic(run_info_path(unit), info.dump(2) + "\n");
}

void write_failed_run_info(const ExperimentSpec &spec, const ExperimentUnit &unit, const std::string &error) {
  nlohmann::json info = run_info(spec, unit, "failed");
  keep_plant_signals(run_info_path(unit), info);
  info["error"] = error;
  write_file_atomic(run_info_path(unit), info.dump(2) + "\n");
}

// A run folder made with other settings (steps, overrides, manifest) is not
// this unit: skipping or resuming it would mix two experiments.
void check_same_settings(const ExperimentSpec &spec, const ExperimentUnit &u) {
  const fs::path info = run_info_path(u);
  std::error_code ec;
  if (!fs::is_regular_file(info, ec)) return;
  nlohmann::json old;
  try {
    old = nlohmann::json::parse(read_file(info.string()));
  } catch (const std::exception &e) {
    throw DataError(info.string() + " is not readable JSON (" + e.what() +
                    "); remove the run folder to retrain it");
  }
  const nlohmann::json now = run_info(spec, u, "");
  for (const char *key : {"manifest", "seed", "total_steps", "eval_every", "overrides"}) {
    if (old.value(key, nlohmann::json()) != now[key])
      throw Error("run folder " + u.dir + " was made with another " + key + " (" +
                  old.value(key, nlohmann::json()).dump() + ", now " + now[key].dump() +
                  "); remove it, or choose another --out, to train this experiment");
  }
}

bool unit_finished(const ExperimentUnit &unit) {
  std::error_code ec;
  return fs::is_regular_file(fs::path(unit.dir) / "final.ckpt", ec);
}

void write_baseline_result(const std::string &dir, const ExperimentBaseline &b, const EvalResult &r,
                           const PlantInfo *plant) {
  nlohmann::json j{{"name", b.id},
                   {"label", b.label},
                   {"manifest", b.manifest},
                   {"episodes", r.returns.size()},
                   {"mean_return", r.return_spread.mean},
                   {"std_return", r.return_spread.std},
                   {"mean_abs_error", r.abs_error_spread.mean},
                   {"std_abs_error", r.abs_error_spread.std},
                   {"returns", r.returns}};
  if (plant != nullptr) {
    add_plant_signals(*plant, j);
    if (plant->n_output > 1)
      for (std::size_t i = 0; i < r.output_abs_error_spread.size() && i < j["outputs"].size(); ++i) {
        j["outputs"][i]["mean_abs_error"] = r.output_abs_error_spread[i].mean;
        j["outputs"][i]["std_abs_error"] = r.output_abs_error_spread[i].std;
      }
  }
  write_file_atomic((fs::path(dir) / "baseline.json").string(), j.dump(2) + "\n");
}

}  // namespace aidrl::detail
