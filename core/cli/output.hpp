// How commands print figures: text for people, or one JSON object with the
// same key names in every command (mean_return, mean_abs_error, ...). Keys
// carry no unit; the plant's units stand beside the figures
// ("output_unit", "input_unit") and in every line of text.
#pragma once

#include <aidrl/core/components.hpp>
#include <aidrl/core/evaluation.hpp>

#include <aidrl/core/units.hpp>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace aidrl::cli {

using aidrl::common_unit;
using aidrl::unit_suffix;

/// {"output_unit": .., "input_unit": ..} of plant (common_unit of each).
nlohmann::json unit_json(const PlantInfo &plant);
/// The evaluation figures as JSON (keys shared by every command): the
/// summed figures, output_unit and input_unit, and with several outputs
/// "outputs": one object per output (name, unit, its own figures).
nlohmann::json eval_json(const EvalResult &e, const PlantInfo &plant);
/// One line of evaluation figures for people, in the plant's units; with
/// several outputs, each output's mean |e| after the summed one.
std::string eval_text(const EvalResult &e, const PlantInfo &plant);
/// Prints a JSON object on stdout.
void print_json(const nlohmann::json &j);

}  // namespace aidrl::cli
