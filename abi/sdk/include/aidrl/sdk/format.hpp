/**
 * @file format.hpp
 * The one number formatter for error text: the shortest decimal that reads
 * back to the same double, so a message shows exactly the value that was
 * refused (0.1 stays "0.1", 1/3 shows all 16 digits it needs).
 */
#ifndef AIDRL_SDK_FORMAT_HPP
#define AIDRL_SDK_FORMAT_HPP

#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

namespace aidrl::sdk {

/** The shortest text that std::strtod reads back to v ("0.1", "1e-300",
 *  "-2.5"); "inf", "-inf" and "nan" (any NaN, whatever its sign) for the
 *  non-finite values. */
inline std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];  // the longest shortest form, "-2.2250738585072014e-308", has 24
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
  if (r.ec != std::errc()) return "?";  // unreachable: the buffer is large enough
  return std::string(buf, r.ptr);
}

}  // namespace aidrl::sdk

#endif  // AIDRL_SDK_FORMAT_HPP
