// format_number: the shortest text that reads back to the same double.
#include <aidrl/sdk/format.hpp>

#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

using aidrl::sdk::format_number;

TEST_CASE("format_number writes the shortest text of common values", "[sdk][format]") {
  CHECK(format_number(0.1) == "0.1");
  CHECK(format_number(-2.5) == "-2.5");
  CHECK(format_number(1e-300) == "1e-300");
  CHECK(format_number(1.0 / 3.0) == "0.3333333333333333");
  CHECK(format_number(0.0) == "0");
  CHECK(format_number(30.0) == "30");
  CHECK(format_number(123456.5) == "123456.5");
}

TEST_CASE("format_number reads back to the same double", "[sdk][format]") {
  const double values[] = {0.1,     1e-300,  -2.5,   1.0 / 3.0, 2.0 / 3.0, 981.0, 0.0019,
                           DBL_MAX, DBL_MIN, 5e-324, -0.0,      1e21,      1e-7,  9007199254740993.0};
  for (const double v : values) {
    const std::string text = format_number(v);
    INFO(text);
    const double back = std::strtod(text.c_str(), nullptr);
    CHECK(back == v);
    CHECK(std::signbit(back) == std::signbit(v));
  }
}

TEST_CASE("format_number names the non-finite values", "[sdk][format]") {
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(format_number(inf) == "inf");
  CHECK(format_number(-inf) == "-inf");
  CHECK(format_number(std::nan("")) == "nan");
  CHECK(format_number(-std::nan("")) == "nan");  // no "-nan": a NaN's sign means nothing to a reader
}
