/**
 * @file emulator_loop.cpp
 * poll() loop over the pty, stdin and a signalfd; fault injection.
 */
#include "emulator_loop.hpp"

#include "fault_plan.hpp"
#include "line_assembler.hpp"
#include "pty_line.hpp"
#include "rig_protocol.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <deque>
#include <limits>
#include <optional>
#include <stdexcept>
#include <system_error>

namespace aidrl::serial_rig::emulator {
namespace {

constexpr std::int64_t kMs = 1'000'000;

std::int64_t monotonic_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

/** Bytes to write to the line no earlier than due_ns. */
struct Chunk {
  std::int64_t due_ns;
  std::string bytes;
};

class EmulatorLoop {
 public:
  explicit EmulatorLoop(const EmulatorOptions &o)
      : options_(o), line_(o.link), physics_(o.physics), firmware_(o.firmware, physics_, monotonic_ns()) {
    for (const std::string &spec : o.faults) {
      const std::string err = faults_.apply(spec);
      if (!err.empty()) throw std::invalid_argument("--fault '" + spec + "': " + err);
    }
  }

  int run();

 private:
  void say(const std::string &text);
  void note(const std::string &text);
  void on_request(const std::string &line, std::int64_t now);
  void queue_reply(const FirmwareReply &r, std::int64_t now);
  void flush_output(std::int64_t now);
  void on_control(const std::string &line, std::int64_t now);
  void hang_up(std::int64_t now);
  std::string state_line(std::int64_t now);
  void read_line_input(std::int64_t now);
  void read_control_input(std::int64_t now);
  void advance(std::int64_t now);
  int poll_timeout_ms(std::int64_t now) const;
  void wait_and_serve(int sigfd, int timeout_ms);
  std::string exit_line(std::int64_t now);

