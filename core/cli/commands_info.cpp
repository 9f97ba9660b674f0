// `aidrl plugins` and `aidrl describe`: what is installed and what each
// plugin (or core section) takes, read from the static descriptors without
// creating an instance; and `aidrl describe MANIFEST`, the task a manifest
// resolves to (that one opens the session: the plant declares the ranges).
#include "cli.hpp"
#include "output.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/evaluation.hpp>
#include <aidrl/core/plugin_library.hpp>
#include <aidrl/core/quote.hpp>
#include <aidrl/core/safety.hpp>
#include <aidrl/core/session.hpp>
#include <aidrl/core/task.hpp>
#include <aidrl/sdk/format.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

namespace aidrl::cli {

namespace {

struct InfoOptions {
  std::vector<std::string> plugin_dirs;
  bool json = false;
  bool markdown = false;
  std::string name;                    ///< plugin, core section or manifest path
  std::vector<std::string> overrides;  ///< --set, for a manifest
};

// The current folder is not searched: `aidrl plugins` run in a folder others
// can write must not load what they left there. --plugin-path . asks for it.
PluginSearchPath search_path(const InfoOptions &o) { return PluginSearchPath::standard(o.plugin_dirs); }

// "from build tree /x" : where a listed plugin was found and why that folder is searched.
std::string found_in(const FoundPlugin &f) {
  return std::string("from ") + origin_name(f.folder.origin) + " " + f.folder.dir;
}

std::string range_text(const aidrl_param_info &p) {
  if (p.type == AIDRL_PARAM_STRING) return p.choices ? p.choices : "";
  if (p.type == AIDRL_PARAM_BOOL) return "true|false";
  const bool lo = std::isfinite(p.min_value), hi = std::isfinite(p.max_value);
  if (!lo && !hi) return "";
  const bool integral = p.type == AIDRL_PARAM_INT || p.type == AIDRL_PARAM_INT_LIST;
  auto num = [&](double v) { return display_number(v, integral); };
  return "[" + (lo ? num(p.min_value) : std::string("-inf")) + ", " +
         (hi ? num(p.max_value) : std::string("inf")) + "]";
}

// The default as a person writes it in a manifest ("150.0", not format_value's "1.5e+02").
std::string default_text(const aidrl_param_info &p) {
  if (p.flags & AIDRL_PARAM_FLAG_OPTIONAL) return "(unset)";
  Schema s;
  s.params.push_back(&p);
  const ParamValue v = ParamSet::defaults(s).at(p.name);
  if (v.type == AIDRL_PARAM_REAL) return display_number(v.number, false);
  if (v.type != AIDRL_PARAM_REAL_LIST) return format_value(v);
  std::string out = "[";
  for (std::size_t i = 0; i < v.list.size(); ++i) out += (i ? ", " : "") + display_number(v.list[i], false);
  return out + "]";
}

void describe_schema(const std::string &title, const std::string &subtitle, const Schema &schema,
                     const InfoOptions &o) {
  if (o.json) {
    nlohmann::json params = nlohmann::json::array();
    for (const aidrl_param_info *p : schema.params)
      params.push_back({{"name", p->name},
                        {"type", param_type_name(p->type)},
                        {"default", default_text(*p)},
                        {"range", range_text(*p)},
                        {"unit", p->unit},
                        {"doc", p->doc},
                        {"varies", (p->flags & AIDRL_PARAM_FLAG_VARIES) != 0}});
    print_json({{"name", title}, {"description", subtitle}, {"parameters", params}});
    return;
  }
  if (o.markdown) {
    std::printf(
        "### %s\n\n%s\n\n| key | type | default | range | unit | description |\n|---|---|---|---|---|---|\n",
        title.c_str(), subtitle.c_str());
    // A '|' inside a cell would end it: escape it.
    auto cell = [](std::string text) {
      for (std::size_t i = text.find('|'); i != std::string::npos; i = text.find('|', i + 2))
        text.replace(i, 1, "\\|");
      return text;
    };
    for (const aidrl_param_info *p : schema.params)
      std::printf("| `%s` | %s | `%s` | %s | %s | %s%s |\n", p->name, param_type_name(p->type),
                  cell(default_text(*p)).c_str(), cell(range_text(*p)).c_str(), cell(p->unit).c_str(),
                  cell(p->doc).c_str(),
                  (p->flags & AIDRL_PARAM_FLAG_VARIES) ? " May vary per episode (ensembles)." : "");
    std::printf("\n");
    return;
  }
  std::printf("%s\n  %s\n\n", title.c_str(), subtitle.c_str());
  if (schema.params.empty()) std::printf("  (no parameters)\n");
  for (const aidrl_param_info *p : schema.params) {
    std::printf("  %-22s %-16s default %-18s %s %s\n", p->name, param_type_name(p->type),
                default_text(*p).c_str(), range_text(*p).c_str(), p->unit);
    std::printf("      %s%s\n", p->doc,
                (p->flags & AIDRL_PARAM_FLAG_VARIES) ? " (may vary per episode)" : "");
  }
}

// One plugin found on the path: its descriptor (a line, or an entry of
// list), or why it does not load.
void list_plugin(const FoundPlugin &found, bool json, nlohmann::json &list) {
  const nlohmann::json where = {
      {"path", found.path}, {"folder", found.folder.dir}, {"origin", origin_key(found.folder.origin)}};
  try {
    auto lib = PluginLibrary::open(found.path);
    const auto &d = lib->descriptor();
    if (json) {
      nlohmann::json entry = where;
      entry.update({{"name", d.name},
                    {"kind", kind_name(d.kind)},
                    {"version", d.version},
                    {"description", d.description},
                    {"abi", std::to_string(d.abi_major) + "." + std::to_string(d.abi_minor)}});
      list.push_back(entry);
    } else {
      std::printf("%-16s %-8s %-8s %s\n%35s%s\n%35s(%s)\n", d.name, kind_name(d.kind), d.version,
                  d.description, "", found.path.c_str(), "", found_in(found).c_str());
    }
  } catch (const Error &e) {
    if (json) {
      nlohmann::json entry = where;
      entry["error"] = e.what();
      list.push_back(entry);
    } else {
      std::printf("%-16s %-8s %-8s %s\n%35s(%s)\n", "?", "broken", "", e.what(), "", found_in(found).c_str());
    }
  }
}

// `aidrl plugins`: every plugin on the search path, then the path itself.
void list_plugins(const InfoOptions &o) {
  const PluginSearchPath path = search_path(o);
  nlohmann::json list = nlohmann::json::array();
  if (!o.json) std::printf("%-16s %-8s %-8s %s\n", "NAME", "KIND", "VERSION", "DESCRIPTION / PATH");
  for (const FoundPlugin &found : path.list()) list_plugin(found, o.json, list);
  nlohmann::json folders = nlohmann::json::array();
  for (const PluginFolder &f : path.folders())
    folders.push_back({{"folder", f.dir}, {"origin", origin_key(f.origin)}});
  if (o.json) {
    print_json({{"plugins", list}, {"search_path", path.dirs()}, {"search_folders", folders}});
  } else {
    std::printf("\nSearch path (first match wins; the current folder is searched only if named):\n");
    for (const PluginFolder &f : path.folders())
      std::printf("  %-50s %s\n", f.dir.c_str(), origin_name(f.origin));
    std::printf("Add folders with --plugin-path, AIDRL_PLUGIN_PATH or a manifest's [plugins] path.\n");
  }
}

// ---- `aidrl describe MANIFEST`: the task a manifest resolves to ----------
// One JSON object holds the description; the text form prints it, so the
// two never say different things (docs/observation.md explains it).

std::string num(double v) { return sdk::format_number(v); }

// names[i], or "<kind> <i+1>" for a plant that gave no name. The plant's
// text goes through printable(): a control byte in a name must not reach
// the terminal.
std::string name_of(const std::vector<std::string> &names, uint32_t i, const char *kind) {
  return i < names.size() && !names[i].empty() ? printable(names[i])
                                               : std::string(kind) + " " + std::to_string(i + 1);
}
std::string unit_of(const std::vector<std::string> &units, uint32_t i) {
  return i < units.size() ? printable(units[i]) : std::string();
}
// " [cm]", or "" for a quantity without a unit.
std::string bracketed(const std::string &unit) { return unit.empty() ? std::string() : " [" + unit + "]"; }

nlohmann::json mapped_entry(const std::string &kind, const std::string &signal, const std::string &unit,
                            double lo, double hi) {
  return {{"kind", kind},
          {"signal", signal},
          {"unit", unit},
          {"from", {lo, hi}},
          {"to", {-1.0, 1.0}},
          {"text", signal + bracketed(unit) + " mapped from [" + num(lo) + ", " + num(hi) + "] to [-1, 1]"}};
}

nlohmann::json integral_entry(const std::string &output, const std::string &unit, double scale, double clip) {
  const std::string z_unit = unit.empty() ? std::string("s") : unit + "*s";
  const std::string signal = "integral of (r_" + output + " - " + output + ")";
  return {
      {"kind", "integral_error"},
      {"signal", signal},
      {"unit", z_unit},
      {"scale", scale},
      {"clip", clip},
      {"text", signal + bracketed(z_unit) + " divided by " + num(scale) +
                   (clip > 0.0 ? ", clipped to [" + num(-clip) + ", " + num(clip) + "]" : ", not clipped")}};
}

nlohmann::json observation_json(const Task &task, const PlantInfo &plant) {
  nlohmann::json out = nlohmann::json::array();
  for (const ObservationEntry &e : task.observation_layout(plant)) {
    nlohmann::json entry;
    if (e.kind == ObservationEntry::Kind::State)
      entry = mapped_entry("state", name_of(plant.state_names, e.of, "state"),
                           unit_of(plant.state_units, e.of), e.lo, e.hi);
    else if (e.kind == ObservationEntry::Kind::Setpoint)
      entry = mapped_entry("setpoint", "r_" + name_of(plant.output_names, e.of, "output"),
                           unit_of(plant.output_units, e.of), e.lo, e.hi);
    else
      entry = integral_entry(name_of(plant.output_names, e.of, "output"), unit_of(plant.output_units, e.of),
                             e.scale, e.clip);
    entry["index"] = out.size();
    out.push_back(entry);
  }
  return out;
}

// What each input gets: u = u_prior + scale * a with a prior, offset + scale * a without.
nlohmann::json actions_json(Session &s) {
  const PlantInfo &plant = s.plant().info();
  const Task &task = s.task();
  nlohmann::json out = nlohmann::json::array();
  for (uint32_t k = 0; k < plant.n_input; ++k) {
    const std::string u = name_of(plant.input_names, k, "input");
    const std::string base = s.prior() ? u + "_prior" : num(task.action_offset[k]);
    const std::string law =
        u + " = " + base +
        (s.learner() ? " + " + num(task.action_scale[k]) + " * a" + std::to_string(k) : "");
    out.push_back({{"index", k},
                   {"input", u},
                   {"unit", unit_of(plant.input_units, k)},
                   {"scale", task.action_scale[k]},
                   {"offset", task.action_offset[k]},
                   {"offset_used", s.prior() == nullptr},
                   {"input_min", plant.input_min[k]},
                   {"input_max", plant.input_max[k]},
                   {"law", law}});
  }
  return out;
}

nlohmann::json reward_json(const Task &task, const PlantInfo &plant) {
  const bool squared = task.reward == RewardKind::SquaredError;
  nlohmann::json weights = nlohmann::json::array();
  std::string terms;
  for (uint32_t j = 0; j < plant.n_output; ++j) {
    const std::string y = name_of(plant.output_names, j, "output");
    const std::string e = "r_" + y + " - " + y;
    terms +=
        (j ? " + " : "") + num(task.error_weights[j]) + " * " + (squared ? "(" + e + ")^2" : "|" + e + "|");
    weights.push_back({{"output", y}, {"weight", task.error_weights[j]}});
  }
  return {{"kind", squared ? "squared_error" : "abs_error"},
          {"weights", weights},
          {"formula", "-(" + terms + ")"}};
}

nlohmann::json ranges_json(const std::vector<std::string> &names, const std::vector<std::string> &units,
                           const char *kind, const std::vector<double> &lo, const std::vector<double> &hi) {
  nlohmann::json out = nlohmann::json::array();
  for (uint32_t i = 0; i < lo.size(); ++i)
    out.push_back(
        {{kind, name_of(names, i, kind)}, {"unit", unit_of(units, i)}, {"min", lo[i]}, {"max", hi[i]}});
  return out;
}

nlohmann::json task_json(Session &s) {
  const PlantInfo &plant = s.plant().info();
  const Task &task = s.task();
  auto plugin = [](const auto *c) { return c ? nlohmann::json(c->library().name()) : nlohmann::json(); };
  return {{"manifest", s.manifest().path()},
          {"plant", s.plant().library().name()},
          {"prior", plugin(s.prior())},
          {"learner", plugin(s.learner())},
          {"observation", observation_json(task, plant)},
          {"actions", actions_json(s)},
          {"reward", reward_json(task, plant)},
          {"setpoint_ranges", ranges_json(plant.output_names, plant.output_units, "output", task.setpoint_min,
                                          task.setpoint_max)},
          {"initial_state_ranges",
           ranges_json(plant.state_names, plant.state_units, "state", task.initial_min, task.initial_max)},
          {"episode",
           {{"samples", task.episode_steps},
            {"sample_time_s", plant.sample_time_s},
            {"seconds", task.episode_steps * plant.sample_time_s}}}};
}

// " cm" after a number, or "" for a quantity without a unit.
std::string unit_after(const nlohmann::json &unit) {
  const std::string u = unit.get<std::string>();
  return u.empty() ? u : " " + u;
}

void print_ranges(const char *title, const nlohmann::json &ranges, const char *kind, const char *prefix) {
  std::printf("\n%s (drawn uniformly for each episode):\n", title);
  for (const nlohmann::json &r : ranges)
    std::printf("  %s%s in [%s, %s]%s\n", prefix, r[kind].get<std::string>().c_str(), num(r["min"]).c_str(),
                num(r["max"]).c_str(), unit_after(r["unit"]).c_str());
}

void print_actions(const nlohmann::json &t) {
  if (t["learner"].is_null())
    std::printf("\nInputs (no learner: the prior alone drives the plant, which saturates each input):\n");
  else
    std::printf(
        "\nActions (the learner's %s, about [-1, 1]; the plant saturates each input):\n",
        t["actions"].size() == 1 ? "a0" : ("a0..a" + std::to_string(t["actions"].size() - 1)).c_str());
  for (const nlohmann::json &a : t["actions"])
    std::printf("  [%zu] %s%s: %s, saturated to [%s, %s]%s\n", a["index"].get<std::size_t>(),
                a["input"].get<std::string>().c_str(), bracketed(a["unit"]).c_str(),
                a["law"].get<std::string>().c_str(), num(a["input_min"]).c_str(), num(a["input_max"]).c_str(),
                unit_after(a["unit"]).c_str());
}

void print_task(const nlohmann::json &t) {
  std::printf("Task of %s: plant '%s'", t["manifest"].get<std::string>().c_str(),
              t["plant"].get<std::string>().c_str());
  if (!t["prior"].is_null()) std::printf(", prior '%s'", t["prior"].get<std::string>().c_str());
  if (!t["learner"].is_null()) std::printf(", learner '%s'", t["learner"].get<std::string>().c_str());
  std::printf("\n\nObservation (%zu entries, after each sample; r_<output> is a set point):\n",
              t["observation"].size());
  for (const nlohmann::json &e : t["observation"])
    std::printf("  [%zu] %s\n", e["index"].get<std::size_t>(), e["text"].get<std::string>().c_str());
  print_actions(t);
  std::printf("\nReward after each step (%s): %s\n", t["reward"]["kind"].get<std::string>().c_str(),
              t["reward"]["formula"].get<std::string>().c_str());
  print_ranges("Set-point ranges", t["setpoint_ranges"], "output", "r_");
  print_ranges("Initial-state ranges", t["initial_state_ranges"], "state", "");
  const nlohmann::json &ep = t["episode"];
  std::printf("\nEpisode: %d samples = %s s (sample time %s s)\n", ep["samples"].get<int>(),
              num(ep["seconds"]).c_str(), num(ep["sample_time_s"]).c_str());
}

// A manifest, not a plugin or section name: a name ending in ".toml", or an
// existing file that no plugin could be called (plugin names are
// identifiers; anything else is refused as one, never searched for).
bool names_a_manifest(const std::string &name) {
  const std::string ext = ".toml";
  if (name.size() > ext.size() && name.compare(name.size() - ext.size(), ext.size(), ext) == 0) return true;
  std::error_code ec;
  return !is_plugin_name(name) && std::filesystem::is_regular_file(name, ec);
}

void describe_manifest(const InfoOptions &o) {
  ManifestOptions mo;
  mo.manifest = o.name;
  mo.overrides = o.overrides;
  mo.plugin_dirs = o.plugin_dirs;
  install_stop_handlers();  // before the plant is opened
  auto session = open_session(load_manifest(mo), mo);
  const nlohmann::json description = task_json(*session);
  if (o.json)
    print_json(description);
  else
    print_task(description);
}

// `aidrl describe NAME`: a core section's schema, or a plugin's.
void describe_named(const InfoOptions &o) {
  if (names_a_manifest(o.name)) return describe_manifest(o);
  if (o.name == "task")
    return describe_schema(
        "[task]",
        "The set-point task (core); `aidrl describe MANIFEST` prints the task a manifest resolves to "
        "(docs/observation.md).",
        task_schema(), o);
  if (o.name == "training")
    return describe_schema("[training]", "Algorithm 1: the training loop (core).", training_schema(), o);
  if (o.name == "evaluation")
    return describe_schema("[evaluation]", "The fixed evaluation set (core).", evaluation_schema(), o);
  if (o.name == "safety")
    return describe_schema("[safety]", "The safety supervisor between controller and plant (core).",
                           safety_schema(), o);
  if (o.name == "tuning")
    return describe_schema("[tuning]", "Tuning a prior on a simulation plant (core).", tuning_schema(), o);
  if (o.name == "tracking")
    return describe_schema("[tracking]", "The tracking run of simulate, reports and experiments (core).",
                           tracking_schema(), o);
  auto lib = load_plugin(search_path(o), o.name, 0, "describe");
  const auto &d = lib->descriptor();
  describe_schema(std::string(d.name) + " (" + kind_name(d.kind) + " plugin, version " + d.version + ")",
                  std::string(d.description) + "\n  " + lib->path(), lib->schema(), o);
}

}  // namespace

void add_info_commands(CLI::App &app) {
  auto o = std::make_shared<InfoOptions>();

  CLI::App *plugins = app.add_subcommand("plugins", "List the plugins found on the search path");
  plugins->add_option("--plugin-path", o->plugin_dirs, "Extra folder to search first, repeatable");
  plugins->add_flag("--json", o->json, "Print one JSON object instead of text");
  plugins->callback([o] { list_plugins(*o); });

  CLI::App *describe = app.add_subcommand(
      "describe",
      "Show the parameters of a plugin or of a core section (task, training, evaluation, safety, tuning, "
      "tracking), "
      "or the task a manifest resolves to: observation entry by entry, actions, reward, ranges, episode length");
  describe
      ->add_option(
          "name", o->name,
          "Plugin name; task / training / evaluation / safety / tuning / tracking; or a manifest (a file ending in .toml, "
          "or any existing file that is not a plugin name)")
      ->required();
  describe->add_option("--set", o->overrides, "With a manifest: override section.key=value, repeatable");
  describe->add_option("--plugin-path", o->plugin_dirs, "Extra folder to search first, repeatable");
  describe->add_flag("--json", o->json, "Print one JSON object instead of text");
  describe->add_flag("--markdown", o->markdown, "Print a Markdown table (for the manifest reference)");
  describe->callback([o] { describe_named(*o); });
}

}  // namespace aidrl::cli
