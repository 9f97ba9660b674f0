// `aidrl tune`: tunes the prior on a simulation plant and writes the
// manifest with the tuned values filled in, so tuning is done once. A prior
// with one loop per input (p_controller, pi_controller) tunes every loop in
// one search; the values are printed per loop.
#include "cli.hpp"
#include "output.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/tuning.hpp>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace aidrl::cli {

namespace {

struct TuneOptions : ManifestOptions {
  std::string out;
};

// A prior's list parameter with one value per input holds one value per
// loop (loop k drives input k); other values are printed by name.
bool per_loop(const std::vector<double> &values, const PlantInfo &plant) {
  return plant.n_input > 1 && values.size() == plant.n_input;
}

std::string input_name(const PlantInfo &plant, std::size_t k) {
  return k < plant.input_names.size() ? plant.input_names[k] : "input " + std::to_string(k);
}

// {"kp": [..], "tracking_gain": ..}: a list parameter as an array.
nlohmann::json values_json(const PriorValues &values, const Schema &schema) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto &[name, v] : values) {
    const aidrl_param_info *p = schema.find(name);
    j[name] = p != nullptr && p->type == AIDRL_PARAM_REAL ? nlohmann::json(v.at(0)) : nlohmann::json(v);
  }
  return j;
}

// {"kp": .., "ki": ..} of loop k: element k of every per-loop parameter.
nlohmann::json loop_values_json(const PriorValues &values, const PlantInfo &plant, std::size_t k) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto &[name, v] : values)
    if (per_loop(v, plant)) j[name] = v[k];
  return j;
}

// "loops": one object per input with its per-loop values before and after
// (only for a prior with several loops).
nlohmann::json loops_json(const TuneReport &r, const PlantInfo &plant) {
  nlohmann::json loops = nlohmann::json::array();
  for (std::size_t k = 0; k < plant.n_input; ++k)
    loops.push_back({{"input", input_name(plant, k)},
                     {"parameters_before", loop_values_json(r.before, plant, k)},
                     {"parameters_after", loop_values_json(r.after, plant, k)}});
  return loops;
}

// Adds each output's tuning cost to its object in j["outputs"] (which the
// evaluation figures may have created already).
void add_output_costs(nlohmann::json &j, const TuneReport &r, const PlantInfo &plant) {
  if (plant.n_output < 2 || r.output_cost_after.size() != plant.n_output) return;
  if (!j.contains("outputs")) {
    j["outputs"] = nlohmann::json::array();
    for (std::size_t i = 0; i < plant.n_output; ++i)
      j["outputs"].push_back({{"name", plant.output_names.at(i)}, {"unit", plant.output_units.at(i)}});
  }
  for (std::size_t i = 0; i < plant.n_output; ++i) {
    j["outputs"][i]["tuning_cost_before"] = r.output_cost_before.at(i);
    j["outputs"][i]["tuning_cost_after"] = r.output_cost_after.at(i);
  }
}

void print_tune_json(const TuneOptions &o, Session &session, const TuneReport &r) {
  const PlantInfo &plant = session.plant().info();
  const Schema &schema = session.prior()->library().schema();
  nlohmann::json j{{"manifest", o.manifest},
                   {"out", o.out},
                   {"prior", session.prior()->library().name()},
                   {"tuning_plant", r.plant_name},
                   {"parameters_before", values_json(r.before, schema)},
                   {"parameters_after", values_json(r.after, schema)},
                   {"tuning_cost_before", r.cost_before},
                   {"tuning_cost_after", r.cost_after}};
  j.update(unit_json(plant));
  if (plant.n_input > 1) j["loops"] = loops_json(r, plant);
  if (r.eval_after) {
    j["before"] = eval_json(*r.eval_before, plant);
    j.update(eval_json(*r.eval_after, plant));
  }
  add_output_costs(j, r, plant);
  print_json(j);
}

