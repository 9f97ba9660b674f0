#include <aidrl/core/errors.hpp>
#include <aidrl/core/params.hpp>
#include <aidrl/core/quote.hpp>
#include <aidrl/sdk/format.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace aidrl {

const char *status_name(aidrl_status status) noexcept {
  switch (status) {
    case AIDRL_OK: return "AIDRL_OK";
    case AIDRL_INCOMPLETE: return "AIDRL_INCOMPLETE (output truncated)";
    case AIDRL_E_DISCARD: return "AIDRL_E_DISCARD (rejected, unchanged)";
    case AIDRL_E_INVALID_ARG: return "AIDRL_E_INVALID_ARG (invalid argument)";
    case AIDRL_E_BAD_STATE: return "AIDRL_E_BAD_STATE (call not allowed now)";
    case AIDRL_E_UNSUPPORTED: return "AIDRL_E_UNSUPPORTED (not implemented by the plugin)";
    case AIDRL_E_VERSION: return "AIDRL_E_VERSION (version mismatch)";
    case AIDRL_E_IO: return "AIDRL_E_IO (input/output failed)";
    case AIDRL_E_TIMEOUT: return "AIDRL_E_TIMEOUT (device did not answer)";
    case AIDRL_E_NOMEM: return "AIDRL_E_NOMEM (out of memory)";
    case AIDRL_E_FORMAT: return "AIDRL_E_FORMAT (malformed data)";
    case AIDRL_E_INTERNAL: return "AIDRL_E_INTERNAL (internal error)";
    case AIDRL_E_FATAL: return "AIDRL_E_FATAL (instance unusable)";
    default: return status < 0 ? "unknown error status" : "unknown information status";
  }
}

const aidrl_param_info *Schema::find(const std::string &name) const {
  for (const aidrl_param_info *p : params)
    if (name == p->name) return p;
  return nullptr;
}

static std::vector<double> parse_list_text(const char *text) {
  std::vector<double> out;
  if (text == nullptr) return out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ','))
    if (item.find_first_not_of(" \t") != std::string::npos) out.push_back(std::stod(item));
  return out;
}

ParamSet ParamSet::defaults(const Schema &schema) {
  ParamSet set;
  for (const aidrl_param_info *p : schema.params) {
    if (p->flags & AIDRL_PARAM_FLAG_OPTIONAL) continue;
    ParamValue v;
    v.type = p->type;
    switch (p->type) {
      case AIDRL_PARAM_STRING: v.text = p->default_text ? p->default_text : ""; break;
      case AIDRL_PARAM_REAL_LIST:
      case AIDRL_PARAM_INT_LIST: v.list = parse_list_text(p->default_text); break;
      default: v.number = p->default_value; break;
    }
    set.values_[p->name] = std::move(v);
  }
  return set;
}

const ParamValue &ParamSet::at(const std::string &name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw std::out_of_range("parameter " + quoted(name) + " has no value");
  return it->second;
}

std::optional<double> ParamSet::optional_real(const std::string &name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second.number;
}

static std::string format_number(double x, bool integral) {
  if (integral) return std::to_string(static_cast<long long>(x));
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (std::isnan(x)) return "nan";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  // Shortest text that reads back to the same double.
  for (int prec = 1; prec <= 17; ++prec) {
    char trial[64];
    std::snprintf(trial, sizeof trial, "%.*g", prec, x);
    if (std::strtod(trial, nullptr) == x) {
      std::snprintf(buf, sizeof buf, "%s", trial);
      break;
    }
  }
  std::string s(buf);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

std::string display_number(double v, bool integral) {
  // Below 2^63 every whole double converts to long long exactly.
  if (integral && std::fabs(v) < 9223372036854775808.0) return std::to_string(static_cast<long long>(v));
  std::string s = sdk::format_number(v);  // shortest round trip; "inf", "-inf", "nan"
  const std::size_t e = s.find('e');
  if (e != std::string::npos) {
    // "1e+07" -> "1e7", "1e-06" -> "1e-6": the exponent as a person types it.
    std::size_t digits = e + 1;
    if (s[digits] == '+')
      s.erase(digits, 1);
    else if (s[digits] == '-')
      ++digits;
    while (digits + 1 < s.size() && s[digits] == '0') s.erase(digits, 1);
  } else if (!integral && s.find_first_not_of("-0123456789") == std::string::npos) {
    s += ".0";
  }
  return s;
}

std::string format_value(const ParamValue &value) {
  switch (value.type) {
    case AIDRL_PARAM_BOOL: return value.number != 0.0 ? "true" : "false";
    case AIDRL_PARAM_INT: return format_number(value.number, true);
    case AIDRL_PARAM_STRING: {
      std::string out = "\"";
      for (char c : value.text) {
        const auto b = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
          out += '\\';
          out += c;
        } else if (c == '\n') {
          out += "\\n";
        } else if (b < 0x20 || b == 0x7F) {
          char esc[8];
          std::snprintf(esc, sizeof esc, "\\u%04X", b);
          out += esc;
        } else {
          out += c;
        }
      }
      return out + "\"";
    }
    case AIDRL_PARAM_REAL_LIST:
    case AIDRL_PARAM_INT_LIST: {
      std::string out = "[";
      for (std::size_t i = 0; i < value.list.size(); ++i) {
        if (i) out += ", ";
        out += format_number(value.list[i], value.type == AIDRL_PARAM_INT_LIST);
      }
      return out + "]";
    }
    default: return format_number(value.number, false);
  }
}

const char *param_type_name(int32_t type) {
  switch (type) {
    case AIDRL_PARAM_REAL: return "real";
    case AIDRL_PARAM_INT: return "integer";
    case AIDRL_PARAM_BOOL: return "boolean";
    case AIDRL_PARAM_STRING: return "string";
    case AIDRL_PARAM_REAL_LIST: return "list of reals";
    case AIDRL_PARAM_INT_LIST: return "list of integers";
    default: return "unknown type";
  }
}

std::size_t edit_distance(const std::string &a, const std::string &b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string closest_match(const std::string &word, const std::vector<std::string> &candidates) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const std::string &c : candidates) {
    std::size_t d = edit_distance(word, c);
    // A prefix or suffix match counts as close too ("lr" -> "learning_rate" does not, "kpp" -> "kp" does).
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  return best_d <= limit ? best : std::string();
}

}  // namespace aidrl
