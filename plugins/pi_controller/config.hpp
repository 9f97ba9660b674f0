/**
 * @file config.hpp
 * The resolved manifest values of one pi_controller instance, read through
 * the host services. The host has checked each value against the schema
 * (type, range, choices); what is checked here is what the schema cannot
 * say: that each per-loop list has one value per input (or one for all),
 * that the pairing is a permutation, and that each search range is ordered.
 */
#ifndef AIDRL_PI_CONTROLLER_CONFIG_HPP
#define AIDRL_PI_CONTROLLER_CONFIG_HPP

#include "pi_law.hpp"
#include "tune_settings.hpp"

#include <aidrl/plugin.h>

#include <cstdint>
#include <vector>

namespace aidrl::pi_controller {

/** Everything the manifest sets. */
struct Config {
  /** The gains of each loop to start with (manifest values until tune()
   *  replaces them). */
  LoopGains gains;
  /** pairing[i]: the output whose error drives input i. */
  std::vector<uint32_t> pairing;
  /** The law's other settings. */
  LawSettings law;
  /** How tune() searches. */
  TuneSettings tune;
};

/** Reads every parameter for a plant with n_loops inputs and as many
 *  outputs. Throws aidrl::sdk::Error: AIDRL_E_INVALID_ARG naming the key
 *  when a per-loop list has the wrong length or the pairing is not a
 *  permutation, naming both keys when a search range is empty or reversed
 *  (checked here, so a bad search box is reported when the manifest is
 *  loaded, not after a long training run has started), or the host's status
 *  when it cannot give a value. */
Config read_config(const aidrl_host *host, uint32_t n_loops);

}  // namespace aidrl::pi_controller

#endif  // AIDRL_PI_CONTROLLER_CONFIG_HPP
