#include "isolation.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>

namespace aidrl::check {

namespace {

// Messages from the child, one a line: "P<phase>", "N<key>\t<value>" or
// "R<result>\t<detail>",
// with '\\', '\n' and '\t' escaped so any text fits on its line.
std::string escape(const std::string &text) {
  std::string out;
  for (const char c : text) {
    if (c == '\\')
      out += "\\\\";
    else if (c == '\n')
      out += "\\n";
    else if (c == '\t')
      out += "\\t";
    else
      out += c;
  }
  return out;
}

std::string unescape(const std::string &text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\\' || i + 1 == text.size()) {
      out += text[i];
      continue;
    }
    const char next = text[++i];
    out += next == 'n' ? '\n' : next == 't' ? '\t' : next;
  }
  return out;
}

void write_all(int fd, const std::string &text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the parent has gone: nothing to report to
    done += static_cast<std::size_t>(n);
  }
}

std::string signal_text(int signo) {
  switch (signo) {
    case SIGSEGV: return "SIGSEGV";
    case SIGBUS: return "SIGBUS";
    case SIGABRT: return "SIGABRT";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    case SIGKILL: return "SIGKILL";
    case SIGTERM: return "SIGTERM";
    case SIGPIPE: return "SIGPIPE";
    case SIGTRAP: return "SIGTRAP";
    default: return "signal " + std::to_string(signo);
  }
}

// A crash must end the child by its signal, for the parent to name it, so
// a handler inherited from the checker goes back to the default. A
// sanitizer's handler (which would report and exit with status 1) survives
// signal(): its interceptor keeps it. On Linux the kernel's rt_sigaction is
// called directly; its struct is {handler, flags, restorer, 64-bit mask}
// on x86-64 and AArch64.
void restore_default(int signo) {
  std::signal(signo, SIG_DFL);
#if defined(__linux__) && (defined(__x86_64__) || defined(__aarch64__))
  struct {
    void (*handler)(int);
    unsigned long flags;
    void (*restorer)();
    unsigned long mask;
  } action{SIG_DFL, 0, nullptr, 0};
  ::syscall(SYS_rt_sigaction, signo, &action, nullptr, sizeof action.mask);
#endif
}

// The child: runs the body, reports its row, and ends without running this
// process's atexit handlers or static destructors (they belong to the parent).
[[noreturn]] void run_child(int fd, const CheckBody &body) {
  ::dup2(STDERR_FILENO, STDOUT_FILENO);
  for (const int signo : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGTRAP}) restore_default(signo);
  Row row;
  try {
    Probe probe(fd);
    row = body(probe);
  } catch (const std::exception &e) {
    row = {"", Result::fail, e.what()};
  } catch (...) {
    row = {"", Result::fail, "the check threw an unknown exception"};
  }
  write_all(fd, std::string("R") + result_name(row.result) + "\t" + escape(row.detail) + "\n");
  std::fflush(nullptr);
  ::_exit(0);
}

// What the parent heard from the child.
struct Heard {
  std::string phase = "the check's set-up";
  std::optional<Row> row;
  std::map<std::string, std::string> notes;
  std::string pending;  // an incomplete last line
};

void take_lines(Heard &heard, const std::string &check) {
  for (std::size_t nl; (nl = heard.pending.find('\n')) != std::string::npos;) {
    const std::string line = heard.pending.substr(0, nl);
    heard.pending.erase(0, nl + 1);
    if (line.empty()) continue;
    const std::size_t tab = line.find('\t');
    if (line[0] == 'P') heard.phase = unescape(line.substr(1));
    if (line[0] == 'N' && tab != std::string::npos)
      heard.notes[unescape(line.substr(1, tab - 1))] = unescape(line.substr(tab + 1));
    if (line[0] != 'R') continue;
    const std::string result = line.substr(1, tab == std::string::npos ? std::string::npos : tab - 1);
    const Result r = result == "PASS" ? Result::pass : result == "SKIP" ? Result::skip : Result::fail;
    heard.row = Row{check, r, tab == std::string::npos ? "" : unescape(line.substr(tab + 1))};
  }
}

// Reads the child's messages until it closes the pipe (true) or the time is
// up (false).
bool listen(int fd, double timeout_s, Heard &heard, const std::string &check) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
    if (ready < 0 && errno != EINTR) return true;
    if (ready <= 0) continue;
    char buf[4096];
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return true;
    heard.pending.append(buf, static_cast<std::size_t>(n));
    take_lines(heard, check);
  }
}

std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", s);
  return text;
}

}  // namespace

void Probe::phase(const std::string &call) { write_all(fd_, "P" + escape(call) + "\n"); }

void Probe::note(const std::string &key, const std::string &value) {
  write_all(fd_, "N" + escape(key) + "\t" + escape(value) + "\n");
}

Row run_isolated(const std::string &check, double timeout_s, const CheckBody &body,
                 std::map<std::string, std::string> *notes) {
  int fds[2];
  if (::pipe(fds) != 0)
    return {check, Result::fail, std::string("cannot make a pipe: ") + std::strerror(errno)};
  std::fflush(nullptr);  // the child must not write this process's buffered output again
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return {check, Result::fail, std::string("cannot fork: ") + std::strerror(errno)};
  }
  if (pid == 0) {
    ::close(fds[0]);
    run_child(fds[1], body);
  }
  ::close(fds[1]);
  Heard heard;
  const bool ended = listen(fds[0], timeout_s, heard, check);
  ::close(fds[0]);
  if (notes != nullptr) *notes = heard.notes;
  if (!ended) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!ended) return {check, Result::fail, "hung > " + seconds_text(timeout_s) + " s in " + heard.phase};
  if (WIFSIGNALED(status))
    return {check, Result::fail, "crashed: " + signal_text(WTERMSIG(status)) + " in " + heard.phase};
  if (heard.row) return *heard.row;
  return {check, Result::fail,
          "the process exited with status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
              " in " + heard.phase + " (a plugin must never end the host's process)"};
}

}  // namespace aidrl::check
