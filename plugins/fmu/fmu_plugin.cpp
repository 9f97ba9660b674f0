/**
 * @file fmu_plugin.cpp
 * The fmu plant (docs/fmu-plants.md): an FMU (FMI 2.0 co-simulation or
 * model exchange, FMI 3.0 co-simulation) as an aidrl plant. This file owns
 * the parameter schema and the plant class the SDK wraps into the C table;
 * the archive, the model description, the variable selection and the
 * simulations live in their own files.
 *
 * FMU parameters are set once, before initialisation: the ABI's set_param
 * takes names from the static schema, and an FMU's parameter names are
 * known only at run time, so the plugin offers no set_param and no model
 * ensemble over FMU parameters.
 */
#include "fmu_archive.hpp"
#include "fmu_config.hpp"
#include "fmu_log.hpp"
#include "fmu_ranges.hpp"
#include "fmu_simulation.hpp"
#include "model_description.hpp"
#include "variable_selection.hpp"

#include <aidrl/sdk/sdk.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

using aidrl::sdk::Error;
using aidrl::sdk::format_number;
using aidrl::sdk::int_param;
using aidrl::sdk::kUnbounded;
using aidrl::sdk::real_list_param;
using aidrl::sdk::real_param;
using aidrl::sdk::text_param;

namespace aidrl::fmu {
namespace {

constexpr uint32_t kOptional = AIDRL_PARAM_FLAG_OPTIONAL;

constexpr aidrl_param_info kParams[] = {
    text_param(
        "path", "",
        "The .fmu file, relative to the manifest's folder. FMI 2.0 (co-simulation or model exchange) or "
        "FMI 3.0 co-simulation, with Linux x86-64 binaries.",
        nullptr, AIDRL_PARAM_FLAG_PATH),
    text_param(
        "interface", "auto",
        "Which FMI interface runs the FMU: auto takes co-simulation when the FMU offers it, else model "
        "exchange (integrated by the plugin with RK4).",
        "auto|co_simulation|model_exchange"),
    text_param(
        "inputs", "",
        "The FMU's input variables (causality input, Real), comma-separated, e.g. \"u\" or \"u1, u2\": "
        "the plant's inputs, in this order."),
    text_param(
        "outputs", "",
        "The FMU's variables the plant outputs (causality output or local, Real), comma-separated: what "
        "set points are given for."),
    text_param(
        "states", "",
        "The FMU's variables the plant's state holds (Real, start value settable before initialisation: "
        "initial exact or approx), comma-separated: observed by the learner; a reset sets their start "
        "values."),
    text_param("parameters", "",
               "FMU parameters (causality parameter) set before every initialisation, e.g. \"k = 0.12, c1 = "
               "0.0019\". Fixed for the run: FMU parameters cannot vary per episode."),
    real_param("sample_time", 0.0, 0.0, kUnbounded, "s",
               "Communication step: inputs are held this long per step. 0 takes the FMU's DefaultExperiment "
               "stepSize."),
    int_param("substeps", 10.0, 1.0, 1e6, "",
              "Model exchange only: RK4 substeps per communication step; event indicators are checked after "
              "each."),
    real_param("event_tolerance", 1e-9, 1e-15, 1.0, "s",
               "Model exchange only: a state event is located by bisection to an interval of this width."),
    real_list_param("input_min", nullptr, -kUnbounded, kUnbounded, "input unit",
                    "Lowest value of each input (one per input); the plant saturates to it. Default: the "
                    "variable's min.",
                    kOptional),
    real_list_param("input_max", nullptr, -kUnbounded, kUnbounded, "input unit",
                    "Highest value of each input (one per input); the plant saturates to it. Default: the "
                    "variable's max.",
                    kOptional),
    real_list_param("input_safe", nullptr, -kUnbounded, kUnbounded, "input unit",
                    "The input that leaves the process safe, one per input. Default: the input's start value "
                    "when inside its range, else input_min.",
                    kOptional),
    real_list_param("state_min", nullptr, -kUnbounded, kUnbounded, "state unit",
                    "Nominal lower value of each state, for scaling and drawn initial states. Default: the "
                    "variable's min, else 0 (or max - 2*nominal).",
                    kOptional),
    real_list_param("state_max", nullptr, -kUnbounded, kUnbounded, "state unit",
                    "Nominal upper value of each state. Default: the variable's max, else state_min + "
                    "2*nominal.",
                    kOptional),
    real_list_param("output_min", nullptr, -kUnbounded, kUnbounded, "output unit",
                    "Nominal lower value of each output (the set point range). Default as for state_min.",
                    kOptional),
    real_list_param("output_max", nullptr, -kUnbounded, kUnbounded, "output unit",
                    "Nominal upper value of each output. Default as for state_max.", kOptional),
    real_list_param("state_start", nullptr, -kUnbounded, kUnbounded, "state unit",
                    "Nominal start state (tracking runs, and a reset without a state). Default: the states' "
                    "start values.",
                    kOptional),
    text_param("cache_dir", "",
               "Where archives are unpacked, one folder per archive hash; must be yours and not writable by "
               "others. Empty: ${XDG_CACHE_HOME:-$HOME/.cache}/aidrl/fmu.",
               nullptr, AIDRL_PARAM_FLAG_PATH),
};
constexpr auto kSchema = sdk::schema_of(kParams);

UnpackedFmu open_archive(const FmuConfig &config, const FmuLog &log) {
  const std::string cache = config.cache_dir.empty() ? default_cache_dir() : config.cache_dir;
  UnpackedFmu u = unpack_fmu(config.path, cache);
  if (u.reused)
    log.write(AIDRL_LOG_DEBUG, "using the cached FMU in '" + u.folder + "' (unpacked before)");
  else
    log.write(AIDRL_LOG_INFO, "unpacked '" + config.path + "' into '" + u.folder + "'");
  return u;
}

std::vector<uint32_t> references(const std::vector<const Variable *> &vars) {
  std::vector<uint32_t> out;
  for (const Variable *v : vars) out.push_back(v->value_reference);
  return out;
}

/** One FMU simulator: the unpacked archive, its model description, the
 *  variables chosen, the plant info and the running simulation. Member
 *  order matters: each is built from the ones above it. */
class FmuPlant {
 public:
  explicit FmuPlant(const aidrl_host *host)
      : log_(host),
        config_(read_config(host)),
        unpacked_(open_archive(config_, log_)),
        md_(read_model_description(unpacked_.folder)),
        selection_(select_variables(md_, config_.selection)),
        model_exchange_(use_model_exchange(config_, md_)),
        shape_(selection_, resolve_ranges(selection_, config_), sample_time_of(config_, md_)),
        sim_(open_simulation(setup())) {
    read_vrs_ = references(selection_.states);
    const std::vector<uint32_t> outputs = references(selection_.outputs);
    read_vrs_.insert(read_vrs_.end(), outputs.begin(), outputs.end());
    values_.resize(read_vrs_.size());
  }

