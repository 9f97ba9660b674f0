/**
 * @file model_description_fmi3.cpp
 * The FMI 3.0 reader: one element per variable (Float64, Int32, ...),
 * Float64Type definitions, and the states behind
 * ModelStructure/ContinuousStateDerivative (by value reference).
 */
#include "model_description_parts.hpp"

#include <map>

namespace aidrl::fmu::detail {
namespace {

std::map<std::string, TypeDefinition> fmi3_types(const XmlSource &src, const pugi::xml_node &root) {
  std::map<std::string, TypeDefinition> types;
  for (const pugi::xml_node &t : root.child("TypeDefinitions").children("Float64Type")) {
    TypeDefinition def;
    def.unit = t.attribute("unit").value();
    def.min = src.number(t, "min");
    def.max = src.number(t, "max");
    def.nominal = src.number(t, "nominal");
    types[t.attribute("name").value()] = def;
  }
  return types;
}

Variable fmi3_variable(const XmlSource &src, const pugi::xml_node &e,
                       const std::map<std::string, TypeDefinition> &types) {
  Variable v;
  v.line = src.line_of(e);
  v.name = e.attribute("name").value();
  if (v.name.empty()) src.fail(e, std::string("a <") + e.name() + "> variable has no name");
  v.value_reference = static_cast<uint32_t>(src.unsigned_number(e, "valueReference"));
  v.causality = e.attribute("causality").as_string("local");
  v.type = e.name();
  v.variability =
      e.attribute("variability").as_string(v.type.rfind("Float", 0) == 0 ? "continuous" : "discrete");
  v.initial = e.attribute("initial").value();
  // An array variable cannot be one entry of the host's vectors.
  if (e.child("Dimension")) v.type += " array";
  if (v.type != "Float64") return v;
  v.start = src.number(e, "start");
  v.min = src.number(e, "min");
  v.max = src.number(e, "max");
  v.nominal = src.number(e, "nominal");
  v.unit = e.attribute("unit").value();
  v.declared_type = e.attribute("declaredType").value();
  if (e.attribute("derivative")) v.derivative_of = src.unsigned_number(e, "derivative") + 1;
  if (!v.declared_type.empty()) {
    const auto t = types.find(v.declared_type);
    if (t == types.end())
      src.fail(e, "variable '" + v.name + "' declares type '" + v.declared_type +
                      "', which <TypeDefinitions> does not define");
    apply_declared_type(v, t->second);
  }
  return v;
}

std::size_t index_of_reference(const XmlSource &src, const pugi::xml_node &at, const ModelDescription &md,
                               uint64_t vr) {
  for (std::size_t i = 0; i < md.variables.size(); ++i)
    if (md.variables[i].value_reference == vr && md.variables[i].is_real()) return i;
  src.fail(at, "no Float64 variable has valueReference " + std::to_string(vr));
}

void fmi3_states(const XmlSource &src, const pugi::xml_node &root, ModelDescription &md) {
  const pugi::xml_node ms = root.child("ModelStructure");
  for (const pugi::xml_node &d : ms.children("ContinuousStateDerivative")) {
    const Variable &der =
        md.variables[index_of_reference(src, d, md, src.unsigned_number(d, "valueReference"))];
    if (der.derivative_of == 0) src.fail(d, "the derivative '" + der.name + "' has no derivative attribute");
    md.continuous_states.push_back(index_of_reference(src, d, md, der.derivative_of - 1));
  }
  for (const pugi::xml_node &e : ms.children("EventIndicator")) {
    (void)e;
    ++md.n_event_indicators;
  }
}

}  // namespace

void read_fmi3(const XmlSource &src, const pugi::xml_node &root, ModelDescription &md) {
  md.token = root.attribute("instantiationToken").value();
  if (md.token.empty())
    src.fail(root, "<fmiModelDescription> has no instantiationToken (FMI 3.0 requires one)");
  md.co_simulation = read_interface(src, root.child("CoSimulation"));
  md.model_exchange = read_interface(src, root.child("ModelExchange"));
  const auto types = fmi3_types(src, root);
  const pugi::xml_node vars = root.child("ModelVariables");
  if (!vars) src.fail(root, "<fmiModelDescription> has no <ModelVariables>");
  for (const pugi::xml_node &e : vars.children()) {
    if (e.type() != pugi::node_element) continue;
    md.variables.push_back(fmi3_variable(src, e, types));
  }
  fmi3_states(src, root, md);
}

}  // namespace aidrl::fmu::detail
