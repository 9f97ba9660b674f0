/**
 * @file fmu_config.hpp
 * The [plant] parameters of the fmu plugin as the host resolved them, and
 * the choices that follow from them and the model description (the
 * interface, the sample time).
 */
#ifndef AIDRL_FMU_FMU_CONFIG_HPP
#define AIDRL_FMU_FMU_CONFIG_HPP

#include "model_description.hpp"
#include "variable_selection.hpp"

#include <aidrl/plugin.h>

#include <optional>
#include <string>
#include <vector>

namespace aidrl::fmu {

/** An optional REAL_LIST parameter: absent, or its values. */
using OptionalList = std::optional<std::vector<double>>;

/** The resolved parameters. */
struct FmuConfig {
  std::string path;       ///< absolute (the host resolved it against the manifest)
  std::string interface;  ///< "auto", "co_simulation" or "model_exchange"
  std::string cache_dir;  ///< "" for the default
  SelectionText selection;
  double sample_time = 0.0;  ///< 0: DefaultExperiment stepSize
  int substeps = 10;
  double event_tolerance = 1e-9;
  OptionalList input_min, input_max, input_safe, state_min, state_max, output_min, output_max, state_start;
};

/** Reads every parameter through host. Throws aidrl::sdk::Error. */
FmuConfig read_config(const aidrl_host *host);

/** Whether the FMU is run through model exchange (else co-simulation), from
 *  config.interface and what md offers. Throws when the choice is not
 *  offered. */
bool use_model_exchange(const FmuConfig &config, const ModelDescription &md);

/** The communication step: config.sample_time, else the model's
 *  DefaultExperiment stepSize. Throws when neither is given. */
double sample_time_of(const FmuConfig &config, const ModelDescription &md);

}  // namespace aidrl::fmu

#endif  // AIDRL_FMU_FMU_CONFIG_HPP
