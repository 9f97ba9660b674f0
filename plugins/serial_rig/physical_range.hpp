/**
 * @file physical_range.hpp
 * What the rig can physically report: a level between an empty tank and its
 * rim, a pump voltage within the pump's range. A reading outside that is a
 * fault (a broken sensor, a wrong calibration, firmware sending nonsense or
 * a damaged line that happens to pass its CRC-8), never a sample: a
 * controller fed `x2 = 1e300 cm` would drive the pump to its limit.
 */
#ifndef AIDRL_SERIAL_RIG_PHYSICAL_RANGE_HPP
#define AIDRL_SERIAL_RIG_PHYSICAL_RANGE_HPP

namespace aidrl::serial_rig {

/** A closed interval [min, max] widened by a tolerance on both sides, for
 *  the noise and calibration error of a value that may sit at its end (a
 *  full tank reads a little above its rim half of the time). */
struct PhysicalRange {
  /** Lowest physically possible value (an empty tank: 0 cm). */
  double min = 0.0;
  /** Highest physically possible value (the tank's rim). */
  double max = 10.0;
  /** Margin accepted beyond either end (>= 0). */
  double tolerance = 1.0;

  /** Lowest accepted value, min - tolerance. */
  double lowest() const noexcept { return min - tolerance; }
  /** Highest accepted value, max + tolerance. */
  double highest() const noexcept { return max + tolerance; }
  /** True if v is finite and within [lowest(), highest()]. NaN is not. */
  bool admits(double v) const noexcept;
};

}  // namespace aidrl::serial_rig

#endif  // AIDRL_SERIAL_RIG_PHYSICAL_RANGE_HPP
