/**
 * @file fmu_config.cpp
 * Reading the fmu plugin's parameters.
 */
#include "fmu_config.hpp"

#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/format.hpp>
#include <aidrl/sdk/params.hpp>

using aidrl::sdk::Error;

namespace aidrl::fmu {
namespace {

/** An optional list: AIDRL_E_DISCARD from the host means unset. */
OptionalList optional_list(const aidrl_host *host, const char *name) {
  std::vector<double> values(16);
  uint32_t count = 0;
  aidrl_status s =
      host->param_list(host->ctx, name, values.data(), static_cast<uint32_t>(values.size()), &count);
  if (s == AIDRL_E_DISCARD) return std::nullopt;
  if (s == AIDRL_INCOMPLETE) {
    values.resize(count);
    s = host->param_list(host->ctx, name, values.data(), count, &count);
  }
  if (s < 0) throw Error(s, std::string("parameter '") + name + "' could not be read");
  values.resize(count);
  return values;
}

}  // namespace

FmuConfig read_config(const aidrl_host *host) {
  const sdk::Params params(host);
  FmuConfig c;
  c.path = params.text("path");
  if (c.path.empty())
    throw Error(AIDRL_E_INVALID_ARG,
                "parameter 'path' is empty: set path = \"models/your_model.fmu\" in [plant] "
                "(relative to the manifest's folder)");
  c.interface = params.text("interface");
  c.cache_dir = params.text("cache_dir");
  c.selection = {params.text("inputs"), params.text("outputs"), params.text("states"),
                 params.text("parameters")};
  c.sample_time = params.real("sample_time");
  c.substeps = static_cast<int>(params.integer("substeps"));
  c.event_tolerance = params.real("event_tolerance");
  c.input_min = optional_list(host, "input_min");
  c.input_max = optional_list(host, "input_max");
  c.input_safe = optional_list(host, "input_safe");
  c.state_min = optional_list(host, "state_min");
  c.state_max = optional_list(host, "state_max");
  c.output_min = optional_list(host, "output_min");
  c.output_max = optional_list(host, "output_max");
  c.state_start = optional_list(host, "state_start");
  return c;
}

bool use_model_exchange(const FmuConfig &config, const ModelDescription &md) {
  if (config.interface == "co_simulation") {
    if (!md.co_simulation.present)
      throw Error(AIDRL_E_UNSUPPORTED,
                  "interface = \"co_simulation\", but the FMU '" + md.model_name +
                      "' offers model exchange only; set interface = \"model_exchange\" or "
                      "\"auto\"");
    return false;
  }
  if (config.interface == "model_exchange") {
    if (!md.model_exchange.present)
      throw Error(AIDRL_E_UNSUPPORTED,
                  "interface = \"model_exchange\", but the FMU '" + md.model_name +
                      "' offers co-simulation only; set interface = \"co_simulation\" or "
                      "\"auto\"");
    return true;
  }
  return !md.co_simulation.present;
}

double sample_time_of(const FmuConfig &config, const ModelDescription &md) {
  if (config.sample_time > 0.0) return config.sample_time;
  if (md.default_step_size && *md.default_step_size > 0.0) return *md.default_step_size;
  throw Error(AIDRL_E_INVALID_ARG,
              "no sample time: the FMU's modelDescription.xml has no DefaultExperiment "
              "stepSize; set sample_time (s) in [plant]");
}

}  // namespace aidrl::fmu
