/**
 * @file rig_protocol.cpp
 * CRC-8, line framing and locale-independent number text of the rig
 * protocol.
 */
#include "rig_protocol.hpp"

#include <charconv>
#include <cmath>

namespace aidrl::serial_rig {
namespace {

constexpr char kHexDigits[] = "0123456789ABCDEF";

std::string_view trim_line_end(std::string_view line) noexcept {
  // Arduino's println() ends lines with "\r\n" (the '\n' is gone already);
  // trailing blanks carry no meaning in either framing.
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.remove_suffix(1);
  return line;
}

/** The payload before " *CC" and whether the checksum matches. */
struct Checked {
  bool has_checksum = false;
  bool crc_ok = false;
  std::string_view payload;
  std::string problem;
};

Checked check_frame(std::string_view line) {
  Checked c;
  const std::size_t star = line.rfind(" *");
  if (star == std::string_view::npos || line.size() != star + 4) {
    c.payload = line;
    c.problem = "no ' *CC' checksum at the end";
    return c;
  }
  c.has_checksum = true;
  c.payload = line.substr(0, star);
  std::uint32_t sent = 0;
  const std::string_view digits = line.substr(star + 2, 2);
  const auto r = std::from_chars(digits.data(), digits.data() + 2, sent, 16);
  if (r.ec != std::errc() || r.ptr != digits.data() + 2) {
    c.problem = "checksum '" + std::string(digits) + "' is not two hex digits";
    return c;
  }
  const std::uint8_t computed = crc8(c.payload);
  c.crc_ok = sent == computed;
  if (!c.crc_ok)
    c.problem = "checksum mismatch: line says " + hex2(static_cast<std::uint8_t>(sent)) + ", computed " +
                hex2(computed);
  return c;
}

bool parse_seq(const std::string &token, std::uint16_t &seq) {
  std::int64_t v = 0;
  if (!parse_integer(token, v) || v < 0 || v > static_cast<std::int64_t>(kMaxSeq)) return false;
  seq = static_cast<std::uint16_t>(v);
  return true;
}

std::string join(const std::vector<std::string> &tokens, std::size_t from) {
  std::string out;
  for (std::size_t i = from; i < tokens.size(); ++i) {
    if (i > from) out += ' ';
    out += tokens[i];
  }
  return out;
}

std::string with_checksum(std::string payload) {
  const std::uint8_t c = crc8(payload);
  payload += " *";
  payload += hex2(c);
  payload += '\n';
  return payload;
}

}  // namespace

std::uint8_t crc8(std::string_view data) noexcept {
  std::uint8_t crc = 0x00;
  for (const char ch : data) {
    crc = static_cast<std::uint8_t>(crc ^ static_cast<std::uint8_t>(ch));
    for (int bit = 0; bit < 8; ++bit)
      crc = (crc & 0x80u) != 0 ? static_cast<std::uint8_t>((crc << 1) ^ 0x07u)
                               : static_cast<std::uint8_t>(crc << 1);
  }
  return crc;
}

std::string hex2(std::uint8_t v) { return std::string{kHexDigits[(v >> 4) & 0xF], kHexDigits[v & 0xF]}; }

std::string frame_request(Framing framing, std::uint16_t seq, std::string_view body) {
  if (framing == Framing::plain) return std::string(body) + '\n';
  return with_checksum(std::to_string(seq) + ' ' + std::string(body));
}

ReplyLine parse_reply(Framing framing, std::string_view raw) {
  ReplyLine r;
  const std::string_view line = trim_line_end(raw);
  std::vector<std::string> tokens;
  if (framing == Framing::sequenced) {
    const Checked c = check_frame(line);
    if (!c.crc_ok) {
      r.problem = c.problem;
      return r;
    }
    tokens = split_tokens(c.payload);
    if (tokens.size() < 2 || (tokens[0] != "OK" && tokens[0] != "ERR")) {
      r.problem = "does not start with 'OK <seq>' or 'ERR <seq>'";
      return r;
    }
    if (!parse_seq(tokens[1], r.seq)) {
      r.problem = "sequence number '" + tokens[1] + "' is not in 0..65535";
      return r;
    }
    tokens.erase(tokens.begin() + 1);
  } else {
    tokens = split_tokens(line);
    if (tokens.empty()) {
      r.problem = "empty line";
      return r;
    }
  }
  if (tokens[0] == "ERR") {
    std::int64_t code = 0;
    if (tokens.size() < 2 || !parse_integer(tokens[1], code) || code < 0 || code > 999) {
      r.problem = "ERR without a numeric error code";
      return r;
    }
    r.kind = ReplyKind::error;
    r.error_code = static_cast<int>(code);
    r.error_text = join(tokens, 2);
    return r;
  }
  r.kind = ReplyKind::ok;
  if (framing == Framing::sequenced) tokens.erase(tokens.begin());  // "OK"
  r.tokens = std::move(tokens);
  return r;
}

RequestLine parse_request(Framing framing, std::string_view raw) {
  RequestLine r;
  const std::string_view line = trim_line_end(raw);
  if (framing == Framing::plain) {
    r.tokens = split_tokens(line);
    r.valid = !r.tokens.empty();
    if (!r.valid) {
      r.error_code = rig_error::syntax;
      r.problem = "empty request";
    }
    return r;
  }
  const Checked c = check_frame(line);
  std::vector<std::string> tokens = split_tokens(c.payload);
  // Even a damaged request gets its seq echoed when it can be read, so that
  // the host can tell which of its requests the ERR belongs to.
  const bool seq_ok = !tokens.empty() && parse_seq(tokens[0], r.seq);
  if (!seq_ok) r.seq = 0;
  if (!c.has_checksum) {
    r.error_code = rig_error::syntax;
    r.problem = c.problem;
    return r;
  }
  if (!c.crc_ok) {
    r.error_code = rig_error::checksum;
    r.problem = c.problem;
    return r;
  }
  if (!seq_ok || tokens.size() < 2) {
    r.error_code = rig_error::syntax;
    r.problem = seq_ok ? "no command after the sequence number" : "no sequence number";
    return r;
  }
  tokens.erase(tokens.begin());
  r.tokens = std::move(tokens);
  r.valid = true;
  return r;
}

std::string frame_ok(Framing framing, std::uint16_t seq, std::string_view body) {
  std::string payload = "OK";
  if (framing == Framing::sequenced) payload += ' ' + std::to_string(seq);
  if (!body.empty()) {
    payload += ' ';
    payload += body;
  }
  if (framing == Framing::plain) return payload + '\n';
  return with_checksum(std::move(payload));
}

std::string frame_error(Framing framing, std::uint16_t seq, int code, std::string_view text) {
  std::string payload = "ERR";
  if (framing == Framing::sequenced) payload += ' ' + std::to_string(seq);
  payload += ' ' + std::to_string(code);
  if (!text.empty()) {
    payload += ' ';
    payload += text;
  }
  if (framing == Framing::plain) return payload + '\n';
  return with_checksum(std::move(payload));
}

std::string format_fixed(double v, int decimals) {
  if (!std::isfinite(v)) return v != v ? "nan" : (v > 0 ? "inf" : "-inf");
  // Avoid "-0.0000": a rig firmware's parser need not know negative zero.
  if (v == 0.0) v = 0.0;
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  std::string s(buf, r.ptr);
  if (s.size() > 1 && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

bool parse_real(std::string_view token, double &out) noexcept {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  double v = 0.0;
  const auto r = std::from_chars(token.data(), token.data() + token.size(), v);
  if (r.ec != std::errc() || r.ptr != token.data() + token.size() || !std::isfinite(v)) return false;
  out = v;
  return true;
}

bool parse_integer(std::string_view token, std::int64_t &out) noexcept {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  std::int64_t v = 0;
  const auto r = std::from_chars(token.data(), token.data() + token.size(), v, 10);
  if (r.ec != std::errc() || r.ptr != token.data() + token.size()) return false;
  out = v;
  return true;
}

bool parse_hex(std::string_view token, std::uint32_t &out) noexcept {
  if (token.size() > 2 && token[0] == '0' && (token[1] == 'x' || token[1] == 'X')) token.remove_prefix(2);
  if (token.empty()) return false;
  std::uint32_t v = 0;
  const auto r = std::from_chars(token.data(), token.data() + token.size(), v, 16);
  if (r.ec != std::errc() || r.ptr != token.data() + token.size()) return false;
  out = v;
  return true;
}

std::vector<std::string> split_tokens(std::string_view text) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < text.size() && text[i] != ' ' && text[i] != '\t') ++i;
    if (i > start) out.emplace_back(text.substr(start, i - start));
  }
  return out;
}

std::string printable(std::string_view text) {
  std::string out;
  for (const char ch : text) {
    const auto u = static_cast<unsigned char>(ch);
    if (u >= 0x20 && u < 0x7F) {
      out += ch;
    } else {
      out += "\\x";
      out += hex2(u);
    }
  }
  return out;
}

}  // namespace aidrl::serial_rig
