/**
 * @file value_checks.hpp
 * Checks of a model's parameter values that the schema cannot express (a
 * finite, positive or fractional value, relations between parameters).
 * They throw std::invalid_argument, so a model stays free of the ABI (the
 * rig emulator links one too); a plant maps that exception to
 * AIDRL_E_INVALID_ARG with model_or_invalid_arg(). Messages name the
 * manifest key, not the plugin: the host prefixes them with where they
 * came from.
 */
#ifndef AIDRL_SDK_VALUE_CHECKS_HPP
#define AIDRL_SDK_VALUE_CHECKS_HPP

#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/format.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace aidrl::sdk {

/** Throws std::invalid_argument(message). */
[[noreturn]] inline void reject(const std::string &message) { throw std::invalid_argument(message); }

/** Refuses a value that is not finite: "<name> must be finite, got inf <unit>". */
inline void require_finite(const std::string &name, double v, const char *unit) {
  if (!std::isfinite(v)) reject(name + " must be finite, got " + format_number(v) + " " + unit);
}

/** Refuses a value below lo (or not finite). */
inline void require_at_least(const std::string &name, double v, double lo, const char *unit) {
  require_finite(name, v, unit);
  if (v < lo) reject(name + " must be >= " + format_number(lo) + " " + unit + ", got " + format_number(v));
}

/** Refuses a value that is not > 0 (or not finite). */
inline void require_positive(const std::string &name, double v, const char *unit) {
  require_finite(name, v, unit);
  if (!(v > 0.0)) reject(name + " must be > 0 " + unit + ", got " + format_number(v));
}

/** Refuses a value outside [0, 1] (or not finite). */
inline void require_fraction(const std::string &name, double v) {
  require_finite(name, v, "");
  if (v < 0.0 || v > 1.0) reject(name + " must be in [0, 1], got " + format_number(v));
}

/** make(), with the std::invalid_argument of a model's checks turned into
 *  an Error of AIDRL_E_INVALID_ARG (the SDK maps other exceptions to
 *  AIDRL_E_INTERNAL). */
template <class Make>
auto model_or_invalid_arg(Make &&make) -> decltype(make()) {
  try {
    return std::forward<Make>(make)();
  } catch (const std::invalid_argument &e) {
    throw Error(AIDRL_E_INVALID_ARG, e.what());
  }
}

}  // namespace aidrl::sdk

#endif  // AIDRL_SDK_VALUE_CHECKS_HPP
