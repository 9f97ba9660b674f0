/**
 * @file variable_selection.cpp
 * Resolving the manifest's variable lists against the model description.
 */
#include "variable_selection.hpp"

#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/format.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>

using aidrl::sdk::Error;

namespace aidrl::fmu {
namespace {

std::string trimmed(const std::string &s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

std::size_t edit_distance(const std::string &a, const std::string &b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/** "'a', 'b' and 'c'" of up to max names ("..." beyond). */
std::string quoted_list(const std::vector<std::string> &names, std::size_t max = 8) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < max; ++i)
    out += (i == 0 ? "" : (i + 1 == names.size() ? " and " : ", ")) + ("'" + names[i] + "'");
  if (names.size() > max) out += ", ...";
  return names.empty() ? "none" : out;
}

using Fits = std::function<bool(const Variable &)>;

std::vector<std::string> names_that_fit(const ModelDescription &md, const Fits &fits) {
  std::vector<std::string> names;
  for (const Variable &v : md.variables)
    if (fits(v)) names.push_back(v.name);
  return names;
}

bool settable_before_init(const Variable &v) {
  if (v.initial == "exact" || v.initial == "approx") return true;
  if (!v.initial.empty()) return false;
  // No initial attribute: parameters and inputs default to "exact"; a start
  // value without initial is read as exact too (some exporters omit it).
  return v.causality == "parameter" || v.causality == "input" || v.start.has_value();
}

/** The role of each list: its key, what fits, and what the message says. */
struct Role {
  const char *key;
  const char *wanted;  ///< "causality=\"input\"", for messages
  Fits fits;
};

const Variable &resolve(const ModelDescription &md, const std::string &name, const Role &role) {
  const Variable *v = md.find(name);
  if (v == nullptr) {
    std::vector<std::string> all;
    for (const Variable &x : md.variables) all.push_back(x.name);
    const std::string hint = did_you_mean(name, all);
    throw Error(AIDRL_E_INVALID_ARG, std::string(role.key) + ": the FMU '" + md.model_name +
                                         "' has no variable '" + name + "'" +
                                         (hint.empty() ? "; variables that fit " + std::string(role.key) +
                                                             ": " + quoted_list(names_that_fit(md, role.fits))
                                                       : hint));
  }
  if (!v->is_real())
    throw Error(AIDRL_E_INVALID_ARG, std::string(role.key) + ": '" + name + "' is of type " + v->type + " (" +
                                         md.file + ":" + std::to_string(v->line) +
                                         "); only Real (FMI 2) / Float64 (FMI 3) scalars are supported");
  if (!role.fits(*v))
    throw Error(AIDRL_E_INVALID_ARG,
                std::string(role.key) + ": '" + name + "' has causality=\"" + v->causality +
                    "\" variability=\"" + v->variability + "\"" +
                    (v->initial.empty() ? "" : " initial=\"" + v->initial + "\"") + " (" + md.file + ":" +
                    std::to_string(v->line) + "), but " + role.key + " need " + role.wanted +
                    "; variables that fit: " + quoted_list(names_that_fit(md, role.fits)));
  return *v;
}

std::vector<const Variable *> resolve_list(const ModelDescription &md, const std::string &text,
                                           const Role &role, bool required) {
  const std::vector<std::string> names = split_names(text, role.key);
  if (names.empty() && required)
    throw Error(AIDRL_E_INVALID_ARG,
                std::string("parameter '") + role.key + "' is empty: name the FMU's " + role.key +
                    " as a comma-separated list, e.g. " + role.key + " = \"" +
                    (names_that_fit(md, role.fits).empty() ? "x" : names_that_fit(md, role.fits)[0]) +
                    "\" (variables that fit: " + quoted_list(names_that_fit(md, role.fits)) + ")");
  std::vector<const Variable *> out;
  for (const std::string &n : names) {
    const Variable &v = resolve(md, n, role);
    if (std::find(out.begin(), out.end(), &v) != out.end())
      throw Error(AIDRL_E_INVALID_ARG, std::string(role.key) + ": '" + n + "' is named twice");
    out.push_back(&v);
  }
  return out;
}

const Role kInputs{"inputs", "causality=\"input\"",
                   [](const Variable &v) { return v.is_real() && v.causality == "input"; }};
const Role kOutputs{"outputs", "causality=\"output\" or \"local\"", [](const Variable &v) {
                      return v.is_real() && (v.causality == "output" || v.causality == "local");
                    }};
const Role kStates{
    "states", "a start value that can be set before initialisation (initial=\"exact\" or \"approx\")",
    [](const Variable &v) {
      return v.is_real() && v.causality != "input" && v.causality != "independent" && settable_before_init(v);
    }};
const Role kParameters{"parameters", "causality=\"parameter\" with variability \"fixed\" or \"tunable\"",
                       [](const Variable &v) {
                         return v.is_real() && v.causality == "parameter" &&
                                (v.variability == "fixed" || v.variability == "tunable");
                       }};

}  // namespace

std::vector<std::string> split_names(const std::string &list, const char *key) {
  std::vector<std::string> names;
  if (trimmed(list).empty()) return names;
  int depth = 0;
  std::string current;
  for (char c : list + ",") {
    if (c == '[' || c == '(') ++depth;
    if (c == ']' || c == ')') --depth;
    if (c != ',' || depth > 0) {
      current += c;
      continue;
    }
    const std::string name = trimmed(current);
    if (name.empty())
      throw Error(AIDRL_E_INVALID_ARG,
                  std::string(key) + " = \"" + list +
                      "\" has an empty name; write the names separated by single commas");
    names.push_back(name);
    current.clear();
  }
  return names;
}

std::vector<std::pair<std::string, double>> parse_assignments(const std::string &text) {
  std::vector<std::pair<std::string, double>> out;
  for (const std::string &item : split_names(text, "parameters")) {
    const auto eq = item.rfind('=');
    const std::string name = eq == std::string::npos ? "" : trimmed(item.substr(0, eq));
    const std::string value = eq == std::string::npos ? "" : trimmed(item.substr(eq + 1));
    char *end = nullptr;
    errno = 0;
    const double v = std::strtod(value.c_str(), &end);
    if (name.empty() || value.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
      throw Error(AIDRL_E_INVALID_ARG,
                  "parameters: '" + item +
                      "' is not of the form name = number, e.g. parameters = \"k = 0.12, c1 = "
                      "0.0019\"");
    out.emplace_back(name, v);
  }
  return out;
}

std::string did_you_mean(const std::string &name, const std::vector<std::string> &candidates) {
  std::size_t best = std::string::npos;
  for (const std::string &c : candidates) best = std::min(best, edit_distance(name, c));
  const std::size_t limit = std::max<std::size_t>(2, name.size() / 3);
  if (best == std::string::npos || best > limit) return "";
  std::vector<std::string> closest;
  for (const std::string &c : candidates)
    if (edit_distance(name, c) == best && closest.size() < 3) closest.push_back(c);
  std::string out = "; did you mean ";
  for (std::size_t i = 0; i < closest.size(); ++i)
    out += (i == 0 ? "" : (i + 1 == closest.size() ? " or " : ", ")) + ("'" + closest[i] + "'");
  return out + "?";
}

Selection select_variables(const ModelDescription &md, const SelectionText &text) {
  Selection s;
  s.inputs = resolve_list(md, text.inputs, kInputs, true);
  s.outputs = resolve_list(md, text.outputs, kOutputs, true);
  s.states = resolve_list(md, text.states, kStates, true);
  for (const auto &[name, value] : parse_assignments(text.parameters)) {
    const Variable &v = resolve(md, name, kParameters);
    if (std::find(s.states.begin(), s.states.end(), &v) != s.states.end())
      throw Error(AIDRL_E_INVALID_ARG, "parameters: '" + name + "' is also one of the states; name it once");
    for (const auto &p : s.parameters)
      if (p.first == &v) throw Error(AIDRL_E_INVALID_ARG, "parameters: '" + name + "' is set twice");
    if ((v.min && value < *v.min) || (v.max && value > *v.max))
      throw Error(AIDRL_E_INVALID_ARG, "parameters: " + name + " = " + sdk::format_number(value) +
                                           " is outside [" + (v.min ? sdk::format_number(*v.min) : "-inf") +
                                           ", " + (v.max ? sdk::format_number(*v.max) : "inf") +
                                           "] of modelDescription.xml");
    s.parameters.emplace_back(&v, value);
  }
  return s;
}

}  // namespace aidrl::fmu
