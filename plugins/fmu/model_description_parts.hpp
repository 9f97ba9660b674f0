/**
 * @file model_description_parts.hpp
 * What the FMI 2.0 and 3.0 readers of modelDescription.xml share: the
 * source text (to turn pugixml's offsets into line numbers), number
 * attributes and the errors, which always name the file and the line.
 */
#ifndef AIDRL_FMU_MODEL_DESCRIPTION_PARTS_HPP
#define AIDRL_FMU_MODEL_DESCRIPTION_PARTS_HPP

#include "model_description.hpp"

#include <pugixml.hpp>

#include <cstddef>
#include <optional>
#include <string>

namespace aidrl::fmu::detail {

/** The text being parsed and its name, for messages. */
struct XmlSource {
  const std::string &text;
  const std::string &file;

  /** The 1-based line of a byte offset into text. */
  int line_of(std::ptrdiff_t offset) const;
  /** The line of node's element. */
  int line_of(const pugi::xml_node &node) const { return line_of(node.offset_debug()); }
  /** Throws AIDRL_E_FORMAT "<file>:<line>: <what>". */
  [[noreturn]] void fail(const pugi::xml_node &node, const std::string &what) const;
  /** An optional number attribute; a malformed one fails. */
  std::optional<double> number(const pugi::xml_node &node, const char *name) const;
  /** A required unsigned integer attribute (a value reference, an index). */
  uint64_t unsigned_number(const pugi::xml_node &node, const char *name) const;
};

/** A unit or type definition of the file: name -> unit, min, max, nominal. */
struct TypeDefinition {
  std::string unit;
  std::optional<double> min, max, nominal;
};

/** Fills the attributes a variable takes from its declared type where it
 *  has none of its own. */
void apply_declared_type(Variable &v, const TypeDefinition &type);

/** The interface element (CoSimulation, ModelExchange) as InterfaceInfo. */
InterfaceInfo read_interface(const XmlSource &src, const pugi::xml_node &node);

/** Fills the DefaultExperiment values of md from root. */
void read_default_experiment(const XmlSource &src, const pugi::xml_node &root, ModelDescription &md);

/** The FMI 2.0 and FMI 3.0 readers (root is fmiModelDescription). */
void read_fmi2(const XmlSource &src, const pugi::xml_node &root, ModelDescription &md);
void read_fmi3(const XmlSource &src, const pugi::xml_node &root, ModelDescription &md);

}  // namespace aidrl::fmu::detail

#endif  // AIDRL_FMU_MODEL_DESCRIPTION_PARTS_HPP
