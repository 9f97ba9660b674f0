/**
 * @file seeded_random.hpp
 * The one random generator of aidrl, shared by the core and every plugin:
 * bit-reproducible draws from a 64-bit seed.
 *
 * std::uniform_real_distribution and std::normal_distribution are
 * implementation-defined, so the same seed could give other numbers with
 * another standard library. Only the engine (std::mt19937_64, fully
 * specified by the standard) is taken from the library; every transform to
 * uniform, normal and integer draws is written out here. Header-only, so a
 * plugin gets it without linking anything of the host or of another plugin.
 */
#ifndef AIDRL_SDK_SEEDED_RANDOM_HPP
#define AIDRL_SDK_SEEDED_RANDOM_HPP

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace aidrl::sdk {

/** SplitMix64 step: derives well-mixed, independent seeds from one seed. */
constexpr std::uint64_t splitmix64(std::uint64_t x) noexcept {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/** Uniform, normal, integer and permutation draws from std::mt19937_64 with
 *  fixed transforms. */
class SeededRandom {
 public:
  /** A generator whose whole sequence is determined by seed. */
  explicit SeededRandom(std::uint64_t seed = 0) : engine_(seed) {}

  /** The next raw 64 bits (e.g. a seed for another generator). */
  std::uint64_t bits() { return engine_(); }

  /** Uniform in [0, 1) with 53 random bits (the top bits of one draw). */
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  /** Uniform in [lo, hi). */
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  /** Standard normal N(0, 1) by the Box-Muller transform. Uses two uniform
   *  draws per call and keeps no cached second value, so the sequence
   *  depends only on the number of calls and the whole state is the
   *  engine's. */
  double normal() {
    const double u1 = 1.0 - uniform();  // in (0, 1]: log(u1) is finite
    const double u2 = uniform();
    constexpr double kTwoPi = 6.283185307179586476925286766559;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
  }

  /** Uniform integer in [0, bound), bound > 0, without modulo bias: the
   *  lowest (2^64 mod bound) outputs are rejected, so that every residue
   *  class has the same number of accepted values. */
  std::uint64_t below(std::uint64_t bound) {
    const std::uint64_t threshold = (0 - bound) % bound;
    for (;;) {
      const std::uint64_t x = engine_();
      if (x >= threshold) return x % bound;
    }
  }

  /** Writes a uniformly random permutation of 0..n-1 into perm (resized to
   *  n) by Fisher-Yates. */
  void permutation(std::vector<int> &perm, int n) {
    perm.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) perm[static_cast<std::size_t>(i)] = i;
    for (int i = n - 1; i > 0; --i) {
      const auto j = static_cast<std::size_t>(below(static_cast<std::uint64_t>(i) + 1));
      std::swap(perm[static_cast<std::size_t>(i)], perm[j]);
    }
  }

  /** The engine's state as words (its standard textual representation,
   *  parsed), for checkpoints. */
  std::vector<std::uint64_t> state() const {
    std::ostringstream os;
    os << engine_;
    std::istringstream is(os.str());
    std::vector<std::uint64_t> words;
    std::uint64_t w = 0;
    while (is >> w) words.push_back(w);
    return words;
  }

  /** Restores a state from state(); returns false (state unchanged) if the
   *  words do not form a valid state. */
  bool set_state(const std::vector<std::uint64_t> &words) {
    // The same library wrote it: the word count must match ours. libstdc++
    // appends the engine's position after the 312 words and trusts it when
    // reading, so bound it here rather than index out of the state.
    const std::size_t expected = SeededRandom().state().size();
    if (words.size() != expected) return false;
    constexpr std::size_t n = std::mt19937_64::state_size;
    if (expected == n + 1 && words[n] > n) return false;
    std::ostringstream os;
    for (std::size_t i = 0; i < words.size(); ++i) os << (i ? " " : "") << words[i];
    std::istringstream is(os.str());
    std::mt19937_64 restored;
    is >> restored;
    if (is.fail()) return false;
    std::string rest;  // the representation must have been consumed exactly
    if (is >> rest) return false;
    engine_ = restored;
    return true;
  }

  /** The engine itself, for code that streams its state directly. */
  std::mt19937_64 &engine() { return engine_; }

  /** Two generators are equal when their future outputs are. */
  bool operator==(const SeededRandom &other) const { return engine_ == other.engine_; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace aidrl::sdk

#endif  // AIDRL_SDK_SEEDED_RANDOM_HPP
