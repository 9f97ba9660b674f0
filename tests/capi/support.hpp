// Helpers of the C API tests: where things are (compile definitions from
// CMake), scratch folders, running programs, and reading their figures.
#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace capi_test {

/// The source tree (for examples/).
std::string source_dir();
/// The `aidrl` program.
std::string cli_path();
/// examples/<name>.
std::string example(const std::string &name);
/// The whole text of a file.
std::string read_text(const std::string &path);

/// A fresh empty folder, removed with what it holds when destroyed.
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

/// What a program printed on stdout and its exit status.
struct RunResult {
  int exit_code = -1;
  std::string out;
};
/// Runs a shell command (stderr goes to the test's stderr).
RunResult run(const std::string &command);
/// Quotes an argument for the shell.
std::string quote(const std::string &arg);

/// The "key = number" lines of a program's output.
std::map<std::string, double> key_values(const std::string &text);

/// The message of the last failure on handle (aidrl_errmsg).
std::string errmsg(uint64_t handle);

/// A session opened from manifest text whose relative paths are against
/// base_dir (examples/ when empty); fails the test, with the message,
/// unless it opens.
uint64_t open_text(const std::string &text, const std::string &base_dir = "");

/// A manifest for residual PPO on the double tank, with [training] settings
/// small enough for a test; base_dir for open_text is examples/.
std::string residual_manifest(long total_steps, long eval_every);

}  // namespace capi_test
