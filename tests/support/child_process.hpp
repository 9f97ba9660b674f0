// A program a test starts and controls: spawned with posix_spawn from an
// argument vector (no shell), with its own environment additions, working
// folder and standard streams (inherited, /dev/null, a file or a pipe);
// signalled, waited for with a timeout and killed by its pid, never by name.
// A test that fails half way cannot leave its child behind: the destructor
// closes the child's stdin, gives it a grace period to end and then kills it.
#ifndef AIDRL_TESTS_SUPPORT_CHILD_PROCESS_HPP
#define AIDRL_TESTS_SUPPORT_CHILD_PROCESS_HPP

#include <sys/types.h>

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace aidrl_test {

/** How a child ended. */
struct ExitStatus {
  bool exited = false;  ///< it called exit (not killed by a signal)
  int code = -1;        ///< its exit code, when exited
  int signal = 0;       ///< the signal that killed it, when not exited
  /** "exit code 3" or "killed by signal 9", for failure output. */
  std::string text() const;
};

/** Where one standard stream of the child goes. */
struct Stream {
  enum class Kind {
    inherit,  ///< this process's own stream
    null,     ///< /dev/null
    file,     ///< a file, created or truncated (for stdin: read)
    pipe      ///< a pipe to this process (write() / read_line())
  };
  Kind kind = Kind::inherit;
  std::string path;  ///< for Kind::file

  static Stream inherit() { return {Kind::inherit, ""}; }
  static Stream null() { return {Kind::null, ""}; }
  static Stream file(std::string path) { return {Kind::file, std::move(path)}; }
  static Stream pipe() { return {Kind::pipe, ""}; }
};

/** What to start and how. */
struct SpawnOptions {
  /** The program's path (not looked up on PATH). */
  std::string program;
  /** Its arguments after argv[0] (which is program). */
  std::vector<std::string> args;
  /** Variables set in the child on top of this process's environment. */
  std::map<std::string, std::string> env;
  /** Variables removed from the child's environment. */
  std::vector<std::string> env_unset;
  /** Its working folder ("" = this process's). */
  std::string cwd;
  Stream in = Stream::null();
  Stream out = Stream::inherit();
  Stream err = Stream::inherit();
  /** How long the destructor waits, after closing the child's stdin, for
   *  the child to end by itself before it kills it (0: kill at once). */
  double grace_s = 0.0;
};

/** A running (or ended, not yet destroyed) child process. */
class ChildProcess {
 public:
  /** Starts the program. The child starts with every signal at its default
   *  disposition and none blocked, as from a shell: the test runner's own
   *  signal setup must not leak into it. Throws std::runtime_error naming
   *  the program if it cannot be started (e.g. it does not exist). */
  explicit ChildProcess(SpawnOptions options);
  /** Starts program with args, stdin from /dev/null and stdout and stderr
   *  into the two files, in folder cwd ("" = this process's). */
  ChildProcess(const std::string &program, const std::vector<std::string> &args,
               const std::string &stdout_path, const std::string &stderr_path, const std::string &cwd = "");
  /** Closes the pipes and ends the child (see SpawnOptions::grace_s). */
  ~ChildProcess();
  ChildProcess(const ChildProcess &) = delete;
  ChildProcess &operator=(const ChildProcess &) = delete;

  /** The child's process id. */
  pid_t pid() const { return pid_; }
  /** Sends sig to the child (nothing once it has been reaped). */
  void send(int sig) const;
  /** Waits up to timeout_s for the child to end; nullopt if it has not. */
  std::optional<ExitStatus> wait_for(double timeout_s);
  /** Whether it still runs. */
  bool running();
  /** Kills the child with SIGKILL (unless it already ended) and reaps it. */
  ExitStatus kill();

  /** Writes text to the child's stdin pipe; throws std::runtime_error if
   *  stdin is not a pipe or the child closed it. */
  void write(const std::string &text);
  /** Closes the child's stdin pipe (the child reads end of file). */
  void close_stdin();
  /** The next line (without its '\n') the child writes to its stdout pipe,
   *  waiting up to timeout_s; nullopt on timeout or end of file. Throws
   *  std::runtime_error if stdout is not a pipe. */
  std::optional<std::string> read_line(double timeout_s);

 private:
  void spawn();
  std::optional<ExitStatus> reap(bool block);
  bool fill_stdout(double timeout_s);

  SpawnOptions options_;
  pid_t pid_ = -1;
  int stdin_pipe_ = -1;   // our end of the child's stdin, or -1
  int stdout_pipe_ = -1;  // our end of the child's stdout, or -1
  std::string stdout_pending_;
  std::optional<ExitStatus> status_;
};

/** Seconds on the monotonic clock. */
double now_s();

}  // namespace aidrl_test

#endif  // AIDRL_TESTS_SUPPORT_CHILD_PROCESS_HPP
