#include <aidrl/core/errors.hpp>
#include <aidrl/core/plugin_library.hpp>

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <set>

namespace fs = std::filesystem;

#ifndef AIDRL_BUILD_PLUGIN_DIR
#define AIDRL_BUILD_PLUGIN_DIR ""
#endif
#ifndef AIDRL_INSTALL_PLUGIN_DIR
#define AIDRL_INSTALL_PLUGIN_DIR ""
#endif
#ifndef AIDRL_BUILD_CORE_DIR
#define AIDRL_BUILD_CORE_DIR ""
#endif

namespace aidrl {

const char *kind_name(int32_t kind) {
  switch (kind) {
    case AIDRL_KIND_PLANT: return "plant";
    case AIDRL_KIND_PRIOR: return "prior";
    case AIDRL_KIND_LEARNER: return "learner";
    default: return "unknown kind";
  }
}

std::string plugin_file_name(const std::string &name) { return "aidrl_" + name + ".so"; }

namespace {

bool valid_identifier(const char *s) {
  if (s == nullptr || *s == '\0') return false;
  for (const char *c = s; *c; ++c)
    if (!((*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') || *c == '_')) return false;
  return true;
}

// The v1.0 size of each table: a plugin may declare more (a later minor), never less.
constexpr uint32_t kDescriptorV1 = offsetof(aidrl_plugin_descriptor, api) + sizeof(void *);
constexpr uint32_t kParamV1 = offsetof(aidrl_param_info, flags) + sizeof(uint32_t);
constexpr uint32_t kPlantApiV1 = offsetof(aidrl_plant_api, set_param) + sizeof(void *);
constexpr uint32_t kPriorApiV1 = offsetof(aidrl_prior_api, get_param) + sizeof(void *);
constexpr uint32_t kLearnerApiV1 = offsetof(aidrl_learner_api, load_state) + sizeof(void *);

void check_param(const std::string &where, const aidrl_param_info *p, uint32_t index) {
  const std::string at = where + ": parameter " + std::to_string(index);
  if (p == nullptr) throw PluginError(at + " is NULL in the schema");
  if (p->struct_size < kParamV1)
    throw PluginError(at + ": struct_size " + std::to_string(p->struct_size) + " is smaller than ABI 1.0's " +
                      std::to_string(kParamV1));
  if (!valid_identifier(p->name)) throw PluginError(at + ": name must be lower case letters, digits and '_'");
  const bool numeric = p->type == AIDRL_PARAM_REAL || p->type == AIDRL_PARAM_INT || p->type == AIDRL_PARAM_BOOL;
  if (p->type < AIDRL_PARAM_REAL || p->type > AIDRL_PARAM_INT_LIST)
    throw PluginError(at + " (" + p->name + "): unknown type " + std::to_string(p->type));
  if (numeric && !(p->flags & AIDRL_PARAM_FLAG_OPTIONAL) &&
      (std::isnan(p->default_value) || p->default_value < p->min_value || p->default_value > p->max_value))
    throw PluginError(at + " (" + p->name + "): default is outside [min, max]");
  if (p->doc == nullptr || p->unit == nullptr)
    throw PluginError(at + " (" + p->name + "): doc and unit must not be NULL (use \"\" for no unit)");
}

}  // namespace

std::shared_ptr<PluginLibrary> PluginLibrary::open(const std::string &path) {
  dlerror();
  void *handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char *why = dlerror();
    throw PluginError("cannot load plugin '" + path + "': " + (why ? why : "dlopen failed") +
                      (fs::exists(path) ? "" : " (the file does not exist)"));
  }
  std::shared_ptr<PluginLibrary> lib(new PluginLibrary());
  lib->path_ = path;
  lib->handle_ = handle;

  auto entry = reinterpret_cast<aidrl_plugin_entry_fn>(dlsym(handle, AIDRL_PLUGIN_ENTRY_SYMBOL));
  if (entry == nullptr) {
    for (int major = 2; major <= 9; ++major) {
      const std::string other = "aidrl_plugin_entry_v" + std::to_string(major);
      if (dlsym(handle, other.c_str()) != nullptr)
        throw PluginError("plugin '" + path + "' was built for aidrl plugin ABI " + std::to_string(major) +
                          " (it exports " + other + "), but this host speaks ABI " +
                          std::to_string(AIDRL_ABI_MAJOR) + "; rebuild the plugin against this aidrl's plugin.h");
    }
    throw PluginError("'" + path + "' is not an aidrl plugin: it exports no " AIDRL_PLUGIN_ENTRY_SYMBOL
                      " symbol (a plugin is built with aidrl_add_plugin() from aidrl's CMake package)");
  }
  const aidrl_plugin_descriptor *d = entry(AIDRL_ABI_MINOR);
  if (d == nullptr)
    throw PluginError("plugin '" + path + "' refused to serve this host (its entry returned NULL for ABI " +
                      std::to_string(AIDRL_ABI_MAJOR) + "." + std::to_string(AIDRL_ABI_MINOR) + ")");
  if (d->struct_size < kDescriptorV1)
    throw PluginError("plugin '" + path + "': descriptor struct_size " + std::to_string(d->struct_size) +
                      " is smaller than ABI 1.0's " + std::to_string(kDescriptorV1) + "; the plugin is broken");
  if (d->abi_major != AIDRL_ABI_MAJOR)
    throw PluginError("plugin '" + path + "' declares ABI major " + std::to_string(d->abi_major) +
                      ", this host speaks " + std::to_string(AIDRL_ABI_MAJOR) + "; rebuild it against this aidrl");
  if (!valid_identifier(d->name))
    throw PluginError("plugin '" + path + "': its name must be lower case letters, digits and '_'");
  const std::string where = "plugin '" + std::string(d->name) + "' (" + path + ")";
  if (d->kind != AIDRL_KIND_PLANT && d->kind != AIDRL_KIND_PRIOR && d->kind != AIDRL_KIND_LEARNER)
    throw PluginError(where + ": unknown kind " + std::to_string(d->kind));
  if (d->version == nullptr || d->description == nullptr)
    throw PluginError(where + ": version and description must not be NULL");
  if (d->n_params > 0 && d->params == nullptr) throw PluginError(where + ": n_params > 0 but params is NULL");
  lib->schema_.owner = std::string("plugin ") + d->name;
  for (uint32_t i = 0; i < d->n_params; ++i) {
    check_param(where, d->params[i], i);
    lib->schema_.params.push_back(d->params[i]);
  }
  if (d->api == nullptr) throw PluginError(where + ": api is NULL");
  const uint32_t api_size = *static_cast<const uint32_t *>(d->api);
  const uint32_t need = d->kind == AIDRL_KIND_PLANT ? kPlantApiV1 : d->kind == AIDRL_KIND_PRIOR ? kPriorApiV1 : kLearnerApiV1;
  if (api_size < need)
    throw PluginError(where + ": its " + kind_name(d->kind) + " table has struct_size " + std::to_string(api_size) +
                      ", smaller than ABI 1.0's " + std::to_string(need));
  bool complete = true;
  if (d->kind == AIDRL_KIND_PLANT) {
    auto *a = static_cast<const aidrl_plant_api *>(d->api);
    complete = a->create && a->destroy && a->last_error && a->info && a->reset && a->step;
  } else if (d->kind == AIDRL_KIND_PRIOR) {
    auto *a = static_cast<const aidrl_prior_api *>(d->api);
    complete = a->create && a->destroy && a->last_error && a->reset && a->compute;
  } else {
    auto *a = static_cast<const aidrl_learner_api *>(d->api);
    complete = a->create && a->destroy && a->last_error && a->act && a->observe && a->update && a->state_size &&
               a->save_state && a->load_state;
  }
  if (!complete) throw PluginError(where + ": a mandatory function of its table is NULL");
  lib->descriptor_ = d;
  lib->abi_minor_ = std::min<uint32_t>(d->abi_minor, AIDRL_ABI_MINOR);
  return lib;
}

PluginLibrary::~PluginLibrary() {
  // Plugins are left mapped on purpose when AIDRL_KEEP_PLUGINS is set, so a
  // leak checker can still symbolise their frames.
  if (handle_ != nullptr && std::getenv("AIDRL_KEEP_PLUGINS") == nullptr) dlclose(handle_);
}

// The folder libaidrl_core.so was loaded from: plugins are found relative
// to it, so an installed tree can be moved, and the build tree's plugins are
// searched only by a core that runs from the build tree.
static std::string core_library_dir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void *>(&core_library_dir), &info) == 0 || info.dli_fname == nullptr) return {};
  std::error_code ec;
  fs::path lib = fs::canonical(info.dli_fname, ec);
  return ec ? std::string() : lib.parent_path().string();
}

