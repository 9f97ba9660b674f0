/// @file export_name.cpp
/// The one rule for export names, shared by the three writers and the CLI.
#include <aidrl/core/controller_export.hpp>

namespace aidrl {

std::string export_name_problem(const std::string &name) {
  if (name.empty()) return "is empty";
  if (name.size() > 40) return "is longer than 40 characters";
  if (name[0] < 'a' || name[0] > 'z') return "must start with a lower-case letter";
  for (char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'))
      return std::string("holds '") + c + "'; use lower-case letters, digits and '_'";
  return "";
}

}  // namespace aidrl
