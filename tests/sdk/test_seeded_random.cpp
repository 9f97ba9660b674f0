// SeededRandom: the engine is the standard's mt19937_64, the transforms are
// the SDK's own, and the state round-trips.
#include <aidrl/sdk/seeded_random.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

using aidrl::sdk::SeededRandom;
using aidrl::sdk::splitmix64;

TEST_CASE("SeededRandom's engine gives the standard's reference values", "[sdk][random]") {
  SeededRandom r(5489);
  CHECK(r.bits() == 14514284786278117030ull);  // the first output for the default seed
  for (int i = 2; i < 10000; ++i) r.bits();
  CHECK(r.bits() == 9981545732273789042ull);  // [rand.predef]: the 10000th output
}

TEST_CASE("SeededRandom's transforms are fixed functions of the raw bits", "[sdk][random]") {
  SeededRandom raw(5489), r(5489);
  const uint64_t first = raw.bits(), second = raw.bits();
  const double u1 = static_cast<double>(first >> 11) * 0x1.0p-53;
  const double u2 = static_cast<double>(second >> 11) * 0x1.0p-53;
  CHECK(r.uniform() == u1);
  CHECK(r.uniform(2.0, 4.0) == 2.0 + 2.0 * u2);
  const double n1 = static_cast<double>(raw.bits() >> 11) * 0x1.0p-53;
  const double n2 = static_cast<double>(raw.bits() >> 11) * 0x1.0p-53;
  CHECK(r.normal() == std::sqrt(-2.0 * std::log(1.0 - n1)) * std::cos(6.283185307179586476925286766559 * n2));
  CHECK(splitmix64(0) == 0xE220A8397B1DCDAFull);  // SplitMix64's first output for state 0
}

TEST_CASE("the same seed gives the same sequence, another seed another", "[sdk][random]") {
  SeededRandom a(42), b(42), c(43);
  bool all_equal = true, any_differs = false;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.normal();
    all_equal = all_equal && x == b.normal();
    any_differs = any_differs || x != c.normal();
  }
  CHECK(all_equal);
  CHECK(any_differs);
  CHECK(a == b);
  CHECK_FALSE(a == c);
}

TEST_CASE("below stays in range and permutation is a permutation", "[sdk][random]") {
  SeededRandom r(7);
  for (int i = 0; i < 1000; ++i) CHECK(r.below(6) < 6);
  CHECK(r.below(1) == 0);
  std::vector<int> perm;
  r.permutation(perm, 50);
  std::vector<int> sorted = perm;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 50; ++i) CHECK(sorted[static_cast<std::size_t>(i)] == i);
  CHECK(perm != sorted);  // 1 in 50! chance of a false alarm
}

TEST_CASE("state and set_state round-trip, set_state refuses a bad state unchanged", "[sdk][random]") {
  SeededRandom a(11);
  for (int i = 0; i < 17; ++i) a.bits();
  const std::vector<uint64_t> words = a.state();
  const uint64_t next = a.bits();

  SeededRandom b(99);
  REQUIRE(b.set_state(words));
  CHECK(b.bits() == next);

  SeededRandom c(5);
  const SeededRandom c_before = c;
  std::vector<uint64_t> short_words(words.begin(), words.end() - 1);
  CHECK_FALSE(c.set_state(short_words));
  std::vector<uint64_t> long_words = words;
  long_words.push_back(1);
  CHECK_FALSE(c.set_state(long_words));
  CHECK_FALSE(c.set_state({}));
  CHECK(c == c_before);
}
