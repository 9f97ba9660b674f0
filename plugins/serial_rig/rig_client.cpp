/**
 * @file rig_client.cpp
 * Retries, sequence checks, reconnection and the handshake.
 */
#include "rig_client.hpp"

#include <cerrno>
#include <utility>

namespace aidrl::serial_rig {
namespace {

using aidrl::plugin::Error;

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
  if (!r.ok) throw Error(AIDRL_E_IO, "serial_rig: " + r.message + open_hint(r.error_number));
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
  if (settings_.connect_delay_ns > 0)
    hooks_.sleep_until(hooks_.now_ns() + settings_.connect_delay_ns, false);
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
      throw Error(AIDRL_E_VERSION, "serial_rig: the device on '" + path() + "' identifies as '" + reported +
                                       "', not as '" + settings_.expected_identity +
                                       "' (parameter 'expected_identity'); refusing to drive it");
    if (identity_.channels >= 0 && identity_.channels < settings_.min_channels)
      throw Error(AIDRL_E_VERSION, "serial_rig: the rig on '" + path() + "' reports " +
                                       std::to_string(identity_.channels) + " sensor channel(s); the double tank needs " +
                                       std::to_string(settings_.min_channels));
  } else if (!warned_no_id_) {
    warned_no_id_ = true;
    hooks_.log(AIDRL_LOG_WARNING, "the dialect has no identify command: cannot check that '" + path() +
                                      "' is a tank rig");
  }
  identity_confirmed_ = true;
  if (settings_.watchdog_ms < 0) return;
  if (!supports(Op::watchdog)) {
    if (!warned_no_wdt_) {
      warned_no_wdt_ = true;
      hooks_.log(AIDRL_LOG_WARNING, "the dialect has no watchdog command: if this host dies, the "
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
    hooks_.log(AIDRL_LOG_WARNING, "rig watchdog disabled (watchdog_timeout = 0): if this host "
                                  "dies, the pump keeps its last voltage");
  }
}

void RigClient::recover(std::string why, Reconnect policy) {
  const std::int64_t start = hooks_.now_ns();
  const std::int64_t deadline = policy == Reconnect::full ? start + settings_.reopen_timeout_ns : start;
  if (policy == Reconnect::full)
    hooks_.log(AIDRL_LOG_WARNING, "reopening '" + path() + "' (" + why + ") for up to " +
                                      ms_text(settings_.reopen_timeout_ns));
  for (;;) {
    const OpenResult r = port_.reopen(deadline, [this] { return hooks_.stop_requested(); });
    if (!r.ok) {
      link_given_up_ = true;
      throw Error(AIDRL_E_IO, "serial_rig: lost '" + path() + "' (" + why + ") and could not reopen it within " +
                                  ms_text(deadline - start) + ": " + r.message);
    }
    link_given_up_ = false;
    try {
      settle();
      handshake();
      ++counters_.reconnects;
      hooks_.log(AIDRL_LOG_WARNING, "reconnected to '" + path() + "' after " +
                                        ms_text(hooks_.now_ns() - start));
      return;
    } catch (const LinkLost &e) {
      why = e.what();
      port_.close();
      if (hooks_.now_ns() >= deadline) {
        link_given_up_ = true;
        throw Error(AIDRL_E_IO, "serial_rig: lost '" + path() + "' and the handshake after reopening failed: " + why);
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
    throw Error(AIDRL_E_UNSUPPORTED, "serial_rig: the '" + dialect_.name + "' dialect has no " + word + " command");
  const int attempts = 1 + settings_.max_retries;
  int used = 0;
  int reconnects_here = 0;
  int timeouts = 0;
  int corrupt = 0;
  Attempt last;
  // Every attempt sends the same idempotent request, so an intact reply to
  // an earlier attempt of this operation answers it as well as the latest.
  std::vector<Unanswered> unanswered;
  while (used < attempts) {
    if (!port_.is_open()) {
      const std::string why = last.detail.empty() ? "the port is closed" : last.detail;
      if (policy == Reconnect::never) throw LinkLost("serial_rig: " + word + ": " + why);
      recover(why, policy);
    }
    if (used > 0) ++counters_.retries;
    ++used;
    last = attempt(cmd, values, unanswered);
    switch (last.outcome) {
      case Outcome::ok:
        ++counters_.exchanges;
        return last.fields;
      case Outcome::disconnected:
        ++counters_.disconnects;
        port_.close();
        unanswered.clear();  // their replies went with the old line
        hooks_.log(AIDRL_LOG_WARNING, "lost '" + path() + "' during " + word + ": " + last.detail);
        if (policy == Reconnect::never) throw LinkLost("serial_rig: lost '" + path() + "' during " + word + ": " + last.detail);
        // Reopening is bounded by reopen_timeout; an exchange that fails
        // only because the line dropped gets its attempt back, but a line
        // that keeps dropping is not retried for ever.
        if (++reconnects_here > attempts)
          throw Error(AIDRL_E_IO, "serial_rig: '" + path() + "' dropped " + std::to_string(reconnects_here) +
                                      " times during one " + word + "; giving up");
        --used;
        break;
      case Outcome::refused:
        throw Error(AIDRL_E_IO, "serial_rig: the rig on '" + path() + "' refused " + word + ": " + last.detail);
      case Outcome::failed:
        throw Error(AIDRL_E_IO, "serial_rig: I/O error on '" + path() + "' during " + word + ": " + last.detail);
      case Outcome::timeout:
        ++timeouts;
        hooks_.log(AIDRL_LOG_INFO, "" + word + " attempt " + std::to_string(used) + "/" +
                                       std::to_string(attempts) + ": " + last.detail);
        break;
      case Outcome::corrupt:
        ++corrupt;
        hooks_.log(AIDRL_LOG_INFO, "" + word + " attempt " + std::to_string(used) + "/" +
                                       std::to_string(attempts) + ": " + last.detail);
        break;
    }
  }
  const std::string message = "serial_rig: no valid reply from '" + path() + "' to " + word + " after " +
                              std::to_string(attempts) + " attempt(s) (reply_timeout " +
                              ms_text(settings_.reply_timeout_ns) + "; " + std::to_string(timeouts) +
                              " timed out, " + std::to_string(corrupt) + " corrupt); last: " + last.detail;
  // Silence is a timeout; a line that only delivers garbage is an I/O fault.
  throw Error(last.outcome == Outcome::timeout ? AIDRL_E_TIMEOUT : AIDRL_E_IO, message);
}

RigClient::Attempt RigClient::attempt(const CommandFormat &cmd, const RequestValues &values,
                                      std::vector<Unanswered> &unanswered) {
  // Unread input is stale: a reply that arrived after its request timed out
  // would otherwise be read as the answer to this one (plain framing cannot
  // tell). Not so after a line that could not be read: the intact reply
  // may be right behind it, already received, and it answers this request.
  if (unanswered.empty()) counters_.stale_bytes += port_.discard_input();
  const Framing framing = dialect_.framing;
  Attempt out;
  for (std::size_t index = 0; index < cmd.exchanges.size(); ++index) {
    const Exchange &ex = cmd.exchanges[index];
    const std::string body = fill_request(ex.request, values);
    const std::uint16_t seq = next_seq();
    const std::string line = frame_request(framing, seq, body);
    const std::int64_t deadline = hooks_.now_ns() + settings_.reply_timeout_ns;
    const IoResult w = port_.write_all(line, deadline);
    if (!w.ok()) {
      out.outcome = w.status == IoStatus::disconnected ? Outcome::disconnected
                    : w.status == IoStatus::timeout    ? Outcome::timeout
                                                       : Outcome::failed;
      out.detail = w.detail;
      if (w.status == IoStatus::timeout) ++counters_.timeouts;
      return out;
    }
    if (!ex.expects_reply) continue;
    // Set after a line that could not be read: what to report if nothing
    // readable is already here behind it.
    std::string unreadable;
    for (;;) {
      std::string text;
      // After an unreadable line only input that has already arrived is
      // read: noise and the reply behind it often come in one read, and if
      // the line was our reply, damaged, the resend should not wait.
      const IoResult r = port_.read_line(text, unreadable.empty() ? deadline : hooks_.now_ns());
      if (r.status == IoStatus::timeout && !unreadable.empty()) {
        out.outcome = Outcome::corrupt;
        out.detail = unreadable;
        return out;
      }
      if (r.status == IoStatus::timeout) {
        ++counters_.timeouts;
        out.outcome = Outcome::timeout;
        out.detail = "no reply to '" + body + "' within " + ms_text(settings_.reply_timeout_ns);
        return out;
      }
      if (!r.ok()) {
        out.outcome = r.status == IoStatus::disconnected ? Outcome::disconnected : Outcome::failed;
        out.detail = r.detail;
        return out;
      }
      const ReplyLine reply = parse_reply(framing, text);
      if (reply.kind == ReplyKind::malformed) {
        // Its seq cannot be trusted, so it may well have been our reply:
        // resend now rather than wait out the timeout. If it was noise in
        // front of our intact reply instead, that reply is taken from what
        // has already arrived, or else by the next attempt (sequenced
        // framing: its seq says which request it answers).
        ++counters_.corrupt_replies;
        const std::string detail = "discarded reply '" + printable(text) + "': " + printable(reply.problem);
        if (framing == Framing::plain) {
          out.outcome = Outcome::corrupt;
          out.detail = detail;
          return out;
        }
        if (unreadable.empty()) unanswered.push_back({index, seq});
        unreadable = detail;
        continue;
      }
      const auto answers_earlier_attempt = [&] {
        for (const Unanswered &u : unanswered)
          if (u.exchange == index && u.seq == reply.seq) return true;
        return false;
      };
      // ERR with seq 0: the rig could not read our seq (a damaged request).
      const bool ours = framing == Framing::plain || reply.seq == seq ||
                        (reply.kind == ReplyKind::error && reply.seq == 0) || answers_earlier_attempt();
      if (!ours) {
        ++counters_.out_of_sequence;
        hooks_.log(AIDRL_LOG_DEBUG, "discarded reply '" + printable(text) + "' with seq " +
                                        std::to_string(reply.seq) + " (waiting for " + std::to_string(seq) + ")");
        continue;
      }
      if (reply.kind == ReplyKind::error) {
        if (reply.error_code == rig_error::checksum) {
          ++counters_.rig_checksum_errors;
          out.outcome = Outcome::corrupt;
          out.detail = "the rig received '" + body + "' corrupted: " + printable(text);
          return out;
        }
        out.outcome = Outcome::refused;
        out.detail = "'" + body + "' -> ERR " + std::to_string(reply.error_code) + " " + reply.error_text;
        return out;
      }
      std::string why;
      if (!match_reply(ex.reply, reply.tokens, out.fields, &why)) {
        ++counters_.corrupt_replies;
        out.outcome = Outcome::corrupt;
        out.detail = "unexpected reply '" + printable(text) + "' to '" + body + "': " + printable(why);
        return out;
      }
      break;
    }
  }
  return out;
}

}  // namespace aidrl::serial_rig
