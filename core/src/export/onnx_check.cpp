/// @file onnx_check.cpp
/// check_onnx_export: writes the samples as CSV and runs the export's own
/// check script on them in a child process (posix_spawn, no shell, so no
/// path or name is ever parsed by one).
#include <aidrl/core/controller_export.hpp>
#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/onnx_check.hpp>

#include "onnx_check_script.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <set>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

namespace aidrl {

namespace {

namespace fs = std::filesystem;

/// A file made by mkstemp in $TMPDIR (or /tmp), removed when this goes.
class TempFile {
 public:
  explicit TempFile(const std::string &tag) {
    const char *tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/aidrl-" + tag + "-XXXXXX";
    fd_ = ::mkstemp(pattern.data());
    if (fd_ < 0) throw IoError("cannot create a temporary file " + pattern + ": " + std::strerror(errno));
    path_ = pattern;
  }
  ~TempFile() {
    ::close(fd_);
    ::unlink(path_.c_str());
  }
  TempFile(const TempFile &) = delete;
  TempFile &operator=(const TempFile &) = delete;
  const std::string &path() const { return path_; }
  int fd() const { return fd_; }

 private:
  std::string path_;
  int fd_ = -1;
};

void add_columns(std::string &header, const char *name, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k)
    header += (header.empty() ? "" : ",") + std::string(name) + "_" + std::to_string(k);
}

/// The samples as the script's CSV: columns x_0.., r_0.., and y, z, u only
/// when the first sample has them; every sample must have the same sizes.
std::string samples_csv(const std::vector<OnnxSample> &samples) {
  if (samples.empty()) throw Error("check_onnx_export: no samples to compare; give at least one");
  using Field = std::vector<double> OnnxSample::*;
  static const std::pair<const char *, Field> fields[] = {{"x", &OnnxSample::x},
                                                          {"r", &OnnxSample::r},
                                                          {"z", &OnnxSample::z},
                                                          {"y", &OnnxSample::y},
                                                          {"u_residual", &OnnxSample::u_residual},
                                                          {"u", &OnnxSample::u}};
  std::string text;
  for (const auto &[name, field] : fields) add_columns(text, name, (samples.front().*field).size());
  text += "\n";
  for (std::size_t i = 0; i < samples.size(); ++i) {
    std::string row;
    for (const auto &[name, field] : fields) {
      const std::vector<double> &v = samples[i].*field;
      if (v.size() != (samples.front().*field).size())
        throw Error("check_onnx_export: sample " + std::to_string(i) + " has " + std::to_string(v.size()) +
                    " " + name + " values, sample 0 has " + std::to_string((samples.front().*field).size()) +
                    "; give every sample the same sizes");
      for (double a : v) row += (row.empty() ? "" : ",") + csv_number(a);
    }
    text += row + "\n";
  }
  return text;
}

bool executable_file(const std::string &path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec) && ::access(path.c_str(), X_OK) == 0;
}

/// The interpreters to try, in order: $AIDRL_PYTHON alone when set, else
/// every python3 on PATH, each once (a version manager's python3 often
/// comes first on PATH without Debian's python3-onnx).
std::vector<std::string> python_candidates() {
  if (const char *forced = std::getenv("AIDRL_PYTHON"); forced && *forced) {
    if (!executable_file(forced))
      throw Error(std::string("AIDRL_PYTHON='") + forced +
                  "' is not an executable file; point it at a python3 with numpy and onnx, or unset it");
    return {forced};
  }
  std::vector<std::string> out;
  std::set<std::string> seen;
  const char *path = std::getenv("PATH");
  const std::string dirs = path ? path : "";
  for (std::size_t start = 0; start <= dirs.size();) {
    std::size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const std::string dir = dirs.substr(start, end - start);
    start = end + 1;
    const std::string candidate = (fs::path(dir.empty() ? "." : dir) / "python3").string();
    std::error_code ec;
    if (!executable_file(candidate)) continue;
    const std::string real = fs::canonical(candidate, ec).string();
    if (seen.insert(ec ? candidate : real).second) out.push_back(candidate);
  }
  if (out.empty())
    throw Error(
        "the ONNX check needs python3, and there is none on PATH: apt-get install python3 python3-numpy "
        "python3-onnx, or set AIDRL_PYTHON to one");
  return out;
}

struct ProcessResult {
  int status = -1;  ///< exit status, or -1 when killed by a signal
  std::string output;
};

/// Runs argv (argv[0] a path) with standard output and error in one file.
ProcessResult run_process(std::vector<std::string> argv) {
  TempFile log("onnx-check-log");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, log.fd(), 1);
  posix_spawn_file_actions_adddup2(&actions, log.fd(), 2);
  std::vector<char *> args;
  for (std::string &a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, argv[0].c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw Error("cannot run " + argv[0] + ": " + std::strerror(rc));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  ProcessResult r;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.output = read_file(log.path(), kMaxTextFileBytes);
  return r;
}

/// The number after "key: " at the start of a line of text, or NaN.
double field_after(const std::string &text, const std::string &key) {
  std::size_t at = 0;
  while ((at = text.find(key + ": ", at)) != std::string::npos) {
    if (at == 0 || text[at - 1] == '\n') return std::strtod(text.c_str() + at + key.size() + 2, nullptr);
    at += key.size();
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

OnnxCheckResult check_onnx_export(const std::string &dir, const std::string &name,
                                  const std::vector<OnnxSample> &samples) {
  if (const std::string bad = export_name_problem(name); !bad.empty())
    throw Error("check_onnx_export: the export name '" + name + "' " + bad);
  const std::string script = dir + "/" + name + "_check.py";
  std::error_code ec;
  if (!fs::is_regular_file(script, ec))
    throw Error("check_onnx_export: no " + script + "; write the export first (aidrl export --format onnx)");
  TempFile csv("onnx-check-samples");
  write_file_atomic(csv.path(), samples_csv(samples));
  ProcessResult run;
  std::string tried;
  for (const std::string &python : python_candidates()) {
    run = run_process({python, script, "--compare", csv.path()});
    tried += (tried.empty() ? "" : ", ") + python;
    if (run.status != static_cast<int>(OnnxScriptStatus::MissingModule)) break;
  }
  OnnxCheckResult result;
  result.output = run.output;
  switch (static_cast<OnnxScriptStatus>(run.status)) {
    case OnnxScriptStatus::Ok:
    case OnnxScriptStatus::AboveTolerance: {
      // A status without its figures is a script that ended early: an error.
      const double diff = field_after(run.output, "max_abs_difference"),
                   n = field_after(run.output, "samples");
      if (std::isnan(diff) || !(n >= 0)) break;
      result.checker_passed = true;
      result.max_abs_difference = diff;
      result.samples = static_cast<std::size_t>(n);
      return result;
    }
    case OnnxScriptStatus::CheckerFailed:
      result.max_abs_difference = std::numeric_limits<double>::infinity();
      return result;
    case OnnxScriptStatus::MissingModule:
      throw Error("the ONNX check needs python3 with numpy and onnx (tried " + tried + "): " + run.output);
    default: break;
  }
  throw Error("the ONNX check " + script + " could not compare (exit status " + std::to_string(run.status) +
              "): " + run.output);
}

}  // namespace aidrl
