/**
 * @file physical_range.cpp
 * Range test and compact number text for fault messages.
 */
#include "physical_range.hpp"

#include <charconv>
#include <cmath>

namespace aidrl::serial_rig {

bool PhysicalRange::admits(double v) const noexcept {
  // Written so that NaN fails both comparisons and is refused.
  return std::isfinite(v) && v >= lowest() && v <= highest();
}

std::string short_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
  return std::string(buf, r.ptr);
}

}  // namespace aidrl::serial_rig
