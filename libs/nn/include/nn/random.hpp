/**
 * @file random.hpp
 * The network library's random generator is the SDK's (one generator for
 * the core and every plugin, with every transform spelled out so that a seed
 * gives the same numbers on every build).
 */
#ifndef AIDRL_NN_RANDOM_HPP
#define AIDRL_NN_RANDOM_HPP

#include <aidrl/sdk/seeded_random.hpp>

namespace aidrl::nn {

/** Seeded generator with portable uniform, normal and permutation draws. */
using Rng = aidrl::sdk::SeededRandom;

}  // namespace aidrl::nn

#endif  // AIDRL_NN_RANDOM_HPP
