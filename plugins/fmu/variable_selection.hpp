/**
 * @file variable_selection.hpp
 * The manifest's lists of FMU variables (inputs, outputs, states,
 * parameters) resolved against the model description, with the checks of
 * causality, variability and type each role needs, and the model's own
 * names suggested on a typo.
 */
#ifndef AIDRL_FMU_VARIABLE_SELECTION_HPP
#define AIDRL_FMU_VARIABLE_SELECTION_HPP

#include "model_description.hpp"

#include <string>
#include <utility>
#include <vector>

namespace aidrl::fmu {

/** The manifest's text of each list, as written. */
struct SelectionText {
  std::string inputs, outputs, states, parameters;
};

/** The resolved variables (pointers into the model description). */
struct Selection {
  std::vector<const Variable *> inputs, outputs, states;
  std::vector<std::pair<const Variable *, double>> parameters;
};

/** "u1, u2" -> {"u1", "u2"}: split at commas outside brackets (FMI names
 *  may hold "a[1,2]"), blanks trimmed; empty items are errors. */
std::vector<std::string> split_names(const std::string &list, const char *key);

/** "c1 = 0.0019, k = 0.12" -> {{"c1", 0.0019}, {"k", 0.12}}. */
std::vector<std::pair<std::string, double>> parse_assignments(const std::string &text);

/** "; did you mean 'x1' or 'x2'?" for the names of candidates closest to
 *  name (edit distance), or "" if none is close. */
std::string did_you_mean(const std::string &name, const std::vector<std::string> &candidates);

/** Resolves and checks every list. Throws aidrl::sdk::Error
 *  (AIDRL_E_INVALID_ARG) naming the manifest key, the variable, what is
 *  wrong and what would fit. */
Selection select_variables(const ModelDescription &md, const SelectionText &text);

}  // namespace aidrl::fmu

#endif  // AIDRL_FMU_VARIABLE_SELECTION_HPP
