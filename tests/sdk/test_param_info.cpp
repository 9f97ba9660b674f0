// The schema constructors fill every member of aidrl_param_info, and
// schema_of() points at each entry in order.
#include <aidrl/sdk/param_info.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace aidrl::sdk;

namespace {

// Every constructor with every argument set to something distinct, as a
// constant expression (a schema is static).
constexpr aidrl_param_info kParams[] = {
    real_param("gain", 2.5, -1.0, 8.0, "V/cm", "A real.", AIDRL_PARAM_FLAG_VARIES),
    int_param("substeps", 10, 1, 1e6, "steps", "An int.", AIDRL_PARAM_FLAG_OPTIONAL),
    bool_param("clamp", true, "A bool."),
    text_param("method", "rk4", "A text.", "rk4|euler", AIDRL_PARAM_FLAG_OPTIONAL),
    real_list_param("weights", "0.5,1", 0.0, 2.0, "kg", "A real list.", AIDRL_PARAM_FLAG_VARIES),
    int_list_param("layers", "64,64", 1, 4096, "units", "An int list.", AIDRL_PARAM_FLAG_OPTIONAL),
};
constexpr auto kSchema = schema_of(kParams);

void check_common(const aidrl_param_info &p, int32_t type, const char *name, const char *doc) {
  CHECK(p.struct_size == sizeof(aidrl_param_info));
  CHECK(p.type == type);
  CHECK(std::string(p.name) == name);
  CHECK(std::string(p.doc) == doc);
  CHECK(p.reserved0 == 0);
}

}  // namespace

TEST_CASE("real_param and int_param fill default, bounds, unit, doc and flags", "[sdk][schema]") {
  const aidrl_param_info &real = kParams[0];
  check_common(real, AIDRL_PARAM_REAL, "gain", "A real.");
  CHECK(real.default_value == 2.5);
  CHECK(real.default_text == nullptr);
  CHECK(real.min_value == -1.0);
  CHECK(real.max_value == 8.0);
  CHECK(std::string(real.unit) == "V/cm");
  CHECK(real.choices == nullptr);
  CHECK(real.flags == AIDRL_PARAM_FLAG_VARIES);

  const aidrl_param_info &integer = kParams[1];
  check_common(integer, AIDRL_PARAM_INT, "substeps", "An int.");
  CHECK(integer.default_value == 10.0);
  CHECK(integer.default_text == nullptr);
  CHECK(integer.min_value == 1.0);
  CHECK(integer.max_value == 1e6);
  CHECK(std::string(integer.unit) == "steps");
  CHECK(integer.choices == nullptr);
  CHECK(integer.flags == AIDRL_PARAM_FLAG_OPTIONAL);
}

TEST_CASE("bool_param is a 0/1 number without unit", "[sdk][schema]") {
  const aidrl_param_info &b = kParams[2];
  check_common(b, AIDRL_PARAM_BOOL, "clamp", "A bool.");
  CHECK(b.default_value == 1.0);
  CHECK(bool_param("off", false, "x").default_value == 0.0);
  CHECK(b.default_text == nullptr);
  CHECK(b.min_value == 0.0);
  CHECK(b.max_value == 1.0);
  CHECK(std::string(b.unit).empty());
  CHECK(b.choices == nullptr);
  CHECK(b.flags == 0);
}

TEST_CASE("text_param holds its default as text and its choices", "[sdk][schema]") {
  const aidrl_param_info &t = kParams[3];
  check_common(t, AIDRL_PARAM_STRING, "method", "A text.");
  CHECK(t.default_value == 0.0);
  CHECK(std::string(t.default_text) == "rk4");
  CHECK(t.min_value == -kUnbounded);
  CHECK(t.max_value == kUnbounded);
  CHECK(std::string(t.unit).empty());
  CHECK(std::string(t.choices) == "rk4|euler");
  CHECK(t.flags == AIDRL_PARAM_FLAG_OPTIONAL);
  const aidrl_param_info free_text = text_param("port", "/dev/ttyUSB0", "Any text.");
  CHECK(free_text.choices == nullptr);
  CHECK(free_text.flags == 0);
}

TEST_CASE("the list constructors hold the default as manifest text with element bounds", "[sdk][schema]") {
  const aidrl_param_info &reals = kParams[4];
  check_common(reals, AIDRL_PARAM_REAL_LIST, "weights", "A real list.");
  CHECK(reals.default_value == 0.0);
  CHECK(std::string(reals.default_text) == "0.5,1");
  CHECK(reals.min_value == 0.0);
  CHECK(reals.max_value == 2.0);
  CHECK(std::string(reals.unit) == "kg");
  CHECK(reals.choices == nullptr);
  CHECK(reals.flags == AIDRL_PARAM_FLAG_VARIES);

  const aidrl_param_info &ints = kParams[5];
  check_common(ints, AIDRL_PARAM_INT_LIST, "layers", "An int list.");
  CHECK(std::string(ints.default_text) == "64,64");
  CHECK(ints.min_value == 1.0);
  CHECK(ints.max_value == 4096.0);
  CHECK(std::string(ints.unit) == "units");
  CHECK(ints.choices == nullptr);
  CHECK(ints.flags == AIDRL_PARAM_FLAG_OPTIONAL);
}

TEST_CASE("kUnbounded is HUGE_VAL and the default flags are 0", "[sdk][schema]") {
  CHECK(kUnbounded == HUGE_VAL);
  CHECK(real_param("a", 0, -kUnbounded, kUnbounded, "", "d").flags == 0);
  CHECK(int_param("a", 0, 0, 1, "", "d").flags == 0);
  CHECK(real_list_param("a", "1", 0, 1, "", "d").flags == 0);
  CHECK(int_list_param("a", "1", 0, 1, "", "d").flags == 0);
}

TEST_CASE("schema_of points at every entry in order", "[sdk][schema]") {
  static_assert(kSchema.size() == 6, "one pointer per entry");
  for (std::size_t i = 0; i < kSchema.size(); ++i) CHECK(kSchema[i] == &kParams[i]);
}
