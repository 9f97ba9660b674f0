/**
 * @file rig_client.hpp
 * Request/reply engine over a serial port: sequence numbers, deadlines,
 * retries, discarding of corrupt and stale replies, reconnection with a
 * fresh handshake, and the counters of all of it. Failures are thrown as
 * aidrl::sdk::Error with the status code the ABI returns.
 */
#ifndef AIDRL_SERIAL_RIG_RIG_CLIENT_HPP
#define AIDRL_SERIAL_RIG_RIG_CLIENT_HPP

#include "host_hooks.hpp"
#include "rig_dialect.hpp"
#include "serial_port.hpp"

#include <aidrl/sdk/error.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace aidrl::serial_rig {

/** How the client talks. Defaults suit a rig on a USB serial adapter. */
struct ClientSettings {
  /** How long to wait for each reply (ns). */
  std::int64_t reply_timeout_ns = 250'000'000;
  /** Attempts after the first before an operation fails. */
  int max_retries = 3;
  /** How long to keep reopening a device that went away (ns). */
  std::int64_t reopen_timeout_ns = 5'000'000'000;
  /** Pause after opening before the first request (ns): an Arduino resets
   *  when the port opens and its boot loader needs about 2 s. */
  std::int64_t connect_delay_ns = 0;
  /** The identity the rig must report; "" accepts any. */
  std::string expected_identity = "AIDRL-TANK-RIG";
  /** Rig watchdog timeout sent at every handshake (ms); 0 disables the
   *  rig's watchdog, < 0 leaves it as the rig has it. */
  std::int64_t watchdog_ms = 5000;
  /** Fewest sensor channels the rig must report. */
  std::int64_t min_channels = 2;
};

/** What happened on the link; summed over the client's life. */
struct LinkCounters {
  std::uint64_t exchanges = 0;            ///< operations completed
  std::uint64_t retries = 0;              ///< attempts after the first
  std::uint64_t timeouts = 0;             ///< attempts without a reply in time
  std::uint64_t corrupt_replies = 0;      ///< bad checksum, bad framing or unexpected content
  std::uint64_t out_of_sequence = 0;      ///< replies carrying another request's seq
  std::uint64_t rig_checksum_errors = 0;  ///< ERR 1: the rig got a corrupted request
  std::uint64_t disconnects = 0;          ///< times the device went away
  std::uint64_t reconnects = 0;           ///< successful reopen + handshake
  std::uint64_t stale_bytes = 0;          ///< unread input dropped before requests
};

/** What the rig said it is. */
struct RigIdentity {
  std::string id;              ///< product ("AIDRL-TANK-RIG")
  std::string firmware;        ///< firmware version ("1.0.0")
  std::int64_t channels = -1;  ///< sensor channels, -1 if not reported
};

/** How hard to try when the port is found closed. */
enum class Reconnect {
  full,   ///< reopen with back-off until reopen_timeout
  once,   ///< one open attempt (shutdown paths after a lost link)
  never,  ///< fail at once (inside a handshake)
};

/** The client. Borrows the port, which must outlive it. */
class RigClient {
 public:
  /** A client for port, speaking dialect. Does not touch the port yet. */
  RigClient(SerialPort &port, Dialect dialect, ClientSettings settings, HostHooks hooks);

  /** Opens the port and runs the handshake: identify (and refuse a device
   *  that is not the expected rig) and configure the watchdog. Throws
   *  Error: AIDRL_E_IO if the device cannot be opened (the message names
   *  the path), AIDRL_E_VERSION for a wrong identity, AIDRL_E_TIMEOUT if
   *  the device does not answer. */
  void connect();

  /** Runs op with up to 1 + max_retries attempts, reopening the device if
   *  it went away (per policy). Throws Error: AIDRL_E_TIMEOUT when the last
   *  attempt got no reply, AIDRL_E_IO for persistent corruption, a refusal
   *  by the rig, or a device that could not be reopened. */
  ReplyFields transact(Op op, const RequestValues &values = {}, Reconnect policy = Reconnect::full);

  /** True if the dialect has op. */
  bool supports(Op op) const { return dialect_[op].supported; }

  /** The rig's identity from the last handshake. */
  const RigIdentity &identity() const noexcept { return identity_; }

