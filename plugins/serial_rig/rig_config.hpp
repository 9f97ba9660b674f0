/**
 * @file rig_config.hpp
 * The serial_rig parameter schema and its conversion into a RigConfig:
 * the manifest side of the plugin, kept apart from the ABI tables so that
 * tests can build a driver from manifest-style parameters.
 */
#ifndef AIDRL_SERIAL_RIG_RIG_CONFIG_HPP
#define AIDRL_SERIAL_RIG_RIG_CONFIG_HPP

#include "rig_plant.hpp"

#include <aidrl/plugin.h>

#include <cstdint>

namespace aidrl::serial_rig {

/** The schema: an array of rig_schema_size() pointers, static. */
const aidrl_param_info *const *rig_schema() noexcept;

/** Number of entries in rig_schema(). */
std::uint32_t rig_schema_size() noexcept;

/** Reads and checks every parameter through host. Throws
 *  aidrl::plugin::Error(AIDRL_E_INVALID_ARG) naming the key of a value that
 *  is out of range or inconsistent with another. */
RigConfig read_config(const aidrl_host *host);

}  // namespace aidrl::serial_rig

#endif  // AIDRL_SERIAL_RIG_RIG_CONFIG_HPP
