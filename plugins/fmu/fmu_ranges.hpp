/**
 * @file fmu_ranges.hpp
 * The plant's ranges, names and units from the selected FMU variables,
 * with the manifest's overrides, and the aidrl_plant_info over them.
 *
 * Defaults (docs/fmu-plants.md):
 *  - input_min / input_max: the input's min / max; required from one side.
 *  - input_safe: the input's start value when inside [min, max], else min.
 *  - state and output ranges: lower = min, or (max - 2*nominal) when only
 *    max is given, or 0; upper = max, or lower + 2*nominal (nominal defaults
 *    to 1, as in FMI).
 *  - state_start: the state's start value, else the middle of its range.
 */
#ifndef AIDRL_FMU_FMU_RANGES_HPP
#define AIDRL_FMU_FMU_RANGES_HPP

#include "fmu_config.hpp"
#include "variable_selection.hpp"

#include <aidrl/plugin.h>

#include <string>
#include <vector>

namespace aidrl::fmu {

/** The ranges of every selected variable, in the lists' order. */
struct PlantRanges {
  std::vector<double> input_min, input_max, input_safe;
  std::vector<double> state_min, state_max, output_min, output_max;
  std::vector<double> state_start;
};

/** The ranges for selection with config's overrides. Throws
 *  aidrl::sdk::Error on a list of the wrong length, an empty range, a
 *  missing input bound. */
PlantRanges resolve_ranges(const Selection &selection, const FmuConfig &config);

/** An aidrl_plant_info of run-time sizes and the arrays it points to. Not
 *  copyable (the info points into it). */
class PlantInfoVectors {
 public:
  PlantInfoVectors(const Selection &selection, PlantRanges ranges, double sample_time);
  PlantInfoVectors(const PlantInfoVectors &) = delete;
  PlantInfoVectors &operator=(const PlantInfoVectors &) = delete;

  const aidrl_plant_info &info() const { return info_; }
  const PlantRanges &ranges() const { return ranges_; }

 private:
  struct Texts {
    std::vector<std::string> text;
    std::vector<const char *> pointers;
    void assign(std::vector<std::string> from);
  };
  PlantRanges ranges_;
  Texts state_names_, state_units_, output_names_, output_units_, input_names_, input_units_;
  aidrl_plant_info info_{};
};

}  // namespace aidrl::fmu

#endif  // AIDRL_FMU_FMU_RANGES_HPP