  const aidrl_plant_info &info() const { return shape_.info(); }

  void reset(uint64_t /*seed: the plant has no noise*/, const double *x0, double *x, double *y) {
    const std::vector<double> &start = shape_.ranges().state_start;
    if (x0 != nullptr) check_state(x0);
    std::vector<StartValue> starts;
    for (const auto &[v, value] : selection_.parameters) starts.push_back({v->value_reference, value});
    for (std::size_t i = 0; i < selection_.states.size(); ++i)
      starts.push_back({selection_.states[i]->value_reference, x0 != nullptr ? x0[i] : start[i]});
    sim_->reset(starts);
    read_back(x, y);
  }

  void step(const double *u, double *x, double *y, double *u_applied) {
    const PlantRanges &r = shape_.ranges();
    for (std::size_t i = 0; i < selection_.inputs.size(); ++i) {
      if (!std::isfinite(u[i]))
        throw Error(AIDRL_E_INVALID_ARG, "u[" + std::to_string(i) + "] (" + selection_.inputs[i]->name +
                                             ") = " + format_number(u[i]) +
                                             " is not finite; state unchanged");
    }
    for (std::size_t i = 0; i < selection_.inputs.size(); ++i)
      u_applied[i] = std::clamp(u[i], r.input_min[i], r.input_max[i]);
    sim_->step(u_applied, shape_.info().sample_time_s);
    read_back(x, y);
  }

 private:
  SimulationSetup setup() {
    SimulationSetup s;
    s.md = &md_;
    s.folder = unpacked_.folder;
    s.model_exchange = model_exchange_;
    s.substeps = config_.substeps;
    s.event_tolerance = config_.event_tolerance;
    s.input_vrs = references(selection_.inputs);
    s.log = &log_;
    return s;
  }

  /** x0 within the variables' own min/max (what the FMU would refuse). */
  void check_state(const double *x0) const {
    for (std::size_t i = 0; i < selection_.states.size(); ++i) {
      const Variable &v = *selection_.states[i];
      const bool below = v.min && x0[i] < *v.min, above = v.max && x0[i] > *v.max;
      if (!std::isfinite(x0[i]) || below || above)
        throw Error(AIDRL_E_INVALID_ARG,
                    "x0[" + std::to_string(i) + "] (" + v.name + ") = " + format_number(x0[i]) + " " +
                        v.unit + " is " +
                        (std::isfinite(x0[i])
                             ? std::string("outside [") + (v.min ? format_number(*v.min) : "-inf") + ", " +
                                   (v.max ? format_number(*v.max) : "inf") + "] of modelDescription.xml"
                             : std::string("not finite")));
    }
  }

  void read_back(double *x, double *y) {
    sim_->read(read_vrs_, values_.data());
    const std::size_t nx = selection_.states.size();
    std::copy(values_.begin(), values_.begin() + static_cast<std::ptrdiff_t>(nx), x);
    std::copy(values_.begin() + static_cast<std::ptrdiff_t>(nx), values_.end(), y);
  }

  FmuLog log_;
  FmuConfig config_;
  UnpackedFmu unpacked_;
  ModelDescription md_;
  Selection selection_;
  bool model_exchange_;
  PlantInfoVectors shape_;
  std::unique_ptr<FmuSimulation> sim_;
  std::vector<uint32_t> read_vrs_;  ///< states, then outputs
  std::vector<double> values_;
};

constexpr aidrl_plant_api kApi = sdk::plant_api<FmuPlant>();

constexpr aidrl_plugin_descriptor kDescriptor = sdk::make_descriptor(
    AIDRL_KIND_PLANT, "fmu", "0.1.0",
    "A Functional Mock-up Unit as a plant (docs/fmu-plants.md): FMI 2.0 co-simulation and model exchange (RK4 "
    "with state, time and step events), FMI 3.0 co-simulation",
    kSchema, &kApi);

}  // namespace
}  // namespace aidrl::fmu

AIDRL_SDK_ENTRY(aidrl::fmu::kDescriptor)
