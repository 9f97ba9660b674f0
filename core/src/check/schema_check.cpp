// The schema row: every parameter a manifest can set is described so that
// the host can validate it and a person can read it.
#include "static_checks.hpp"

#include <cmath>
#include <set>
#include <sstream>

namespace aidrl::check {

namespace {

bool is_numeric(int32_t type) { return type == AIDRL_PARAM_REAL || type == AIDRL_PARAM_INT; }
bool is_list(int32_t type) { return type == AIDRL_PARAM_REAL_LIST || type == AIDRL_PARAM_INT_LIST; }
bool is_integral(double v) { return std::isfinite(v) && std::floor(v) == v; }

// The problems of a number (or a list element) v against p's range.
void check_value(const aidrl_param_info &p, double v, const std::string &what,
                 std::vector<std::string> &problems) {
  const bool integral = p.type == AIDRL_PARAM_INT || p.type == AIDRL_PARAM_INT_LIST;
  if (std::isnan(v) || v < p.min_value || v > p.max_value)
    problems.push_back(what + " " + number(v) + " is outside its range [" + number(p.min_value) + ", " +
                       number(p.max_value) + "]");
  else if (integral && !is_integral(v))
    problems.push_back(what + " " + number(v) + " is not an integer");
}

void check_list_default(const aidrl_param_info &p, std::vector<std::string> &problems) {
  std::istringstream in(p.default_text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char *end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (end == item.c_str() ||
        item.find_first_not_of(" \t", static_cast<std::size_t>(end - item.c_str())) != std::string::npos) {
      problems.push_back("default_text '" + std::string(p.default_text) +
                         "' is not a comma-separated list of numbers");
      return;
    }
    check_value(p, v, "default element", problems);
  }
}

void check_string_default(const aidrl_param_info &p, std::vector<std::string> &problems) {
  if (p.choices == nullptr) return;
  std::set<std::string> options;
  std::istringstream in(p.choices);
  for (std::string o; std::getline(in, o, '|');) {
    if (o.empty()) problems.push_back("choices '" + std::string(p.choices) + "' has an empty choice");
    options.insert(o);
  }
  if (p.default_text != nullptr && options.count(p.default_text) == 0)
    problems.push_back("default '" + std::string(p.default_text) + "' is not one of its choices " +
                       p.choices);
}

// The default, by type (an OPTIONAL parameter has none to check).
void check_default(const aidrl_param_info &p, std::vector<std::string> &problems) {
  if (p.flags & AIDRL_PARAM_FLAG_OPTIONAL) return;
  if (is_numeric(p.type)) check_value(p, p.default_value, "default", problems);
  if (p.type == AIDRL_PARAM_BOOL && p.default_value != 0.0 && p.default_value != 1.0)
    problems.push_back("a BOOL default must be 0 or 1, not " + number(p.default_value));
  const bool text_default = p.type == AIDRL_PARAM_STRING || is_list(p.type);
  if (text_default && p.default_text == nullptr) {
    problems.push_back(
        "default_text is NULL: give the default as text (or flag it AIDRL_PARAM_FLAG_OPTIONAL)");
    return;
  }
  if (is_list(p.type)) check_list_default(p, problems);
  if (p.type == AIDRL_PARAM_STRING) check_string_default(p, problems);
}

void check_description(const aidrl_param_info &p, std::vector<std::string> &problems) {
  if (p.unit == nullptr) problems.push_back("unit is NULL (use \"\" for a number without unit)");
  if (p.doc == nullptr || *p.doc == '\0')
    problems.push_back("doc is empty: say what it is and why one changes it");
  if (p.flags & ~(AIDRL_PARAM_FLAG_VARIES | AIDRL_PARAM_FLAG_OPTIONAL | AIDRL_PARAM_FLAG_PATH))
    problems.push_back("flags has unknown bits " + std::to_string(p.flags));
  if ((p.flags & AIDRL_PARAM_FLAG_VARIES) && p.type != AIDRL_PARAM_REAL)
    problems.push_back("AIDRL_PARAM_FLAG_VARIES is for REAL parameters only");
  if ((p.flags & AIDRL_PARAM_FLAG_PATH) && p.type != AIDRL_PARAM_STRING)
    problems.push_back("AIDRL_PARAM_FLAG_PATH is for STRING parameters only");
  if (AIDRL_STRUCT_HAS(&p, aidrl_param_info, reserved0) && p.reserved0 != 0)
    problems.push_back("reserved0 is " + std::to_string(p.reserved0) + ", must be 0");
}

// Every problem of parameter index i, each prefixed with its name.
std::vector<std::string> param_problems(const aidrl_param_info *p, uint32_t i, std::set<std::string> &names) {
  const std::string at = "parameter " + std::to_string(i);
  if (p == nullptr) return {at + " is NULL"};
  if (p->struct_size < AIDRL_PARAM_INFO_SIZE_V1_0)
    return {at + ": struct_size " + std::to_string(p->struct_size) + " is smaller than ABI 1.0's " +
            std::to_string(AIDRL_PARAM_INFO_SIZE_V1_0) + ": set it to sizeof(aidrl_param_info)"};
  if (p->name == nullptr) return {at + ": name is NULL"};
  std::vector<std::string> problems;
  if (!is_snake_case(p->name))
    problems.push_back("name is not snake case (lower case letters, digits, single '_')");
  if (!names.insert(p->name).second) problems.push_back("name is used twice");
  if (p->type < AIDRL_PARAM_REAL || p->type > AIDRL_PARAM_INT_LIST) {
    problems.push_back("type " + std::to_string(p->type) + " is none of AIDRL_PARAM_*");
  } else {
    const bool ranged = is_numeric(p->type) || is_list(p->type);
    if (ranged && (std::isnan(p->min_value) || std::isnan(p->max_value) || p->min_value > p->max_value))
      problems.push_back("range [" + number(p->min_value) + ", " + number(p->max_value) + "] is empty");
    else
      check_default(*p, problems);
  }
  check_description(*p, problems);
  for (std::string &problem : problems) problem = at + " '" + p->name + "': " + problem;
  return problems;
}

}  // namespace

Row check_schema(const Subject &subject, Probe &probe) {
  const aidrl_plugin_descriptor *d = nullptr;
  try {
    d = raw_descriptor(subject.path, probe);
  } catch (const Finding &) {
    throw NotApplicable("the descriptor cannot be read (see the descriptor row)");
  }
  if (d->n_params > 0 && d->params == nullptr) throw NotApplicable("params is NULL (see the descriptor row)");
  std::vector<std::string> problems;
  std::set<std::string> names;
  for (uint32_t i = 0; i < d->n_params; ++i)
    for (std::string &problem : param_problems(d->params[i], i, names))
      problems.push_back(std::move(problem));
  if (problems.empty())
    return {"schema", Result::pass,
            counted(d->n_params, "parameter") + ": names, types, ranges, defaults, choices, units and docs"};
  std::string detail;
  for (const std::string &p : problems) detail += (detail.empty() ? "" : "; ") + p;
  return {"schema", Result::fail, detail};
}

}  // namespace aidrl::check
