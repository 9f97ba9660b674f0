#include <aidrl/core/errors.hpp>
#include <aidrl/core/random.hpp>
#include <aidrl/core/session.hpp>

#include <cstdio>

namespace aidrl {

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

namespace {

// A plugin section's library and its values, validated against its schema.
struct LoadedSection {
  std::shared_ptr<PluginLibrary> lib;
  ParamSet values;
};

// The section's file parameters (AIDRL_PARAM_FLAG_PATH) made absolute
// against the manifest's folder, as the core's own paths are: a plugin
// then reads the file the manifest means, from whatever folder it runs in.
ParamSet with_resolved_file_params(const Manifest &manifest, ParamSet values, const Schema &schema) {
  for (const aidrl_param_info *p : schema.params) {
    if (p->type != AIDRL_PARAM_STRING || (p->flags & AIDRL_PARAM_FLAG_PATH) == 0 || !values.has(p->name))
      continue;
    ParamValue v = values.at(p->name);
    if (v.text.empty()) continue;
    v.text = manifest.resolve_path(v.text);
    values.set(p->name, v);
  }
  return values;
}

// Loads the plugin a section names and validates the section's values,
// recording them for the resolved manifest.
LoadedSection load_section(const Manifest &manifest, const PluginSearchPath &search,
                           const std::string &section, int32_t kind, std::vector<ResolvedSection> &resolved) {
  const std::string name = manifest.plugin_of(section);
  check_plugin_name(name, manifest.location(section, "plugin") + ": [" + section + "] plugin");
  auto lib = load_plugin(search, name, kind, manifest.path() + ": [" + section + "]");
  // [prior] may hold a [prior.tuning_plant] subtable, [task] an ensemble;
  // the core reads those itself.
  const std::vector<std::string> reserved = section == "prior"
                                                ? std::vector<std::string>{"plugin", "tuning_plant"}
                                                : std::vector<std::string>{"plugin"};
  ParamSet values =
      with_resolved_file_params(manifest, manifest.resolve(section, lib->schema(), reserved), lib->schema());
  resolved.push_back({section, name, &lib->schema(), values, {}});
  return {lib, values};
}

// The resolved [task] section's `ensemble = { ... }` line ("" without one).
std::string ensemble_toml(const std::vector<ManifestRange> &ensemble) {
  std::string text;
  for (const ManifestRange &r : ensemble) {
    ParamValue lims;
    lims.type = AIDRL_PARAM_REAL_LIST;
    lims.list = {r.lo, r.hi};
    text += (text.empty() ? "" : ", ") + r.name + " = " + format_value(lims);
  }
  return text.empty() ? text : "ensemble = { " + text + " }\n";
}

// The resolved manifest lives in a run folder: its paths must be absolute
// (an empty `episodes`, a drawn set, stays empty).
ParamSet with_absolute_paths(const Manifest &manifest, const ParamSet &evaluation) {
  ParamSet resolved = evaluation;
  ParamValue episodes = evaluation.at("episodes");
  if (episodes.text.empty()) return resolved;
  episodes.text = manifest.resolve_path(episodes.text);
  resolved.set("episodes", episodes);
  return resolved;
}

// The [task] ensemble as the plant will vary it; throws ManifestError for
// a parameter the plant does not let vary, naming those it does.
std::vector<EnsembleRange> checked_ensemble(const std::vector<ManifestRange> &ensemble, const Plant &plant,
                                            const LoadedSection &plant_section, const std::string &path) {
  std::vector<EnsembleRange> out;
  for (const ManifestRange &range : ensemble) {
    if (!plant.can_vary(range.name)) {
      std::string varying;
      for (const aidrl_param_info *p : plant_section.lib->schema().params)
        if (plant.can_vary(p->name)) varying += (varying.empty() ? "" : ", ") + std::string(p->name);
      throw ManifestError(path + ":" + std::to_string(range.line) + ": [task] ensemble." + range.name +
                          ": plant '" + plant_section.lib->name() + "' does not let '" + range.name +
                          "' vary between episodes" +
                          (varying.empty() ? " (it varies none)" : "; it varies: " + varying));
    }
    out.push_back({range.name, range.lo, range.hi, plant_section.values.real(range.name)});
  }
  return out;
}

}  // namespace

// Everything a manifest asks for, validated, before anything is created.
struct Session::Sections {
  LoadedSection plant;
  std::optional<LoadedSection> prior, learner, tuning_plant;
  ParamSet task, safety;
  std::vector<ManifestRange> ensemble;
};

Session::Session(Manifest manifest, SessionOptions options)
    : manifest_(std::move(manifest)),
      logger_(options.logger ? options.logger : &default_logger()),
      stop_(options.stop) {
  // Validate everything before creating anything, so a typo in [learner]
  // is reported before a real-time plant is opened.
  const Sections sections = validate_sections(options);
  create_instances(sections);
}

Session::Sections Session::validate_sections(const SessionOptions &options) {
  // The manifest's folder is searched only when its [plugins] path names it:
  // a manifest in a folder others can write must not run their code.
  const std::vector<std::string> manifest_dirs =
      options.use_manifest_plugin_path ? manifest_plugin_dirs(manifest_) : std::vector<std::string>{};
  const PluginSearchPath search = PluginSearchPath::standard(options.plugin_dirs, manifest_dirs);
  if (!manifest_dirs.empty())
    resolved_.push_back({"plugins", "", nullptr, ParamSet{}, plugin_path_toml(manifest_dirs)});

  Sections s{load_section(manifest_, search, "plant", AIDRL_KIND_PLANT, resolved_), {}, {}, {}, {}, {}, {}};
  if (manifest_.has_section("prior"))
    s.prior = load_section(manifest_, search, "prior", AIDRL_KIND_PRIOR, resolved_);
  if (manifest_.has_section("learner"))
    s.learner = load_section(manifest_, search, "learner", AIDRL_KIND_LEARNER, resolved_);
  if (manifest_.has_section("prior.tuning_plant"))
    s.tuning_plant = load_section(manifest_, search, "prior.tuning_plant", AIDRL_KIND_PLANT, resolved_);
  s.task = manifest_.resolve("task", task_schema(), {"ensemble"});
  training_ = manifest_.resolve("training", training_schema(), {});
  evaluation_ = manifest_.resolve("evaluation", evaluation_schema(), {});
  s.safety = manifest_.resolve("safety", safety_schema(), {});
  tuning_ = manifest_.resolve("tuning", tuning_schema(), {});
  s.ensemble = manifest_.ranges("task", "ensemble");
  // [tracking]'s keys and types now; its values need the plant (create_instances).
  manifest_.resolve("tracking", tracking_schema(), {"setpoints"});
  manifest_.number_rows("tracking", "setpoints");
  resolved_.push_back({"task", "", &task_schema(), s.task, ensemble_toml(s.ensemble)});
  resolved_.push_back({"training", "", &training_schema(), training_, {}});
  resolved_.push_back(
      {"evaluation", "", &evaluation_schema(), with_absolute_paths(manifest_, evaluation_), {}});
  resolved_.push_back({"safety", "", &safety_schema(), s.safety, {}});
  resolved_.push_back({"tuning", "", &tuning_schema(), tuning_, {}});
  return s;
}

void Session::create_instances(const Sections &s) {
  plant_ = std::make_unique<Plant>(s.plant.lib, s.plant.values, logger_, stop_);
  task_ = Task::from_params(s.task, plant_->info(), manifest_.path());
  for (EnsembleRange &range : checked_ensemble(s.ensemble, *plant_, s.plant, manifest_.path()))
    task_.ensemble.push_back(std::move(range));
  set_tracking(tracking_plan(manifest_, plant_->info(), task_));
  safety_ = std::make_unique<SafetySupervisor>(s.safety, plant_->info(), logger_);
  if (s.tuning_plant) {
    tuning_plant_ = std::make_unique<Plant>(s.tuning_plant->lib, s.tuning_plant->values, logger_, stop_);
    if (!tuning_plant_->info().simulator)
      throw ManifestError(manifest_.path() + ": [prior.tuning_plant] plugin '" + s.tuning_plant->lib->name() +
                          "' is not a simulator; tuning needs a plant that can be reset to a given state");
  }
  if (s.prior)
    prior_ = std::make_unique<Prior>(s.prior->lib, s.prior->values, plant_->info(), logger_, stop_);
  if (s.learner) {
    aidrl_learner_config config{};
    config.struct_size = sizeof config;
    config.n_obs = task_.n_obs(plant_->info());  // after the task options
    config.n_action = plant_->info().n_input;
    config.residual = prior_ ? 1 : 0;
    config.seed = learner_seed(seed());
    config.steps_per_update =
        static_cast<uint32_t>(training_.integer("episodes_per_update") * task_.episode_steps);
    learner_ = std::make_unique<Learner>(s.learner->lib, s.learner->values, config, logger_, stop_);
  }
  loop_ = std::make_unique<ClosedLoop>(*plant_, prior_.get(), learner_.get(), task_, safety_.get());
}

void Session::set_tracking(TrackingPlan plan) {
  tracking_ = std::move(plan);
  ResolvedSection section{"tracking", "", &tracking_schema(), ParamSet{},
                          tracking_toml(tracking_, plant_->info())};
  for (ResolvedSection &s : resolved_)
    if (s.name == "tracking") {
      s = std::move(section);
      return;
    }
  resolved_.push_back(std::move(section));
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

std::string Session::resolved_manifest_with_prior(
    const std::map<std::string, std::vector<double>> &values) const {
  std::vector<ResolvedSection> sections = resolved_;
  for (ResolvedSection &s : sections) {
    if (s.name != "prior") continue;
    for (const auto &[name, v] : values) {
      ParamValue pv = s.values.at(name);
      const bool list = pv.type == AIDRL_PARAM_REAL_LIST || pv.type == AIDRL_PARAM_INT_LIST;
      if (list)
        pv.list = v;  // one value per loop: the tuned manifest spells every loop out
      else
        pv.number = v.at(0);
      s.values.set(name, pv);
    }
  }
  return format_resolved_manifest(
      sections, "Resolved from " + manifest_.path() + " by aidrl tune: the prior's tuned values filled in.");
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
    const std::string &episodes = evaluation_.text("episodes");
    if (episodes.empty())  // a set drawn from the task's ranges (docs/evaluation-set.md)
      eval_episodes_ =
          draw_eval_episodes(task_, plant_->info(), static_cast<int>(evaluation_.integer("count")),
                             static_cast<uint64_t>(evaluation_.integer("draw_seed")));
    else
      eval_episodes_ = load_eval_episodes(manifest_.resolve_path(episodes), plant_->info());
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
  return aidrl::evaluate(*loop_, episodes, task_.episode_steps,
                         static_cast<uint64_t>(evaluation_.integer("seed")), stop);
}

std::string Session::resolved_manifest() const {
  return format_resolved_manifest(
      resolved_, "Resolved from " + manifest_.path() + " by aidrl: every value that ran, defaults included.");
}

}  // namespace aidrl
