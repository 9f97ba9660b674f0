// `aidrl plugins` and `aidrl describe`: what is installed and what each
// plugin (or core section) takes, read from the static descriptors without
// creating an instance.
#include "cli.hpp"
#include "output.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/evaluation.hpp>
#include <aidrl/core/plugin_library.hpp>
#include <aidrl/core/safety.hpp>
#include <aidrl/core/session.hpp>
#include <aidrl/core/task.hpp>

#include <cmath>
#include <cstdio>

namespace aidrl::cli {

namespace {

struct InfoOptions {
  std::vector<std::string> plugin_dirs;
  bool json = false;
  bool markdown = false;
  std::string name;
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
  auto num = [&](double v) {
    ParamValue pv;
    pv.type =
        p.type == AIDRL_PARAM_INT || p.type == AIDRL_PARAM_INT_LIST ? AIDRL_PARAM_INT : AIDRL_PARAM_REAL;
    pv.number = v;
    return format_value(pv);
  };
  return "[" + (lo ? num(p.min_value) : std::string("-inf")) + ", " +
         (hi ? num(p.max_value) : std::string("inf")) + "]";
}

std::string default_text(const aidrl_param_info &p) {
  if (p.flags & AIDRL_PARAM_FLAG_OPTIONAL) return "(unset)";
  Schema s;
  s.params.push_back(&p);
  return format_value(ParamSet::defaults(s).at(p.name));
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

// `aidrl describe NAME`: a core section's schema, or a plugin's.
void describe_named(const InfoOptions &o) {
  if (o.name == "task") return describe_schema("[task]", "The set-point task (core).", task_schema(), o);
  if (o.name == "training")
    return describe_schema("[training]", "Algorithm 1: the training loop (core).", training_schema(), o);
  if (o.name == "evaluation")
    return describe_schema("[evaluation]", "The fixed evaluation set (core).", evaluation_schema(), o);
  if (o.name == "safety")
    return describe_schema("[safety]", "The safety supervisor between controller and plant (core).",
                           safety_schema(), o);
  if (o.name == "tuning")
    return describe_schema("[tuning]", "Tuning a prior on a simulation plant (core).", tuning_schema(), o);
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
      "Show the parameters of a plugin, or of a core section (task, training, evaluation, safety, tuning)");
  describe->add_option("name", o->name, "Plugin name, or task / training / evaluation / safety / tuning")
      ->required();
  describe->add_option("--plugin-path", o->plugin_dirs, "Extra folder to search first, repeatable");
  describe->add_flag("--json", o->json, "Print one JSON object instead of text");
  describe->add_flag("--markdown", o->markdown, "Print a Markdown table (for the manifest reference)");
  describe->callback([o] { describe_named(*o); });
}

}  // namespace aidrl::cli
