// `aidrl check PLUGIN`: the conformance checker for plugin authors
// (core/src/check/checker.hpp; what each row means: docs/checking-a-plugin.md).
#include "arguments.hpp"
#include "cli.hpp"

#include "../src/check/checker.hpp"

#include <aidrl/core/errors.hpp>

#include <cstdint>
#include <cstdio>
#include <memory>

namespace aidrl::cli {

namespace {

struct CheckCommand {
  check::Options options;
  std::vector<std::string> sets;  // name=value
  bool json = false;
};

std::vector<std::pair<std::string, std::string>> parse_sets(const std::vector<std::string> &sets) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string &set : sets) {
    const auto eq = set.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ManifestError("--set '" + set + "': expected name=value, e.g. --set device=/dev/ttyUSB0");
    out.emplace_back(set.substr(0, eq), set.substr(eq + 1));
  }
  return out;
}

void run_check(CheckCommand &c) {
  c.options.overrides = parse_sets(c.sets);
  const check::Report report = check::run_checks(c.options);
  const std::string text = c.json ? check::format_json(report) : check::format_table(report);
  std::fputs(text.c_str(), stdout);
  std::fflush(stdout);
  if (!report.passed()) {
    std::size_t failures = 0;
    for (const check::Row &row : report.rows) failures += row.result == check::Result::fail ? 1 : 0;
    throw Error("plugin check failed: " + std::to_string(failures) + " of " +
                std::to_string(report.rows.size()) +
                " checks FAIL (see docs/checking-a-plugin.md for what each checks and how to fix it)");
  }
}

}  // namespace

void add_check_command(CLI::App &app) {
  auto c = std::make_shared<CheckCommand>();
  CLI::App *cmd = app.add_subcommand(
      "check",
      "Check that a plugin conforms to the aidrl plugin ABI: exports, descriptor, schema, every call with "
      "valid and invalid arguments, determinism, state round trip, bounds (exit 0 only if every row PASSes)");
  cmd->add_option("plugin", c->options.plugin, "Plugin name (on the search path) or path to its .so")
      ->required();
  cmd->add_option("--plugin-path", c->options.plugin_dirs,
                  "Extra folder to search for plugins first, repeatable");
  cmd->add_option(
      "--set", c->sets,
      "Set a parameter of the plugin: name=value as in a manifest (strings need no quotes), repeatable");
  cmd->add_flag("--json", c->json, "Print one JSON document instead of the table");
  cmd->add_option("--seed", c->options.seed, "Seed of every random draw of the checks")
      ->check(whole_number(0, UINT64_MAX, "NONNEGATIVE"))
      ->capture_default_str();
  cmd->add_option("--timeout", c->options.timeout_s, "Seconds one check may take before it counts as hung")
      ->check(positive_number())
      ->capture_default_str();
  cmd->callback([c] { run_check(*c); });
}

}  // namespace aidrl::cli
