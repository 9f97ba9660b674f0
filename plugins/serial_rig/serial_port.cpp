/**
 * @file serial_port.cpp
 * termios configuration, poll-bounded I/O and reopening of a serial line.
 */
#include "serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <system_error>
#include <utility>

namespace aidrl::serial_rig {
namespace {

constexpr std::int64_t kMillisecond = 1'000'000;
constexpr std::int64_t kFirstBackoff = 10 * kMillisecond;
constexpr std::int64_t kMaxBackoff = 500 * kMillisecond;

struct BaudEntry {
  int baud;
  speed_t speed;
};

constexpr BaudEntry kBauds[] = {
    {1200, B1200},       {2400, B2400},       {4800, B4800},       {9600, B9600},       {19200, B19200},
    {38400, B38400},     {57600, B57600},     {115200, B115200},   {230400, B230400},   {460800, B460800},
    {500000, B500000},   {576000, B576000},   {921600, B921600},   {1000000, B1000000}, {1152000, B1152000},
    {1500000, B1500000}, {2000000, B2000000}, {3000000, B3000000}, {4000000, B4000000},
};

bool speed_of(int baud, speed_t &speed) noexcept {
  for (const BaudEntry &e : kBauds)
    if (e.baud == baud) {
      speed = e.speed;
      return true;
    }
  return false;
}

/** Thread-safe text for errno (strerror may share a static buffer). */
std::string errno_text(int e) { return std::generic_category().message(e); }

/** Errors after which the device is gone rather than merely busy: a USB
 *  adapter unplugged (ENODEV, EIO), a pty whose other side closed (EIO),
 *  a line hung up (ENXIO, EPIPE). */
bool is_disconnect(int e) noexcept {
  return e == EIO || e == ENXIO || e == ENODEV || e == EPIPE || e == EBADF;
}

IoResult from_errno(int e, const char *call) {
  return {is_disconnect(e) ? IoStatus::disconnected : IoStatus::failed,
          std::string(call) + ": " + errno_text(e)};
}

void sleep_ns(std::int64_t ns) noexcept {
  if (ns <= 0) return;
  timespec ts{static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
  while (nanosleep(&ts, &ts) != 0 && errno == EINTR) {
  }
}

OpenResult open_failure(int e, std::string message) { return {false, e, std::move(message)}; }

}  // namespace

bool make_termios(const PortSettings &settings, termios &t) noexcept {
  speed_t speed{};
  if (!speed_of(settings.baud, speed)) return false;
  cfmakeraw(&t);
  // CLOCAL: no modem control lines on a rig cable. ~HUPCL: keep DTR up on
  // close, because an Arduino resets (and restarts its pump logic) on every
  // DTR edge.
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(HUPCL | CSIZE | PARENB | PARODD | CSTOPB | CRTSCTS);
  switch (settings.data_bits) {
    case 5: t.c_cflag |= CS5; break;
    case 6: t.c_cflag |= CS6; break;
    case 7: t.c_cflag |= CS7; break;
    default: t.c_cflag |= CS8; break;
  }
  if (settings.parity != Parity::none) {
    t.c_cflag |= PARENB;
    if (settings.parity == Parity::odd) t.c_cflag |= PARODD;
    t.c_iflag |= INPCK;
  }
  if (settings.stop_bits == 2) t.c_cflag |= CSTOPB;
  if (settings.rtscts) t.c_cflag |= CRTSCTS;
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  return cfsetispeed(&t, speed) == 0 && cfsetospeed(&t, speed) == 0;
}

bool is_supported_baud(int baud) noexcept {
  speed_t s{};
  return speed_of(baud, s);
}

std::string describe_line(const PortSettings &s) {
  const char parity = s.parity == Parity::none ? 'N' : s.parity == Parity::even ? 'E' : 'O';
  std::string out =
      std::to_string(s.baud) + ' ' + std::to_string(s.data_bits) + parity + std::to_string(s.stop_bits);
  if (s.rtscts) out += " RTS/CTS";
  return out;
}

SerialPort::SerialPort(PortSettings settings, Clock clock)
    : settings_(std::move(settings)), clock_(std::move(clock)) {}

SerialPort::~SerialPort() { close(); }

OpenResult SerialPort::open() {
  close();
  const std::string &path = settings_.path;
  if (!is_supported_baud(settings_.baud))
    return open_failure(EINVAL,
                        "baud rate " + std::to_string(settings_.baud) + " is not supported by termios");
  // O_NONBLOCK: every wait goes through poll() with a deadline, never a
  // blocking read. O_NOCTTY: the rig must not become our controlling tty.
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    return open_failure(e, "cannot open serial device '" + path + "': " + errno_text(e));
  }
  auto fail = [&](const std::string &what) {
    const int e = errno;
    ::close(fd);
    return open_failure(e, what + ": " + errno_text(e));
  };
  termios t{};
  if (tcgetattr(fd, &t) != 0) return fail("'" + path + "' is not a serial device (tcgetattr)");
  if (settings_.exclusive && ioctl(fd, TIOCEXCL) != 0)
    return fail("cannot claim '" + path + "' for exclusive use (TIOCEXCL)");
  if (!make_termios(settings_, t)) return fail("cfsetspeed on '" + path + "'");
  if (tcsetattr(fd, TCSANOW, &t) != 0) return fail("cannot configure '" + path + "' (tcsetattr)");
  // Whatever arrived before we were listening (a boot banner, a reply to
  // the previous owner) is not for us.
  tcflush(fd, TCIOFLUSH);
  fd_ = fd;
  assembler_.clear();
  return {true, 0, ""};
}

OpenResult SerialPort::reopen(std::int64_t deadline_ns, const StopCheck &stop) {
  close();
  std::int64_t backoff = kFirstBackoff;
  for (;;) {
    OpenResult r = open();
    if (r.ok) return r;
    if (stop && stop()) {
      r.message += " (gave up: stop requested)";
      return r;
    }
    const std::int64_t now = clock_();
    if (now >= deadline_ns) return r;
    sleep_ns(std::min(backoff, deadline_ns - now));
    backoff = std::min(2 * backoff, kMaxBackoff);
  }
}

void SerialPort::close() noexcept {
  if (fd_ < 0) return;
  // TIOCEXCL belongs to the tty, not to our descriptor: a tty that stays
  // open elsewhere (a pty, a console server) would refuse our own reopen.
  if (settings_.exclusive) ioctl(fd_, TIOCNXCL);
  ::close(fd_);
  fd_ = -1;
  assembler_.clear();
}

IoResult SerialPort::wait(short events, std::int64_t deadline_ns, short &revents) {
  revents = 0;
  if (fd_ < 0) return {IoStatus::disconnected, "the port is closed"};
  for (;;) {
    const std::int64_t remaining = deadline_ns - clock_();
    // Round up: a 0.4 ms remainder must not become a busy poll(…, 0) loop.
    const std::int64_t ms = remaining <= 0 ? 0 : (remaining + kMillisecond - 1) / kMillisecond;
    pollfd p{fd_, events, 0};
    const int n = ::poll(&p, 1, static_cast<int>(std::min<std::int64_t>(ms, INT_MAX)));
    if (n < 0) {
      if (errno == EINTR) continue;
      return from_errno(errno, "poll");
    }
    if (n == 0) {
      if (clock_() < deadline_ns) continue;  // poll woke early by rounding
      return {IoStatus::timeout, "no data before the deadline"};
    }
    revents = p.revents;
    return {};
  }
}

IoResult SerialPort::write_all(std::string_view bytes, std::int64_t deadline_ns) {
  if (fd_ < 0) return {IoStatus::disconnected, "the port is closed"};
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n > 0) {
      bytes.remove_prefix(static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN) return from_errno(errno, "write");
    short revents = 0;
    const IoResult w = wait(POLLOUT, deadline_ns, revents);
    if (!w.ok())
      return w.status == IoStatus::timeout
                 ? IoResult{IoStatus::timeout, "write: the line did not take the bytes in time"}
                 : w;
    if ((revents & (POLLHUP | POLLERR | POLLNVAL)) != 0 && (revents & POLLOUT) == 0)
      return {IoStatus::disconnected, "write: the device hung up"};
  }
  return {};
}

