/**
 * @file rig_dialect.hpp
 * Dialects: what each driver operation looks like on the wire. A dialect is
 * a framing (rig_protocol.hpp) plus, per operation, a request template and
 * a reply template, so a rig with its own firmware is driven by editing
 * templates in the manifest instead of the driver (docs/rig-protocol.md,
 * "Adapting the driver to another firmware").
 *
 * Request templates are text with placeholders: {u} (pump voltage, V, four
 * decimals), {u_mv} (pump voltage in integer mV), {ms} (watchdog timeout in
 * integer ms). Reply templates are space-separated tokens; a token is a
 * literal that must match, or one placeholder with an optional literal
 * prefix and suffix ("h1={v1}"): {v1} {v2} (sensor readings), {status}
 * (hex status word), {u} (applied pump voltage, V), {u_mv}, {ms}, {id}
 * {fw} {channels} (identity), {*} (any one token, ignored). ';' separates
 * the exchanges of an operation that takes several request/reply pairs
 * ("a;b" with "{v1};{v2}"). "-" as a whole request template means the rig
 * has no such command; "-" as a reply means no reply is expected.
 */
#ifndef AIDRL_SERIAL_RIG_RIG_DIALECT_HPP
#define AIDRL_SERIAL_RIG_RIG_DIALECT_HPP

#include "rig_protocol.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace aidrl::serial_rig {

/** The driver's operations on a rig. */
enum class Op : std::size_t {
  identify,      ///< ID: who is there (product, firmware, channels)
  set_pump,      ///< SET: pump voltage
  read_sensors,  ///< GET: sensor readings and status word
  stop,          ///< STOP: pump off
  watchdog,      ///< WDT: rig-side watchdog timeout
};

/** Number of operations. */
constexpr std::size_t kOpCount = 5;

/** The operation's command word in the aidrl dialect ("SET"), for messages. */
const char *op_word(Op op) noexcept;

/** The manifest key of an operation's request ("cmd_set") or reply
 *  ("reply_set") template. */
std::string template_key(Op op, bool reply);

/** One token of a reply template. */
struct PatternToken {
  /** Literal text before the placeholder, or the whole literal token. */
  std::string prefix;
  /** Placeholder name ("v1", "*"); empty for a literal token. */
  std::string name;
  /** Literal text after the placeholder. */
  std::string suffix;
};

/** One request line and the reply it expects. */
struct Exchange {
  /** Request template ("SET {u}"). */
  std::string request;
  /** False if the rig sends nothing back. */
  bool expects_reply = true;
  /** Reply template, as tokens. */
  std::vector<PatternToken> reply;
};

/** How one operation is carried out. */
struct CommandFormat {
  /** False if the rig has no such command. */
  bool supported = true;
  /** The exchanges, in order (usually one). */
  std::vector<Exchange> exchanges;
};

/** A complete wire format. */
struct Dialect {
  /** "aidrl", "plain", or the base name when templates were overridden. */
  std::string name;
  /** Line framing. */
  Framing framing = Framing::sequenced;
  /** Format of each operation, indexed by Op. */
  std::array<CommandFormat, kOpCount> commands;
  /** The format of op. */
  const CommandFormat &operator[](Op op) const { return commands[static_cast<std::size_t>(op)]; }
};

/** Template text from a manifest: "" keeps the dialect's own. */
struct TemplateText {
  /** Request template, "" for the dialect's, "-" for none. */
  std::string request;
  /** Reply template, "" for the dialect's, "-" for none. */
  std::string reply;
};

/** The built-in dialect name ("aidrl" or "plain") with the given template
 *  overrides (indexed by Op). Throws std::invalid_argument naming the
 *  manifest key of a template that does not parse or is not allowed. */
Dialect make_dialect(std::string_view name, const std::array<TemplateText, kOpCount> &overrides = {});

/** Values a request template may refer to. */
struct RequestValues {
  /** Pump voltage (V) for {u} and {u_mv}. */
  double u = 0.0;
  /** Watchdog timeout (ms) for {ms}. */
  std::int64_t ms = 0;
};

/** The request text for tmpl with its placeholders filled in. */
std::string fill_request(std::string_view tmpl, const RequestValues &values);

/** Values captured from replies; a field is set only if the template has
 *  its placeholder. */
struct ReplyFields {
  std::optional<double> v1;              ///< sensor 1 reading
  std::optional<double> v2;              ///< sensor 2 reading
  std::optional<std::uint32_t> status;   ///< status word (status_bit)
  std::optional<double> u;               ///< applied pump voltage (V)
  std::optional<std::int64_t> ms;        ///< watchdog timeout (ms)
  std::optional<std::string> id;         ///< product identity
  std::optional<std::string> fw;         ///< firmware version
  std::optional<std::int64_t> channels;  ///< number of sensor channels
};

/** Matches reply tokens against a template, adding what it captures to
 *  out (only on a complete match). On mismatch returns false and says why
 *  in *why (may be NULL; the text quotes the tokens raw). Total on
 *  arbitrary tokens: throws nothing but std::bad_alloc. */
bool match_reply(const std::vector<PatternToken> &pattern, const std::vector<std::string> &tokens,
                 ReplyFields &out, std::string *why);

}  // namespace aidrl::serial_rig

#endif  // AIDRL_SERIAL_RIG_RIG_DIALECT_HPP
