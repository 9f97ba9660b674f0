#include "fuzz_target.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace aidrl::fuzz {

ScratchFile::ScratchFile(const char *tag) {
  const char *tmp = std::getenv("TMPDIR");
  std::string pattern =
      std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/aidrl-fuzz-" + tag + "-XXXXXX";
  const int fd = mkstemp(pattern.data());
  if (fd < 0) {
    std::fprintf(stderr,
                 "aidrl fuzz: cannot create a scratch file %s: %s (set TMPDIR to a writable folder)\n",
                 pattern.c_str(), std::strerror(errno));
    std::abort();
  }
  ::close(fd);
  path_ = pattern;
}

ScratchFile::~ScratchFile() { ::unlink(path_.c_str()); }

void ScratchFile::write(const void *bytes, std::size_t size) {
  const int fd = ::open(path_.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  bool ok = fd >= 0;
  const char *p = static_cast<const char *>(bytes);
  for (std::size_t left = size; ok && left > 0;) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    if (ok) {
      p += n;
      left -= static_cast<std::size_t>(n);
    }
  }
  if (fd >= 0 && ::close(fd) != 0) ok = false;
  if (!ok) {
    std::fprintf(stderr, "aidrl fuzz: cannot write the scratch file %s: %s\n", path_.c_str(),
                 std::strerror(errno));
    std::abort();
  }
}

}  // namespace aidrl::fuzz
