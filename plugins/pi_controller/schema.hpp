/**
 * @file schema.hpp
 * The manifest parameters of the pi_controller prior (static, readable
 * before any instance exists).
 */
#ifndef AIDRL_PI_CONTROLLER_SCHEMA_HPP
#define AIDRL_PI_CONTROLLER_SCHEMA_HPP

#include <aidrl/plugin.h>

#include <cstdint>

namespace aidrl::pi_controller {

/** The schema as the descriptor hands it out: pointers to static entries. */
const aidrl_param_info *const *schema() noexcept;

/** Number of entries in schema(). */
std::uint32_t schema_size() noexcept;

}  // namespace aidrl::pi_controller

#endif  // AIDRL_PI_CONTROLLER_SCHEMA_HPP
