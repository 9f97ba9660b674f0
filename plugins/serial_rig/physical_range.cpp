/**
 * @file physical_range.cpp
 * Range test of a physical value.
 */
#include "physical_range.hpp"

#include <cmath>

namespace aidrl::serial_rig {

bool PhysicalRange::admits(double v) const noexcept {
  // Written so that NaN fails both comparisons and is refused.
  return std::isfinite(v) && v >= lowest() && v <= highest();
}

}  // namespace aidrl::serial_rig