IoResult SerialPort::read_line(std::string &line, std::int64_t deadline_ns) {
  for (;;) {
    if (assembler_.next(line)) return {};
    short revents = 0;
    const IoResult w = wait(POLLIN, deadline_ns, revents);
    if (!w.ok()) return w;
    if ((revents & POLLIN) != 0) {
      char buf[256];
      const ssize_t n = ::read(fd_, buf, sizeof buf);
      if (n > 0) {
        assembler_.feed(std::string_view(buf, static_cast<std::size_t>(n)));
        continue;
      }
      if (n == 0) return {IoStatus::disconnected, "read: end of file (the device hung up)"};
      if (errno == EAGAIN || errno == EINTR) continue;
      return from_errno(errno, "read");
    }
    if ((revents & (POLLHUP | POLLERR | POLLNVAL)) != 0)
      return {IoStatus::disconnected, "poll: the device hung up"};
  }
}

std::size_t SerialPort::discard_input() {
  std::size_t dropped = assembler_.pending_bytes();
  assembler_.clear();
  if (fd_ < 0) return dropped;
  // Read rather than tcflush(): the count tells the log how much stale
  // traffic there was. Bounded, in case a broken device streams forever.
  char buf[256];
  for (int i = 0; i < 256; ++i) {
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n <= 0) break;
    dropped += static_cast<std::size_t>(n);
  }
  return dropped;
}

}  // namespace aidrl::serial_rig
