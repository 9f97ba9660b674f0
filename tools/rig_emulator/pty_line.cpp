/**
 * @file pty_line.cpp
 * openpty in raw mode, the symlink, hang-up.
 */
#include "pty_line.hpp"

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <stdexcept>
#include <system_error>

namespace aidrl::serial_rig::emulator {

PtyLine::~PtyLine() { hang_up(); }

void PtyLine::open() {
  hang_up();
  // Raw from the start (toolchain notes, 4a): a default pty echoes and
  // works line by line, and a race would echo the driver's first command
  // back to it.
  termios raw{};
  cfmakeraw(&raw);
  raw.c_cflag |= CLOCAL | CREAD;
  cfsetispeed(&raw, B115200);
  cfsetospeed(&raw, B115200);
  char name[PATH_MAX] = "";
  int master = -1;
  int slave = -1;
  if (openpty(&master, &slave, name, &raw, nullptr) != 0)
    throw std::runtime_error("openpty: " + std::generic_category().message(errno));
  // The master never blocks the emulator: replies wait in its own queue.
  fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK);
  fcntl(master, F_SETFD, FD_CLOEXEC);
  fcntl(slave, F_SETFD, FD_CLOEXEC);
  // The slave stays open here (never read): without it the master would
  // report POLLHUP in a busy loop whenever the driver has closed its end,
  // e.g. between two test cases or while it reopens.
  master_ = master;
  slave_ = slave;
  pts_ = name;
  if (!link_.empty()) {
    // Atomic replacement: a client opening the link never sees it missing
    // or half-written.
    const std::string tmp = link_ + ".new";
    ::unlink(tmp.c_str());
    if (::symlink(pts_.c_str(), tmp.c_str()) != 0 || ::rename(tmp.c_str(), link_.c_str()) != 0) {
      const int e = errno;
      hang_up();
      throw std::runtime_error("cannot link '" + link_ + "' to " + name + ": " +
                               std::generic_category().message(e));
    }
  }
}

void PtyLine::hang_up() noexcept {
  if (master_ >= 0) ::close(master_);
  if (slave_ >= 0) ::close(slave_);
  master_ = slave_ = -1;
}

void PtyLine::remove_link() noexcept {
  if (!link_.empty()) ::unlink(link_.c_str());
}

}  // namespace aidrl::serial_rig::emulator
