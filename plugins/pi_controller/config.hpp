/**
 * @file config.hpp
 * The resolved manifest values of one pi_controller instance, read through
 * the host services. The host has checked each value against the schema
 * (type, range, choices); what is checked here is what the schema cannot
 * say: that each search range is ordered.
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

/** Reads every parameter. Throws aidrl::sdk::Error: AIDRL_E_INVALID_ARG
 *  naming both keys when a search range is empty or reversed (checked here,
 *  so a bad search box is reported when the manifest is loaded, not after a
 *  long training run has started), or the host's status when it cannot give
 *  a value. */
Config read_config(const aidrl_host *host);

}  // namespace aidrl::pi_controller

#endif  // AIDRL_PI_CONTROLLER_CONFIG_HPP
