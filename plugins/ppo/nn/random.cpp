#include "nn/random.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <utility>

namespace aidrl::nn {

double Rng::normal() {
  // u1 in (0, 1] so that log(u1) is finite.
  const double u1 = 1.0 - uniform();
  const double u2 = uniform();
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

uint64_t Rng::below(uint64_t bound) {
  // Reject the lowest (2^64 mod bound) outputs, so that every residue class
  // has the same number of accepted values.
  const uint64_t threshold = (0 - bound) % bound;
  for (;;) {
    const uint64_t x = next_u64();
    if (x >= threshold) return x % bound;
  }
}

void Rng::permutation(std::vector<int>& perm, int n) {
  perm.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) perm[static_cast<std::size_t>(i)] = i;
  for (int i = n - 1; i > 0; --i) {
    const auto j = static_cast<std::size_t>(below(static_cast<uint64_t>(i) + 1));
    std::swap(perm[static_cast<std::size_t>(i)], perm[j]);
  }
}

std::vector<uint64_t> Rng::state() const {
  std::ostringstream os;
  os << engine_;
  std::istringstream is(os.str());
  std::vector<uint64_t> words;
  uint64_t w = 0;
  while (is >> w) words.push_back(w);
  return words;
}

bool Rng::set_state(const std::vector<uint64_t>& words) {
  // The same library wrote it: the word count must match ours. libstdc++
  // appends the engine's position after the 312 words and trusts it when
  // reading, so bound it here rather than index out of the state.
  const std::size_t expected = Rng().state().size();
  if (words.size() != expected) return false;
  constexpr std::size_t n = std::mt19937_64::state_size;
  if (expected == n + 1 && words[n] > n) return false;
  std::ostringstream os;
  for (std::size_t i = 0; i < words.size(); ++i) os << (i ? " " : "") << words[i];
  std::istringstream is(os.str());
  std::mt19937_64 restored;
  is >> restored;
  if (is.fail()) return false;
  // The representation must have been consumed exactly.
  std::string rest;
  if (is >> rest) return false;
  engine_ = restored;
  return true;
}

}  // namespace aidrl::nn
