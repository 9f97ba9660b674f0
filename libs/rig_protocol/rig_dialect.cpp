/**
 * @file rig_dialect.cpp
 * The built-in dialects, template parsing and validation, request filling
 * and reply matching.
 */
#include "rig_dialect.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

namespace aidrl::serial_rig {
namespace {

struct BuiltinTemplates {
  const char *request;
  const char *reply;
};

// Index order is that of Op. The plain dialect keeps the aidrl commands but
// has no seq/CRC, so its replies are whole lines and start with "OK".
constexpr BuiltinTemplates kAidrl[kOpCount] = {
    {"ID", "{id} {fw} {channels}"}, {"SET {u}", "{u}"}, {"GET", "{v1} {v2} {status}"}, {"STOP", ""},
    {"WDT {ms}", "{ms}"},
};
constexpr BuiltinTemplates kPlain[kOpCount] = {
    {"ID", "OK {id} {fw} {channels}"}, {"SET {u}", "OK {u}"},
    {"GET", "OK {v1} {v2} {status}"},  {"STOP", "OK"},
    {"WDT {ms}", "OK {ms}"},
};

const char *const kOpKeys[kOpCount] = {"id", "set", "get", "stop", "wdt"};
const char *const kOpWords[kOpCount] = {"ID", "SET", "GET", "STOP", "WDT"};

std::set<std::string> request_names(Op op) {
  switch (op) {
    case Op::set_pump: return {"u", "u_mv"};
    case Op::watchdog: return {"ms"};
    default: return {};
  }
}

std::set<std::string> reply_names(Op op) {
  switch (op) {
    case Op::identify: return {"id", "fw", "channels", "*"};
    case Op::set_pump: return {"u", "u_mv", "*"};
    case Op::read_sensors: return {"v1", "v2", "status", "*"};
    case Op::watchdog: return {"ms", "*"};
    default: return {"*"};
  }
}

std::string list_names(const std::set<std::string> &names) {
  if (names.empty() || (names.size() == 1 && *names.begin() == "*")) return "none";
  std::string out;
  for (const std::string &n : names) out += (out.empty() ? "{" : ", {") + n + "}";
  return out;
}

[[noreturn]] void reject(const std::string &key, const std::string &text, const std::string &why) {
  throw std::invalid_argument("parameter '" + key + "' = \"" + text + "\": " + why);
}

std::vector<std::string> split_parts(const std::string &text) {
  std::vector<std::string> parts;
  std::string current;
  for (const char ch : text) {
    if (ch == ';') {
      parts.push_back(current);
      current.clear();
    } else {
      current += ch;
    }
  }
  parts.push_back(current);
  return parts;
}

std::string trim(const std::string &s) {
  const std::size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  const std::size_t b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

/** Checks a request template's placeholders; returns the names used. */
std::set<std::string> check_request(Op op, const std::string &key, const std::string &part) {
  const std::set<std::string> allowed = request_names(op);
  std::set<std::string> used;
  std::size_t i = 0;
  while (i < part.size()) {
    const std::size_t open = part.find_first_of("{}", i);
    if (open == std::string::npos) break;
    if (part[open] == '}') reject(key, part, "'}' without '{'");
    const std::size_t close = part.find_first_of("{}", open + 1);
    if (close == std::string::npos || part[close] == '{') reject(key, part, "'{' without '}'");
    const std::string name = part.substr(open + 1, close - open - 1);
    if (allowed.count(name) == 0)
      reject(key, part, "unknown placeholder {" + name + "}; this command may use " + list_names(allowed));
    used.insert(name);
    i = close + 1;
  }
  return used;
}

std::vector<PatternToken> parse_pattern(Op op, const std::string &key, const std::string &part) {
  const std::set<std::string> allowed = reply_names(op);
  std::vector<PatternToken> out;
  for (const std::string &token : split_tokens(part)) {
    PatternToken t;
    const std::size_t open = token.find('{');
    if (open == std::string::npos) {
      if (token.find('}') != std::string::npos) reject(key, part, "'}' without '{' in '" + token + "'");
      t.prefix = token;
      out.push_back(std::move(t));
      continue;
    }
    const std::size_t close = token.find('}', open);
    if (close == std::string::npos) reject(key, part, "'{' without '}' in '" + token + "'");
    t.prefix = token.substr(0, open);
    t.name = token.substr(open + 1, close - open - 1);
    t.suffix = token.substr(close + 1);
    if (t.prefix.find('}') != std::string::npos || t.suffix.find_first_of("{}") != std::string::npos)
      reject(key, part, "a token holds at most one placeholder: '" + token + "'");
    if (allowed.count(t.name) == 0)
      reject(key, part, "unknown placeholder {" + t.name + "}; this reply may use " + list_names(allowed));
    out.push_back(std::move(t));
  }
  return out;
}

CommandFormat build_command(Op op, const std::string &request, const std::string &reply) {
  const std::string req_key = template_key(op, false);
  const std::string rep_key = template_key(op, true);
  CommandFormat f;
  if (trim(request) == "-") {
    f.supported = false;
    return f;
  }
  const std::vector<std::string> req_parts = split_parts(request);
  const std::vector<std::string> rep_parts = split_parts(reply);
  if (req_parts.size() != rep_parts.size())
    throw std::invalid_argument("'" + req_key + "' = \"" + request + "\" has " +
                                std::to_string(req_parts.size()) + " exchange(s) but '" + rep_key + "' = \"" +
                                reply + "\" has " + std::to_string(rep_parts.size()) +
                                " (separate exchanges with ';' in both)");
  std::set<std::string> sent;
  std::multiset<std::string> captured;
  for (std::size_t i = 0; i < req_parts.size(); ++i) {
    Exchange ex;
    ex.request = trim(req_parts[i]);
    if (ex.request.empty()) reject(req_key, request, "an exchange has an empty request");
    for (const std::string &n : check_request(op, req_key, ex.request)) sent.insert(n);
    const std::string rep = trim(rep_parts[i]);
    if (rep == "-") {
      ex.expects_reply = false;
    } else {
      ex.reply = parse_pattern(op, rep_key, rep);
      for (const PatternToken &t : ex.reply)
        if (!t.name.empty() && t.name != "*") captured.insert(t.name);
    }
    f.exchanges.push_back(std::move(ex));
  }
  for (const std::string &n : captured)
    if (captured.count(n) > 1) reject(rep_key, reply, "{" + n + "} is captured more than once");
  if (op == Op::set_pump && sent.empty()) reject(req_key, request, "must send the voltage as {u} or {u_mv}");
  if (op == Op::watchdog && sent.empty()) reject(req_key, request, "must send the timeout as {ms}");
  if (op == Op::read_sensors && (captured.count("v1") == 0 || captured.count("v2") == 0))
    reject(rep_key, reply, "must capture both sensor readings, {v1} and {v2}");
  return f;
}

}  // namespace

const char *op_word(Op op) noexcept { return kOpWords[static_cast<std::size_t>(op)]; }

std::string template_key(Op op, bool reply) {
  return std::string(reply ? "reply_" : "cmd_") + kOpKeys[static_cast<std::size_t>(op)];
}

Dialect make_dialect(std::string_view name, const std::array<TemplateText, kOpCount> &overrides) {
  const BuiltinTemplates *base = nullptr;
  Dialect d;
  if (name == "aidrl") {
    base = kAidrl;
    d.framing = Framing::sequenced;
  } else if (name == "plain") {
    base = kPlain;
    d.framing = Framing::plain;
  } else {
    throw std::invalid_argument("parameter 'dialect' = \"" + std::string(name) +
                                "\" is not a known dialect (aidrl, plain)");
  }
  d.name = std::string(name);
  for (std::size_t i = 0; i < kOpCount; ++i) {
    const Op op = static_cast<Op>(i);
    const std::string request = overrides[i].request.empty() ? base[i].request : overrides[i].request;
    const std::string reply = overrides[i].reply.empty() ? base[i].reply : overrides[i].reply;
    d.commands[i] = build_command(op, request, reply);
  }
  if (!d[Op::set_pump].supported) reject("cmd_set", "-", "the driver cannot work without a pump command");
  if (!d[Op::read_sensors].supported) reject("cmd_get", "-", "the driver cannot work without a sensor read");
  return d;
}

std::string fill_request(std::string_view tmpl, const RequestValues &values) {
  std::string out;
  std::size_t i = 0;
  while (i < tmpl.size()) {
    const std::size_t open = tmpl.find('{', i);
    if (open == std::string_view::npos) {
      out.append(tmpl.substr(i));
      break;
    }
    out.append(tmpl.substr(i, open - i));
    const std::size_t close = tmpl.find('}', open);
    if (close == std::string_view::npos) {  // validated templates never get here
      out.append(tmpl.substr(open));
      break;
    }
    const std::string_view name = tmpl.substr(open + 1, close - open - 1);
    if (name == "u") {
      out += format_fixed(values.u, 4);
    } else if (name == "u_mv") {
      out += std::to_string(static_cast<long long>(std::llround(values.u * 1000.0)));
    } else if (name == "ms") {
      out += std::to_string(values.ms);
    }
    i = close + 1;
  }
  return out;
}

bool match_reply(const std::vector<PatternToken> &pattern, const std::vector<std::string> &tokens,
                 ReplyFields &out, std::string *why) {
  auto fail = [&](const std::string &text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (tokens.size() != pattern.size())
    return fail("expected " + std::to_string(pattern.size()) + " token(s), got " +
                std::to_string(tokens.size()));
  ReplyFields got = out;  // commit only a complete match
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    const PatternToken &p = pattern[i];
    const std::string &t = tokens[i];
    if (p.name.empty()) {
      if (t != p.prefix)
        return fail("token " + std::to_string(i + 1) + " is '" + t + "', expected '" + p.prefix + "'");
      continue;
    }
    if (t.size() < p.prefix.size() + p.suffix.size() || t.compare(0, p.prefix.size(), p.prefix) != 0 ||
        t.compare(t.size() - p.suffix.size(), p.suffix.size(), p.suffix) != 0)
      return fail("token " + std::to_string(i + 1) + " '" + t + "' does not fit '" + p.prefix + "{" + p.name +
                  "}" + p.suffix + "'");
    const std::string v = t.substr(p.prefix.size(), t.size() - p.prefix.size() - p.suffix.size());
    const std::string bad = "token " + std::to_string(i + 1) + " '" + t + "' is not ";
    if (p.name == "*") continue;
    if (p.name == "v1" || p.name == "v2" || p.name == "u") {
      double x = 0.0;
      if (!parse_real(v, x)) return fail(bad + "a number for {" + p.name + "}");
      (p.name == "v1" ? got.v1 : p.name == "v2" ? got.v2 : got.u) = x;
    } else if (p.name == "u_mv" || p.name == "ms" || p.name == "channels") {
      std::int64_t n = 0;
      if (!parse_integer(v, n)) return fail(bad + "an integer for {" + p.name + "}");
      if (p.name == "u_mv")
        got.u = static_cast<double>(n) / 1000.0;
      else if (p.name == "ms")
        got.ms = n;
      else
        got.channels = n;
    } else if (p.name == "status") {
      std::uint32_t s = 0;
      if (!parse_hex(v, s)) return fail(bad + "a hex status word");
      got.status = s;
    } else if (p.name == "id" || p.name == "fw") {
      if (v.empty()) return fail(bad + "a name for {" + p.name + "}");
      (p.name == "id" ? got.id : got.fw) = v;
    }
  }
  out = std::move(got);
  return true;
}

}  // namespace aidrl::serial_rig
