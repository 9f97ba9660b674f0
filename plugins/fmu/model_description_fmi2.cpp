/**
 * @file model_description_fmi2.cpp
 * The FMI 2.0 reader: ScalarVariable elements with one type child,
 * SimpleType definitions, and the states behind ModelStructure/Derivatives.
 */
#include "model_description_parts.hpp"

#include <map>

namespace aidrl::fmu::detail {
namespace {

std::map<std::string, TypeDefinition> fmi2_types(const XmlSource &src, const pugi::xml_node &root) {
  std::map<std::string, TypeDefinition> types;
  for (const pugi::xml_node &t : root.child("TypeDefinitions").children("SimpleType")) {
    const pugi::xml_node real = t.child("Real");
    if (!real) continue;
    TypeDefinition def;
    def.unit = real.attribute("unit").value();
    def.min = src.number(real, "min");
    def.max = src.number(real, "max");
    def.nominal = src.number(real, "nominal");
    types[t.attribute("name").value()] = def;
  }
  return types;
}

Variable fmi2_variable(const XmlSource &src, const pugi::xml_node &sv,
                       const std::map<std::string, TypeDefinition> &types) {
  Variable v;
  v.line = src.line_of(sv);
  v.name = sv.attribute("name").value();
  if (v.name.empty()) src.fail(sv, "a <ScalarVariable> has no name");
  v.value_reference = static_cast<uint32_t>(src.unsigned_number(sv, "valueReference"));
  v.causality = sv.attribute("causality").as_string("local");
  v.variability = sv.attribute("variability").as_string("continuous");
  v.initial = sv.attribute("initial").value();
  const pugi::xml_node typed = sv.first_child();
  if (!typed) src.fail(sv, "variable '" + v.name + "' has no type element (<Real>, <Integer>, ...)");
  v.type = typed.name();
  if (v.type != "Real") return v;
  v.start = src.number(typed, "start");
  v.min = src.number(typed, "min");
  v.max = src.number(typed, "max");
  v.nominal = src.number(typed, "nominal");
  v.unit = typed.attribute("unit").value();
  v.declared_type = typed.attribute("declaredType").value();
  if (typed.attribute("derivative")) v.derivative_of = src.unsigned_number(typed, "derivative");
  if (!v.declared_type.empty()) {
    const auto t = types.find(v.declared_type);
    if (t == types.end())
      src.fail(typed, "variable '" + v.name + "' declares type '" + v.declared_type +
                          "', which <TypeDefinitions> does not define");
    apply_declared_type(v, t->second);
  }
  return v;
}

/** The states of the Derivatives listed in ModelStructure, in order. */
void fmi2_states(const XmlSource &src, const pugi::xml_node &root, ModelDescription &md) {
  for (const pugi::xml_node &u : root.child("ModelStructure").child("Derivatives").children("Unknown")) {
    const uint64_t index = src.unsigned_number(u, "index");
    if (index == 0 || index > md.variables.size())
      src.fail(u, "Derivatives lists index " + std::to_string(index) + ", but there are " +
                      std::to_string(md.variables.size()) + " variables (indices start at 1)");
    const Variable &der = md.variables[index - 1];
    if (der.derivative_of == 0 || der.derivative_of > md.variables.size())
      src.fail(u, "the derivative '" + der.name +
                      "' names no state (its derivative attribute is missing or "
                      "out of range)");
    md.continuous_states.push_back(static_cast<std::size_t>(der.derivative_of - 1));
  }
}

}  // namespace

void read_fmi2(const XmlSource &src, const pugi::xml_node &root, ModelDescription &md) {
  md.token = root.attribute("guid").value();
  if (md.token.empty()) src.fail(root, "<fmiModelDescription> has no guid (FMI 2.0 requires one)");
  if (root.attribute("numberOfEventIndicators"))
    md.n_event_indicators = static_cast<uint32_t>(src.unsigned_number(root, "numberOfEventIndicators"));
  md.co_simulation = read_interface(src, root.child("CoSimulation"));
  md.model_exchange = read_interface(src, root.child("ModelExchange"));
  const auto types = fmi2_types(src, root);
  const pugi::xml_node vars = root.child("ModelVariables");
  if (!vars) src.fail(root, "<fmiModelDescription> has no <ModelVariables>");
  for (const pugi::xml_node &sv : vars.children("ScalarVariable"))
    md.variables.push_back(fmi2_variable(src, sv, types));
  fmi2_states(src, root, md);
}

}  // namespace aidrl::fmu::detail
