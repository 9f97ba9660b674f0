/**
 * @file model_description.cpp
 * Loading modelDescription.xml and the parts both FMI versions share.
 */
#include "model_description.hpp"

#include "model_description_parts.hpp"

#include <aidrl/sdk/error.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

using aidrl::sdk::Error;

namespace aidrl::fmu {
namespace detail {

int XmlSource::line_of(std::ptrdiff_t offset) const {
  if (offset < 0) return 0;
  const auto end = text.begin() + std::min<std::ptrdiff_t>(offset, static_cast<std::ptrdiff_t>(text.size()));
  return 1 + static_cast<int>(std::count(text.begin(), end, '\n'));
}

void XmlSource::fail(const pugi::xml_node &node, const std::string &what) const {
  throw Error(AIDRL_E_FORMAT, file + ":" + std::to_string(line_of(node)) + ": " + what);
}

std::optional<double> XmlSource::number(const pugi::xml_node &node, const char *name) const {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) return std::nullopt;
  const char *s = a.value();
  char *end = nullptr;
  errno = 0;
  const double v = std::strtod(s, &end);
  if (end == s || *end != '\0' || errno == ERANGE)
    fail(node, std::string("attribute ") + name + "=\"" + s + "\" of <" + node.name() + "> is not a number");
  return v;
}

uint64_t XmlSource::unsigned_number(const pugi::xml_node &node, const char *name) const {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) fail(node, std::string("<") + node.name() + "> has no " + name + " attribute");
  const char *s = a.value();
  char *end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(s, &end, 10);
  if (end == s || *end != '\0' || errno == ERANGE || *s == '-')
    fail(node, std::string("attribute ") + name + "=\"" + s + "\" of <" + node.name() +
                   "> is not an unsigned integer");
  return v;
}

void apply_declared_type(Variable &v, const TypeDefinition &type) {
  if (v.unit.empty()) v.unit = type.unit;
  if (!v.min) v.min = type.min;
  if (!v.max) v.max = type.max;
  if (!v.nominal) v.nominal = type.nominal;
}

InterfaceInfo read_interface(const XmlSource &src, const pugi::xml_node &node) {
  InterfaceInfo info;
  if (!node) return info;
  info.present = true;
  info.model_identifier = node.attribute("modelIdentifier").value();
  if (info.model_identifier.empty())
    src.fail(node, std::string("<") + node.name() + "> has no modelIdentifier (the shared library's name)");
  info.can_handle_variable_step = node.attribute("canHandleVariableCommunicationStepSize").as_bool(false);
  info.needs_execution_tool = node.attribute("needsExecutionTool").as_bool(false);
  return info;
}

void read_default_experiment(const XmlSource &src, const pugi::xml_node &root, ModelDescription &md) {
  const pugi::xml_node de = root.child("DefaultExperiment");
  if (!de) return;
  md.default_start_time = src.number(de, "startTime");
  md.default_stop_time = src.number(de, "stopTime");
  md.default_tolerance = src.number(de, "tolerance");
  md.default_step_size = src.number(de, "stepSize");
}

}  // namespace detail

const Variable *ModelDescription::find(const std::string &name) const {
  for (const Variable &v : variables)
    if (v.name == name) return &v;
  return nullptr;
}

ModelDescription parse_model_description(const std::string &text, const std::string &file) {
  const detail::XmlSource src{text, file};
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
  if (!parsed)
    throw Error(AIDRL_E_FORMAT, file + ":" + std::to_string(src.line_of(parsed.offset)) +
                                    ": malformed XML: " + parsed.description() +
                                    "; the FMU's model description is broken: re-export the FMU");
  const pugi::xml_node root = doc.child("fmiModelDescription");
  if (!root) {
    const pugi::xml_node first = doc.first_child();
    src.fail(first, std::string("the root element is <") + first.name() +
                        ">, not <fmiModelDescription>: not an FMI model description");
  }
  ModelDescription md;
  md.file = file;
  md.fmi_version = root.attribute("fmiVersion").value();
  md.model_name = root.attribute("modelName").value();
  if (md.fmi_version == "2.0") {
    md.fmi_major = 2;
    detail::read_fmi2(src, root, md);
  } else if (md.fmi_version.rfind("3.", 0) == 0) {
    md.fmi_major = 3;
    detail::read_fmi3(src, root, md);
  } else {
    src.fail(root,
             "fmiVersion=\"" + md.fmi_version + "\" is not supported; aidrl reads FMI 2.0 and 3.0 FMUs");
  }
  detail::read_default_experiment(src, root, md);
  if (!md.co_simulation.present && !md.model_exchange.present)
    src.fail(root, "the FMU offers neither <CoSimulation> nor <ModelExchange>");
  return md;
}

ModelDescription read_model_description(const std::string &folder) {
  const std::string file = folder + "/modelDescription.xml";
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw Error(AIDRL_E_FORMAT,
                "cannot read '" + file + "': " + std::strerror(errno) + "; the FMU has no model description");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_model_description(text.str(), file);
}

}  // namespace aidrl::fmu
