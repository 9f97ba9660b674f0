/**
 * @file pty_line.hpp
 * The emulator's end of the serial line: a pseudo-terminal in raw mode,
 * optionally behind a stable symlink (like /dev/serial/by-id/...), that
 * can be hung up and brought back under a new /dev/pts/N.
 */
#ifndef AIDRL_SERIAL_RIG_EMULATOR_PTY_LINE_HPP
#define AIDRL_SERIAL_RIG_EMULATOR_PTY_LINE_HPP

#include <string>
#include <utility>

namespace aidrl::serial_rig::emulator {

/** A pty master plus its slave held open. */
class PtyLine {
 public:
  /** A line that is not up yet; link_path "" for no symlink. */
  explicit PtyLine(std::string link_path) : link_(std::move(link_path)) {}
  ~PtyLine();
  PtyLine(const PtyLine &) = delete;
  PtyLine &operator=(const PtyLine &) = delete;

  /** Opens a new pty (raw, non-blocking master) and points the link at
   *  it. Throws std::runtime_error. */
  void open();

  /** Closes both ends: the client sees a hang-up (EIO) and the
   *  /dev/pts/N node disappears, as when a USB adapter is unplugged. */
  void hang_up() noexcept;

  /** True while the line is up. */
  bool is_up() const noexcept { return master_ >= 0; }

  /** Master descriptor (-1 while down). */
  int master_fd() const noexcept { return master_; }

  /** What a client should open: the link if there is one, else the pts. */
  const std::string &device_path() const noexcept { return link_.empty() ? pts_ : link_; }

  /** The current /dev/pts/N. */
  const std::string &pts_path() const noexcept { return pts_; }

  /** Removes the link (at exit). */
  void remove_link() noexcept;

 private:
  std::string link_;
  std::string pts_;
  int master_ = -1;
  int slave_ = -1;
};

}  // namespace aidrl::serial_rig::emulator

#endif  // AIDRL_SERIAL_RIG_EMULATOR_PTY_LINE_HPP
