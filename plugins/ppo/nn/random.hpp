/**
 * @file random.hpp
 * The learner's one random generator: std::mt19937_64 with transforms
 * written here.
 *
 * The engine's output sequence is fixed by the C++ standard, but the
 * std:: distributions are implementation-defined, so runs would differ
 * between standard libraries. Every transform below is spelled out, so a
 * seed gives the same numbers on every build.
 */
#ifndef AIDRL_NN_RANDOM_HPP
#define AIDRL_NN_RANDOM_HPP

#include <cstdint>
#include <random>
#include <vector>

namespace aidrl::nn {

/** Seeded generator with portable uniform, normal and permutation draws. */
class Rng {
 public:
  /** A generator seeded with seed (std::mt19937_64's seeding). */
  explicit Rng(uint64_t seed = 0) : engine_(seed) {}

  /** The next raw 64-bit output. */
  uint64_t next_u64() { return engine_(); }

  /** Uniform on [0, 1) with 53 random bits. */
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

  /** Uniform on [lo, hi). */
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  /** Standard normal by Box-Muller from two uniforms (the second variate is
   *  not kept, so the whole state is the engine's). */
  double normal();

  /** Uniform integer in [0, bound), bound > 0, without modulo bias
   *  (rejection of the short top range). */
  uint64_t below(uint64_t bound);

  /** Writes a uniformly random permutation of 0..n-1 into perm (resized to
   *  n) by Fisher-Yates. */
  void permutation(std::vector<int>& perm, int n);

  /** The engine's state as words (its standard textual representation,
   *  parsed), for checkpoints. */
  std::vector<uint64_t> state() const;

  /** Restores a state from state(); returns false (state unchanged) if the
   *  words do not form a valid state. */
  bool set_state(const std::vector<uint64_t>& words);

  /** Two generators are equal when their future outputs are. */
  bool operator==(const Rng& other) const { return engine_ == other.engine_; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace aidrl::nn

#endif  // AIDRL_NN_RANDOM_HPP
