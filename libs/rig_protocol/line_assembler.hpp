/**
 * @file line_assembler.hpp
 * Reassembles '\n'-terminated lines from the arbitrary fragments a serial
 * read returns.
 */
#ifndef AIDRL_SERIAL_RIG_LINE_ASSEMBLER_HPP
#define AIDRL_SERIAL_RIG_LINE_ASSEMBLER_HPP

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <string_view>

namespace aidrl::serial_rig {

/** Collects bytes and hands out complete lines. A read may end in the
 *  middle of a line (at 115200 baud a 30-byte reply takes 2.6 ms, and the
 *  USB bridge forwards whatever it has every millisecond), so a line is only
 *  complete at its '\n'. Lines longer than the limit are line noise, not
 *  replies: they are dropped whole and counted instead of growing a buffer
 *  without bound. */
class LineAssembler {
 public:
  /** An assembler that drops lines longer than max_line bytes. */
  explicit LineAssembler(std::size_t max_line = 512) : max_line_(max_line) {}

  /** Appends received bytes. */
  void feed(std::string_view bytes);

  /** Moves the oldest complete line (without '\n') into line; false if
   *  there is none yet. */
  bool next(std::string &line);

  /** Forgets complete lines and the partial one (before a new request). */
  void clear() noexcept;

  /** Bytes held: complete lines plus the partial line. */
  std::size_t pending_bytes() const noexcept;

  /** Number of lines dropped for being longer than the limit. */
  std::uint64_t overlong_lines() const noexcept { return overlong_; }

 private:
  std::size_t max_line_;
  std::string partial_;
  std::deque<std::string> lines_;
  bool skipping_ = false;  // inside an over-long line: drop until '\n'
  std::uint64_t overlong_ = 0;
};

}  // namespace aidrl::serial_rig

#endif  // AIDRL_SERIAL_RIG_LINE_ASSEMBLER_HPP
