/**
 * @file rig_config.hpp
 * The serial_rig parameters (schema in rig_schema.hpp) read into a
 * RigConfig: the manifest side of the plugin, kept apart from the function
 * table so that tests can build a driver from manifest-style parameters.
 */
#ifndef AIDRL_SERIAL_RIG_RIG_CONFIG_HPP
#define AIDRL_SERIAL_RIG_RIG_CONFIG_HPP

#include "rig_plant.hpp"

#include <aidrl/plugin.h>

namespace aidrl::serial_rig {

/** Reads every parameter through host, which has checked each against the
 *  schema (type, range, choices). Throws aidrl::sdk::Error
 *  (AIDRL_E_INVALID_ARG) naming the key of a value the schema cannot rule
 *  out: inconsistent with another, not a termios rate, not finite. */
RigConfig read_config(const aidrl_host *host);

}  // namespace aidrl::serial_rig

#endif  // AIDRL_SERIAL_RIG_RIG_CONFIG_HPP
