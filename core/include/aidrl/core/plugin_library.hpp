/// @file plugin_library.hpp
/// Finding plugins on the search path, loading them with dlopen and checking
/// their descriptor against the ABI before anything else touches them.
#pragma once

#include <aidrl/core/params.hpp>
#include <aidrl/plugin.h>

#include <memory>
#include <string>
#include <vector>

namespace aidrl {

/// A loaded plugin shared object. Stays loaded while any instance created
/// from it lives (instances hold a shared_ptr to it).
class PluginLibrary {
 public:
  /// Loads the shared object at path and validates its descriptor. Throws
  /// PluginError with a message that says what is wrong and how to fix it.
  static std::shared_ptr<PluginLibrary> open(const std::string &path);
  ~PluginLibrary();
  PluginLibrary(const PluginLibrary &) = delete;
  PluginLibrary &operator=(const PluginLibrary &) = delete;

  /// The file it was loaded from.
  const std::string &path() const { return path_; }
  /// The validated descriptor.
  const aidrl_plugin_descriptor &descriptor() const { return *descriptor_; }
  /// The ABI minor both sides use.
  uint32_t abi_minor() const { return abi_minor_; }
  /// The parameter schema as a Schema.
  const Schema &schema() const { return schema_; }
  /// The plugin's name.
  std::string name() const { return descriptor_->name; }
  /// The kind (AIDRL_KIND_*).
  int32_t kind() const { return descriptor_->kind; }

 private:
  PluginLibrary() = default;
  std::string path_;
  void *handle_ = nullptr;
  const aidrl_plugin_descriptor *descriptor_ = nullptr;
  uint32_t abi_minor_ = 0;
  Schema schema_;
};

/// Text for a kind ("plant", "prior", "learner").
const char *kind_name(int32_t kind);

/// Where plugins are looked for, in order: the manifest's folder (and its
/// plugins/ subfolder), each folder of AIDRL_PLUGIN_PATH (':'-separated),
/// the build tree, the install prefix.
class PluginSearchPath {
 public:
  /// The default path, with manifest_dir first when given.
  static PluginSearchPath standard(const std::string &manifest_dir = "");
  /// The folders, in search order.
  const std::vector<std::string> &dirs() const { return dirs_; }
  /// Adds a folder at the end.
  void append(const std::string &dir);
  /// The file that implements plugin name (aidrl_<name>.so) in the first
  /// folder that has it. Throws PluginError listing the folders searched.
  std::string find(const std::string &name) const;
  /// Every aidrl_*.so on the path; a name found twice is listed once (the
  /// first one wins, as for find).
  std::vector<std::string> list() const;

 private:
  std::vector<std::string> dirs_;
};

/// The file name a plugin called name has ("aidrl_name.so").
std::string plugin_file_name(const std::string &name);

/// Finds and opens a plugin of the expected kind (AIDRL_KIND_*, or 0 for any).
/// `context` is prefixed to messages (e.g. "examples/p_prior.toml: [plant]").
std::shared_ptr<PluginLibrary> load_plugin(const PluginSearchPath &path, const std::string &name,
                                           int32_t expected_kind, const std::string &context);

}  // namespace aidrl