PluginSearchPath PluginSearchPath::standard(const std::string &manifest_dir) {
  PluginSearchPath p;
  if (!manifest_dir.empty()) {
    p.append(manifest_dir);
    p.append((fs::path(manifest_dir) / "plugins").string());
  }
  if (const char *env = std::getenv("AIDRL_PLUGIN_PATH")) {
    std::string s(env), item;
    for (std::size_t start = 0; start <= s.size();) {
      std::size_t end = s.find(':', start);
      if (end == std::string::npos) end = s.size();
      item = s.substr(start, end - start);
      if (!item.empty()) p.append(item);
      start = end + 1;
    }
  }
  const std::string lib_dir = core_library_dir();
  std::error_code ec;
  const bool in_build_tree = !lib_dir.empty() && *AIDRL_BUILD_CORE_DIR &&
                             fs::equivalent(lib_dir, AIDRL_BUILD_CORE_DIR, ec);
  if (in_build_tree && *AIDRL_BUILD_PLUGIN_DIR) p.append(AIDRL_BUILD_PLUGIN_DIR);
  if (!in_build_tree && !lib_dir.empty()) p.append((fs::path(lib_dir) / "aidrl" / "plugins").string());
  if (*AIDRL_INSTALL_PLUGIN_DIR) p.append(AIDRL_INSTALL_PLUGIN_DIR);
  return p;
}

