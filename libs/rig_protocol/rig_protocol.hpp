/**
 * @file rig_protocol.hpp
 * Framing of the tank-rig line protocol (docs/rig-protocol.md): the CRC-8,
 * how a request and a reply line are built and taken apart, the error codes
 * and the status word. Free of I/O and of the plugin ABI, so the driver, the
 * emulator and the unit tests share exactly this code.
 *
 * Sequenced framing (the "aidrl" dialect):
 *
 *     host -> rig:  <seq> <CMD> <args> *<CC>\n
 *     rig -> host:  OK <seq> <values> *<CC>\n   or   ERR <seq> <code> <text> *<CC>\n
 *
 * where <CC> is the CRC-8 of every byte before the " *" as two hex digits.
 * Plain framing drops <seq> and " *<CC>" from both directions.
 */
#ifndef AIDRL_SERIAL_RIG_RIG_PROTOCOL_HPP
#define AIDRL_SERIAL_RIG_RIG_PROTOCOL_HPP

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace aidrl::serial_rig {

/** CRC-8/SMBUS: polynomial 0x07, initial value 0x00, not reflected, no
 *  final XOR. Its check value (of "123456789") is 0xF4. Chosen because it
 *  is the best known 8-bit CRC and is a five-line loop on a microcontroller. */
std::uint8_t crc8(std::string_view data) noexcept;

/** How lines are framed on the wire. */
enum class Framing {
  /** Sequence number in front, CRC-8 behind: stale and corrupt lines are
   *  recognised. The aidrl dialect. */
  sequenced,
  /** Bare text lines: for firmware without sequence numbers or checksums. */
  plain,
};

/** Error codes a rig sends in `ERR <seq> <code> <text>`. */
namespace rig_error {
/** The request's checksum did not match: it was corrupted on the way. The
 *  host may resend it at once. */
constexpr int checksum = 1;
/** The request is not a well-formed line (missing seq or checksum, wrong
 *  number of arguments, a number that does not parse). */
constexpr int syntax = 2;
/** The command word is not known to the rig. */
constexpr int unknown_command = 3;
/** An argument is out of its range (a negative watchdog timeout). */
constexpr int range = 4;
/** The rig refuses because of a fault of its own (an interlock). */
constexpr int fault = 5;
}  // namespace rig_error

/** Bits of the status word a rig reports with every `GET`. */
namespace status_bit {
/** The upper tank reached its rim (overflowed) since the previous GET. */
constexpr std::uint32_t overflow_upper = 0x0001;
/** The lower tank reached its rim (overflowed) since the previous GET. */
constexpr std::uint32_t overflow_lower = 0x0002;
/** The rig's watchdog stopped the pump since the previous GET. */
constexpr std::uint32_t watchdog = 0x0004;
/** Sensor 1 is at the end of its range (the reading is clipped). */
constexpr std::uint32_t saturated1 = 0x0008;
/** Sensor 2 is at the end of its range (the reading is clipped). */
constexpr std::uint32_t saturated2 = 0x0010;
/** The pump is running (applied voltage above 0). */
constexpr std::uint32_t pump_on = 0x0020;
/** The rig is an emulator in lock-step mode (time advances per GET). */
constexpr std::uint32_t lockstep = 0x8000;
}  // namespace status_bit

/** Largest sequence number; the host counts 1..65535 and wraps to 1. A rig
 *  answers 0 when it could not read the request's sequence number. */
constexpr std::uint32_t kMaxSeq = 65535;

/** The request line for body ("SET 5.0000") with its framing and the final
 *  '\n'. seq is ignored by plain framing. */
std::string frame_request(Framing framing, std::uint16_t seq, std::string_view body);

/** What kind of line a reply is. */
enum class ReplyKind {
  /** `OK ...`: the tokens after OK (and seq) are the values. */
  ok,
  /** `ERR ...`: error_code and error_text are set. */
  error,
  /** Not a reply: bad checksum, no checksum, unparseable seq or code. */
  malformed,
};

/** A reply line taken apart (only its framing; the values are matched
 *  against the dialect's reply template afterwards). */
struct ReplyLine {
  /** What kind of line it is. */
  ReplyKind kind = ReplyKind::malformed;
  /** The sequence number the line carries (sequenced framing only). */
  std::uint16_t seq = 0;
  /** Sequenced framing: the value tokens after `OK <seq>`. Plain framing:
   *  every token of the line, including a leading OK. */
  std::vector<std::string> tokens;
  /** The rig's error code of an `ERR` line. */
  int error_code = 0;
  /** The rig's error text of an `ERR` line. */
  std::string error_text;
  /** Why a malformed line was rejected, for logs. */
  std::string problem;
};

/** Parses one reply line (without its '\n'; a trailing '\r' is ignored).
 *  Total on arbitrary bytes: any content (NUL, '\n', bytes above 0x7F, any
 *  length) gives an ok, error or malformed ReplyLine, never undefined
 *  behaviour; the only exception it can throw is std::bad_alloc. The texts
 *  it returns (tokens, error_text, problem) may hold those bytes: pass them
 *  through printable() before they reach a log. The fuzz target drives it
 *  together with LineAssembler and match_reply() (rig_dialect.hpp), which
 *  keep the same promise. */
ReplyLine parse_reply(Framing framing, std::string_view line);

/** A request line taken apart on the rig's side. */
struct RequestLine {
  /** True if the frame is intact; otherwise error_code says why not. */
  bool valid = false;
  /** The sequence number (sequenced framing; 0 if it could not be read). */
  std::uint16_t seq = 0;
  /** The command word and its arguments. */
  std::vector<std::string> tokens;
  /** rig_error code for an invalid frame. */
  int error_code = 0;
  /** Why the frame is invalid, for the ERR text. */
  std::string problem;
};

/** Parses one request line as a rig does (without '\n'; '\r' ignored).
 *  Total on arbitrary bytes like parse_reply(). */
RequestLine parse_request(Framing framing, std::string_view line);

/** A success reply `OK [<seq>] [<body>]` with framing and '\n'. */
std::string frame_ok(Framing framing, std::uint16_t seq, std::string_view body);

/** An error reply `ERR [<seq>] <code> <text>` with framing and '\n'. */
std::string frame_error(Framing framing, std::uint16_t seq, int code, std::string_view text);

/** v with a fixed number of decimals ("5.0000"), independent of the C
 *  locale: a host program that set LC_NUMERIC to a comma locale must not
 *  change what goes on the wire. */
std::string format_fixed(double v, int decimals);

/** Two upper-case hex digits. */
std::string hex2(std::uint8_t v);

/** Parses a whole token as a finite real (locale-independent; a leading
 *  '+' is accepted). */
bool parse_real(std::string_view token, double &out) noexcept;

/** Parses a whole token as a decimal integer (a leading '+' is accepted). */
bool parse_integer(std::string_view token, std::int64_t &out) noexcept;

/** Parses a whole token as a hexadecimal word (an optional 0x prefix). */
bool parse_hex(std::string_view token, std::uint32_t &out) noexcept;

/** Splits at runs of spaces and tabs. */
std::vector<std::string> split_tokens(std::string_view text);

/** text with control characters shown as \\xNN, for log messages about
 *  garbage lines. */
std::string printable(std::string_view text);

}  // namespace aidrl::serial_rig

#endif  // AIDRL_SERIAL_RIG_RIG_PROTOCOL_HPP
