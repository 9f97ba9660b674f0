// Two test case names that the name check must refuse (tests/layout), one
// of each form it reads; kept as written (not compiled).
// clang-format off
TEST_CASE("one name; a second part", "[x]") {}
TEST_CASE(
    "a long name on the next line; with a second part", "[x]") {}
// clang-format on
