/**
 * @file nlopt_algorithms.cpp
 * The table behind nlopt_algorithms.hpp. A test checks that every name in
 * the schema's choice strings is found here.
 */
#include "nlopt_algorithms.hpp"

namespace aidrl::pi_controller {
namespace {

// DIRECT-L is the locally biased DIRECT variant NLopt recommends over the
// original for most problems; both are offered, under their own names.
constexpr AlgorithmInfo kAlgorithms[] = {
    {"sbplx", nlopt::LN_SBPLX, false},   {"neldermead", nlopt::LN_NELDERMEAD, false},
    {"bobyqa", nlopt::LN_BOBYQA, false}, {"cobyla", nlopt::LN_COBYLA, false},
    {"direct", nlopt::GN_DIRECT, true},  {"direct_l", nlopt::GN_DIRECT_L, true},
    {"crs2", nlopt::GN_CRS2_LM, true},   {"isres", nlopt::GN_ISRES, true},
};

}  // namespace

const AlgorithmInfo *find_algorithm(const std::string &name) noexcept {
  for (const AlgorithmInfo &a : kAlgorithms)
    if (name == a.name) return &a;
  return nullptr;
}

}  // namespace aidrl::pi_controller
