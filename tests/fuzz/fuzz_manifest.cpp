// Fuzz target: the manifest reader. The input is manifest text; it is
// parsed, and every section is resolved as a session resolves it (the
// plugin sections against the shipped plugins' schemas, the rest against
// the core's), without creating any instance. A manifest that resolves
// must also survive the trip a run folder puts it through: its resolved
// text (format_resolved_manifest) parses again to the same values.
#include "fuzz_target.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/evaluation.hpp>
#include <aidrl/core/manifest.hpp>
#include <aidrl/core/plugin_library.hpp>
#include <aidrl/core/safety.hpp>
#include <aidrl/core/session.hpp>
#include <aidrl/core/task.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace aidrl;

// The shipped plugins, opened once: only their schemas are used.
std::map<std::string, std::shared_ptr<PluginLibrary>> &plugins() {
  static std::map<std::string, std::shared_ptr<PluginLibrary>> libs;
  return libs;
}

struct SectionRule {
  const char *name;
  const Schema *core_schema;  // nullptr: the schema of the plugin it names
  std::vector<std::string> reserved;
};

const std::vector<SectionRule> &section_rules() {
  static const std::vector<SectionRule> rules = {
      {"plant", nullptr, {"plugin"}},
      {"prior", nullptr, {"plugin", "tuning_plant"}},
      {"prior.tuning_plant", nullptr, {"plugin"}},
      {"learner", nullptr, {"plugin"}},
      {"task", &task_schema(), {"ensemble"}},
      {"training", &training_schema(), {}},
      {"evaluation", &evaluation_schema(), {}},
      {"safety", &safety_schema(), {}},
      {"tuning", &tuning_schema(), {}},
  };
  return rules;
}

// Resolves every section present; plugin sections naming a plugin that is
// not shipped are skipped (a session would fail to load it).
std::vector<ResolvedSection> resolve_all(const Manifest &m) {
  std::vector<ResolvedSection> out;
  for (const SectionRule &rule : section_rules()) {
    if (!m.has_section(rule.name)) continue;
    const Schema *schema = rule.core_schema;
    std::string plugin;
    if (schema == nullptr) {
      plugin = m.plugin_of(rule.name);
      const auto lib = plugins().find(plugin);
      if (lib == plugins().end()) continue;
      schema = &lib->second->schema();
    }
    ResolvedSection s{rule.name, plugin, schema, m.resolve(rule.name, *schema, rule.reserved), {}};
    // A dotted section is written back as a subtable of its parent only by
    // the session's own code; keep the round trip to top-level sections.
    if (std::string(rule.name).find('.') == std::string::npos) out.push_back(std::move(s));
  }
  for (const ManifestRange &r : m.ranges("task", "ensemble")) {
    FUZZ_CHECK(r.lo <= r.hi);
    (void)m.location("task", "ensemble");
  }
  return out;
}

bool same_values(const ParamSet &a, const ParamSet &b) {
  if (a.values().size() != b.values().size()) return false;
  for (const auto &[name, v] : a.values()) {
    if (!b.has(name)) return false;
    const ParamValue &w = b.at(name);
    if (v.type != w.type || v.number != w.number || v.text != w.text || v.list != w.list) return false;
  }
  return true;
}

void check_round_trip(const std::vector<ResolvedSection> &sections) {
  const std::string text = format_resolved_manifest(sections, "fuzz round trip");
  Manifest again = [&] {
    try {
      return Manifest::parse(text, "resolved.toml", "/nonexistent");
    } catch (const ManifestError &e) {
      std::fprintf(stderr, "the resolved manifest does not parse: %s\n--- text\n%s\n", e.what(),
                   text.c_str());
      std::abort();
    }
  }();
  for (const ResolvedSection &s : sections) {
    std::vector<std::string> reserved = {"plugin"};
    if (s.name == "task") reserved = {"ensemble"};
    const ParamSet values = again.resolve(s.name, *s.schema, reserved);
    if (!same_values(values, s.values)) {
      std::fprintf(stderr, "[%s] resolves to other values after the round trip\n--- text\n%s\n",
                   s.name.c_str(), text.c_str());
      std::abort();
    }
    if (!s.plugin.empty()) FUZZ_CHECK(again.plugin_of(s.name) == s.plugin);
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int *, char ***) {
  for (const char *name : {"double_tank", "p_controller", "pi_controller", "ppo", "serial_rig"}) {
    const std::string path = std::string(AIDRL_FUZZ_PLUGIN_DIR) + "/" + plugin_file_name(name);
    plugins()[name] = PluginLibrary::open(path);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
  const std::string text(reinterpret_cast<const char *>(data), size);
  std::vector<ResolvedSection> sections;
  try {
    const Manifest m = Manifest::parse(text, "fuzz.toml", "/nonexistent");
    sections = resolve_all(m);
  } catch (const Error &) {
    return 0;  // a reported error is the right answer to a bad manifest
  }
  check_round_trip(sections);
  return 0;
}
