// Shared pieces of the `aidrl` commands: registration functions, the
// options every manifest command takes, and the process-wide stop flag.
#pragma once

#include <aidrl/core/logging.hpp>
#include <aidrl/core/manifest.hpp>
#include <aidrl/core/session.hpp>

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

namespace aidrl::cli {

/// Options common to the commands that open a manifest.
struct ManifestOptions {
  std::string manifest;                  ///< path
  std::vector<std::string> overrides;    ///< "section.key=value"
  std::vector<std::string> plugin_dirs;  ///< --plugin-path
  bool json = false;                     ///< one JSON object on stdout
  int verbose = 0;                       ///< -v: info-level log lines, -vv: debug too
};

/// Adds -v/--verbose to a command, counted: -v info-level log lines, -vv debug too.
void add_verbose_flag(CLI::App &cmd, int &verbose);
/// Lowers the logger's level as add_verbose_flag()'s count asks (0: warnings only).
void apply_verbosity(int verbose);

/// Adds MANIFEST, --set, --plugin-path, --json and --verbose to a command.
void add_manifest_options(CLI::App &cmd, ManifestOptions &o);
/// Reads the manifest and applies the overrides.
Manifest load_manifest(const ManifestOptions &o);
/// Opens a session for the options (logger, stop flag).
std::unique_ptr<Session> open_session(Manifest manifest, const ManifestOptions &o);

/// Set by SIGINT, SIGTERM or SIGHUP once install_stop_handlers() ran; the
/// loops that drive a plant check it every sample.
StopFlag &stop_flag();
/// Installs the handlers of SIGINT, SIGTERM and SIGHUP (sigaction): each
/// sets stop_flag() and nothing else, so the command unwinds within one
/// sample and the plant's safe_stop runs on the way out. Further signals
/// only print a note: nothing ends the process before the plant is safe.
/// Every command that opens a plant calls it before opening the session.
void install_stop_handlers();
/// 128 + the number of the signal that asked first (130 without one).
int stop_exit_status();

/// Registers `plugins` and `describe`.
void add_info_commands(CLI::App &app);
/// Registers `evaluate`, `simulate` and `train`.
void add_run_commands(CLI::App &app);
/// Registers `tune`.
void add_tune_command(CLI::App &app);
/// Registers `experiment`.
void add_experiment_command(CLI::App &app);
/// Registers `report`.
void add_report_command(CLI::App &app);
/// Registers `check`.
void add_check_command(CLI::App &app);
/// Registers `eval-set`.
void add_eval_set_command(CLI::App &app);
/// Registers `export`.
void add_export_command(CLI::App &app);

}  // namespace aidrl::cli
