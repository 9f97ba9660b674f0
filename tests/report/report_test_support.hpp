// Helpers of the report tests: scratch folders, text files, and run and
// baseline folders written by hand in the layout trainer.cpp and
// experiment.cpp write.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace report_test {

/// The source tree (examples/).
std::string source_dir();
/// The `aidrl` program.
std::string cli_path();

/// A fresh empty folder, removed with its contents when destroyed.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir &) = delete;
  TempDir &operator=(const TempDir &) = delete;
  const std::string &path() const { return path_; }
  /// path()/relative.
  std::string at(const std::string &relative) const;

 private:
  std::string path_;
};

void write_text(const std::string &path, const std::string &text);
std::string read_text(const std::string &path);
bool exists(const std::string &path);

/// One evaluation: steps and mean |e| per step (the return is -200 times it).
struct Eval {
  uint64_t steps;
  double mean_abs_error;
};

/// The key names of the files written: this aidrl's, or those of an older
/// one that carried the double tank's unit (mean_abs_error_cm, ...).
enum class Keys { current, legacy };

/// Writes an experiment run folder: run.json, manifest.toml, evaluations.csv
/// and, if finished, an (empty) final.ckpt.
void write_run(const std::string &dir, const std::string &method, uint64_t seed,
               const std::vector<Eval> &evals, bool finished = true, const std::string &label = "",
               Keys keys = Keys::current);

/// Writes a baseline folder: baseline.json and manifest.toml.
void write_baseline(const std::string &dir, const std::string &name, double mean_abs_error,
                    Keys keys = Keys::current);

/// Runs a shell command; returns its stdout and sets status.
std::string run_command(const std::string &command_line, int &status);

}  // namespace report_test
