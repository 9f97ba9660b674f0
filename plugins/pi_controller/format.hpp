/**
 * @file format.hpp
 * Numbers in messages: enough digits to tell the values apart, and the same
 * text on every run so that logs can be compared.
 */
#ifndef AIDRL_PI_CONTROLLER_FORMAT_HPP
#define AIDRL_PI_CONTROLLER_FORMAT_HPP

#include <cstdio>
#include <string>

namespace aidrl::pi_controller {

/** v with `digits` significant digits ("%.*g"). */
inline std::string number(double v, int digits = 10) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace aidrl::pi_controller

#endif  // AIDRL_PI_CONTROLLER_FORMAT_HPP
