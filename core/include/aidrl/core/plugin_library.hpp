/// @file plugin_library.hpp
/// Finding plugins on the search path, loading them with dlopen and checking
/// their descriptor against the ABI before anything else touches them.
#pragma once

#include <aidrl/core/params.hpp>
#include <aidrl/plugin.h>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace aidrl {

/// A loaded plugin shared object. Stays loaded while any instance created
/// from it lives (instances hold a shared_ptr to it).
class PluginLibrary {
 public:
  /// Loads the shared object at path and validates its descriptor. Before
  /// dlopen() runs any of its code, the file and every folder above it must
  /// be trusted (see check_trusted_plugin()). Throws PluginError with a
  /// message that says what is wrong and how to fix it.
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

/// Why a folder is on the plugin search path. Only folders someone asked
/// for are searched: the manifest's own folder and the current folder are
/// never searched implicitly, since anyone who can write there could plant
/// an aidrl_<name>.so whose constructor runs on dlopen().
enum class PluginOrigin {
  command_line,   ///< --plugin-path (or SessionOptions::plugin_dirs, the C API's caller)
  manifest,       ///< the manifest's [plugins] path
  environment,    ///< AIDRL_PLUGIN_PATH
  build_tree,     ///< the plugins built next to this core
  install_prefix  ///< the plugins installed with this core: <libdir>/aidrl/plugins beside libaidrl_core.so
};
/// Text for an origin, as `aidrl plugins` shows it ("--plugin-path",
/// "manifest [plugins] path", "AIDRL_PLUGIN_PATH", "build tree", "install prefix").
const char *origin_name(PluginOrigin origin);
/// A stable key for an origin, for JSON ("command_line", "manifest", ...).
const char *origin_key(PluginOrigin origin);

/// A folder of the search path and why it is there.
struct PluginFolder {
  std::string dir;
  PluginOrigin origin;
};

/// A plugin file found on the search path, with the folder it was found in.
struct FoundPlugin {
  std::string path;
  PluginFolder folder;
};

/// The longest plugin name (its file name aidrl_<name>.so stays far below
/// NAME_MAX, and a message can quote it whole).
inline constexpr std::size_t kMaxPluginName = 64;
/// Whether name can be a plugin's name: [a-z_][a-z0-9_]*, at most
/// kMaxPluginName characters. Plugin names become file names, so anything
/// else ('/', "..") is refused before any file is looked at.
bool is_plugin_name(const std::string &name);
/// Throws PluginError unless is_plugin_name(name); the message quotes the
/// name escaped and says what a name may hold. context prefixes it.
void check_plugin_name(const std::string &name, const std::string &context);

/// Where plugins are looked for, in order: the --plugin-path folders, the
/// manifest's [plugins] path, each folder of AIDRL_PLUGIN_PATH
/// (':'-separated), then the folder of this core's own plugins: the build
/// tree's for a core that runs from the build tree, else the install's
/// (<libdir>/aidrl/plugins, found from where libaidrl_core.so lies, so a
/// moved install still finds its own). No other folder is compiled in: a
/// plugin installed anywhere else must be named by one of the first three.
/// The first folder holding aidrl_<name>.so wins.
class PluginSearchPath {
 public:
  /// The path a command searches: command_line folders (relative to the
  /// current folder), then manifest folders (already absolute), then
  /// AIDRL_PLUGIN_PATH, then the build tree's or the install's own plugin
  /// folder (one of the two, never both).
  static PluginSearchPath standard(const std::vector<std::string> &command_line = {},
                                   const std::vector<std::string> &manifest = {});
  /// The folders with their origins, in search order.
  const std::vector<PluginFolder> &folders() const { return folders_; }
  /// The folders, in search order.
  std::vector<std::string> dirs() const;
  /// Adds a folder at the end (a folder already on the path keeps its place).
  void append(const std::string &dir, PluginOrigin origin);
  /// The file that implements plugin name (aidrl_<name>.so) in the first
  /// folder that has it. Throws PluginError for a name that is not an
  /// identifier (before any file access) and when no folder has it (the
  /// message lists the folders searched).
  FoundPlugin find(const std::string &name) const;
  /// Every aidrl_*.so on the path; a name found twice is listed once (the
  /// first one wins, as for find).
  std::vector<FoundPlugin> list() const;

 private:
  std::vector<PluginFolder> folders_;
};

class Manifest;
/// The folders of the manifest's [plugins] path, made absolute against the
/// manifest's folder; empty when it has none. Throws ManifestError (file:line)
/// for an unknown key in [plugins], a path that is not a list of non-empty
/// strings.
std::vector<std::string> manifest_plugin_dirs(const Manifest &manifest);

/// The file name a plugin called name has ("aidrl_name.so").
std::string plugin_file_name(const std::string &name);

/// Throws PluginError unless the plugin file at path may be loaded: it is a
/// regular file (not a symbolic link), and neither it, nor its folder, nor
/// any folder above is writable by others or by a group other than its
/// owner's private group (folders with the sticky bit, such as /tmp, may be),
/// or owned by someone other than this process's effective user or root.
/// The message says which, and the command that fixes it, as ssh does for
/// keys: "refusing to load /x/aidrl_foo.so: the folder /x is writable by
/// others (mode 0777); chmod o-w /x".
void check_trusted_plugin(const std::string &path);

/// Finds and opens a plugin of the expected kind (AIDRL_KIND_*, or 0 for any).
/// `context` is prefixed to messages (e.g. "examples/p_prior.toml: [plant]").
/// The name is checked (check_plugin_name) before any file is looked at.
std::shared_ptr<PluginLibrary> load_plugin(const PluginSearchPath &path, const std::string &name,
                                           int32_t expected_kind, const std::string &context);

}  // namespace aidrl
