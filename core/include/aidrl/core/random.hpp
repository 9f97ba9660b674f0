/// @file random.hpp
/// Reproducible random numbers for the core: a fixed generator and our own
/// transforms, because std:: distributions differ between standard libraries
/// and the same manifest and seed must give the same run.
#pragma once

#include <cstdint>
#include <random>

namespace aidrl {

/// SplitMix64 step: derives independent seeds from one seed.
inline uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// The core's generator with the few draws it needs.
class Random {
 public:
  explicit Random(uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// 64 random bits (e.g. a seed for a plugin).
  uint64_t bits() { return engine_(); }
  /// The engine, for saving and restoring its state.
  std::mt19937_64 &engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace aidrl
