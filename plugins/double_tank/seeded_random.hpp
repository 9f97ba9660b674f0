/**
 * @file seeded_random.hpp
 * The one random generator of the double-tank plant: bit-reproducible draws
 * from a 64-bit seed.
 *
 * std::uniform_real_distribution and std::normal_distribution are
 * implementation-defined, so the same seed could give other numbers with
 * another standard library. Only the engine (std::mt19937_64, fully
 * specified by the standard) is taken from the library; the transforms to
 * uniform and normal numbers are written out here.
 */
#ifndef AIDRL_DOUBLE_TANK_SEEDED_RANDOM_HPP
#define AIDRL_DOUBLE_TANK_SEEDED_RANDOM_HPP

#include <cmath>
#include <cstdint>
#include <random>

namespace aidrl::double_tank {

/** Uniform and normal draws from std::mt19937_64 with fixed transforms. */
class SeededRandom {
 public:
  /** A generator whose whole sequence is determined by seed. */
  explicit SeededRandom(std::uint64_t seed = 0) : engine_(seed) {}

  /** Uniform in [0, 1) with 53 random bits (the top bits of one draw). */
  double uniform01() {
    return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  }

  /** Uniform in [lo, hi). */
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

  /** Standard normal N(0, 1) by the Box-Muller transform. Uses two uniform
   *  draws per call and keeps no cached second value, so the sequence
   *  depends only on the number of calls. */
  double normal() {
    const double u1 = 1.0 - uniform01();  // in (0, 1]: log(u1) is finite
    const double u2 = uniform01();
    constexpr double two_pi = 6.283185307179586476925286766559;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(two_pi * u2);
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace aidrl::double_tank

#endif  // AIDRL_DOUBLE_TANK_SEEDED_RANDOM_HPP
