// `aidrl check PLUGIN`: a conformance checker for plugin authors, in the
// manner of FMI's compliance checker and clap-validator. It reads the
// plugin's exported symbols, descriptor and schema, then drives instances
// through the one host (plugin_host.hpp), each check in a child process of
// its own, and reports one row per check. docs/checking-a-plugin.md says
// what each row checks and how to fix a failure.
#pragma once

#include "check_report.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace aidrl::check {

/// What to check and how.
struct Options {
  std::string plugin;                    ///< a name on the search path or a path to a .so
  std::vector<std::string> plugin_dirs;  ///< --plugin-path, searched first
  std::vector<std::pair<std::string, std::string>> overrides;  ///< --set name=value
  uint64_t seed = 1;                                           ///< of every random draw of the checks
  double timeout_s = 30.0;                                     ///< per check, before it counts as hung
};

/// The names of the rows, in the order they run.
const std::vector<std::string> &check_names();

/// The file options.plugin names: a path (it holds a '/' or ends in ".so")
/// as given, a name found on the standard search path after plugin_dirs.
/// Throws PluginError when no file is found.
std::string plugin_file(const Options &options);

/// Runs every check on the plugin. Throws PluginError when there is nothing
/// to check: no such file, not an ELF shared object, no
/// aidrl_plugin_entry_v1 symbol, or a file the host refuses to trust.
Report run_checks(const Options &options);

}  // namespace aidrl::check
