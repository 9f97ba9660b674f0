/// @file params.hpp
/// Parameter values resolved against a schema: what the host hands to a
/// plugin (through aidrl_host) and what the core reads for its own sections.
#pragma once

#include <aidrl/plugin.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace aidrl {

/// One resolved value. Its meaning follows the schema entry's type.
struct ParamValue {
  int32_t type = AIDRL_PARAM_REAL;  ///< AIDRL_PARAM_* of the schema entry
  double number = 0.0;              ///< REAL, INT, BOOL
  std::string text;                 ///< STRING
  std::vector<double> list;         ///< REAL_LIST, INT_LIST
  int line = 0;                     ///< manifest line it came from, 0 = default
};

/// A schema: the parameter list of a plugin or of a core section.
struct Schema {
  std::string owner;  ///< for messages: "plugin double_tank", "[task]"
  std::vector<const aidrl_param_info *> params;

  /// The entry called name, or nullptr.
  const aidrl_param_info *find(const std::string &name) const;
};

/// Values resolved against a schema: every non-optional parameter present.
class ParamSet {
 public:
  /// All parameters at their defaults.
  static ParamSet defaults(const Schema &schema);

  /// The value of name; throws std::out_of_range if absent.
  const ParamValue &at(const std::string &name) const;
  /// Whether name has a value (optional parameters may not).
  bool has(const std::string &name) const { return values_.count(name) != 0; }
  /// Sets (or replaces) a value.
  void set(const std::string &name, ParamValue value) { values_[name] = std::move(value); }

  /// Convenience readers for core sections.
  double real(const std::string &name) const { return at(name).number; }
  long long integer(const std::string &name) const { return static_cast<long long>(at(name).number); }
  bool boolean(const std::string &name) const { return at(name).number != 0.0; }
  const std::string &text(const std::string &name) const { return at(name).text; }
  const std::vector<double> &list(const std::string &name) const { return at(name).list; }
  std::optional<double> optional_real(const std::string &name) const;

  /// Every value, by name.
  const std::map<std::string, ParamValue> &values() const { return values_; }

 private:
  std::map<std::string, ParamValue> values_;
};

/// The manifest text of a value ("0.0019", "\"tanh\"", "[128, 128, 128]").
std::string format_value(const ParamValue &value);

/// A number as people write it, for messages and listings: the shortest
/// text that reads back to the same double, with a plain exponent ("150.0",
/// "1e-6", "1e7", "0.0003", "inf"; reals keep a ".0" so they read as reals,
/// integral ones print as integers: "-5"). Unlike format_value's %g text,
/// whose exponent forms ("1.5e+02") are kept where they are recorded.
std::string display_number(double v, bool integral);

/// Type name for people ("real", "integer", "list of integers").
const char *param_type_name(int32_t type);

/// The edit distance between two short strings (for "did you mean").
std::size_t edit_distance(const std::string &a, const std::string &b);

/// The closest of candidates to word, or "" if none is close.
std::string closest_match(const std::string &word, const std::vector<std::string> &candidates);

}  // namespace aidrl
