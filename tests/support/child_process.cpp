#include "support/child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <utility>

extern char **environ;

namespace aidrl_test {
namespace {

std::runtime_error os_error(const std::string &what, int error) {
  return std::runtime_error(what + ": " + std::strerror(error));
}

/** Owns a posix_spawn_file_actions_t. */
class FileActions {
 public:
  FileActions() { posix_spawn_file_actions_init(&actions_); }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions_); }
  FileActions(const FileActions &) = delete;
  FileActions &operator=(const FileActions &) = delete;
  posix_spawn_file_actions_t *get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_;
};

/** Owns a posix_spawnattr_t that starts the child with every signal at its
 *  default disposition and an empty mask. */
class DefaultSignals {
 public:
  DefaultSignals() {
    posix_spawnattr_init(&attr_);
    sigset_t none, all;
    sigemptyset(&none);
    sigfillset(&all);  // glibc skips SIGKILL, SIGSTOP and its own signals
    posix_spawnattr_setsigmask(&attr_, &none);
    posix_spawnattr_setsigdefault(&attr_, &all);
    posix_spawnattr_setflags(&attr_, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  }
  ~DefaultSignals() { posix_spawnattr_destroy(&attr_); }
  DefaultSignals(const DefaultSignals &) = delete;
  DefaultSignals &operator=(const DefaultSignals &) = delete;
  const posix_spawnattr_t *get() const { return &attr_; }

 private:
  posix_spawnattr_t attr_;
};

/** A pipe whose two ends close with it unless released. Both ends are
 *  close-on-exec: dup2 in the child's file actions clears the flag on the
 *  copy the child keeps, and no other child inherits either end. */
struct Pipe {
  int read_end = -1, write_end = -1;
  Pipe() {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) throw os_error("pipe2", errno);
    read_end = fds[0];
    write_end = fds[1];
  }
  ~Pipe() {
    if (read_end >= 0) ::close(read_end);
    if (write_end >= 0) ::close(write_end);
  }
  Pipe(const Pipe &) = delete;
  Pipe &operator=(const Pipe &) = delete;
  int release_read() { return std::exchange(read_end, -1); }
  int release_write() { return std::exchange(write_end, -1); }
};

/** Adds the file action that connects descriptor fd of the child to stream;
 *  for a pipe, pipe_end is the child's end. */
void connect_stream(FileActions &actions, int fd, const Stream &stream, int pipe_end) {
  const bool input = fd == STDIN_FILENO;
  switch (stream.kind) {
    case Stream::Kind::inherit: break;
    case Stream::Kind::null:
      posix_spawn_file_actions_addopen(actions.get(), fd, "/dev/null", input ? O_RDONLY : O_WRONLY, 0);
      break;
    case Stream::Kind::file:
      posix_spawn_file_actions_addopen(actions.get(), fd, stream.path.c_str(),
                                       input ? O_RDONLY : O_WRONLY | O_CREAT | O_TRUNC, 0644);
      break;
    case Stream::Kind::pipe: posix_spawn_file_actions_adddup2(actions.get(), pipe_end, fd); break;
  }
}

/** This process's environment with the options' changes: "NAME=value". */
std::vector<std::string> child_environment(const SpawnOptions &options) {
  const auto replaced = [&](const std::string &entry) {
    const std::string name = entry.substr(0, entry.find('='));
    if (options.env.count(name) != 0) return true;
    for (const std::string &gone : options.env_unset)
      if (gone == name) return true;
    return false;
  };
  std::vector<std::string> out;
  for (char **e = environ; *e != nullptr; ++e)
    if (!replaced(*e)) out.emplace_back(*e);
  for (const auto &[name, value] : options.env) out.push_back(name + "=" + value);
  return out;
}

/** Pointers into strings, NULL-terminated, as execve wants them. */
std::vector<char *> c_strings(std::vector<std::string> &strings) {
  std::vector<char *> out;
  for (std::string &s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

ExitStatus decode(int wait_status) {
  ExitStatus s;
  s.exited = WIFEXITED(wait_status);
  s.code = s.exited ? WEXITSTATUS(wait_status) : -1;
  s.signal = WIFSIGNALED(wait_status) ? WTERMSIG(wait_status) : 0;
  return s;
}

/** Blocks SIGPIPE in this thread for its lifetime, and discards the one a
 *  write to a pipe without reader raised: that write then fails with EPIPE
 *  instead of ending the test runner. */
class SigpipeBlocked {
 public:
  SigpipeBlocked() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_, &saved_);
  }
  ~SigpipeBlocked() {
    const timespec zero{0, 0};
    while (sigtimedwait(&pipe_, nullptr, &zero) > 0) {
    }
    pthread_sigmask(SIG_SETMASK, &saved_, nullptr);
  }
  SigpipeBlocked(const SigpipeBlocked &) = delete;
  SigpipeBlocked &operator=(const SigpipeBlocked &) = delete;

 private:
  sigset_t pipe_, saved_;
};

}  // namespace

std::string ExitStatus::text() const {
  return exited ? "exit code " + std::to_string(code) : "killed by signal " + std::to_string(signal);
}

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

ChildProcess::ChildProcess(SpawnOptions options) : options_(std::move(options)) { spawn(); }

