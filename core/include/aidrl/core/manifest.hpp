/// @file manifest.hpp
/// A TOML manifest: one table per part ([plant], [prior], [learner], [task],
/// [training], [evaluation]). Sections are validated against their schema
/// when resolved, so every error can name the file, line and key.
#pragma once

#include <aidrl/core/params.hpp>

#include <memory>
#include <string>
#include <vector>

namespace toml {
inline namespace v3 {
class table;
}
}  // namespace toml

namespace aidrl {

/// A [low, high] range from a manifest table (e.g. a model ensemble).
struct ManifestRange {
  std::string name;  ///< key
  double lo = 0, hi = 0;
  int line = 0;  ///< manifest line
};

/// One list of numbers from a manifest, with the line it is on.
struct ManifestRow {
  std::vector<double> values;
  int line = 0;  ///< manifest line, 0 for a command-line override
};

/// A parsed manifest file.
class Manifest {
 public:
  /// Parses the file at path. Throws ManifestError (syntax, unknown
  /// section) or IoError (cannot read).
  static Manifest load(const std::string &path);
  /// Parses text as if it were the file display_path in folder base_dir.
  static Manifest parse(const std::string &text, const std::string &display_path,
                        const std::string &base_dir);

  Manifest(Manifest &&) noexcept;
  Manifest &operator=(Manifest &&) noexcept;
  Manifest(const Manifest &);
  ~Manifest();

  /// The file name used in messages.
  const std::string &path() const { return path_; }
  /// The folder relative paths in the manifest are resolved against.
  const std::string &base_dir() const { return base_dir_; }

  /// Whether the manifest has section name (a dotted name is a subtable,
  /// e.g. "prior.tuning_plant").
  bool has_section(const std::string &name) const;
  /// The "plugin" key of a section; throws ManifestError if missing.
  std::string plugin_of(const std::string &section) const;
  /// Validates section against schema and returns the values with defaults
  /// filled in. Keys in `reserved` (e.g. "plugin") are skipped. A missing
  /// section resolves to the defaults.
  ParamSet resolve(const std::string &section, const Schema &schema,
                   const std::vector<std::string> &reserved = {"plugin"}) const;

  /// The entries of table section.key, each a [low, high] list. Empty when
  /// absent; throws ManifestError for anything else.
  std::vector<ManifestRange> ranges(const std::string &section, const std::string &key) const;
  /// The keys of section, in file order; empty when it is absent.
  std::vector<std::string> keys(const std::string &section) const;
  /// The strings of the list section.key; empty when absent. Throws
  /// ManifestError (file:line) when it is not a list of strings.
  std::vector<std::string> strings(const std::string &section, const std::string &key) const;
  /// The numbers of section.key as rows (e.g. [tracking] setpoints): one
  /// number or a flat list is one row, a list of lists one row per inner
  /// list. Empty when absent. Throws ManifestError (file:line) for anything
  /// else: a string, a list mixing numbers and lists, a deeper nesting.
  std::vector<ManifestRow> number_rows(const std::string &section, const std::string &key) const;
  /// "file:line" of section.key (or the file name), for messages.
  std::string location(const std::string &section, const std::string &key) const;

  /// Sets section.key from TOML value text ("3", "[1,2]", "\"x\""), as a
  /// command-line override; the value is validated when resolved. The
  /// manifest's own value of the key, if any, is validated then too: an
  /// override never hides an invalid manifest.
  void set_override(const std::string &section, const std::string &key, const std::string &value_text);

  /// A path from the manifest made absolute against base_dir().
  std::string resolve_path(const std::string &relative) const;

 private:
  Manifest();
  std::string path_;
  std::string base_dir_;
  std::unique_ptr<toml::table> root_;
  /// The file's values that set_override() replaced, by section and key,
  /// with their source lines: validated by resolve() like the others.
  std::unique_ptr<toml::table> shadowed_;
};

/// The section names a manifest may hold.
const std::vector<std::string> &manifest_sections();

/// Writes a manifest with every section's resolved values (defaults made
/// explicit), so a run folder records exactly what ran.
struct ResolvedSection {
  std::string name;      ///< section name
  std::string plugin;    ///< "" for core sections
  const Schema *schema;  ///< for the comments (units)
  ParamSet values;       ///< resolved values
  std::string extra;     ///< TOML lines the core adds (e.g. an ensemble table)
};
/// The TOML text of a resolved manifest.
std::string format_resolved_manifest(const std::vector<ResolvedSection> &sections,
                                     const std::string &header_comment);

}  // namespace aidrl
