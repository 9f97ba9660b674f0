/// @file octave_controller.cpp
/// OctaveController: octave-cli as a child process on three pipes. The
/// protocol is one line each way per request and every wait is a poll with a
/// deadline, so a child that hangs, dies or writes to stderr without end can
/// neither block the host nor leave a zombie behind.
#include <aidrl/core/octave_controller.hpp>

#include <aidrl/core/controller_export.hpp>
#include <aidrl/core/errors.hpp>
#include <aidrl/core/quote.hpp>

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace aidrl {

namespace {

using Clock = std::chrono::steady_clock;

/// Octave's stderr kept for messages: the end of it, where the error is.
constexpr std::size_t kStderrKeep = 16 * 1024;
/// How long a child that was asked to stop (stdin closed) may take to exit.
constexpr std::chrono::milliseconds kExitGrace{2000};

std::string find_on_path(const std::string &program) {
  const char *path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
    const std::string candidate = dir + "/" + program;
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    start = end + 1;
  }
  return "";
}

/// A double as text Octave's sscanf('%f') reads back exactly.
void append_number(std::string &line, double v) {
  char buf[40];
  if (std::isnan(v))
    std::snprintf(buf, sizeof buf, " NaN");
  else if (std::isinf(v))
    std::snprintf(buf, sizeof buf, v > 0 ? " Inf" : " -Inf");
  else
    std::snprintf(buf, sizeof buf, " %.17g", v);
  line += buf;
}

/// The loop octave runs: one request line in, one answer line out. A
/// request is a command (1: step, 0: reset) and x, y, r. Read with fscanf and
/// a count: Octave's fgetl on a pipe waits for more than the line.
std::string driver_script(const std::string &name, uint32_t nx, uint32_t ny, uint32_t nu) {
  const std::string n = std::to_string(1 + nx + 2 * ny), x0 = "2", y0 = std::to_string(2 + nx),
                    r0 = std::to_string(2 + nx + ny), nus = std::to_string(nu);
  return "more off; addpath(pwd()); s = " + name +
         "(); disp('aidrl-ready'); fflush(stdout);\n"
         "while true\n"
         "  [v, count] = fscanf(stdin, '%f', " +
         n +
         ");\n"
         "  if count < " +
         n +
         ", break; end\n"
         "  if v(1) == 0, s = " +
         name +
         "(); disp('aidrl-ready'); fflush(stdout); continue; end\n"
         "  [u, s] = " +
         name + "(s, v(" + x0 + ":" + std::to_string(1 + nx) + "), v(" + y0 + ":" +
         std::to_string(1 + nx + ny) + "), v(" + r0 + ":" + n +
         "));\n"
         "  if ~isnumeric(u) || numel(u) ~= " +
         nus + ", error('aidrl:driver', '" + name + ".m returned u with %d elements, expected " + nus +
         " (one per input)', numel(u)); end\n"
         "  printf('aidrl-u'); printf(' %.17g', double(u)); printf('\\n'); fflush(stdout);\n"
         "end\n";
}

std::string exit_text(int status) {
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  return "status " + std::to_string(status);
}

/// Octave's stderr without the line Octave 7 adds to every error exit.
std::string clean_stderr(const std::string &err) {
  std::string out;
  std::size_t start = 0;
  while (start < err.size()) {
    std::size_t end = err.find('\n', start);
    end = end == std::string::npos ? err.size() : end + 1;
    const std::string line = err.substr(start, end - start);
    if (line.find("ignoring const execution_exception") == std::string::npos) out += line;
    start = end;
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

}  // namespace

/// The child and its pipes. Owned by a unique_ptr, so it is reaped when a
/// constructor throws as well as in the destructor.
struct OctaveController::Child {
  pid_t pid = -1;
  int in = -1, out = -1, err = -1;
  std::string out_buf, err_buf, noise;
  std::string status;  ///< how the child ended, once reaped

  ~Child() { stop(); }
  void spawn(const std::string &exe, const std::string &dir, const std::string &script);
  void write_line(const std::string &line, const std::string &file);
  std::string read_answer(Clock::time_point deadline, const std::string &file, double timeout_s);
  /// Stops the child (stdin closed, then SIGKILL after the grace), reaps it
  /// and closes every pipe. Never throws.
  void stop();
  [[noreturn]] void fail(const std::string &what, const std::string &file);

 private:
  bool pump(int timeout_ms);
  void drain_stderr(Clock::time_point until);
};

void OctaveController::Child::spawn(const std::string &exe, const std::string &dir,
                                    const std::string &script) {
  int pin[2], pout[2], perr[2];
  if (::pipe2(pin, O_CLOEXEC) != 0)
    throw Error(std::string("cannot create a pipe for octave-cli: ") + std::strerror(errno));
  in = pin[1];
  if (::pipe2(pout, O_CLOEXEC) != 0) {
    ::close(pin[0]);
    throw Error(std::string("cannot create a pipe for octave-cli: ") + std::strerror(errno));
  }
  out = pout[0];
  if (::pipe2(perr, O_CLOEXEC) != 0) {
    ::close(pin[0]), ::close(pout[1]);
    throw Error(std::string("cannot create a pipe for octave-cli: ") + std::strerror(errno));
  }
  err = perr[0];
  std::vector<std::string> args = {exe, "--no-gui", "--quiet", "--norc", "--no-history", "--eval", script};
  std::vector<char *> argv;
  for (std::string &a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid = ::fork();
  if (pid == 0) {
    // Only async-signal-safe calls from here to exec.
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    ::setpgid(0, 0);  // a Ctrl-C meant for the host does not kill octave mid-answer
    const int fds[3] = {pin[0], pout[1], perr[1]};
    for (int t = 0; t < 3; ++t) {
      if (fds[t] == t)
        ::fcntl(t, F_SETFD, 0);
      else
        ::dup2(fds[t], t);
    }
    if (::chdir(dir.c_str()) != 0) {
      static const char msg[] = "error: cannot change into the export's folder\n";
      (void)!::write(2, msg, sizeof msg - 1);
      ::_exit(126);
    }
    ::execv(exe.c_str(), argv.data());
    static const char msg[] = "error: cannot execute octave-cli\n";
    (void)!::write(2, msg, sizeof msg - 1);
    ::_exit(127);
  }
  const int fork_errno = errno;
  ::close(pin[0]), ::close(pout[1]), ::close(perr[1]);
  if (pid < 0) throw Error(std::string("cannot start octave-cli: fork failed: ") + std::strerror(fork_errno));
  for (int fd : {out, err}) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
}

void OctaveController::Child::write_line(const std::string &line, const std::string &file) {
  // SIGPIPE blocked in this thread only: a dead child is an EPIPE to report,
  // not a signal that kills the host. A SIGPIPE raised meanwhile is consumed.
  sigset_t pipe_set, old;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old);
  sigset_t pending;
  sigpending(&pending);
  const bool was_pending = sigismember(&pending, SIGPIPE) == 1;
  std::size_t done = 0;
  int error = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(in, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      error = errno;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  if (error == EPIPE && !was_pending) {
    const timespec zero{0, 0};
    while (sigtimedwait(&pipe_set, nullptr, &zero) < 0 && errno == EINTR) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  if (error == EPIPE) fail("exited while running", file);
  if (error != 0)
    fail(std::string("could not be written to (") + std::strerror(error) + ") while running", file);
}

/// Reads what the child wrote within timeout_ms; false at EOF of stdout.
bool OctaveController::Child::pump(int timeout_ms) {
  pollfd fds[2] = {{out, POLLIN, 0}, {err, POLLIN, 0}};
  const int n = ::poll(fds, err >= 0 ? 2 : 1, timeout_ms);
  if (n < 0 && errno != EINTR) return false;
  char buf[4096];
  if (err >= 0 && (fds[1].revents & (POLLIN | POLLHUP | POLLERR))) {
    const ssize_t k = ::read(err, buf, sizeof buf);
    if (k > 0) {
      err_buf.append(buf, static_cast<std::size_t>(k));
      if (err_buf.size() > 2 * kStderrKeep) err_buf.erase(0, err_buf.size() - kStderrKeep);
    } else if (k == 0) {
      ::close(err), err = -1;
    }
  }
  if (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) {
    const ssize_t k = ::read(out, buf, sizeof buf);
    if (k == 0 || (k < 0 && errno != EAGAIN && errno != EINTR)) return false;
    if (k > 0) out_buf.append(buf, static_cast<std::size_t>(k));
  }
  return true;
}

std::string OctaveController::Child::read_answer(Clock::time_point deadline, const std::string &file,
                                                 double timeout_s) {
  for (;;) {
    for (std::size_t nl; (nl = out_buf.find('\n')) != std::string::npos;) {
      std::string line = out_buf.substr(0, nl);
      out_buf.erase(0, nl + 1);
      if (line.compare(0, 6, "aidrl-") == 0) return line;
      // Output the export printed itself (a statement without ';'): kept for messages.
      noise += line + "\n";
      if (noise.size() > 2048) noise.erase(0, noise.size() - 1024);
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      ::kill(pid, SIGKILL);
      char secs[32];
      std::snprintf(secs, sizeof secs, "%g", timeout_s);
      fail(std::string("gave no answer within ") + secs +
               " s (a step that loops or waits, e.g. for pause or input) and was stopped while running",
           file);
    }
    if (!pump(static_cast<int>(std::min<long long>(left, 1000)))) fail("exited while running", file);
  }
}

void OctaveController::Child::drain_stderr(Clock::time_point until) {
  char buf[4096];
  while (err >= 0 && Clock::now() < until) {
    pollfd p{err, POLLIN, 0};
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now()).count();
    if (::poll(&p, 1, static_cast<int>(std::clamp<long long>(left, 1, 50))) <= 0) continue;
    const ssize_t k = ::read(err, buf, sizeof buf);
    if (k > 0)
      err_buf.append(buf, static_cast<std::size_t>(k));
    else if (k == 0 || errno != EAGAIN)
      ::close(err), err = -1;
  }
  if (err_buf.size() > kStderrKeep) err_buf.erase(0, err_buf.size() - kStderrKeep);
}

void OctaveController::Child::stop() {
  if (in >= 0) ::close(in), in = -1;
  if (pid > 0) {
    int st = 0;
    const auto until = Clock::now() + kExitGrace;
    pid_t r;
    while ((r = ::waitpid(pid, &st, WNOHANG)) == 0 && Clock::now() < until) {
      if (err >= 0)
        drain_stderr(Clock::now() + std::chrono::milliseconds(10));
      else
        ::usleep(2000);
    }
    if (r == 0) {
      ::kill(pid, SIGKILL);
      while ((r = ::waitpid(pid, &st, 0)) < 0 && errno == EINTR) {
      }
    }
    status = r == pid ? exit_text(st) : "status unknown";
    pid = -1;
  }
  if (out >= 0) ::close(out), out = -1;
  if (err >= 0) ::close(err), err = -1;
}

void OctaveController::Child::fail(const std::string &what, const std::string &file) {
  drain_stderr(Clock::now() + std::chrono::milliseconds(500));
  stop();
  std::string message = "octave-cli " + what + " " + quoted(file, kQuotePathMaxBytes) + " (" + status + ")";
  const std::string said = clean_stderr(err_buf);
  if (!said.empty()) message += "; octave said:\n" + printable(said, 4000);
  if (!noise.empty()) message += "\nits other output:\n" + printable(noise, 1000);
  throw Error(message + "\nFix the file or export it again (aidrl export --format matlab).");
}

OctaveController::OctaveController(const std::string &dir, const std::string &name, uint32_t n_state,
                                   uint32_t n_output, uint32_t n_input, double timeout_s)
    : file_(dir + "/" + name + ".m"),
      n_state_(n_state),
      n_output_(n_output),
      n_input_(n_input),
      timeout_s_(timeout_s) {
  if (const std::string problem = export_name_problem(name); !problem.empty())
    throw Error("octave controller: the export name " + quoted(name) + " " + problem);
  if (n_output == 0 || n_input == 0)
    throw Error("octave controller: a controller needs at least one output and one input");
  if (!(timeout_s > 0.0)) throw Error("octave controller: the timeout must be > 0 s");
  if (::access(file_.c_str(), R_OK) != 0) {
    const std::string why = std::strerror(errno);
    throw Error("octave controller: cannot read " + quoted(file_, kQuotePathMaxBytes) + " (" + why +
                "); write it with aidrl export --format matlab --out " + quoted(dir, kQuotePathMaxBytes));
  }
  const std::string exe = find_on_path("octave-cli");
  if (exe.empty())
    throw Error(
        "octave controller: octave-cli was not found on PATH; install Octave (apt-get install octave) "
        "or add the folder holding octave-cli to PATH");
  child_ = std::make_unique<Child>();
  child_->spawn(exe, dir, driver_script(name, n_state, n_output, n_input));
  // Octave's start-up and its first parse of the file take far longer than a step.
  const double start_s = std::max(timeout_s, 60.0);
  child_->read_answer(Clock::now() + std::chrono::milliseconds(static_cast<long long>(start_s * 1000)), file_,
                      start_s);
}

OctaveController::~OctaveController() = default;

void OctaveController::reset() {
  if (!child_ || child_->pid <= 0)
    throw Error("octave-cli is no longer running " + quoted(file_, kQuotePathMaxBytes) +
                " (an earlier error stopped it); start a new controller");
  // A reset carries x, y and r too (zeros), so every request has one length.
  line_.assign("0");
  for (uint32_t i = 0; i < n_state_ + 2 * n_output_; ++i) line_ += " 0";
  line_ += '\n';
  child_->write_line(line_, file_);
  child_->read_answer(Clock::now() + std::chrono::milliseconds(static_cast<long long>(timeout_s_ * 1000)),
                      file_, timeout_s_);
}

void OctaveController::step(const double *x, const double *y, const double *r, double *u) {
  if (!child_ || child_->pid <= 0)
    throw Error("octave-cli is no longer running " + quoted(file_, kQuotePathMaxBytes) +
                " (an earlier error stopped it); start a new controller");
  line_.assign("1");
  for (uint32_t i = 0; i < n_state_; ++i) append_number(line_, x[i]);
  for (uint32_t i = 0; i < n_output_; ++i) append_number(line_, y[i]);
  for (uint32_t i = 0; i < n_output_; ++i) append_number(line_, r[i]);
  line_ += '\n';
  child_->write_line(line_, file_);
  const std::string answer = child_->read_answer(
      Clock::now() + std::chrono::milliseconds(static_cast<long long>(timeout_s_ * 1000)), file_, timeout_s_);
  const bool is_u = answer.compare(0, 8, "aidrl-u ") == 0;
  const char *p = answer.c_str() + (is_u ? 8 : 0);
  uint32_t got = 0;
  for (char *end = nullptr; is_u; p = end) {
    const double v = std::strtod(p, &end);
    if (end == p) break;
    if (got < n_input_) u[got] = v;
    ++got;
  }
  if (!is_u || got != n_input_ || *p != '\0')
    child_->fail(
        "answered " + quoted(answer) + ", not the " + std::to_string(n_input_) + " values of u, running",
        file_);
}

std::string OctaveController::describe() const { return "octave-cli " + file_; }

int OctaveController::pid() const { return child_ && child_->pid > 0 ? static_cast<int>(child_->pid) : 0; }

}  // namespace aidrl