  /** True once a handshake accepted the device (or the dialect cannot
   *  identify it): only then may the driver send it pump commands on its
   *  own initiative, e.g. an emergency STOP. */
  bool identity_confirmed() const noexcept { return identity_confirmed_; }

  /** True after reopening failed for good; cleared by a successful open. */
  bool link_given_up() const noexcept { return link_given_up_; }

  /** The link's counters. */
  const LinkCounters &counters() const noexcept { return counters_; }

  /** The dialect in use. */
  const Dialect &dialect() const noexcept { return dialect_; }

  /** The device path. */
  const std::string &path() const noexcept { return port_.settings().path; }

 private:
  enum class Outcome { ok, timeout, corrupt, disconnected, refused, failed };
  struct Attempt {
    Outcome outcome = Outcome::ok;
    std::string detail;
    ReplyFields fields;
  };

  /** A request of the current operation whose reply may still arrive:
   *  its attempt ended on a line that could not be read, which may have
   *  been noise in front of the intact reply. */
  struct Unanswered {
    std::size_t exchange;  ///< index of the exchange in the command
    std::uint16_t seq;     ///< the request's sequence number
  };

  /** One request of an attempt, as sent. */
  struct Request {
    std::size_t index;         ///< index of the exchange in the command
    std::string body;          ///< the request text without framing
    std::uint16_t seq;         ///< its sequence number
    std::int64_t deadline_ns;  ///< when its reply is overdue
  };

  /** What one operation has used up so far. */
  struct Tally {
    int used = 0;        ///< attempts made (a dropped line gives its attempt back)
    int reconnects = 0;  ///< line drops during this operation
    int timeouts = 0;    ///< attempts without a reply in time
    int corrupt = 0;     ///< attempts that got only unreadable or wrong replies
  };

  /** transact(): attempts until one gets a reply, reopening as policy allows. */
  ReplyFields run(Op op, const RequestValues &values, Reconnect policy);
  /** Counts and logs a dropped line; throws if the operation may not (or
   *  may no longer) reconnect. */
  void on_disconnect(const std::string &word, const std::string &detail, Reconnect policy,
                     int reconnects_here, int attempts);
  /** Throws for a refusal or an I/O error; counts and logs a timeout or a
   *  corrupt reply, which the next attempt retries. */
  void note_failed_attempt(const std::string &word, const Attempt &last, Tally &tally, int attempts);
  /** One attempt: every exchange of cmd, sent and answered in turn. */
  Attempt attempt(const CommandFormat &cmd, const RequestValues &values, std::vector<Unanswered> &unanswered);
  /** Reads lines until one answers req (true, its fields added to out) or
   *  the attempt fails (false, out says how). */
  bool await_reply(const Exchange &ex, const Request &req, std::vector<Unanswered> &unanswered, Attempt &out);
  /** Sets out to a failed outcome; returns false for await_reply(). */
  static bool failed(Outcome outcome, std::string detail, Attempt &out);
  /** The outcome of a read that returned no line. */
  bool read_failed(const IoResult &r, const Request &req, const std::string &unreadable, Attempt &out);
  /** True if reply answers req or an unanswered earlier attempt of it. */
  bool answers(const ReplyLine &reply, const Request &req, const std::vector<Unanswered> &unanswered) const;
  /** Takes a reply that answers req: an ERR fails the attempt, values that
   *  do not fit the template make it corrupt. */
  bool accept_reply(const Exchange &ex, const Request &req, const ReplyLine &reply, const std::string &text,
                    Attempt &out);
  void settle();
  void handshake();
  void recover(std::string why, Reconnect policy);
  std::uint16_t next_seq() noexcept;

  SerialPort &port_;
  Dialect dialect_;
  ClientSettings settings_;
  HostHooks hooks_;
  RigIdentity identity_;
  LinkCounters counters_;
  std::uint16_t seq_ = 0;
  bool identity_confirmed_ = false;
  bool link_given_up_ = false;
  bool warned_no_id_ = false;
  bool warned_no_wdt_ = false;
};

}  // namespace aidrl::serial_rig

#endif  // AIDRL_SERIAL_RIG_RIG_CLIENT_HPP
