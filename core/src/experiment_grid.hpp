// The methods and units of an experiment: a [[method]]'s grid expanded into
// methods, the methods times the seeds into units, and the units of a shard.
// Plain text in, plain text out: the TOML is read by experiment_spec.cpp.
#pragma once

#include <aidrl/core/experiment.hpp>

#include <string>
#include <utility>
#include <vector>

namespace aidrl::detail {

/// One value of a grid axis, in the two spellings a method needs.
struct GridValue {
  std::string toml;   ///< the override's TOML text: "-0.5", "\"tanh\""
  std::string plain;  ///< for ids and labels, strings unquoted: "tanh"
};

/// One key of a [[method]] grid and the values it takes.
struct GridAxis {
  std::string key;  ///< "section.key"
  std::vector<GridValue> values;
};

/// What one [[method]] table says, before its grid is expanded.
struct MethodTemplate {
  std::string name;                                        ///< [[method]] name
  std::string manifest;                                    ///< absolute path
  std::vector<std::pair<std::string, std::string>> fixed;  ///< `set`: "section.key" -> TOML value text
  std::vector<GridAxis> axes;                              ///< `grid`, in key order
};

/// The methods of one [[method]]: one per point of the cross product of its
/// axes (the first axis varying fastest), or the method itself without a
/// grid. Ids are folder-safe; labels name the grid point.
std::vector<ExperimentMethod> expand_grid(const MethodTemplate &method);

}  // namespace aidrl::detail
