// The request/reply engine against a rig the test plays by hand on a bare
// pseudo-terminal, for timings the emulator's faults cannot arrange: a
// reply that is still arriving when the driver resends.
#include "driver_host.hpp"
#include "rig_client.hpp"
#include "rig_config.hpp"
#include "rig_protocol.hpp"

#include <catch2/catch.hpp>

#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <climits>
#include <stdexcept>
#include <string>
#include <thread>

using namespace aidrl::serial_rig;

namespace {

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/** The rig's end of a pty: reads request lines, writes raw bytes. */
class HandRig {
 public:
  HandRig() {
    termios raw{};
    cfmakeraw(&raw);
    char name[PATH_MAX] = "";
    if (openpty(&master_, &slave_, name, &raw, nullptr) != 0) throw std::runtime_error("openpty failed");
    path_ = name;
  }
  ~HandRig() {
    ::close(slave_);
    ::close(master_);
  }
  HandRig(const HandRig &) = delete;
  HandRig &operator=(const HandRig &) = delete;

  const std::string &path() const { return path_; }

  /** The next request, parsed; invalid (seq 0) if none within 2 s. */
  RequestLine next_request() {
    std::string line;
    const std::int64_t deadline = now_ns() + 2'000'000'000;
    while (!rx_.next(line)) {
      pollfd p{master_, POLLIN, 0};
      if (now_ns() >= deadline || ::poll(&p, 1, 50) < 0) return {};
      char buf[256];
      const ssize_t n = ::read(master_, buf, sizeof buf);
      if (n > 0) rx_.feed(std::string_view(buf, static_cast<std::size_t>(n)));
    }
    return parse_request(Framing::sequenced, line);
  }

  /** Writes bytes whole; false if the pty took fewer (no Catch2 macro:
   *  this runs on the rig's thread). */
  bool send(const std::string &bytes) {
    return ::write(master_, bytes.data(), bytes.size()) == static_cast<ssize_t>(bytes.size());
  }

 private:
  int master_ = -1;
  int slave_ = -1;
  std::string path_;
  LineAssembler rx_;
};

}  // namespace

TEST_CASE("serial_rig client: the reply behind noise answers the resent request",
          "[serial_rig][client][noise]") {
  HandRig rig;
  rig_test::DriverHost host;
  PortSettings port_settings;
  port_settings.path = rig.path();
  SerialPort port(port_settings, now_ns);
  REQUIRE(port.open().ok);
  ClientSettings settings;
  settings.reply_timeout_ns = 200'000'000;
  RigClient client(port, make_dialect("aidrl"), settings, HostHooks(host.services()));

  // The rig answers the first GET with a noise line and the first half of
  // its reply, the second half only after the resend came; the resend
  // itself it never answers. Only the first request's reply can answer.
  std::uint16_t first_seq = 0;
  std::uint16_t resent_seq = 0;
  bool sent = true;
  std::thread rig_side([&] {
    const RequestLine first = rig.next_request();
    first_seq = first.seq;
    const std::string reply = frame_ok(Framing::sequenced, first.seq, "2.3039 1.4921 0020");
    sent = rig.send("~#\x01 line noise \x7f#~\n" + reply.substr(0, 8));
    resent_seq = rig.next_request().seq;
    sent = rig.send(reply.substr(8)) && sent;
  });
  ReplyFields f;
  try {
    f = client.transact(Op::read_sensors, {}, Reconnect::never);
  } catch (...) {
    rig_side.join();
    throw;
  }
  rig_side.join();
  REQUIRE(sent);

  REQUIRE(f.v1);
  CHECK(*f.v1 == 2.3039);
  CHECK(*f.v2 == 1.4921);
  CHECK(*f.status == 0x0020);
  CHECK(first_seq != 0);
  CHECK(resent_seq == first_seq + 1);
  const LinkCounters &c = client.counters();
  CHECK(c.corrupt_replies == 1);
  CHECK(c.retries == 1);
  CHECK(c.timeouts == 0);
  CHECK(c.out_of_sequence == 0);
}
