#include <aidrl/core/errors.hpp>
#include <aidrl/core/random.hpp>
#include <aidrl/core/session.hpp>

#include "schema_builder.hpp"

#include <cstdio>

namespace aidrl {

const Schema &training_schema() {
  static const Schema schema =
      detail::SchemaBuilder("[training]")
          .integer("seed", 1, 0, 9.2e18, "", "Seed of the run: set points, initial states, plant noise and the learner.")
          .integer("total_steps", 50000, 0, 1e12, "steps", "Environment steps (samples) to train for.")
          .integer("episodes_per_update", 5, 1, 1e6, "episodes",
                   "M: episodes, each with its own set point, collected per learner update (docs/canonical-task.md: 5).")
          .integer("eval_every", 5000, 0, 1e12, "steps",
                   "Evaluate on the fixed set every this many steps, and at step 0 and at the end (0: only then).")
          .integer("checkpoint_every", 0, 0, 1e12, "steps",
                   "Write a checkpoint every this many steps (0: at every evaluation). Always at the end.")
          .build();
  return schema;
}

const Schema &tuning_schema() {
  static const Schema schema =
      detail::SchemaBuilder("[tuning]")
          .integer("seed", 1, 0, 9.2e18, "", "Seed of the tuning episodes (set points and initial states, drawn like "
                                             "training episodes) and of a stochastic tuning algorithm.")
          .integer("episodes", 20, 1, 1e6, "episodes", "Number of closed-loop episodes the tuning cost averages over.")
          .integer("episode_steps", 0, 0, 1e9, "steps", "Steps per tuning episode (0: the task's episode_steps).")
          .build();
  return schema;
}

// `path = [...]` of the resolved [plugins] section: the folders, absolute,
// as TOML basic strings.
static std::string plugin_path_toml(const std::vector<std::string> &dirs) {
  std::string out = "path = [";
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    out += i == 0 ? "\"" : ", \"";
    for (const unsigned char c : dirs[i]) {
      if (c == '"' || c == '\\') {
        out += '\\';
        out += static_cast<char>(c);
      } else if (c < 0x20 || c == 0x7f) {
        char esc[8];
        std::snprintf(esc, sizeof esc, "\\u%04x", c);
        out += esc;
      } else {
        out += static_cast<char>(c);
      }
    }
    out += '"';
  }
  return out + "]\n";
}

uint64_t learner_seed(uint64_t training_seed) { return splitmix64(training_seed ^ 0x6C6561726E6572ull); }

