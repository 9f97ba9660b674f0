/// @file units.hpp
/// How the host names the unit of a figure: every unit comes from the
/// plant's info, and a figure summed over signals of different units says
/// so instead of borrowing one of them.
#pragma once

#include <string>
#include <vector>

namespace aidrl {

/// The unit of a figure summed over signals with these units: their common
/// unit, "mixed" when they differ, "" when there are none.
std::string common_unit(const std::vector<std::string> &units);

/// What follows a number in text: " cm" (a space and the unit),
/// " (mixed units)" for "mixed", or "" for a dimensionless figure.
std::string unit_suffix(const std::string &unit);

}  // namespace aidrl
