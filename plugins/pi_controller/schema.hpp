/**
 * @file schema.hpp
 * The manifest parameters of the pi_controller prior (static, readable
 * before any instance exists).
 */
#ifndef AIDRL_PI_CONTROLLER_SCHEMA_HPP
#define AIDRL_PI_CONTROLLER_SCHEMA_HPP

#include <aidrl/plugin.h>

#include <array>
#include <cstddef>

namespace aidrl::pi_controller {

/** Number of parameters in kSchema. */
inline constexpr std::size_t kParamCount = 24;

/** The schema as the descriptor hands it out: pointers to static entries
 *  (schema.cpp defines it; a wrong kParamCount does not compile). */
extern const std::array<const aidrl_param_info *, kParamCount> kSchema;

}  // namespace aidrl::pi_controller

#endif  // AIDRL_PI_CONTROLLER_SCHEMA_HPP
