#include "emulator_process.hpp"

#include "rig_protocol.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

extern char **environ;

namespace rig_test {
namespace {

std::int64_t now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

EmulatorProcess::EmulatorProcess(const std::vector<std::string> &args) {
  int in[2];
  int out[2];
  if (pipe2(in, O_CLOEXEC) != 0 || pipe2(out, O_CLOEXEC) != 0) throw std::runtime_error("pipe2 failed");
  std::vector<std::string> argv_s = {AIDRL_RIG_EMULATOR, "--control"};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char *> argv;
  for (std::string &a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  // dup2 clears close-on-exec on the new descriptor; the originals close.
  posix_spawn_file_actions_adddup2(&fa, in[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&fa, out[1], STDOUT_FILENO);
  const int rc = posix_spawn(&pid_, AIDRL_RIG_EMULATOR, &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(in[0]);
  ::close(out[1]);
  to_child_ = in[1];
  from_child_ = out[0];
  if (rc != 0) {
    pid_ = -1;
    throw std::runtime_error(std::string("posix_spawn " AIDRL_RIG_EMULATOR ": ") + std::strerror(rc));
  }
  device_ = read_line(5000);
  if (device_.empty()) throw std::runtime_error("the emulator printed no device path");
  // One control round-trip: the emulator is now inside its poll loop, so a
  // start-up delay (exec, loading) cannot eat into a driver's reply timeout.
  state();
}

EmulatorProcess::~EmulatorProcess() {
  if (to_child_ >= 0) ::close(to_child_);  // EOF on its stdin ends it
  to_child_ = -1;
  reap(3000);
  if (from_child_ >= 0) ::close(from_child_);
}

void EmulatorProcess::reap(int timeout_ms) {
  if (pid_ < 0) return;
  const std::int64_t end = now_ms() + timeout_ms;
  for (;;) {
    int status = 0;
    const pid_t r = waitpid(pid_, &status, WNOHANG);
    if (r == pid_ || (r < 0 && errno == ECHILD)) break;
    if (now_ms() >= end) {
      kill(pid_, SIGKILL);  // our own child, by its pid
      waitpid(pid_, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  pid_ = -1;
}

std::string EmulatorProcess::read_line(int timeout_ms) {
  const std::int64_t end = now_ms() + timeout_ms;
  std::string line;
  while (!rx_.next(line)) {
    const std::int64_t left = end - now_ms();
    if (left <= 0) return "";
    pollfd p{from_child_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left)) <= 0) continue;
    char buf[512];
    const ssize_t n = ::read(from_child_, buf, sizeof buf);
    if (n <= 0) return "";
    rx_.feed(std::string_view(buf, static_cast<std::size_t>(n)));
  }
  return line;
}

std::string EmulatorProcess::command(const std::string &line) {
  const std::string text = line + "\n";
  if (::write(to_child_, text.data(), text.size()) != static_cast<ssize_t>(text.size()))
    throw std::runtime_error("cannot write to the emulator's stdin");
  const std::string reply = read_line(3000);
  if (reply.empty()) throw std::runtime_error("no answer from the emulator to '" + line + "'");
  return reply;
}

std::map<std::string, double> EmulatorProcess::state() {
  const std::string reply = command("state");
  if (reply.rfind("state ", 0) != 0) throw std::runtime_error("unexpected answer to state: " + reply);
  return parse_key_values(reply);
}

void EmulatorProcess::fault(const std::string &spec) {
  const std::string reply = command("fault " + spec);
  if (reply != "ok") throw std::runtime_error("fault '" + spec + "' refused: " + reply);
}

std::string EmulatorProcess::quit() {
  const std::string text = "quit\n";
  if (::write(to_child_, text.data(), text.size()) < 0) return "";
  return wait_exit(3000);
}

std::string EmulatorProcess::wait_exit(int timeout_ms) {
  const std::int64_t end = now_ms() + timeout_ms;
  for (;;) {
    const std::int64_t left = end - now_ms();
    if (left <= 0) return "";
    const std::string line = read_line(static_cast<int>(left));
    if (line.empty()) return "";
    if (line.rfind("exit ", 0) == 0) {
      reap(timeout_ms);
      return line;
    }
  }
}

std::map<std::string, double> parse_key_values(const std::string &line) {
  std::map<std::string, double> out;
  for (const std::string &word : aidrl::serial_rig::split_tokens(line)) {
    const std::size_t eq = word.find('=');
    if (eq == std::string::npos) continue;
    double v = 0.0;
    if (aidrl::serial_rig::parse_real(word.substr(eq + 1), v)) out[word.substr(0, eq)] = v;
  }
  return out;
}

TempDir::TempDir() {
  const char *base = std::getenv("TMPDIR");
  std::string templ = std::string(base != nullptr && *base != '\0' ? base : "/tmp") + "/aidrl-rig-test-XXXXXX";
  if (mkdtemp(templ.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = templ;
}

TempDir::~TempDir() {
  if (DIR *d = opendir(path_.c_str())) {
    while (dirent *e = readdir(d)) {
      const std::string name = e->d_name;
      if (name != "." && name != "..") ::unlink((path_ + "/" + name).c_str());
    }
    closedir(d);
  }
  ::rmdir(path_.c_str());
}

}  // namespace rig_test