  const EmulatorOptions &options_;
  PtyLine line_;
  RigPhysics physics_;
  RigFirmware firmware_;
  FaultPlan faults_;
  LineAssembler rx_;
  LineAssembler control_rx_{4096};
  std::deque<Chunk> out_;
  std::string pending_;
  std::int64_t last_due_ = 0;
  std::string last_reply_;
  std::optional<std::int64_t> reopen_at_;
  bool done_ = false;
  bool stdin_open_ = true;
  std::string exit_reason_ = "signal";
};

void EmulatorLoop::say(const std::string &text) {
  std::fputs((text + "\n").c_str(), stdout);
  std::fflush(stdout);
}

void EmulatorLoop::note(const std::string &text) {
  std::fprintf(stderr, "aidrl-rig-emulator: %s\n", text.c_str());
}

std::string EmulatorLoop::state_line(std::int64_t now) {
  firmware_.poll(now);
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "t=%.3f x1=%.9f x2=%.9f pump=%.4f cmd=%.4f wdt_ms=%lld wdt_trips=%llu commands=%llu samples=%llu "
      "line=%s",
      physics_.time_s(), physics_.levels().x1, physics_.levels().x2, firmware_.pump_v(),
      firmware_.commanded_v(), static_cast<long long>(firmware_.watchdog_ms()),
      static_cast<unsigned long long>(firmware_.watchdog_trips()),
      static_cast<unsigned long long>(firmware_.commands()),
      static_cast<unsigned long long>(physics_.samples()), line_.is_up() ? "up" : "down");
  return buf;
}

void EmulatorLoop::hang_up(std::int64_t now) {
  line_.hang_up();
  // The stable name goes with the device, as /dev/serial/by-id/... does
  // on unplug; a client reopening it cannot hit a recycled /dev/pts/N.
  line_.remove_link();
  out_.clear();
  pending_.clear();
  rx_.clear();
  last_due_ = 0;
  if (faults_.hangup_ms >= 0) {
    reopen_at_ = now + faults_.hangup_ms * kMs;
    note("fault: line hung up for " + std::to_string(faults_.hangup_ms) + " ms");
  } else {
    reopen_at_.reset();
    note("fault: line hung up for good");
  }
}

void EmulatorLoop::on_request(const std::string &line, std::int64_t now) {
  if (options_.verbose) note("<- " + printable(line));
  if (FaultPlan::countdown(faults_.exit_after)) {
    firmware_.power_off(now);
    exit_reason_ = "fault";
    done_ = true;
    note("fault: power off");
    return;
  }
  if (FaultPlan::countdown(faults_.hangup_after)) {
    hang_up(now);
    return;
  }
  const bool damaged = FaultPlan::take(faults_.bad_crc);
  const FirmwareReply r = firmware_.handle(line, now, damaged);
  if (r.send) queue_reply(r, now);
}

void EmulatorLoop::queue_reply(const FirmwareReply &r, std::int64_t now) {
  const Framing framing = firmware_.settings().framing;
  std::uint16_t seq = r.seq;
  if (FaultPlan::take(faults_.wrong_seq)) seq = static_cast<std::uint16_t>(seq % kMaxSeq + 1);
  // A forged body is framed like a true one: the line is intact, only what
  // the rig says is wrong (a faulty sensor or firmware).
  const bool forged = r.ok && r.command == faults_.forge_command && FaultPlan::take(faults_.forge);
  const std::string &body = forged ? faults_.forge_body : r.body;
  std::string text = r.ok ? frame_ok(framing, seq, body) : frame_error(framing, seq, r.code, r.text);
  const std::string previous = last_reply_;
  last_reply_ = text;
  if (FaultPlan::take(faults_.drop)) {
    if (options_.verbose) note("fault: dropped " + printable(text));
    return;
  }
  if (FaultPlan::take(faults_.corrupt)) {
    // One bit of one payload byte: CRC-8 catches every single-bit error,
    // a plain line does not.
    const std::size_t payload = text.size() > 5 ? text.size() - 5 : text.size() - 1;
    text[payload / 2] = static_cast<char>(text[payload / 2] ^ 0x01);
  }
  std::vector<std::string> lines;
  if (FaultPlan::take(faults_.stale) && !previous.empty()) lines.push_back(previous);
  if (FaultPlan::take(faults_.garbage)) lines.emplace_back("~#\x01 line noise \x7f#~\n");
  const bool split = FaultPlan::take(faults_.split);
  std::int64_t due = now;
  if (FaultPlan::take(faults_.delay)) due += faults_.delay_ms * kMs;
  due = std::max(due, last_due_);  // a serial line delivers in order
  for (std::size_t i = 0; i < lines.size(); ++i) out_.push_back({due, lines[i]});
  if (split && text.size() >= 3) {
    const std::size_t a = text.size() / 3;
    const std::size_t b = 2 * text.size() / 3;
    const std::int64_t gap = options_.split_gap_ms * kMs;
    out_.push_back({due, text.substr(0, a)});
    out_.push_back({due + gap, text.substr(a, b - a)});
    out_.push_back({due + 2 * gap, text.substr(b)});
    due += 2 * gap;
  } else {
    out_.push_back({due, text});
  }
  last_due_ = due;
  if (options_.verbose) note("-> " + printable(text));
}

void EmulatorLoop::flush_output(std::int64_t now) {
  // One write per due chunk, so that fragments really arrive apart.
  while (line_.is_up()) {
    if (pending_.empty()) {
      if (out_.empty() || out_.front().due_ns > now) return;
      pending_ = std::move(out_.front().bytes);
      out_.pop_front();
    }
    const ssize_t n = ::write(line_.master_fd(), pending_.data(), pending_.size());
    if (n > 0) {
      pending_.erase(0, static_cast<std::size_t>(n));
      continue;
    }
    return;  // EAGAIN: the loop waits for POLLOUT
  }
}

void EmulatorLoop::on_control(const std::string &line, std::int64_t now) {
  const std::vector<std::string> t = split_tokens(line);
  if (t.empty()) return;
  if (t[0] == "state") {
    say("state " + state_line(now));
  } else if (t[0] == "fault") {
    const std::size_t at = line.find("fault") + 5;
    const std::string err = faults_.apply(line.substr(at));
    say(err.empty() ? "ok" : "error " + err);
  } else if (t[0] == "quit") {
    exit_reason_ = "quit";
    done_ = true;
  } else {
    say("error unknown control command '" + t[0] + "' (state, fault SPEC, quit)");
  }
}

void EmulatorLoop::read_line_input(std::int64_t now) {
  char buf[512];
  for (;;) {
    const ssize_t n = ::read(line_.master_fd(), buf, sizeof buf);
    if (n <= 0) break;
    rx_.feed(std::string_view(buf, static_cast<std::size_t>(n)));
  }
  std::string line;
  while (!done_ && line_.is_up() && rx_.next(line)) on_request(line, now);
}

void EmulatorLoop::read_control_input(std::int64_t now) {
  char buf[512];
  const ssize_t n = ::read(STDIN_FILENO, buf, sizeof buf);
  if (n <= 0) {
    if (n < 0 && errno == EINTR) return;
    stdin_open_ = false;
    exit_reason_ = "eof";
    done_ = true;
    return;
  }
  control_rx_.feed(std::string_view(buf, static_cast<std::size_t>(n)));
  std::string line;
  while (!done_ && control_rx_.next(line)) on_control(line, now);
}

/** Blocks SIGINT, SIGTERM and SIGHUP and returns a signalfd that reads
 *  them: no global flag, and no race between checking a flag and entering
 *  poll(). */
int open_signal_fd() {
  sigset_t mask;
  sigemptyset(&mask);
  sigaddset(&mask, SIGINT);
  sigaddset(&mask, SIGTERM);
  sigaddset(&mask, SIGHUP);
  sigprocmask(SIG_BLOCK, &mask, nullptr);
  const int sigfd = signalfd(-1, &mask, SFD_CLOEXEC | SFD_NONBLOCK);
  if (sigfd < 0) throw std::runtime_error("signalfd: " + std::generic_category().message(errno));
  return sigfd;
}

void EmulatorLoop::advance(std::int64_t now) {
  if (firmware_.poll(now)) note("watchdog tripped: pump stopped");
  if (!line_.is_up() && reopen_at_ && now >= *reopen_at_) {
    reopen_at_.reset();
    line_.open();
    note("line back on " + line_.pts_path());
  }
  flush_output(now);
}

int EmulatorLoop::poll_timeout_ms(std::int64_t now) const {
  std::int64_t wake = std::numeric_limits<std::int64_t>::max();
  if (!out_.empty() && pending_.empty()) wake = std::min(wake, out_.front().due_ns);
  if (const auto d = firmware_.watchdog_deadline()) wake = std::min(wake, *d);
  if (reopen_at_) wake = std::min(wake, *reopen_at_);
  if (wake == std::numeric_limits<std::int64_t>::max()) return -1;
  return static_cast<int>(std::clamp<std::int64_t>((wake - now + kMs - 1) / kMs, 0, INT_MAX));
}

void EmulatorLoop::wait_and_serve(int sigfd, int timeout_ms) {
  pollfd fds[3];
  nfds_t n = 0;
  fds[n++] = {sigfd, POLLIN, 0};
  const int control_index = options_.control && stdin_open_ ? static_cast<int>(n) : -1;
  if (control_index >= 0) fds[n++] = {STDIN_FILENO, POLLIN, 0};
  const int line_index = line_.is_up() ? static_cast<int>(n) : -1;
  if (line_index >= 0)
    fds[n++] = {line_.master_fd(), static_cast<short>(POLLIN | (pending_.empty() ? 0 : POLLOUT)), 0};
  if (::poll(fds, n, timeout_ms) < 0) {
    if (errno == EINTR) return;
    throw std::runtime_error("poll: " + std::generic_category().message(errno));
  }
  const std::int64_t now = monotonic_ns();
  if ((fds[0].revents & POLLIN) != 0) {
    signalfd_siginfo info{};
    if (::read(sigfd, &info, sizeof info) > 0) {
      exit_reason_ = "signal";
      done_ = true;
    }
  }
  if (!done_ && control_index >= 0 && (fds[control_index].revents & (POLLIN | POLLHUP)) != 0)
    read_control_input(now);
  if (!done_ && line_index >= 0 && line_.is_up()) {
    if ((fds[line_index].revents & POLLIN) != 0) read_line_input(now);
    if ((fds[line_index].revents & POLLOUT) != 0) flush_output(now);
  }
}

std::string EmulatorLoop::exit_line(std::int64_t now) {
  firmware_.poll(now);
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "exit reason=%s pump=%.4f cmd=%.4f x1=%.9f x2=%.9f wdt_trips=%llu commands=%llu",
                exit_reason_.c_str(), firmware_.pump_v(), firmware_.commanded_v(), physics_.levels().x1,
                physics_.levels().x2, static_cast<unsigned long long>(firmware_.watchdog_trips()),
                static_cast<unsigned long long>(firmware_.commands()));
  return buf;
}

int EmulatorLoop::run() {
  const int sigfd = open_signal_fd();
  signal(SIGPIPE, SIG_IGN);

  line_.open();
  say(line_.device_path());
  note("serving " + line_.pts_path() + (options_.firmware.lockstep ? " in lock-step" : " in real time") +
       (options_.link.empty() ? "" : " via " + options_.link));

  while (!done_) {
    const std::int64_t now = monotonic_ns();
    advance(now);
    wait_and_serve(sigfd, poll_timeout_ms(now));
  }

  say(exit_line(monotonic_ns()));
  line_.remove_link();
  ::close(sigfd);
  return 0;
}

}  // namespace

int run_emulator(const EmulatorOptions &options) {
  EmulatorLoop loop(options);
  return loop.run();
}

}  // namespace aidrl::serial_rig::emulator