void PluginSearchPath::append(const std::string &dir) {
  if (std::find(dirs_.begin(), dirs_.end(), dir) == dirs_.end()) dirs_.push_back(dir);
}

std::string PluginSearchPath::find(const std::string &name) const {
  const std::string file = plugin_file_name(name);
  for (const std::string &dir : dirs_) {
    fs::path candidate = fs::path(dir) / file;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
  }
  std::string msg = "plugin '" + name + "' not found: no " + file + " in the search path:";
  for (const std::string &dir : dirs_) msg += "\n  " + dir;
  std::vector<std::string> known;
  for (const std::string &f : list()) {
    std::string stem = fs::path(f).stem().string();
    known.push_back(stem.substr(6));
  }
  std::string hint = closest_match(name, known);
  if (!hint.empty()) msg += "\nDid you mean '" + hint + "'?";
  msg += "\nRun 'aidrl plugins' to list the plugins found, or add a folder with AIDRL_PLUGIN_PATH.";
  throw PluginError(msg);
}

std::vector<std::string> PluginSearchPath::list() const {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const std::string &dir : dirs_) {
    std::error_code ec;
    std::vector<fs::path> files;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string f = it->path().filename().string();
      if (f.rfind("aidrl_", 0) == 0 && it->path().extension() == ".so") files.push_back(it->path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path &f : files)
      if (seen.insert(f.filename().string()).second) out.push_back(f.string());
  }
  return out;
}

std::shared_ptr<PluginLibrary> load_plugin(const PluginSearchPath &path, const std::string &name,
                                           int32_t expected_kind, const std::string &context) {
  std::shared_ptr<PluginLibrary> lib;
  try {
    lib = PluginLibrary::open(path.find(name));
  } catch (const PluginError &e) {
    throw PluginError(context + ": " + e.what());
  }
  if (lib->name() != name)
    throw PluginError(context + ": file " + lib->path() + " calls itself '" + lib->name() + "', not '" + name +
                      "'; rename the file or fix the plugin's descriptor");
  if (expected_kind != 0 && lib->kind() != expected_kind)
    throw PluginError(context + ": plugin '" + name + "' is a " + kind_name(lib->kind()) + ", but this section needs a " +
                      kind_name(expected_kind));
  return lib;
}

}  // namespace aidrl
