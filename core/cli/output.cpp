#include "output.hpp"

#include <aidrl/core/errors.hpp>

#include <cstdio>
#include <filesystem>
#include <system_error>

namespace aidrl::cli {

nlohmann::json unit_json(const PlantInfo &plant) {
  return {{"output_unit", common_unit(plant.output_units)}, {"input_unit", common_unit(plant.input_units)}};
}

namespace {

// One object per output; an EvalResult without per-output figures (an
// evaluation made before they existed) gives none rather than zeros.
nlohmann::json outputs_json(const EvalResult &e, const PlantInfo &plant) {
  nlohmann::json outputs = nlohmann::json::array();
  for (std::size_t i = 0; i < plant.output_names.size() && i < e.output_abs_error_spread.size(); ++i)
    outputs.push_back({{"name", plant.output_names[i]},
                       {"unit", plant.output_units[i]},
                       {"mean_abs_error", e.output_abs_error_spread[i].mean},
                       {"std_abs_error", e.output_abs_error_spread[i].std}});
  return outputs;
}

}  // namespace

nlohmann::json eval_json(const EvalResult &e, const PlantInfo &plant) {
  nlohmann::json j = {{"episodes", e.returns.size()},
                      {"steps_per_episode", e.steps_per_episode},
                      {"mean_return", e.return_spread.mean},
                      {"std_return", e.return_spread.std},
                      {"mean_abs_error", e.abs_error_spread.mean},
                      {"std_abs_error", e.abs_error_spread.std}};
  j.update(unit_json(plant));
  if (plant.n_output > 1) j["outputs"] = outputs_json(e, plant);
  return j;
}

std::string eval_text(const EvalResult &e, const PlantInfo &plant) {
  const std::string unit = unit_suffix(common_unit(plant.output_units));
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "mean return %.4f (std %.4f), mean |e| %.6f%s per step (std %.6f) over %zu episodes",
                e.return_spread.mean, e.return_spread.std, e.abs_error_spread.mean, unit.c_str(),
                e.abs_error_spread.std, e.returns.size());
  std::string text = buf;
  if (plant.n_output < 2) return text;
  text += "; per output:";
  // Names and units are the plant's, of any length: appended, not formatted.
  for (std::size_t i = 0; i < plant.output_names.size() && i < e.output_abs_error_spread.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.6f", e.output_abs_error_spread[i].mean);
    text += (i == 0 ? " " : ", ") + plant.output_names[i] + " " + buf + unit_suffix(plant.output_units[i]);
  }
  return text;
}

void print_json(const nlohmann::json &j) { std::printf("%s\n", j.dump(2).c_str()); }

void claim_output(OutputFile &f, bool force, const char *option) {
  namespace fs = std::filesystem;
  if (f.path.empty()) return;
  std::error_code ec;
  f.existed = fs::symlink_status(f.path, ec).type() != fs::file_type::not_found;
  if (f.existed && !f.given && !force)
    throw Error("'" + f.path + "' already exists in " + fs::absolute(f.path).parent_path().string() +
                " and would be replaced by the default " + option + "; pass --force to replace it, or " +
                option + " PATH to write elsewhere");
}

std::string replaced_note(const OutputFile &f) {
  return f.existed ? " (replaced the file that was there)" : "";
}

}  // namespace aidrl::cli
