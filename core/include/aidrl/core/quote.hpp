/// @file quote.hpp
/// User text made safe to show in an error message. Manifest strings, keys,
/// plugin names, paths and CSV cells come from files anyone may have written;
/// echoed raw, an ESC sequence reaches the terminal and a 200 KB value floods
/// it. Every message that repeats such text passes it through printable() or
/// quoted().
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace aidrl {

/// The default bound on the printed form of a user string, in bytes (before
/// the "... (N bytes)" tail that says how long the text really was).
inline constexpr std::size_t kQuoteMaxBytes = 80;
/// The same for a file path, which is often longer than a value and must be
/// shown whole to be of use.
inline constexpr std::size_t kQuotePathMaxBytes = 256;

/// text with every byte a terminal would act on written as an escape, cut to
/// about max_bytes:
/// - control characters (C0, DEL) as \xNN, except \t, \n and \r as such;
/// - a backslash as "\\", so that the escapes stay unambiguous;
/// - C1 controls (U+0080..U+009F, e.g. the 8-bit CSI) and the bidirectional
///   overrides and isolates (U+202A..U+202E, U+2066..U+2069) as \uNNNN;
/// - bytes that are not valid UTF-8 as \xNN; valid UTF-8 is kept.
/// If the escaped text would exceed max_bytes, it ends after the last whole
/// character that fits, followed by "... (N bytes)", N the size of text.
std::string printable(std::string_view text, std::size_t max_bytes = kQuoteMaxBytes);

/// printable(text) in single quotes, with a single quote inside written as
/// "\'": the form messages use for a user's value ("plugin 'x' not found").
/// A cut text reads 'abc'... (N bytes): the tail follows the closing quote.
/// quoted is a function object rather than a function so that a call with a
/// std::string never reaches std::quoted, which argument-dependent lookup
/// would otherwise find and prefer (it takes the string without conversion):
/// lookup that finds an object performs no argument-dependent lookup.
struct QuotedFn {
  std::string operator()(std::string_view text, std::size_t max_bytes = kQuoteMaxBytes) const;
};
inline constexpr QuotedFn quoted{};

}  // namespace aidrl
