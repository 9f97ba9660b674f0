#include "checker.hpp"

#include "elf_symbols.hpp"
#include "isolation.hpp"
#include "kind_checks.hpp"
#include "static_checks.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/plugin_library.hpp>

#include <algorithm>
#include <functional>
#include <map>

namespace aidrl::check {

namespace {

// The rows that drive instances, with the function of each kind (NULL: the
// row does not apply to that kind and SKIPs).
struct InstanceRow {
  const char *check;
  KindCheck plant, prior, learner;
};

const InstanceRow kInstanceRows[] = {
    {"create", plant_create, prior_create, learner_create},
    {"plant_info", plant_info, nullptr, nullptr},
    {"invalid_arguments", plant_invalid_arguments, prior_invalid_arguments, learner_invalid_arguments},
    {"call_order", plant_call_order, prior_call_order, learner_call_order},
    {"determinism", plant_determinism, prior_determinism, learner_determinism},
    {"state_round_trip", nullptr, nullptr, learner_state_round_trip},
    {"truncated_state", nullptr, nullptr, learner_truncated_state},
    {"nominal_start", plant_nominal_start, nullptr, nullptr},
    {"step_budget", plant_step_budget, nullptr, nullptr},
    {"bounds", plant_bounds, nullptr, nullptr},
    {"finite", nullptr, prior_finite, learner_finite},
};

// The prefix of a create row that failed because the host refused to load
// the plugin (PluginLibrary::open), as opposed to create() failing.
const std::string kHostRefuses = "the host refuses to load the plugin: ";

// fn as the body of an isolated row: a Finding FAILs it, NotApplicable
// SKIPs it, a PluginError is the host refusing the plugin.
CheckBody guarded(const std::function<Row(Probe &)> &fn) {
  return [fn](Probe &probe) -> Row {
    try {
      return fn(probe);
    } catch (const NotApplicable &e) {
      return {"", Result::skip, e.what()};
    } catch (const Finding &e) {
      return {"", Result::fail, e.what()};
    } catch (const PluginError &e) {
      return {"", Result::fail, kHostRefuses + e.what()};
    } catch (const std::exception &e) {
      return {"", Result::fail, e.what()};
    }
  };
}

CheckBody body_of(KindCheck fn, const Subject &subject) {
  return guarded([fn, &subject](Probe &probe) { return Row{"", Result::pass, fn(subject, probe)}; });
}

KindCheck for_kind(const InstanceRow &row, const std::string &kind) {
  if (kind == "plant") return row.plant;
  if (kind == "prior") return row.prior;
  return kind == "learner" ? row.learner : nullptr;
}

std::string applies_to(const InstanceRow &row) {
  std::vector<std::string> kinds;
  if (row.plant) kinds.push_back("plants");
  if (row.prior) kinds.push_back("priors");
  if (row.learner) kinds.push_back("learners");
  std::string out;
  for (std::size_t i = 0; i < kinds.size(); ++i)
    out += (i == 0 ? "" : i + 1 == kinds.size() ? " and " : ", ") + kinds[i];
  return "applies to " + out + " only";
}

bool failed(const Report &report, const char *check) {
  const Row *row = report.find(check);
  return row != nullptr && row->result == Result::fail;
}

// The create row, whose failure to load is the descriptor's or the
// schema's finding when one of those FAILs already.
Row create_row(const Report &report, Row row) {
  const bool refused = row.result == Result::fail && row.detail.rfind(kHostRefuses, 0) == 0;
  if (refused && (failed(report, "descriptor") || failed(report, "schema")))
    return {row.check, Result::skip, row.detail + " (see the descriptor and schema rows)"};
  return row;
}

void run_instance_rows(const Subject &subject, Report &report) {
  for (const InstanceRow &spec : kInstanceRows) {
    const KindCheck fn = for_kind(spec, report.kind);
    const Row *create = report.find("create");
    if (report.kind.empty() || report.kind == kind_name(0)) {
      report.rows.push_back({spec.check, Result::skip, "not run: the descriptor cannot be read"});
    } else if (fn == nullptr) {
      report.rows.push_back({spec.check, Result::skip, applies_to(spec)});
    } else if (create != nullptr && create->result != Result::pass) {
      report.rows.push_back({spec.check, Result::skip, "not run: needs a passing create row"});
    } else {
      Row row = run_isolated(spec.check, subject.timeout_s, body_of(fn, subject));
      report.rows.push_back(create == nullptr ? create_row(report, std::move(row)) : std::move(row));
    }
  }
}

// Throws PluginError unless path is a file aidrl could load as a plugin.
void require_plugin_file(const std::string &path) {
  const std::vector<std::string> exports = exported_symbols(path);
  if (std::find(exports.begin(), exports.end(), AIDRL_PLUGIN_ENTRY_SYMBOL) == exports.end())
    throw PluginError("'" + path +
                      "' is not an aidrl plugin: it exports no " AIDRL_PLUGIN_ENTRY_SYMBOL
                      " symbol (a plugin is built with aidrl_add_plugin() from aidrl's CMake package)");
  check_trusted_plugin(path);  // before any code of the file runs
}

}  // namespace

const std::vector<std::string> &check_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out = {"exports", "descriptor", "schema"};
    for (const InstanceRow &row : kInstanceRows) out.push_back(row.check);
    return out;
  }();
  return names;
}

std::string plugin_file(const Options &options) {
  const std::string &p = options.plugin;
  const bool is_path =
      p.find('/') != std::string::npos || (p.size() > 3 && p.compare(p.size() - 3, 3, ".so") == 0);
  if (is_path) return p;
  return PluginSearchPath::standard(options.plugin_dirs).find(p).path;
}

Report run_checks(const Options &options) {
  Report report;
  report.path = plugin_file(options);
  require_plugin_file(report.path);
  const Subject subject{report.path, options.overrides, options.seed, options.timeout_s};
  report.rows.push_back(check_exports(report.path));
  std::map<std::string, std::string> notes;
  const Subject &s = subject;
  report.rows.push_back(run_isolated("descriptor", s.timeout_s,
                                     guarded([&s](Probe &p) { return check_descriptor(s, p); }), &notes));
  report.name = notes["name"];
  report.kind = notes["kind"];
  report.version = notes["version"];
  report.rows.push_back(
      run_isolated("schema", s.timeout_s, guarded([&s](Probe &p) { return check_schema(s, p); })));
  run_instance_rows(subject, report);
  return report;
}

}  // namespace aidrl::check
