#include <aidrl/core/quote.hpp>

#include <cstdint>
#include <cstdio>

namespace aidrl {

namespace {

/// "\xNN" for one byte.
std::string hex_escape(unsigned char byte) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\x%02X", byte);
  return buf;
}

/// "\uNNNN" for a code point below U+10000.
std::string unicode_escape(uint32_t code_point) {
  char buf[12];
  std::snprintf(buf, sizeof buf, "\\u%04X", static_cast<unsigned>(code_point));
  return buf;
}

/// The length of the well-formed UTF-8 sequence that starts text[at] (2 to
/// 4), storing its code point; 0 if the bytes there are not one (a stray
/// continuation byte, a truncated sequence, an overlong form, a surrogate, a
/// value above U+10FFFF), as RFC 3629 defines it.
std::size_t utf8_sequence(std::string_view text, std::size_t at, uint32_t &code_point) {
  const auto lead = static_cast<unsigned char>(text[at]);
  std::size_t length = 0;
  uint32_t min_value = 0;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2, min_value = 0x80, code_point = lead & 0x1Fu;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3, min_value = 0x800, code_point = lead & 0x0Fu;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4, min_value = 0x10000, code_point = lead & 0x07u;
  } else {
    return 0;
  }
  if (at + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    const auto b = static_cast<unsigned char>(text[at + k]);
    if ((b & 0xC0u) != 0x80u) return 0;
    code_point = (code_point << 6) | (b & 0x3Fu);
  }
  if (code_point < min_value || code_point > 0x10FFFF) return 0;
  if (code_point >= 0xD800 && code_point <= 0xDFFF) return 0;
  return length;
}

/// Characters a terminal or an editor interprets rather than shows: the C1
/// controls and the bidirectional embeddings, overrides and isolates.
bool is_invisible_control(uint32_t code_point) {
  return (code_point >= 0x80 && code_point <= 0x9F) || (code_point >= 0x202A && code_point <= 0x202E) ||
         (code_point >= 0x2066 && code_point <= 0x2069);
}

/// The printed form of the character at text[at]; sets consumed to its
/// length in bytes.
std::string piece_at(std::string_view text, std::size_t at, bool escape_quote, std::size_t &consumed) {
  const auto byte = static_cast<unsigned char>(text[at]);
  consumed = 1;
  if (byte == '\\') return "\\\\";
  if (byte == '\'' && escape_quote) return "\\'";
  if (byte == '\t') return "\\t";
  if (byte == '\n') return "\\n";
  if (byte == '\r') return "\\r";
  if (byte < 0x20 || byte == 0x7F) return hex_escape(byte);
  if (byte < 0x80) return std::string(1, static_cast<char>(byte));
  uint32_t code_point = 0;
  const std::size_t length = utf8_sequence(text, at, code_point);
  if (length == 0) return hex_escape(byte);
  consumed = length;
  if (is_invisible_control(code_point)) return unicode_escape(code_point);
  return std::string(text.substr(at, length));
}

/// The escaped form of text, at most max_bytes long; `cut` tells whether it
/// had to stop before the end of text.
std::string escape(std::string_view text, std::size_t max_bytes, bool escape_quote, bool &cut) {
  std::string out;
  out.reserve(text.size() < max_bytes ? text.size() : max_bytes);
  cut = false;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t consumed = 0;
    const std::string piece = piece_at(text, at, escape_quote, consumed);
    if (out.size() + piece.size() > max_bytes) {
      cut = true;
      break;
    }
    out += piece;
    at += consumed;
  }
  return out;
}

/// What follows a cut text: how long the text really was.
std::string cut_tail(std::string_view text) { return "... (" + std::to_string(text.size()) + " bytes)"; }

}  // namespace

std::string printable(std::string_view text, std::size_t max_bytes) {
  bool cut = false;
  std::string out = escape(text, max_bytes, false, cut);
  return cut ? out + cut_tail(text) : out;
}

std::string QuotedFn::operator()(std::string_view text, std::size_t max_bytes) const {
  bool cut = false;
  const std::string body = escape(text, max_bytes, true, cut);
  return "'" + body + "'" + (cut ? cut_tail(text) : std::string());
}

}  // namespace aidrl