ChildProcess::ChildProcess(const std::string &program, const std::vector<std::string> &args,
                           const std::string &stdout_path, const std::string &stderr_path,
                           const std::string &cwd) {
  options_.program = program;
  options_.args = args;
  options_.cwd = cwd;
  options_.out = Stream::file(stdout_path);
  options_.err = Stream::file(stderr_path);
  spawn();
}

void ChildProcess::spawn() {
  if (options_.err.kind == Stream::Kind::pipe)
    throw std::invalid_argument("ChildProcess: the stderr of " + options_.program +
                                " cannot be a pipe; use a file");
  std::optional<Pipe> in, out;
  if (options_.in.kind == Stream::Kind::pipe) in.emplace();
  if (options_.out.kind == Stream::Kind::pipe) out.emplace();
  FileActions actions;
  connect_stream(actions, STDIN_FILENO, options_.in, in ? in->read_end : -1);
  connect_stream(actions, STDOUT_FILENO, options_.out, out ? out->write_end : -1);
  connect_stream(actions, STDERR_FILENO, options_.err, -1);
  if (!options_.cwd.empty()) posix_spawn_file_actions_addchdir_np(actions.get(), options_.cwd.c_str());
  const DefaultSignals signals;
  std::vector<std::string> argv_strings = {options_.program};
  argv_strings.insert(argv_strings.end(), options_.args.begin(), options_.args.end());
  std::vector<std::string> env_strings = child_environment(options_);
  const std::vector<char *> argv = c_strings(argv_strings);
  const std::vector<char *> envp = c_strings(env_strings);
  const int rc =
      posix_spawn(&pid_, options_.program.c_str(), actions.get(), signals.get(), argv.data(), envp.data());
  if (rc != 0) {
    pid_ = -1;
    throw os_error("cannot start " + options_.program, rc);
  }
  // The child holds its ends now (the Pipes close them here); we keep ours.
  if (in) stdin_pipe_ = in->release_write();
  if (out) stdout_pipe_ = out->release_read();
}

ChildProcess::~ChildProcess() {
  close_stdin();  // end of file on its stdin: a well-behaved child ends
  try {
    if (pid_ > 0 && !(options_.grace_s > 0.0 && wait_for(options_.grace_s))) kill();
  } catch (const std::exception &) {
    // waitpid failed: there is no child of ours left to end
  }
  if (stdout_pipe_ >= 0) ::close(stdout_pipe_);
}

void ChildProcess::send(int sig) const {
  if (pid_ > 0 && !status_) ::kill(pid_, sig);  // our own child, by its pid
}

bool ChildProcess::running() { return !wait_for(0).has_value(); }

std::optional<ExitStatus> ChildProcess::reap(bool block) {
  if (status_ || pid_ <= 0) return status_;
  int st = 0;
  pid_t r;
  do {
    r = waitpid(pid_, &st, block ? 0 : WNOHANG);
  } while (r < 0 && errno == EINTR);
  if (r < 0) throw os_error("waitpid " + std::to_string(pid_), errno);
  if (r == pid_) status_ = decode(st);
  return status_;
}

std::optional<ExitStatus> ChildProcess::wait_for(double timeout_s) {
  const double end = now_s() + timeout_s;
  for (;;) {
    if (reap(false)) return status_;
    if (now_s() >= end) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

ExitStatus ChildProcess::kill() {
  if (!reap(false)) {
    ::kill(pid_, SIGKILL);  // our own child, by its pid
    reap(true);
  }
  return *status_;
}

void ChildProcess::write(const std::string &text) {
  if (stdin_pipe_ < 0)
    throw std::runtime_error("ChildProcess: the stdin of " + options_.program + " is not a pipe");
  const SigpipeBlocked blocked;
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(stdin_pipe_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw os_error("cannot write to the stdin of " + options_.program, errno);
    done += static_cast<std::size_t>(n);
  }
}

void ChildProcess::close_stdin() {
  if (stdin_pipe_ >= 0) ::close(stdin_pipe_);
  stdin_pipe_ = -1;
}

bool ChildProcess::fill_stdout(double timeout_s) {
  const double end = now_s() + timeout_s;
  for (;;) {
    const double left = end - now_s();
    if (left < 0) return false;
    pollfd p{stdout_pipe_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left * 1000.0) + 1);
    if (ready < 0 && errno != EINTR) throw os_error("poll", errno);
    if (ready <= 0) continue;
    char buf[512];
    const ssize_t n = ::read(stdout_pipe_, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;  // end of file (or an error, which ends the stream as well)
    stdout_pending_.append(buf, static_cast<std::size_t>(n));
    return true;
  }
}

std::optional<std::string> ChildProcess::read_line(double timeout_s) {
  if (stdout_pipe_ < 0)
    throw std::runtime_error("ChildProcess: the stdout of " + options_.program + " is not a pipe");
  const double end = now_s() + timeout_s;
  for (;;) {
    const std::size_t eol = stdout_pending_.find('\n');
    if (eol != std::string::npos) {
      std::string line = stdout_pending_.substr(0, eol);
      stdout_pending_.erase(0, eol + 1);
      return line;
    }
    if (!fill_stdout(end - now_s())) return std::nullopt;
  }
}

}  // namespace aidrl_test
