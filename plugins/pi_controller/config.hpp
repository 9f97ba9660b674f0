/**
 * @file config.hpp
 * The resolved manifest values of one pi_controller instance, read through
 * the host services and checked together (a range that depends on another
 * parameter, a known algorithm name).
 */
#ifndef AIDRL_PI_CONTROLLER_CONFIG_HPP
#define AIDRL_PI_CONTROLLER_CONFIG_HPP

#include "pi_law.hpp"
#include "tune_settings.hpp"

#include <aidrl/plugin.h>

namespace aidrl::pi_controller {

/** Everything the manifest sets. */
struct Config {
  /** The gains to start with (manifest values until tune() replaces them). */
  Gains gains;
  /** The law's other settings. */
  LawSettings law;
  /** How tune() searches. */
  TuneSettings tune;
};

/** Reads and checks every parameter. Throws aidrl::plugin::Error
 *  (AIDRL_E_INVALID_ARG) with a message naming the offending key. Tuning
 *  settings are checked here too, so a bad search box is reported when the
 *  manifest is loaded, not after a long training run has started. */
Config read_config(const aidrl_host *host);

}  // namespace aidrl::pi_controller

#endif  // AIDRL_PI_CONTROLLER_CONFIG_HPP