Session::Session(Manifest manifest, SessionOptions options)
    : manifest_(std::move(manifest)),
      logger_(options.logger ? options.logger : &default_logger()),
      stop_(options.stop) {
  // The manifest's folder is searched only when its [plugins] path names it:
  // a manifest in a folder others can write must not run their code.
  const std::vector<std::string> manifest_dirs =
      options.use_manifest_plugin_path ? manifest_plugin_dirs(manifest_) : std::vector<std::string>{};
  const PluginSearchPath search = PluginSearchPath::standard(options.plugin_dirs, manifest_dirs);
  if (!manifest_dirs.empty()) resolved_.push_back({"plugins", "", nullptr, ParamSet{}, plugin_path_toml(manifest_dirs)});

  auto load_section = [&](const std::string &section, int32_t kind) {
    const std::string name = manifest_.plugin_of(section);
    check_plugin_name(name, manifest_.location(section, "plugin") + ": [" + section + "] plugin");
    auto lib = load_plugin(search, name, kind, manifest_.path() + ": [" + section + "]");
    // [prior] may hold a [prior.tuning_plant] subtable, [task] an ensemble;
    // the core reads those itself.
    const std::vector<std::string> reserved =
        section == "prior" ? std::vector<std::string>{"plugin", "tuning_plant"} : std::vector<std::string>{"plugin"};
    ParamSet values = manifest_.resolve(section, lib->schema(), reserved);
    resolved_.push_back({section, name, &lib->schema(), values, {}});
    return std::make_pair(lib, values);
  };

  // Validate everything before creating anything, so a typo in [learner]
  // is reported before a real-time plant is opened.
  auto plant_part = load_section("plant", AIDRL_KIND_PLANT);
  std::optional<std::pair<std::shared_ptr<PluginLibrary>, ParamSet>> prior_part, learner_part;
  if (manifest_.has_section("prior")) prior_part = load_section("prior", AIDRL_KIND_PRIOR);
  if (manifest_.has_section("learner")) learner_part = load_section("learner", AIDRL_KIND_LEARNER);
  std::optional<std::pair<std::shared_ptr<PluginLibrary>, ParamSet>> tuning_part;
  if (manifest_.has_section("prior.tuning_plant")) tuning_part = load_section("prior.tuning_plant", AIDRL_KIND_PLANT);
  ParamSet task_values = manifest_.resolve("task", task_schema(), {"ensemble"});
  training_ = manifest_.resolve("training", training_schema(), {});
  evaluation_ = manifest_.resolve("evaluation", evaluation_schema(), {});
  ParamSet safety_values = manifest_.resolve("safety", safety_schema(), {});
  tuning_ = manifest_.resolve("tuning", tuning_schema(), {});
  const std::vector<ManifestRange> ensemble = manifest_.ranges("task", "ensemble");
  std::string ensemble_text;
  for (const ManifestRange &r : ensemble) {
    ParamValue lims;
    lims.type = AIDRL_PARAM_REAL_LIST;
    lims.list = {r.lo, r.hi};
    ensemble_text += (ensemble_text.empty() ? "" : ", ") + r.name + " = " + format_value(lims);
  }
  if (!ensemble_text.empty()) ensemble_text = "ensemble = { " + ensemble_text + " }\n";
  resolved_.push_back({"task", "", &task_schema(), task_values, ensemble_text});
  resolved_.push_back({"training", "", &training_schema(), training_, {}});
  // The resolved manifest lives in a run folder: its paths must be absolute.
  ParamSet evaluation_resolved = evaluation_;
  {
    ParamValue episodes = evaluation_.at("episodes");
    episodes.text = manifest_.resolve_path(episodes.text);
    evaluation_resolved.set("episodes", episodes);
  }
  resolved_.push_back({"evaluation", "", &evaluation_schema(), evaluation_resolved, {}});
  resolved_.push_back({"safety", "", &safety_schema(), safety_values, {}});
  resolved_.push_back({"tuning", "", &tuning_schema(), tuning_, {}});

  plant_ = std::make_unique<Plant>(plant_part.first, plant_part.second, logger_, stop_);
  task_ = Task::from_params(task_values, plant_->info(), manifest_.path());
  for (const ManifestRange &range : ensemble) {
    if (!plant_->can_vary(range.name)) {
      std::string varying;
      for (const aidrl_param_info *p : plant_part.first->schema().params)
        if (plant_->can_vary(p->name)) varying += (varying.empty() ? "" : ", ") + std::string(p->name);
      throw ManifestError(manifest_.path() + ":" + std::to_string(range.line) + ": [task] ensemble." + range.name +
                          ": plant '" + plant_part.first->name() + "' does not let '" + range.name +
                          "' vary between episodes" + (varying.empty() ? " (it varies none)" : "; it varies: " + varying));
    }
    task_.ensemble.push_back({range.name, range.lo, range.hi, plant_part.second.real(range.name)});
  }
  safety_ = std::make_unique<SafetySupervisor>(safety_values, plant_->info(), logger_);
  if (tuning_part) {
    tuning_plant_ = std::make_unique<Plant>(tuning_part->first, tuning_part->second, logger_, stop_);
    if (!tuning_plant_->info().simulator)
      throw ManifestError(manifest_.path() + ": [prior.tuning_plant] plugin '" + tuning_part->first->name() +
                          "' is not a simulator; tuning needs a plant that can be reset to a given state");
  }
  if (prior_part) prior_ = std::make_unique<Prior>(prior_part->first, prior_part->second, plant_->info(), logger_, stop_);
  if (learner_part) {
    aidrl_learner_config config{};
    config.struct_size = sizeof config;
    config.n_obs = task_.n_obs(plant_->info());  // after the task options
    config.n_action = plant_->info().n_input;
    config.residual = prior_ ? 1 : 0;
    config.seed = learner_seed(seed());
    config.steps_per_update =
        static_cast<uint32_t>(training_.integer("episodes_per_update") * task_.episode_steps);
    learner_ = std::make_unique<Learner>(learner_part->first, learner_part->second, config, logger_, stop_);
  }
  loop_ = std::make_unique<ClosedLoop>(*plant_, prior_.get(), learner_.get(), task_, safety_.get());
}

void Session::restore_nominal_plant() {
  for (const EnsembleRange &e : task_.ensemble) plant_->set_param(e.name, e.nominal);
}

const ParamSet *Session::prior_params() const {
  for (const ResolvedSection &s : resolved_)
    if (s.name == "prior") return &s.values;
  return nullptr;
}

const ParamSet *Session::learner_params() const {
  for (const ResolvedSection &s : resolved_)
    if (s.name == "learner") return &s.values;
  return nullptr;
}

std::string Session::resolved_manifest_with_prior(const std::map<std::string, double> &values) const {
  std::vector<ResolvedSection> sections = resolved_;
  for (ResolvedSection &s : sections) {
    if (s.name != "prior") continue;
    for (const auto &[name, v] : values) {
      ParamValue pv = s.values.at(name);
      pv.number = v;
      s.values.set(name, pv);
    }
  }
  return format_resolved_manifest(sections, "Resolved from " + manifest_.path() +
                                                " by aidrl tune: the prior's tuned values filled in.");
}

Session::~Session() {
  // Destroy in reverse order of dependence: the loop, the learner and prior,
  // then the plant (which leaves a device safe).
  loop_.reset();
  learner_.reset();
  prior_.reset();
  tuning_plant_.reset();
  plant_.reset();
}

const std::vector<EvalEpisode> &Session::eval_episodes() {
  if (!eval_episodes_) {
    const std::string path = manifest_.resolve_path(evaluation_.text("episodes"));
    eval_episodes_ = load_eval_episodes(path, plant_->info());
  }
  return *eval_episodes_;
}

EvalResult Session::evaluate() {
  const auto &episodes = eval_episodes();
  restore_nominal_plant();
  // A real-time plant's evaluation ends within a sample of a stop request (an
  // evaluation on a rig lasts hours); a simulator's runs to its end, which
  // is quick, so a trainer stopped during one still logs a whole figure.
  const StopFlag *stop = plant_->info().realtime ? stop_ : nullptr;
  return aidrl::evaluate(*loop_, episodes, task_.episode_steps, static_cast<uint64_t>(evaluation_.integer("seed")),
                         stop);
}

std::string Session::resolved_manifest() const {
  return format_resolved_manifest(resolved_, "Resolved from " + manifest_.path() +
                                                 " by aidrl: every value that ran, defaults included.");
}

}  // namespace aidrl
