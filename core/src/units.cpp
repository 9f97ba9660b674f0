#include <aidrl/core/units.hpp>

namespace aidrl {

std::string common_unit(const std::vector<std::string> &units) {
  if (units.empty()) return std::string();
  for (const std::string &u : units)
    if (u != units.front()) return "mixed";
  return units.front();
}

std::string unit_suffix(const std::string &unit) {
  if (unit.empty()) return std::string();
  if (unit == "mixed") return " (mixed units)";
  return " " + unit;
}

}  // namespace aidrl
