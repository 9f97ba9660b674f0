/**
 * @file rig_client.cpp
 * Retries, sequence checks, reconnection and the handshake.
 */
#include "rig_client.hpp"

#include <algorithm>
#include <cerrno>
#include <utility>

namespace aidrl::serial_rig {
namespace {

using aidrl::sdk::Error;

/** A disconnect inside a handshake: recover() catches it and keeps trying
 *  to reopen, instead of the handshake recursing into recover(). */
class LinkLost : public Error {
 public:
  explicit LinkLost(const std::string &message) : Error(AIDRL_E_IO, message) {}
};

std::string ms_text(std::int64_t ns) { return std::to_string(ns / 1'000'000) + " ms"; }

std::string open_hint(int error_number) {
  switch (error_number) {
    case ENOENT: return " (check the 'device' parameter: is the rig plugged in, under this name?)";
    case EACCES: return " (no permission: add the user to the 'dialout' group)";
    case EBUSY: return " (another program holds the line)";
    default: return "";
  }
}

}  // namespace

RigClient::RigClient(SerialPort &port, Dialect dialect, ClientSettings settings, HostHooks hooks)
    : port_(port), dialect_(std::move(dialect)), settings_(std::move(settings)), hooks_(hooks) {}

std::uint16_t RigClient::next_seq() noexcept {
  seq_ = seq_ >= kMaxSeq ? 1 : static_cast<std::uint16_t>(seq_ + 1);
  return seq_;
}

void RigClient::connect() {
  const OpenResult r = port_.open();
  if (!r.ok) throw Error(AIDRL_E_IO, r.message + open_hint(r.error_number));
  link_given_up_ = false;
  settle();
  handshake();
  std::string who = identity_.id.empty() ? std::string("a rig") : identity_.id;
  if (!identity_.firmware.empty()) who += " firmware " + identity_.firmware;
  if (identity_.channels >= 0) who += " (" + std::to_string(identity_.channels) + " channels)";
  hooks_.log(AIDRL_LOG_INFO, "connected to " + who + " on '" + path() + "' at " +
                                 describe_line(port_.settings()) + ", dialect " + dialect_.name);
}

void RigClient::settle() {
  if (settings_.connect_delay_ns > 0) hooks_.sleep_until(hooks_.now_ns() + settings_.connect_delay_ns, false);
  counters_.stale_bytes += port_.discard_input();
}

void RigClient::handshake() {
  // A device that comes back after a disconnect may be another one (the
  // USB name was reused), so the identity is checked every time.
  identity_confirmed_ = false;
  if (supports(Op::identify)) {
    const ReplyFields f = run(Op::identify, {}, Reconnect::never);
    identity_ = {f.id.value_or(""), f.fw.value_or(""), f.channels.value_or(-1)};
    std::string reported = identity_.id;
    if (!identity_.firmware.empty()) reported += " " + identity_.firmware;
    if (identity_.channels >= 0) reported += " " + std::to_string(identity_.channels);
    if (!settings_.expected_identity.empty() && identity_.id != settings_.expected_identity)
      throw Error(AIDRL_E_VERSION, "the device on '" + path() + "' identifies as '" + reported +
                                       "', not as '" + settings_.expected_identity +
                                       "' (parameter 'expected_identity'); refusing to drive it");
    if (identity_.channels >= 0 && identity_.channels < settings_.min_channels)
      throw Error(AIDRL_E_VERSION,
                  "the rig on '" + path() + "' reports " + std::to_string(identity_.channels) +
                      " sensor channel(s); the double tank needs " + std::to_string(settings_.min_channels));
  } else if (!warned_no_id_) {
    warned_no_id_ = true;
    hooks_.log(AIDRL_LOG_WARNING,
               "the dialect has no identify command: cannot check that '" + path() + "' is a tank rig");
  }
  identity_confirmed_ = true;
  if (settings_.watchdog_ms < 0) return;
  if (!supports(Op::watchdog)) {
    if (!warned_no_wdt_) {
      warned_no_wdt_ = true;
      hooks_.log(AIDRL_LOG_WARNING,
                 "the dialect has no watchdog command: if this host dies, the "
                 "pump keeps its last voltage");
    }
    return;
  }
  RequestValues v;
  v.ms = settings_.watchdog_ms;
  const ReplyFields f = run(Op::watchdog, v, Reconnect::never);
  if (f.ms && *f.ms != settings_.watchdog_ms)
    hooks_.log(AIDRL_LOG_WARNING, "asked for a " + std::to_string(settings_.watchdog_ms) +
                                      " ms watchdog, the rig set " + std::to_string(*f.ms) + " ms");
  if (settings_.watchdog_ms == 0 && !warned_no_wdt_) {
    warned_no_wdt_ = true;
    hooks_.log(AIDRL_LOG_WARNING,
               "rig watchdog disabled (watchdog_timeout = 0): if this host "
               "dies, the pump keeps its last voltage");
  }
}

void RigClient::recover(std::string why, Reconnect policy) {
  const std::int64_t start = hooks_.now_ns();
  const std::int64_t deadline = policy == Reconnect::full ? start + settings_.reopen_timeout_ns : start;
  if (policy == Reconnect::full)
    hooks_.log(AIDRL_LOG_WARNING,
               "reopening '" + path() + "' (" + why + ") for up to " + ms_text(settings_.reopen_timeout_ns));
  for (;;) {
    const OpenResult r = port_.reopen(deadline, [this] { return hooks_.stop_requested(); });
    if (!r.ok) {
      link_given_up_ = true;
      throw Error(AIDRL_E_IO, "lost '" + path() + "' (" + why + ") and could not reopen it within " +
                                  ms_text(deadline - start) + ": " + r.message);
    }
    link_given_up_ = false;
    try {
      settle();
      handshake();
      ++counters_.reconnects;
      hooks_.log(AIDRL_LOG_WARNING,
                 "reconnected to '" + path() + "' after " + ms_text(hooks_.now_ns() - start));
      return;
    } catch (const LinkLost &e) {
      why = e.what();
      port_.close();
      if (hooks_.now_ns() >= deadline) {
        link_given_up_ = true;
        throw Error(AIDRL_E_IO, "lost '" + path() + "' and the handshake after reopening failed: " + why);
      }
    } catch (const Error &e) {
      // Another device under the rig's name gets no further command, not
      // even a STOP: we do not know what STOP means to it.
      if (e.code() == AIDRL_E_VERSION) port_.close();
      throw;
    }
  }
}

ReplyFields RigClient::transact(Op op, const RequestValues &values, Reconnect policy) {
  return run(op, values, policy);
}

ReplyFields RigClient::run(Op op, const RequestValues &values, Reconnect policy) {
  const CommandFormat &cmd = dialect_[op];
  const std::string word = op_word(op);
  if (!cmd.supported)
    throw Error(AIDRL_E_UNSUPPORTED, "the '" + dialect_.name + "' dialect has no " + word + " command");
  const int attempts = 1 + settings_.max_retries;
  Tally tally;
  Attempt last;
  // Every attempt sends the same idempotent request, so an intact reply to
  // an earlier attempt of this operation answers it as well as the latest.
  std::vector<Unanswered> unanswered;
  while (tally.used < attempts) {
    if (!port_.is_open()) {
      const std::string why = last.detail.empty() ? "the port is closed" : last.detail;
      if (policy == Reconnect::never) throw LinkLost(word + ": " + why);
      recover(why, policy);
    }
    if (tally.used > 0) ++counters_.retries;
    ++tally.used;
    last = attempt(cmd, values, unanswered);
    if (last.outcome == Outcome::ok) {
      ++counters_.exchanges;
      return last.fields;
    }
    if (last.outcome == Outcome::disconnected) {
      unanswered.clear();  // their replies went with the old line
      on_disconnect(word, last.detail, policy, ++tally.reconnects, attempts);
      --tally.used;  // an exchange that fails only because the line dropped gets its attempt back
      continue;
    }
    note_failed_attempt(word, last, tally, attempts);
  }
  const std::string message = "no valid reply from '" + path() + "' to " + word + " after " +
                              std::to_string(attempts) + " attempt(s) (reply_timeout " +
                              ms_text(settings_.reply_timeout_ns) + "; " + std::to_string(tally.timeouts) +
                              " timed out, " + std::to_string(tally.corrupt) +
                              " corrupt); last: " + last.detail;
  // Silence is a timeout; a line that only delivers garbage is an I/O fault.
  throw Error(last.outcome == Outcome::timeout ? AIDRL_E_TIMEOUT : AIDRL_E_IO, message);
}

void RigClient::on_disconnect(const std::string &word, const std::string &detail, Reconnect policy,
                              int reconnects_here, int attempts) {
  ++counters_.disconnects;
  port_.close();
  hooks_.log(AIDRL_LOG_WARNING, "lost '" + path() + "' during " + word + ": " + detail);
  if (policy == Reconnect::never) throw LinkLost("lost '" + path() + "' during " + word + ": " + detail);
  // Reopening is bounded by reopen_timeout; a line that keeps dropping is
  // not retried for ever.
  if (reconnects_here > attempts)
    throw Error(AIDRL_E_IO, "'" + path() + "' dropped " + std::to_string(reconnects_here) +
                                " times during one " + word + "; giving up");
}

void RigClient::note_failed_attempt(const std::string &word, const Attempt &last, Tally &tally,
                                    int attempts) {
  switch (last.outcome) {
    case Outcome::refused:
      throw Error(AIDRL_E_IO, "the rig on '" + path() + "' refused " + word + ": " + last.detail);
    case Outcome::failed:
      throw Error(AIDRL_E_IO, "I/O error on '" + path() + "' during " + word + ": " + last.detail);
    case Outcome::timeout: ++tally.timeouts; break;
    case Outcome::corrupt: ++tally.corrupt; break;
    case Outcome::ok:
    case Outcome::disconnected: return;  // handled by run()
  }
  hooks_.log(AIDRL_LOG_INFO, word + " attempt " + std::to_string(tally.used) + "/" +
                                 std::to_string(attempts) + ": " + last.detail);
}

RigClient::Attempt RigClient::attempt(const CommandFormat &cmd, const RequestValues &values,
                                      std::vector<Unanswered> &unanswered) {
  // Unread input is stale: a reply that arrived after its request timed out
  // would otherwise be read as the answer to this one (plain framing cannot
  // tell). Not so after a line that could not be read: the intact reply
  // may be right behind it, already received, and it answers this request.
  if (unanswered.empty()) counters_.stale_bytes += port_.discard_input();
  Attempt out;
  for (std::size_t index = 0; index < cmd.exchanges.size(); ++index) {
    const Exchange &ex = cmd.exchanges[index];
    Request req{index, fill_request(ex.request, values), next_seq(), 0};
    req.deadline_ns = hooks_.now_ns() + settings_.reply_timeout_ns;
    const IoResult w = port_.write_all(frame_request(dialect_.framing, req.seq, req.body), req.deadline_ns);
    if (!w.ok()) {
      if (w.status == IoStatus::timeout) ++counters_.timeouts;
      out.outcome = w.status == IoStatus::disconnected ? Outcome::disconnected
                    : w.status == IoStatus::timeout    ? Outcome::timeout
                                                       : Outcome::failed;
      out.detail = w.detail;
      return out;
    }
    if (ex.expects_reply && !await_reply(ex, req, unanswered, out)) return out;
  }
  return out;
}

bool RigClient::await_reply(const Exchange &ex, const Request &req, std::vector<Unanswered> &unanswered,
                            Attempt &out) {
  // Set after a line that could not be read: what to report if nothing
  // readable is already here behind it.
  std::string unreadable;
  for (;;) {
    std::string text;
    // After an unreadable line only input that is right behind it is read:
    // if the line was our reply, damaged, the resend should not wait out
    // the timeout. "Right behind" is not "already here": a USB adapter
    // passes on what it has every few ms (FTDI: a 16 ms latency timer), a
    // pty when the kernel's tty worker runs, so the intact reply behind
    // noise can come a little after it. A tenth of the reply timeout covers
    // that and still resends soon.
    const std::int64_t behind = std::min(req.deadline_ns, hooks_.now_ns() + settings_.reply_timeout_ns / 10);
    const IoResult r = port_.read_line(text, unreadable.empty() ? req.deadline_ns : behind);
    if (!r.ok()) return read_failed(r, req, unreadable, out);
    const ReplyLine reply = parse_reply(dialect_.framing, text);
    if (reply.kind == ReplyKind::malformed) {
      // Its seq cannot be trusted, so it may well have been our reply:
      // resend now rather than wait out the timeout. If it was noise in
      // front of our intact reply instead, that reply is taken from what
      // has already arrived, or else by the next attempt (sequenced
      // framing: its seq says which request it answers).
      ++counters_.corrupt_replies;
      const std::string detail = "discarded reply '" + printable(text) + "': " + printable(reply.problem);
      if (dialect_.framing == Framing::plain) return failed(Outcome::corrupt, detail, out);
      if (unreadable.empty()) unanswered.push_back({req.index, req.seq});
      unreadable = detail;
      continue;
    }
    if (answers(reply, req, unanswered)) return accept_reply(ex, req, reply, text, out);
    ++counters_.out_of_sequence;
    hooks_.log(AIDRL_LOG_DEBUG, "discarded reply '" + printable(text) + "' with seq " +
                                    std::to_string(reply.seq) + " (waiting for " + std::to_string(req.seq) +
                                    ")");
    // An intact reply to an earlier request: the line before it was noise in
    // front of that reply, not ours damaged (the rig answers in order), so
    // ours is still to come: wait for it until the deadline. Giving up now
    // would resend while our reply is on its way and leave the link one
    // reply behind, attempt after attempt.
    unreadable.clear();
  }
}

bool RigClient::failed(Outcome outcome, std::string detail, Attempt &out) {
  out.outcome = outcome;
  out.detail = std::move(detail);
  return false;
}

bool RigClient::read_failed(const IoResult &r, const Request &req, const std::string &unreadable,
                            Attempt &out) {
  if (r.status == IoStatus::timeout && !unreadable.empty()) return failed(Outcome::corrupt, unreadable, out);
  if (r.status == IoStatus::timeout) {
    ++counters_.timeouts;
    return failed(Outcome::timeout,
                  "no reply to '" + req.body + "' within " + ms_text(settings_.reply_timeout_ns), out);
  }
  return failed(r.status == IoStatus::disconnected ? Outcome::disconnected : Outcome::failed, r.detail, out);
}

bool RigClient::answers(const ReplyLine &reply, const Request &req,
                        const std::vector<Unanswered> &unanswered) const {
  if (dialect_.framing == Framing::plain || reply.seq == req.seq) return true;
  // ERR with seq 0: the rig could not read our seq (a damaged request).
  if (reply.kind == ReplyKind::error && reply.seq == 0) return true;
  for (const Unanswered &u : unanswered)
    if (u.exchange == req.index && u.seq == reply.seq) return true;
  return false;
}

bool RigClient::accept_reply(const Exchange &ex, const Request &req, const ReplyLine &reply,
                             const std::string &text, Attempt &out) {
  if (reply.kind == ReplyKind::error && reply.error_code == rig_error::checksum) {
    ++counters_.rig_checksum_errors;
    return failed(Outcome::corrupt, "the rig received '" + req.body + "' corrupted: " + printable(text), out);
  }
  if (reply.kind == ReplyKind::error)
    return failed(Outcome::refused,
                  "'" + req.body + "' -> ERR " + std::to_string(reply.error_code) + " " + reply.error_text,
                  out);
  std::string why;
  if (match_reply(ex.reply, reply.tokens, out.fields, &why)) return true;
  ++counters_.corrupt_replies;
  return failed(Outcome::corrupt,
                "unexpected reply '" + printable(text) + "' to '" + req.body + "': " + printable(why), out);
}

}  // namespace aidrl::serial_rig
