// Shared helpers of the core tests: where things are (compile definitions
// from CMake), scratch folders, environment guards, manifests written in the
// test, and running the `aidrl` program.
#pragma once

#include <aidrl/core/logging.hpp>
#include <aidrl/core/manifest.hpp>
#include <aidrl/core/session.hpp>

#include <mutex>
#include <string>
#include <vector>

namespace aidrl_test {

/// The source tree (for examples/).
std::string source_dir();
/// The folder of the fixture plugins (tests/fixtures, built to test_plugins/).
std::string fixture_dir();
/// The build tree's folder of the real plugins.
std::string build_plugin_dir();
/// The `aidrl` program.
std::string cli_path();
/// examples/data/double_tank_eval_episodes.csv.
std::string eval_episodes_csv();

/// A fresh empty folder, removed with everything in it when destroyed.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir &) = delete;
  TempDir &operator=(const TempDir &) = delete;
  const std::string &path() const { return path_; }
  /// path()/name.
  std::string file(const std::string &name) const;

 private:
  std::string path_;
};

/// Sets (or, with nullptr, unsets) an environment variable for a scope.
class EnvGuard {
 public:
  EnvGuard(const char *name, const char *value);
  ~EnvGuard();
  EnvGuard(const EnvGuard &) = delete;
  EnvGuard &operator=(const EnvGuard &) = delete;

 private:
  std::string name_, old_;
  bool had_ = false;
};

/// Keeps every message; the tests check warnings and keep stderr quiet.
class CapturingLogger : public aidrl::Logger {
 public:
  void log(int level, const std::string &source, const std::string &message) override;
  /// Messages at level or above, as "source: message".
  std::vector<std::string> messages(int min_level) const;

 private:
  mutable std::mutex mutex_;
  std::vector<std::pair<int, std::string>> lines_;
};

std::string read_text(const std::string &path);
void write_text(const std::string &path, const std::string &text);
/// Lines of a text, without their '\n' (or "\r\n").
std::vector<std::string> lines_of(const std::string &text);

/// Options that find the fixtures first and log into logger.
aidrl::SessionOptions fixture_options(aidrl::Logger *logger);

/// A manifest parsed from text as the file "test.toml" in folder dir.
aidrl::Manifest parse_manifest(const std::string &text, const std::string &dir);

/// The first five episodes of the shipped evaluation set, so that training
/// tests evaluate quickly; written to dir/eval5.csv, returns that path.
std::string write_small_eval_set(const std::string &dir);

/// An experiment of methods A and B (the fixture learner on the double tank
/// with the P prior, fast and deterministic), seeds 1-3, a "P prior"
/// baseline, a five-episode evaluation set, evaluated at 0, 1/4, 1/2, 3/4
/// and all of total_steps; method_a_set is appended to method A's table
/// (e.g. a `set = {...}` line). Returns the experiment file's path.
std::string write_experiment(const TempDir &dir, uint64_t total_steps, const std::string &method_a_set = "");

/// [plant] double_tank, [prior] p_controller, [learner] test_learner,
/// [training] with these sizes, [evaluation] eval5.csv next to the manifest.
std::string training_manifest(uint64_t seed, uint64_t total_steps, uint64_t eval_every,
                              uint64_t episodes_per_update = 5, const std::string &learner_extra = "");

/// What a program printed and how it ended.
struct CommandResult {
  std::string output;  ///< stdout (and stderr when merged)
  int exit_status = -1;
};
/// Runs a shell command line; merge_stderr adds 2>&1, else stderr is dropped.
CommandResult run_command(const std::string &command_line, bool merge_stderr);
/// Quotes a word for the shell.
std::string shell_quote(const std::string &word);

}  // namespace aidrl_test
