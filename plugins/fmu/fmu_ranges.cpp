/**
 * @file fmu_ranges.cpp
 * Ranges from the model description and the manifest's overrides.
 */
#include "fmu_ranges.hpp"

#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/format.hpp>

#include <cmath>

using aidrl::sdk::Error;
using aidrl::sdk::format_number;

namespace aidrl::fmu {
namespace {

using Variables = std::vector<const Variable *>;

/** The override list if given (checked for length), else from each variable. */
template <class Default>
std::vector<double> values_of(const OptionalList &given, const char *key, const Variables &vars,
                              const char *list, Default &&from_variable) {
  if (given) {
    if (given->size() != vars.size())
      throw Error(AIDRL_E_INVALID_ARG, std::string(key) + " has " + std::to_string(given->size()) +
                                           " values, but " + list + " names " + std::to_string(vars.size()) +
                                           " variables: give one value per variable, in the same order");
    return *given;
  }
  std::vector<double> out;
  for (const Variable *v : vars) out.push_back(from_variable(*v));
  return out;
}

double nominal_of(const Variable &v) { return v.nominal && *v.nominal != 0.0 ? std::fabs(*v.nominal) : 1.0; }

double nominal_low(const Variable &v) {
  if (v.min) return *v.min;
  if (v.max) return *v.max - 2.0 * nominal_of(v);
  return 0.0;
}

double nominal_high(const Variable &v) { return v.max ? *v.max : nominal_low(v) + 2.0 * nominal_of(v); }

double input_bound(const Variable &v, const std::optional<double> &bound, const char *end, const char *key) {
  if (bound) return *bound;
  throw Error(AIDRL_E_INVALID_ARG, "input '" + v.name + "' has no " + end +
                                       " in modelDescription.xml; give " + key +
                                       " in [plant] (one value per input, in the input's unit)");
}

void check_order(const std::vector<double> &lo, const std::vector<double> &hi, const Variables &vars,
                 const char *what) {
  for (std::size_t i = 0; i < vars.size(); ++i)
    if (!(std::isfinite(lo[i]) && std::isfinite(hi[i]) && lo[i] < hi[i]))
      throw Error(AIDRL_E_INVALID_ARG, std::string(what) + " range of '" + vars[i]->name + "' is [" +
                                           format_number(lo[i]) + ", " + format_number(hi[i]) +
                                           "], not a finite range with min < max; set " + what + "_min and " +
                                           what + "_max in [plant]");
}

}  // namespace

PlantRanges resolve_ranges(const Selection &s, const FmuConfig &c) {
  PlantRanges r;
  r.input_min = values_of(c.input_min, "input_min", s.inputs, "inputs",
                          [](const Variable &v) { return input_bound(v, v.min, "min", "input_min"); });
  r.input_max = values_of(c.input_max, "input_max", s.inputs, "inputs",
                          [](const Variable &v) { return input_bound(v, v.max, "max", "input_max"); });
  check_order(r.input_min, r.input_max, s.inputs, "input");
  std::size_t k = 0;
  r.input_safe = values_of(c.input_safe, "input_safe", s.inputs, "inputs", [&](const Variable &v) {
    const std::size_t i = k++;
    return v.start && *v.start >= r.input_min[i] && *v.start <= r.input_max[i] ? *v.start : r.input_min[i];
  });
  for (std::size_t i = 0; i < s.inputs.size(); ++i)
    if (!(r.input_safe[i] >= r.input_min[i] && r.input_safe[i] <= r.input_max[i]))
      throw Error(AIDRL_E_INVALID_ARG, "input_safe of '" + s.inputs[i]->name + "' is " +
                                           format_number(r.input_safe[i]) + ", outside its range [" +
                                           format_number(r.input_min[i]) + ", " +
                                           format_number(r.input_max[i]) + "]");
  r.state_min = values_of(c.state_min, "state_min", s.states, "states", nominal_low);
  r.state_max = values_of(c.state_max, "state_max", s.states, "states", nominal_high);
  check_order(r.state_min, r.state_max, s.states, "state");
  r.output_min = values_of(c.output_min, "output_min", s.outputs, "outputs", nominal_low);
  r.output_max = values_of(c.output_max, "output_max", s.outputs, "outputs", nominal_high);
  check_order(r.output_min, r.output_max, s.outputs, "output");
  k = 0;
  r.state_start = values_of(c.state_start, "state_start", s.states, "states", [&](const Variable &v) {
    const std::size_t i = k++;
    return v.start ? *v.start : 0.5 * (r.state_min[i] + r.state_max[i]);
  });
  return r;
}

void PlantInfoVectors::Texts::assign(std::vector<std::string> from) {
  text = std::move(from);
  pointers.clear();
  for (const std::string &t : text) pointers.push_back(t.c_str());
}

PlantInfoVectors::PlantInfoVectors(const Selection &s, PlantRanges ranges, double sample_time)
    : ranges_(std::move(ranges)) {
  auto names = [](const Variables &vars) {
    std::vector<std::string> out;
    for (const Variable *v : vars) out.push_back(v->name);
    return out;
  };
  auto units = [](const Variables &vars) {
    std::vector<std::string> out;
    for (const Variable *v : vars) out.push_back(v->unit);
    return out;
  };
  state_names_.assign(names(s.states));
  state_units_.assign(units(s.states));
  output_names_.assign(names(s.outputs));
  output_units_.assign(units(s.outputs));
  input_names_.assign(names(s.inputs));
  input_units_.assign(units(s.inputs));
  aidrl_plant_info &i = info_;
  i.struct_size = sizeof(aidrl_plant_info);
  i.flags = AIDRL_PLANT_FLAG_SIMULATOR;
  i.n_state = static_cast<uint32_t>(s.states.size());
  i.n_output = static_cast<uint32_t>(s.outputs.size());
  i.n_input = static_cast<uint32_t>(s.inputs.size());
  i.sample_time_s = sample_time;
  i.input_min = ranges_.input_min.data();
  i.input_max = ranges_.input_max.data();
  i.input_safe = ranges_.input_safe.data();
  i.state_min = ranges_.state_min.data();
  i.state_max = ranges_.state_max.data();
  i.output_min = ranges_.output_min.data();
  i.output_max = ranges_.output_max.data();
  i.state_names = state_names_.pointers.data();
  i.state_units = state_units_.pointers.data();
  i.output_names = output_names_.pointers.data();
  i.output_units = output_units_.pointers.data();
  i.input_names = input_names_.pointers.data();
  i.input_units = input_units_.pointers.data();
  i.state_start = ranges_.state_start.data();
}

}  // namespace aidrl::fmu
