// aidrl: the command-line program. Every command prints figures for people
// by default and one JSON object with --json; the exit status is 0 only on
// success (1: the run failed, 2: the command line is wrong, 130: stopped).
#include "cli.hpp"

#include <aidrl/core/errors.hpp>

#include <csignal>
#include <cstdio>
#include <unistd.h>

namespace aidrl::cli {

StopFlag &stop_flag() {
  static StopFlag flag{false};
  return flag;
}

extern "C" void aidrl_on_interrupt(int) {
  if (stop_flag().exchange(true)) {
    std::signal(SIGINT, SIG_DFL);
    std::raise(SIGINT);
  }
  static const char msg[] = "\naidrl: stopping after the current update (Ctrl-C again to abort)\n";
  ssize_t ignored = write(2, msg, sizeof msg - 1);
  (void)ignored;
}

void install_interrupt_handler() {
  std::signal(SIGINT, aidrl_on_interrupt);
  std::signal(SIGTERM, aidrl_on_interrupt);
}

void add_manifest_options(CLI::App &cmd, ManifestOptions &o) {
  cmd.add_option("manifest", o.manifest, "Manifest file (TOML)")->required()->check(CLI::ExistingFile);
  cmd.add_option("--set", o.overrides,
                 "Override a manifest value: section.key=value (TOML value; strings in quotes), repeatable");
  cmd.add_option("--plugin-path", o.plugin_dirs, "Extra folder to search for plugins first, repeatable");
  cmd.add_flag("--json", o.json, "Print one JSON object instead of text");
  cmd.add_flag("-v,--verbose", o.verbose, "Show informational log messages");
}

Manifest load_manifest(const ManifestOptions &o) {
  Manifest m = Manifest::load(o.manifest);
  for (const std::string &ov : o.overrides) {
    const auto eq = ov.find('=');
    const auto dot = ov.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq)
      throw ManifestError("--set '" + ov + "': expected section.key=value, e.g. --set training.seed=3");
    m.set_override(ov.substr(0, dot), ov.substr(dot + 1, eq - dot - 1), ov.substr(eq + 1));
  }
  return m;
}

std::unique_ptr<Session> open_session(Manifest manifest, const ManifestOptions &o) {
  if (o.verbose) default_logger().set_min_level(AIDRL_LOG_INFO);
  SessionOptions so;
  so.stop = &stop_flag();
  so.plugin_dirs = o.plugin_dirs;
  return std::make_unique<Session>(std::move(manifest), so);
}

}  // namespace aidrl::cli

int main(int argc, char **argv) {
  CLI::App app{"aidrl: reinforcement learning aided by a prior controller, for set-point control.\n"
               "Train a residual learner on a plant, evaluate it on a fixed set, simulate tracking runs."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "aidrl " AIDRL_VERSION_STRING);
  aidrl::cli::add_info_commands(app);
  aidrl::cli::add_run_commands(app);
  aidrl::cli::add_tune_command(app);
  aidrl::cli::add_experiment_command(app);
  aidrl::cli::add_report_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError &e) {
    return app.exit(e);
  } catch (const aidrl::Error &e) {
    std::fprintf(stderr, "aidrl: error: %s\n", e.what());
    return 1;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "aidrl: internal error: %s\n", e.what());
    return 1;
  }
  return aidrl::cli::stop_flag().load() ? 130 : 0;
}
