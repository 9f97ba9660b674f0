/// @file random.hpp
/// Reproducible random numbers for the core: the SDK's seeded generator
/// (the same one the plugins use), because std:: distributions differ
/// between standard libraries and the same manifest and seed must give the
/// same run.
#pragma once

#include <aidrl/sdk/seeded_random.hpp>

namespace aidrl {

using sdk::splitmix64;
/// The core's generator.
using Random = sdk::SeededRandom;

}  // namespace aidrl
