#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/quote.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;

namespace aidrl {

namespace {

// write_file_atomic's temporary names: "." + file name + ".tmp." + the six
// characters mkstemp puts in place of "XXXXXX" (letters and digits).
const std::string kTempInfix = ".tmp.";
constexpr std::size_t kTempRandomLength = 6;

bool is_letter_or_digit(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

}  // namespace

bool is_atomic_write_temp_name(const std::string &name) {
  // At least ".", one character of the target's name, the infix, the random part.
  if (name.size() < 2 + kTempInfix.size() + kTempRandomLength || name[0] != '.') return false;
  const std::size_t random_at = name.size() - kTempRandomLength;
  if (name.compare(random_at - kTempInfix.size(), kTempInfix.size(), kTempInfix) != 0) return false;
  for (std::size_t i = random_at; i < name.size(); ++i)
    if (!is_letter_or_digit(name[i])) return false;
  return true;
}

std::size_t remove_interrupted_writes(const std::string &folder) {
  std::vector<fs::path> leftovers;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code type_ec;
    // Regular files only: never follow a link someone planted under our name.
    if (is_atomic_write_temp_name(it->path().filename().string()) &&
        it->symlink_status(type_ec).type() == fs::file_type::regular)
      leftovers.push_back(it->path());
  }
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw IoError("cannot list folder '" + folder + "': " + ec.message());
  for (const fs::path &p : leftovers)
    if (!fs::remove(p, ec) && ec)
      throw IoError("cannot remove '" + p.string() + "' (left by an interrupted write): " + ec.message());
  return leftovers.size();
}

namespace {

/// Writes all of data to fd; false with errno set on an error.
bool write_all(int fd, const std::string &data) {
  const char *p = data.data();
  std::size_t left = data.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

/// Writes data into an existing character device or FIFO (/dev/null,
/// /dev/stdout, a pipe): renaming a file over it would replace the device
/// itself, and with root's rights turn /dev/null into a regular file.
void write_through(const std::string &path, const std::string &data) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) throw IoError("cannot write '" + path + "': " + std::strerror(errno));
  const bool written = write_all(fd, data);
  const std::string why = std::strerror(errno);
  ::close(fd);
  if (!written) throw IoError("cannot write '" + path + "': " + why);
}

}  // namespace

void write_file_atomic(const std::string &path, const std::string &data) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) return write_through(path, data);
    throw IoError("cannot write '" + path + "': it " +
                  std::string(S_ISDIR(st.st_mode) ? "is a directory" : "is a special file") +
                  "; name a file to write");
  }
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string tmpl =
      (dir / ("." + target.filename().string() + kTempInfix + std::string(kTempRandomLength, 'X'))).string();
  int fd = mkstemp(&tmpl[0]);
  if (fd < 0) throw IoError("cannot write '" + path + "': " + std::strerror(errno));
  if (!write_all(fd, data)) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    ::unlink(tmpl.c_str());
    throw IoError("cannot write '" + path + "': " + why);
  }
  // Permissions as for an ordinary new file (mkstemp makes it 0600).
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmpl.c_str());
    throw IoError("cannot write '" + path + "': " + why);
  }
  if (std::rename(tmpl.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmpl.c_str());
    throw IoError("cannot write '" + path + "': " + why);
  }
}

namespace {

/// What a file that is not a regular file is, for a message.
const char *file_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory";
  if (S_ISFIFO(mode)) return "is a FIFO";
  if (S_ISCHR(mode)) return "is a character device";
  if (S_ISBLK(mode)) return "is a block device";
  if (S_ISSOCK(mode)) return "is a socket";
  return "is a special file";
}

/// Why open() or stat() failed: plain words for the usual causes.
std::string open_problem(int error) {
  if (error == ENOENT) return "no such file";
  if (error == EACCES) return "permission denied";
  return std::strerror(error);
}

/// The problem with a file of this status as an input, or "".
std::string input_problem(const struct stat &st, std::size_t max_bytes) {
  if (!S_ISREG(st.st_mode)) return std::string(file_kind(st.st_mode)) + ", not a regular file";
  if (static_cast<unsigned long long>(st.st_size) > max_bytes)
    return "is " + std::to_string(static_cast<long long>(st.st_size)) + " bytes, more than the " +
           std::to_string(max_bytes) + " an input file may have";
  return {};
}

/// Closes a descriptor on every path out of a scope.
struct FdCloser {
  int fd;
  ~FdCloser() { ::close(fd); }
};

}  // namespace

FileContents read_regular_file(const std::string &path, std::size_t max_bytes) {
  FileContents out;
  // stat() first, so that a device is never even opened (opening some, such
  // as a tape, acts on them); fstat() after the open, because the path may
  // have been replaced in between.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    out.problem = open_problem(errno);
    return out;
  }
  out.problem = input_problem(st, max_bytes);
  if (!out.problem.empty()) return out;
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    out.problem = open_problem(errno);
    return out;
  }
  const FdCloser closer{fd};
  if (::fstat(fd, &st) != 0) {
    out.problem = std::strerror(errno);
    return out;
  }
  out.problem = input_problem(st, max_bytes);
  if (!out.problem.empty()) return out;
  out.data.resize(static_cast<std::size_t>(st.st_size));
  std::size_t have = 0;
  // Read to the end, not to st_size: the file may still be growing. One
  // byte over the bound is enough to know it is too large.
  for (;;) {
    if (have == out.data.size()) {
      if (have > max_bytes) break;
      out.data.resize(std::min(max_bytes + 1, have + std::max<std::size_t>(have, 4096)));
    }
    const ssize_t n = ::read(fd, &out.data[have], out.data.size() - have);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      out.problem = std::strerror(errno);
      out.data.clear();
      return out;
    }
    if (n == 0) break;
    have += static_cast<std::size_t>(n);
  }
  if (have > max_bytes) {
    out.problem = "grew to more than the " + std::to_string(max_bytes) + " bytes an input file may have";
    out.data.clear();
    return out;
  }
  out.data.resize(have);
  out.ok = true;
  return out;
}

std::string read_file(const std::string &path, std::size_t max_bytes) {
  FileContents file = read_regular_file(path, max_bytes);
  if (!file.ok) throw IoError("cannot read " + quoted(path, kQuotePathMaxBytes) + ": " + file.problem);
  return std::move(file.data);
}

uint64_t fnv1a64(const std::string &text) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char ch : text) h = (h ^ ch) * 0x100000001b3ull;
  return h;
}

uint32_t crc32(const void *data, std::size_t size, uint32_t crc) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  const auto *b = static_cast<const uint8_t *>(data);
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) crc = table[(crc ^ b[i]) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

void make_dirs(const std::string &path) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) throw IoError("cannot create folder '" + path + "': " + ec.message());
}

std::string csv_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[40];
  for (int prec = 6; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

}  // namespace aidrl
