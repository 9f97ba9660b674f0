// aidrl: the command-line program. Every command prints figures for people
// by default and one JSON object with --json; the exit status is 0 only on
// success (1: the run failed, 2: the command line is wrong, 128 + N: stopped
// by signal N, i.e. 130 for Ctrl-C, 143 for SIGTERM, 129 for SIGHUP).
#include "arguments.hpp"
#include "cli.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/stop_request.hpp>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <signal.h>
#include <unistd.h>

namespace aidrl::cli {

namespace {

// Written by the signal handler, so: a lock-free atomic and a sig_atomic_t,
// both constant-initialised (no guard a handler could race with).
static_assert(StopFlag::is_always_lock_free, "the stop flag is set from a signal handler");
StopFlag g_stop{false};
volatile std::sig_atomic_t g_stop_signal = 0;  // the signal that asked first

void write_stderr(const char *text, std::size_t n) noexcept {
  ssize_t ignored = write(STDERR_FILENO, text, n);
  (void)ignored;
}

template <std::size_t N>
void write_stderr(const char (&text)[N]) noexcept {
  write_stderr(text, N - 1);
}

// Only async-signal-safe calls: an atomic store and write(2). The handler
// never ends the process: the command's loop sees the flag within one
// sample, and unwinding closes the plant, which calls its safe_stop().
extern "C" void aidrl_on_stop_signal(int signo) {
  const int saved_errno = errno;
  if (!g_stop.exchange(true)) {
    g_stop_signal = signo;
    switch (signo) {
      case SIGINT:
        write_stderr("\naidrl: SIGINT: stopping at the next sample; the plant is left in its safe state\n");
        break;
      case SIGTERM:
        write_stderr("\naidrl: SIGTERM: stopping at the next sample; the plant is left in its safe state\n");
        break;
      default:
        write_stderr("\naidrl: SIGHUP: stopping at the next sample; the plant is left in its safe state\n");
        break;
    }
  } else {
    write_stderr(
        "aidrl: already stopping: waiting for the plant to reach its safe state (SIGKILL would skip that)\n");
  }
  errno = saved_errno;
}

}  // namespace

StopFlag &stop_flag() { return g_stop; }

int stop_exit_status() {
  const int signo = g_stop_signal;
  return 128 + (signo > 0 ? signo : SIGINT);
}

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = &aidrl_on_stop_signal;
  // One handler at a time: a second signal waits until the first returns.
  sigemptyset(&sa.sa_mask);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&sa.sa_mask, s);
  // Restart interrupted reads and writes: the loops poll the flag, and
  // stdio or the serial line must not see a spurious EINTR.
  sa.sa_flags = SA_RESTART;
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaction(s, &sa, nullptr);
}

void add_verbose_flag(CLI::App &cmd, int &verbose) {
  cmd.add_flag("-v,--verbose", verbose,
               "Show informational log messages (-vv: debug messages too, such as the GEMM kernel path)");
}

void apply_verbosity(int verbose) {
  if (verbose > 0) default_logger().set_min_level(verbose > 1 ? AIDRL_LOG_DEBUG : AIDRL_LOG_INFO);
}

void add_manifest_options(CLI::App &cmd, ManifestOptions &o) {
  cmd.add_option("manifest", o.manifest, "Manifest file (TOML)")->required()->check(input_file("manifest"));
  cmd.add_option("--set", o.overrides,
                 "Override a manifest value: section.key=value (TOML value; strings in quotes), repeatable");
  cmd.add_option("--plugin-path", o.plugin_dirs, "Extra folder to search for plugins first, repeatable");
  cmd.add_flag("--json", o.json, "Print one JSON object instead of text");
  add_verbose_flag(cmd, o.verbose);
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
  apply_verbosity(o.verbose);
  SessionOptions so;
  so.stop = &stop_flag();
  so.plugin_dirs = o.plugin_dirs;
  return std::make_unique<Session>(std::move(manifest), so);
}

}  // namespace aidrl::cli

int main(int argc, char **argv) {
  CLI::App app{
      "aidrl: reinforcement learning aided by a prior controller, for set-point control.\n"
      "Train a residual learner on any plant plugin, evaluate it on a fixed set, simulate tracking runs.\n"
      "Figures are printed in the plant's own units; --json keys carry no unit (mean_abs_error, iae, ...)\n"
      "and name the units beside the figures (output_unit, input_unit)."};
  app.require_subcommand(1);
  app.footer(
      "Exit status: 0 success, 1 the run failed, 2 the command line is wrong, 128 + N stopped by signal N "
      "(130 Ctrl-C, 143 SIGTERM, 129 SIGHUP). A stop ends a run on a plant within one sample and leaves the "
      "plant in its safe state; a stopped evaluate, simulate, tune or report writes no output, train and experiment "
      "keep a checkpoint to --resume from.");
  app.set_version_flag("--version", "aidrl " AIDRL_VERSION_STRING);
  aidrl::cli::add_info_commands(app);
  aidrl::cli::add_run_commands(app);
  aidrl::cli::add_tune_command(app);
  aidrl::cli::add_experiment_command(app);
  aidrl::cli::add_report_command(app);
  aidrl::cli::add_check_command(app);
  aidrl::cli::add_eval_set_command(app);
  aidrl::cli::add_export_command(app);
  // Every exception ends here, after the stack (and with it the session and
  // its plant, whose destructor calls safe_stop) has unwound.
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError &e) {
    return aidrl::cli::report_parse_error(app, e, argc, argv);
  } catch (const aidrl::Error &e) {
    // An error after a stop request is most often that request's doing
    // (a report or a tuner that gave up): the stop is what the caller sees.
    if (aidrl::cli::stop_flag().load()) {
      std::fprintf(stderr, "aidrl: stopped: %s\n", e.what());
      return aidrl::cli::stop_exit_status();
    }
    std::fprintf(stderr, "aidrl: error: %s\n", e.what());
    return 1;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "aidrl: internal error: %s\n", e.what());
    return 1;
  }
  return aidrl::cli::stop_flag().load() ? aidrl::cli::stop_exit_status() : 0;
}
