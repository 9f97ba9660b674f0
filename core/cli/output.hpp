// How commands print figures: text for people, or one JSON object with the
// same key names in every command (mean_return, mean_abs_error_cm, ...).
#pragma once

#include <aidrl/core/evaluation.hpp>

#include <nlohmann/json.hpp>

#include <string>

namespace aidrl::cli {

/// The evaluation figures as JSON (keys shared by every command).
nlohmann::json eval_json(const EvalResult &e);
/// One line of evaluation figures for people.
std::string eval_text(const EvalResult &e);
/// Prints a JSON object on stdout.
void print_json(const nlohmann::json &j);

}  // namespace aidrl::cli
