// A child process for the signal tests: `aidrl` started with posix_spawn,
// its stdout and stderr in files, signalled and reaped by its pid (never by
// name), killed with SIGKILL at the end if a test left it running.
#ifndef AIDRL_TESTS_SIGNALS_CHILD_PROCESS_HPP
#define AIDRL_TESTS_SIGNALS_CHILD_PROCESS_HPP

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace signals_test {

/** How a child ended. */
struct ExitStatus {
  bool exited = false;    ///< it called exit (not killed by a signal)
  int code = -1;          ///< its exit code, when exited
  int signal = 0;         ///< the signal that killed it, when not exited
  std::string text() const;
};

/** A running program. */
class ChildProcess {
 public:
  /** Starts program with args in folder cwd ("" = this process's); stdout
   *  and stderr go to those files. */
  ChildProcess(const std::string &program, const std::vector<std::string> &args, const std::string &stdout_path,
               const std::string &stderr_path, const std::string &cwd = "");
  ~ChildProcess();
  ChildProcess(const ChildProcess &) = delete;
  ChildProcess &operator=(const ChildProcess &) = delete;

  /** Sends sig to the child. */
  void send(int sig) const;
  /** Waits up to timeout_s for the child to end; nullopt if it has not. */
  std::optional<ExitStatus> wait_for(double timeout_s);
  /** Whether it still runs. */
  bool running();

 private:
  pid_t pid_ = -1;
  std::optional<ExitStatus> status_;
};

/** The whole content of a file ("" if it cannot be read). */
std::string read_text(const std::string &path);
/** Seconds on the monotonic clock. */
double now_s();

}  // namespace signals_test

#endif  // AIDRL_TESTS_SIGNALS_CHILD_PROCESS_HPP
