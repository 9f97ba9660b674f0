/**
 * @file serial_port.hpp
 * The transport: a serial device opened with termios in raw mode, reads
 * and writes bounded by deadlines (poll), line reassembly, and reopening
 * with back-off after the device went away. No protocol knowledge here.
 */
#ifndef AIDRL_SERIAL_RIG_SERIAL_PORT_HPP
#define AIDRL_SERIAL_RIG_SERIAL_PORT_HPP

#include "line_assembler.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

struct termios;

namespace aidrl::serial_rig {

/** Parity of each character. */
enum class Parity { none, even, odd };

/** How to open the line. Defaults: 115200 8N1, no flow control. */
struct PortSettings {
  /** Device path ("/dev/ttyUSB0", "/dev/serial/by-id/...", "/dev/pts/3"). */
  std::string path;
  /** Baud rate; must be one termios knows (is_supported_baud). */
  int baud = 115200;
  /** Data bits per character, 5..8. */
  int data_bits = 8;
  /** Parity. */
  Parity parity = Parity::none;
  /** Stop bits, 1 or 2. */
  int stop_bits = 1;
  /** RTS/CTS hardware flow control. */
  bool rtscts = false;
  /** Claim the line with TIOCEXCL, so a second program cannot open the
   *  same rig and fight over its pump. */
  bool exclusive = true;
};

/** Fills t for settings: raw mode, CLOCAL | CREAD, data bits, parity,
 *  stop bits, flow control, VMIN = VTIME = 0, no HUPCL, and the speed.
 *  False if the baud rate has no termios constant. A pure function, so the
 *  flags can be tested without hardware (a pty ignores CSIZE and PARENB). */
bool make_termios(const PortSettings &settings, termios &t) noexcept;

/** True if termios has a speed constant for baud. */
bool is_supported_baud(int baud) noexcept;

/** "115200 8N1" (with " RTS/CTS" if set), for messages. */
std::string describe_line(const PortSettings &settings);

/** Outcome of a read or write. */
enum class IoStatus {
  ok,            ///< done
  timeout,       ///< the deadline passed first
  disconnected,  ///< the device went away (EIO, ENODEV, ENXIO, hang-up)
  failed,        ///< another error (see detail)
};

/** Outcome of a read or write, with the system's words for a failure. */
struct IoResult {
  /** What happened. */
  IoStatus status = IoStatus::ok;
  /** "read: Input/output error" and the like; empty on success. */
  std::string detail;
  /** True on success. */
  bool ok() const noexcept { return status == IoStatus::ok; }
};

/** Outcome of an open. */
struct OpenResult {
  /** True if the port is open and configured. */
  bool ok = false;
  /** errno of the failing call, 0 on success. */
  int error_number = 0;
  /** A complete sentence naming the path, e.g. "cannot open serial device
   *  '/dev/ttyUSB0': No such file or directory". */
  std::string message;
};

/** One serial line. Not thread-safe; one owner. */
class SerialPort {
 public:
  /** Monotonic clock in nanoseconds: all deadlines are on this clock. */
  using Clock = std::function<std::int64_t()>;
  /** Asked between reopen attempts; true ends the attempts early. */
  using StopCheck = std::function<bool()>;

  /** A closed port for settings; deadlines are read on clock. */
  SerialPort(PortSettings settings, Clock clock);
  ~SerialPort();
  SerialPort(const SerialPort &) = delete;
  SerialPort &operator=(const SerialPort &) = delete;

  /** Opens and configures the line (raw, settings, VMIN = VTIME = 0),
   *  then discards whatever the kernel had buffered. */
  OpenResult open();

  /** Closes, then tries open() until it succeeds, the deadline passes or
   *  stop() says so, sleeping 10 ms, 20 ms, ... up to 500 ms in between
   *  (a USB serial adapter needs a few hundred ms to re-enumerate). Returns
   *  the last attempt's result. */
  OpenResult reopen(std::int64_t deadline_ns, const StopCheck &stop);

  /** Closes the line (releasing TIOCEXCL first). Idempotent. */
  void close() noexcept;

  /** True while a descriptor is open. */
  bool is_open() const noexcept { return fd_ >= 0; }

  /** Writes all of bytes before the deadline. */
  IoResult write_all(std::string_view bytes, std::int64_t deadline_ns);

  /** Waits for one complete line (without '\n') until the deadline. */
  IoResult read_line(std::string &line, std::int64_t deadline_ns);

  /** Drops unread input: complete and partial lines already received and
   *  whatever the kernel holds. Returns the number of bytes dropped. */
  std::size_t discard_input();

  /** The settings the port was made with. */
  const PortSettings &settings() const noexcept { return settings_; }

  /** Lines dropped for being too long to be a reply. */
  std::uint64_t overlong_lines() const noexcept { return assembler_.overlong_lines(); }

 private:
  IoResult wait(short events, std::int64_t deadline_ns, short &revents);

  PortSettings settings_;
  Clock clock_;
  int fd_ = -1;
  LineAssembler assembler_;
};

}  // namespace aidrl::serial_rig

#endif  // AIDRL_SERIAL_RIG_SERIAL_PORT_HPP
