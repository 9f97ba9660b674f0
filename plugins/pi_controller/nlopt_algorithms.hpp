/**
 * @file nlopt_algorithms.hpp
 * The NLopt algorithms the tuner offers, by their manifest names.
 *
 * Only derivative-free algorithms: the closed-loop cost goes through a
 * saturating, clamped simulation and has no useful gradient.
 */
#ifndef AIDRL_PI_CONTROLLER_NLOPT_ALGORITHMS_HPP
#define AIDRL_PI_CONTROLLER_NLOPT_ALGORITHMS_HPP

#include <nlopt.hpp>

#include <string>

namespace aidrl::pi_controller {

/** One algorithm the manifest may name. */
struct AlgorithmInfo {
  /** Manifest name ("sbplx"). */
  const char *name;
  /** The NLopt algorithm. */
  nlopt::algorithm algorithm;
  /** True for a global algorithm, which the tuner follows by a local
   *  polish; global ones search the whole box and need finite bounds. */
  bool global;
};

/** The algorithm called name, or nullptr. */
const AlgorithmInfo *find_algorithm(const std::string &name) noexcept;

/** Every manifest name, '|'-separated, local ones first: the choices of
 *  the schema's tune_algorithm. */
inline constexpr char kAlgorithmChoices[] = "sbplx|neldermead|bobyqa|cobyla|direct|direct_l|crs2|isres";

/** The local names plus "none": the choices of tune_polish_algorithm. */
inline constexpr char kPolishChoices[] = "sbplx|neldermead|bobyqa|cobyla|none";

}  // namespace aidrl::pi_controller

#endif  // AIDRL_PI_CONTROLLER_NLOPT_ALGORITHMS_HPP
