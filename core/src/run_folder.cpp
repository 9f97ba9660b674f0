#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>

#include "run_folder.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace fs = std::filesystem;

namespace aidrl::detail {

namespace {

std::string run_info_path(const ExperimentUnit &u) { return (fs::path(u.dir) / "run.json").string(); }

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

void write_run_info(const ExperimentSpec &spec, const ExperimentUnit &unit, const std::string &status) {
  write_file_atomic(run_info_path(unit), run_info(spec, unit, status).dump(2) + "\n");
}

void write_failed_run_info(const ExperimentSpec &spec, const ExperimentUnit &unit, const std::string &error) {
  nlohmann::json info = run_info(spec, unit, "failed");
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

void write_baseline_result(const std::string &dir, const ExperimentBaseline &b, const EvalResult &r) {
  nlohmann::json j{{"name", b.id},
                   {"label", b.label},
                   {"manifest", b.manifest},
                   {"episodes", r.returns.size()},
                   {"mean_return", r.return_spread.mean},
                   {"std_return", r.return_spread.std},
                   {"mean_abs_error_cm", r.abs_error_spread.mean},
                   {"std_abs_error_cm", r.abs_error_spread.std},
                   {"returns", r.returns}};
  write_file_atomic((fs::path(dir) / "baseline.json").string(), j.dump(2) + "\n");
}

}  // namespace aidrl::detail
