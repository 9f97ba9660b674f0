// The transport on a bare pseudo-terminal (no emulator): termios setup,
// line reads bounded by deadlines, partial lines, hang-up detection,
// reopening with back-off, and the messages for a missing device.
#include "serial_port.hpp"

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <climits>
#include <string>
#include <thread>

using namespace aidrl::serial_rig;

namespace {

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

constexpr std::int64_t kMs = 1'000'000;

/** A pty whose master the test plays the rig on. */
struct Pty {
  Pty() {
    termios raw{};
    cfmakeraw(&raw);
    char name[PATH_MAX] = "";
    REQUIRE(openpty(&master, &slave, name, &raw, nullptr) == 0);
    path = name;
  }
  ~Pty() {
    close_master();
    close_slave();
  }
  void close_master() {
    if (master >= 0) ::close(master);
    master = -1;
  }
  void close_slave() {
    if (slave >= 0) ::close(slave);
    slave = -1;
  }
  void send(const std::string &s) const {
    REQUIRE(::write(master, s.data(), s.size()) == static_cast<ssize_t>(s.size()));
  }
  std::string receive() const {
    char buf[256];
    const ssize_t n = ::read(master, buf, sizeof buf);
    return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
  }
  int master = -1;
  int slave = -1;
  std::string path;
};

PortSettings settings_for(const std::string &path) {
  PortSettings s;
  s.path = path;
  return s;
}

}  // namespace

TEST_CASE("serial_rig port: raw line, writes and reads with deadlines", "[serial_rig][port]") {
  Pty pty;
  SerialPort port(settings_for(pty.path), now_ns);
  REQUIRE(port.open().ok);
  REQUIRE(port.write_all("1 GET *1F\n", now_ns() + 100 * kMs).ok());
  CHECK(pty.receive() == "1 GET *1F\n");  // no echo, no CR/LF mapping: raw mode

  // Nothing to read: the deadline ends the wait.
  std::string line;
  const std::int64_t t0 = now_ns();
  CHECK(port.read_line(line, t0 + 30 * kMs).status == IoStatus::timeout);
  CHECK(now_ns() - t0 >= 30 * kMs);

  // A reply in three fragments is one line.
  std::thread rig([&] {
    pty.send("OK 1 2.5");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    pty.send("000 1.7");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    pty.send("500 0000 *00\nnext");
  });
  const IoResult r = port.read_line(line, now_ns() + 500 * kMs);
  rig.join();
  REQUIRE(r.ok());
  CHECK(line == "OK 1 2.5000 1.7500 0000 *00");
  // The rest of the next line is stale input now.
  CHECK(port.discard_input() == 4);
}

TEST_CASE("serial_rig port: termios flags for the manifest's line settings", "[serial_rig][port]") {
  PortSettings s = settings_for("/dev/null");
  s.baud = 9600;
  s.parity = Parity::even;
  s.stop_bits = 2;
  s.data_bits = 7;
  termios t{};
  t.c_cflag = HUPCL | CS8;  // what a port may have been left with
  REQUIRE(make_termios(s, t));
  CHECK(cfgetospeed(&t) == B9600);
  CHECK(cfgetispeed(&t) == B9600);
  CHECK((t.c_cflag & CSIZE) == CS7);
  CHECK((t.c_cflag & PARENB) != 0);
  CHECK((t.c_cflag & PARODD) == 0);
  CHECK((t.c_iflag & INPCK) != 0);
  CHECK((t.c_cflag & CSTOPB) != 0);
  CHECK((t.c_cflag & (CLOCAL | CREAD)) == (CLOCAL | CREAD));
  CHECK((t.c_cflag & HUPCL) == 0);  // closing must not reset an Arduino
  CHECK((t.c_cflag & CRTSCTS) == 0);
  CHECK((t.c_lflag & (ICANON | ECHO | ISIG)) == 0);
  CHECK((t.c_oflag & OPOST) == 0);
  CHECK(t.c_cc[VMIN] == 0);
  CHECK(t.c_cc[VTIME] == 0);
  CHECK(describe_line(s) == "9600 7E2");
  s.parity = Parity::odd;
  s.rtscts = true;
  REQUIRE(make_termios(s, t));
  CHECK((t.c_cflag & PARODD) != 0);
  CHECK((t.c_cflag & CRTSCTS) != 0);
  CHECK(describe_line(s) == "9600 7O2 RTS/CTS");
  s.baud = 12345;
  CHECK_FALSE(make_termios(s, t));
  CHECK_FALSE(is_supported_baud(12345));
}

TEST_CASE("serial_rig port: open applies the settings to the line", "[serial_rig][port]") {
  // A pty keeps speed, stop bits and the raw flags, but forces CS8 and no
  // parity (Linux pty_set_termios), so only those are checked here.
  Pty pty;
  PortSettings s = settings_for(pty.path);
  s.baud = 9600;
  s.stop_bits = 2;
  SerialPort port(s, now_ns);
  REQUIRE(port.open().ok);
  termios t{};
  REQUIRE(tcgetattr(pty.slave, &t) == 0);
  CHECK(cfgetospeed(&t) == B9600);
  CHECK((t.c_cflag & CSTOPB) != 0);
  CHECK((t.c_cflag & HUPCL) == 0);
  CHECK((t.c_lflag & (ICANON | ECHO)) == 0);
}

TEST_CASE("serial_rig port: a hang-up is a disconnect, not a timeout", "[serial_rig][port]") {
  Pty pty;
  SerialPort port(settings_for(pty.path), now_ns);
  REQUIRE(port.open().ok);
  pty.close_slave();
  pty.close_master();  // the USB adapter is pulled
  std::string line;
  const IoResult r = port.read_line(line, now_ns() + 500 * kMs);
  CHECK(r.status == IoStatus::disconnected);
  CHECK_FALSE(r.detail.empty());
}

TEST_CASE("serial_rig port: opening a missing device names it", "[serial_rig][port]") {
  SerialPort port(settings_for("/dev/aidrl-no-such-rig"), now_ns);
  const OpenResult r = port.open();
  CHECK_FALSE(r.ok);
  CHECK_THAT(r.message, Catch::Contains("/dev/aidrl-no-such-rig") && Catch::Contains("No such file"));
  // Reopen tries with back-off until its deadline, then gives the last error.
  const std::int64_t t0 = now_ns();
  const OpenResult again = port.reopen(t0 + 30 * kMs, [] { return false; });
  CHECK_FALSE(again.ok);
  CHECK(now_ns() - t0 >= 30 * kMs);
  CHECK(now_ns() - t0 < 1000 * kMs);
  // A stop request ends the attempts at once.
  const std::int64_t t1 = now_ns();
  CHECK_FALSE(port.reopen(t1 + 5000 * kMs, [] { return true; }).ok);
  CHECK(now_ns() - t1 < 1000 * kMs);
}

TEST_CASE("serial_rig port: a regular file is not a serial device", "[serial_rig][port]") {
  char name[] = "/tmp/aidrl-rig-notatty-XXXXXX";
  const int fd = mkstemp(name);
  REQUIRE(fd >= 0);
  ::close(fd);
  SerialPort port(settings_for(name), now_ns);
  const OpenResult r = port.open();
  ::unlink(name);
  CHECK_FALSE(r.ok);
  CHECK_THAT(r.message, Catch::Contains("not a serial device"));
}