void print_value_change(const std::string &label, double before, double after, const char *indent) {
  std::printf("%s%-14s %12.6g -> %-12.6g\n", indent, label.c_str(), before, after);
}

// The values before -> after: per loop for a prior with several loops,
// then the others by name ("name[k]" for the elements of other lists).
void print_values(const TuneReport &r, const PlantInfo &plant) {
  const auto before_of = [&](const std::string &name, std::size_t k, double after) {
    auto it = r.before.find(name);
    return it == r.before.end() || k >= it->second.size() ? after : it->second[k];
  };
  if (plant.n_input > 1)
    for (std::size_t k = 0; k < plant.n_input; ++k) {
      std::printf("  loop %zu (input %s):\n", k, input_name(plant, k).c_str());
      for (const auto &[name, after] : r.after)
        if (per_loop(after, plant)) print_value_change(name, before_of(name, k, after[k]), after[k], "    ");
    }
  for (const auto &[name, after] : r.after) {
    if (per_loop(after, plant)) continue;
    for (std::size_t k = 0; k < after.size(); ++k) {
      const std::string label = after.size() == 1 ? name : name + "[" + std::to_string(k) + "]";
      print_value_change(label, before_of(name, k, after[k]), after[k], "  ");
    }
  }
}

void print_costs(const TuneReport &r, const PlantInfo &plant) {
  const std::string unit = unit_suffix(common_unit(plant.output_units));
  std::printf("  tuning cost (mean |e| per step on the tuning episodes%s): %.6f -> %.6f%s\n",
              plant.n_output > 1 ? ", summed over outputs" : "", r.cost_before, r.cost_after, unit.c_str());
  if (plant.n_output < 2 || r.output_cost_after.size() != plant.n_output) return;
  for (std::size_t i = 0; i < plant.n_output; ++i)
    std::printf("    %-12s %.6f -> %.6f%s\n", plant.output_names.at(i).c_str(), r.output_cost_before.at(i),
                r.output_cost_after.at(i), unit_suffix(plant.output_units.at(i)).c_str());
}

void print_tune_text(const TuneOptions &o, Session &session, const TuneReport &r) {
  const PlantInfo &plant = session.plant().info();
  std::printf("%s: tuned prior '%s' on plant '%s'\n", o.manifest.c_str(),
              session.prior()->library().name().c_str(), r.plant_name.c_str());
  print_values(r, plant);
  print_costs(r, plant);
  if (r.eval_after) {
    std::printf("  evaluation set before: %s\n", eval_text(*r.eval_before, plant).c_str());
    std::printf("  evaluation set after:  %s\n", eval_text(*r.eval_after, plant).c_str());
  }
  std::printf("tuned manifest written to %s\n", o.out.c_str());
}

void run_tune(TuneOptions o) {
  if (!o.json) default_logger().set_min_level(AIDRL_LOG_INFO);  // the tuner's progress lines
  install_stop_handlers();                                      // before the plant is opened
  auto session = open_session(load_manifest(o), o);
  const TuneReport r = tune_prior(*session);
  if (o.out.empty()) {
    const fs::path m(o.manifest);
    o.out = (m.parent_path() / (m.stem().string() + ".tuned.toml")).string();
  }
  write_file_atomic(o.out, session->resolved_manifest_with_prior(r.after));
  if (o.json)
    print_tune_json(o, *session, r);
  else
    print_tune_text(o, *session, r);
}

}  // namespace

void add_tune_command(CLI::App &app) {
  auto o = std::make_shared<TuneOptions>();
  CLI::App *cmd =
      app.add_subcommand("tune", "Tune the prior on a simulation plant and write the tuned manifest");
  add_manifest_options(*cmd, *o);
  cmd->add_option("--out", o->out, "Tuned manifest to write (default: <manifest>.tuned.toml beside it)");
  cmd->callback([o] { run_tune(*o); });
}

}  // namespace aidrl::cli
