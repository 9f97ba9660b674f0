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

/// An output file of a command. Default output files are never replaced
/// silently: a file at a default path (one the user did not name) is
/// refused before anything runs, so a rig is not driven for an hour only to
/// fail at the end; --force replaces it. A path given on the command line
/// is the user's choice: it is replaced, and the summary says so.
struct OutputFile {
  std::string path;
  bool given = false;    ///< named on the command line
  bool existed = false;  ///< a file was there when the command started
};
/// Records whether f exists, and throws Error for a file at the default
/// path without --force (option: "--out", "--csv"). An empty path is no file.
void claim_output(OutputFile &f, bool force, const char *option);
/// " (replaced the file that was there)" when f existed, else "".
std::string replaced_note(const OutputFile &f);

}  // namespace aidrl::cli
