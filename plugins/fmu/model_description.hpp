/**
 * @file model_description.hpp
 * What aidrl reads from an FMU's modelDescription.xml (FMI 2.0 or 3.0):
 * the version, the interfaces offered, the default experiment and the
 * variables with their attributes, units resolved through declaredType.
 */
#ifndef AIDRL_FMU_MODEL_DESCRIPTION_HPP
#define AIDRL_FMU_MODEL_DESCRIPTION_HPP

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aidrl::fmu {

/** One model variable. Only Real (FMI 2) and Float64 (FMI 3) variables can
 *  be selected; others are kept with their type so that a message can say
 *  why they are refused. */
struct Variable {
  std::string name;
  uint32_t value_reference = 0;
  std::string causality;    ///< "input", "output", "parameter", "local", ... (default "local")
  std::string variability;  ///< "continuous", "fixed", "tunable", ... (default "continuous")
  std::string initial;      ///< "exact", "approx", "calculated", or "" (not given)
  std::string type;         ///< "Real" / "Float64", or the other type's element name
  std::optional<double> start, min, max, nominal;
  std::string unit;           ///< own or the declared type's ("" if none)
  std::string declared_type;  ///< "" if none
  /** FMI 2: the 1-based index of the state this is the derivative of (0:
   *  none); FMI 3: the value reference of that state, plus one (0: none). */
  uint64_t derivative_of = 0;
  int line = 0;  ///< of its element in modelDescription.xml

  /** Whether the variable is a Real / Float64. */
  bool is_real() const { return type == "Real" || type == "Float64"; }
};

/** One interface (co-simulation or model exchange) the FMU offers. */
struct InterfaceInfo {
  bool present = false;
  std::string model_identifier;  ///< the shared library's base name
  bool can_handle_variable_step = false;
  bool needs_execution_tool = false;
};

/** The parsed modelDescription.xml. */
struct ModelDescription {
  std::string file;         ///< the path it was read from, for messages
  int fmi_major = 0;        ///< 2 or 3
  std::string fmi_version;  ///< as written ("2.0", "3.0")
  std::string model_name;
  std::string token;  ///< FMI 2 guid, FMI 3 instantiationToken
  InterfaceInfo co_simulation, model_exchange;
  std::optional<double> default_step_size, default_start_time, default_stop_time, default_tolerance;
  std::vector<Variable> variables;
  /** FMI 2: numberOfEventIndicators. */
  uint32_t n_event_indicators = 0;
  /** Model exchange: the continuous states, in the order of
   *  fmi2GetContinuousStates (indices into variables). */
  std::vector<std::size_t> continuous_states;

  /** The variable called name, or NULL. */
  const Variable *find(const std::string &name) const;
};

/** Reads folder/modelDescription.xml. Throws aidrl::sdk::Error
 *  (AIDRL_E_FORMAT) naming the file and the line for anything malformed or
 *  of an FMI version other than 2.0 or 3.0. */
ModelDescription read_model_description(const std::string &folder);

/** Parses text as the modelDescription.xml at file (the name is used only
 *  in messages). */
ModelDescription parse_model_description(const std::string &text, const std::string &file);

}  // namespace aidrl::fmu

#endif  // AIDRL_FMU_MODEL_DESCRIPTION_HPP
