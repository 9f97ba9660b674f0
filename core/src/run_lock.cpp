#include <aidrl/core/io.hpp>
#include <aidrl/core/run_lock.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

namespace fs = std::filesystem;

namespace aidrl {

namespace {

// The locks this process holds, by canonical lock-file path. flock() alone
// cannot tell this thread's nested lock from another thread's: two open()s of
// one file in one process conflict like two processes do.
struct HeldLock {
  int fd = -1;
  std::thread::id owner;
  int depth = 1;
};

std::mutex &registry_mutex() {
  static std::mutex m;
  return m;
}

std::map<std::string, HeldLock> &registry() {
  static std::map<std::string, HeldLock> held;
  return held;
}

// Text from a file or the command line, safe to print: control characters
// (an escape sequence would reach the terminal) become '?', and it is cut.
std::string printable(const std::string &text, std::size_t max_length = 200) {
  std::string out;
  for (char c : text) {
    if (out.size() >= max_length) return out + "...";
    const auto u = static_cast<unsigned char>(c);
    out += (u < 0x20 || u == 0x7f) ? '?' : c;
  }
  return out;
}

// This process's command line, the program by its file name only:
// "aidrl experiment paper.toml --out runs/paper".
std::string this_command() {
  std::string raw;
  try {
    raw = read_file("/proc/self/cmdline");
  } catch (const Error &) {
    return "";
  }
  std::string command;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= raw.size(); ++i) {
    if (i < raw.size() && raw[i] != '\0') continue;
    if (i == raw.size() && start == i) break;
    std::string word = raw.substr(start, i - start);
    if (command.empty()) word = fs::path(word).filename().string();
    command += (command.empty() ? "" : " ") + word;
    start = i + 1;
  }
  return command;
}

std::string host_name() {
  char name[HOST_NAME_MAX + 1] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "";
  return name;
}

// Who holds a lock, as its lock file says ("pid=", "host=", "command=" lines).
struct Holder {
  std::string pid, host, command;
};

Holder read_holder(int fd) {
  char buf[4096];
  const ssize_t n = ::pread(fd, buf, sizeof buf, 0);
  Holder h;
  if (n <= 0) return h;
  std::string text(buf, static_cast<std::size_t>(n));
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    const auto eq = line.find('=');
    if (eq != std::string::npos) {
      const std::string key = line.substr(0, eq), value = printable(line.substr(eq + 1));
      if (key == "pid") h.pid = value;
      if (key == "host") h.host = value;
      if (key == "command") h.command = value;
    }
    start = end + 1;
  }
  return h;
}

// "another aidrl (pid 1234, 'aidrl experiment paper.toml')"; the host only
// when it is not this one (a cluster's shared folder).
std::string describe(const Holder &h) {
  if (h.pid.empty()) return "another aidrl (which has not written its pid yet)";
  std::string who = "another aidrl (pid " + h.pid;
  if (!h.host.empty() && h.host != host_name()) who += " on host " + h.host;
  if (!h.command.empty()) who += ", '" + h.command + "'";
  return who + ")";
}

void write_holder(int fd) {
  const std::string text =
      "pid=" + std::to_string(::getpid()) + "\nhost=" + host_name() + "\ncommand=" + this_command() + "\n";
  // Only for messages: a failure here does not weaken the lock itself.
  if (::ftruncate(fd, 0) == 0) {
    const ssize_t written = ::pwrite(fd, text.data(), text.size(), 0);
    (void)written;
  }
}

// Takes the flock or says why not. Returns the open lock file.
int acquire(const std::string &folder, const std::string &lock_path) {
  // O_NOFOLLOW: a link planted under the lock file's name is refused rather
  // than followed to a file we would then overwrite with our pid.
  const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0)
    throw IoError("cannot lock folder '" + folder + "': cannot open its lock file '" + lock_path +
                  "': " + std::strerror(errno));
  int rc;
  do rc = ::flock(fd, LOCK_EX | LOCK_NB);
  while (rc != 0 && errno == EINTR);
  if (rc == 0) return fd;
  const int why = errno;
  if (why == EWOULDBLOCK) {
    const Holder holder = read_holder(fd);
    ::close(fd);
    throw RunLockedError(describe(holder) + " is writing " + folder +
                         "; wait for it or stop it (its lock: " + lock_path + ")");
  }
  ::close(fd);
  throw IoError(
      "cannot lock folder '" + folder + "' (" + lock_path + "): " + std::strerror(why) +
      (why == ENOLCK || why == EOPNOTSUPP || why == ENOSYS
           ? "; the file system does not support flock(), so aidrl cannot keep a second process out; "
             "write to a local file system or one mounted with lock support"
           : ""));
}

// What interrupted writes left in folder and in the subfolders it covers;
// a subfolder that is a link is not followed (it may lead anywhere).
void remove_leftovers(const std::string &folder, const std::vector<std::string> &covered) {
  remove_interrupted_writes(folder);
  for (const std::string &name : covered) {
    const fs::path sub = fs::path(folder) / name;
    std::error_code ec;
    if (fs::symlink_status(sub, ec).type() == fs::file_type::directory)
      remove_interrupted_writes(sub.string());
  }
}

}  // namespace

RunLock::RunLock(const std::string &folder, const std::string &lock_file,
                 const std::vector<std::string> &covered)
    : folder_(folder) {
  make_dirs(folder);
  std::error_code ec;
  const fs::path canonical = fs::canonical(folder, ec);
  if (ec) throw IoError("cannot lock folder '" + folder + "': " + ec.message());
  const std::string lock_path = (canonical / lock_file).string();
  key_ = lock_path;

  std::lock_guard<std::mutex> guard(registry_mutex());
  auto held = registry().find(key_);
  if (held != registry().end()) {
    if (held->second.owner != std::this_thread::get_id())
      throw RunLockedError("another session of this process (pid " + std::to_string(::getpid()) +
                           ") is writing " + folder +
                           "; wait for it to finish, or give this one another folder");
    ++held->second.depth;
    return;
  }
  const int fd = acquire(folder, lock_path);
  write_holder(fd);
  try {
    remove_leftovers(folder, covered);
  } catch (...) {
    ::close(fd);
    throw;
  }
  registry()[key_] = HeldLock{fd, std::this_thread::get_id(), 1};
}

RunLock::~RunLock() {
  std::lock_guard<std::mutex> guard(registry_mutex());
  auto held = registry().find(key_);
  if (held == registry().end()) return;
  if (--held->second.depth > 0) return;
  // Say nothing stale to a reader; the file stays (unlinking a lock file
  // races with a process that has just opened it).
  const int truncated = ::ftruncate(held->second.fd, 0);
  (void)truncated;
  ::close(held->second.fd);
  registry().erase(held);
}

}  // namespace aidrl
