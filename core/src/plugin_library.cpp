#include <aidrl/core/errors.hpp>
#include <aidrl/core/manifest.hpp>
#include <aidrl/core/plugin_library.hpp>
#include <aidrl/core/quote.hpp>

#include <dlfcn.h>
#include <fcntl.h>
#include <grp.h>
#include <pwd.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>

namespace fs = std::filesystem;

#ifndef AIDRL_BUILD_PLUGIN_DIR
#define AIDRL_BUILD_PLUGIN_DIR ""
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

const char *origin_name(PluginOrigin origin) {
  switch (origin) {
    case PluginOrigin::command_line: return "--plugin-path";
    case PluginOrigin::manifest: return "manifest [plugins] path";
    case PluginOrigin::environment: return "AIDRL_PLUGIN_PATH";
    case PluginOrigin::build_tree: return "build tree";
    default: return "install prefix";
  }
}

const char *origin_key(PluginOrigin origin) {
  switch (origin) {
    case PluginOrigin::command_line: return "command_line";
    case PluginOrigin::manifest: return "manifest";
    case PluginOrigin::environment: return "environment";
    case PluginOrigin::build_tree: return "build_tree";
    default: return "install_prefix";
  }
}

bool is_plugin_name(const std::string &name) {
  if (name.empty() || name.size() > kMaxPluginName) return false;
  if (!((name[0] >= 'a' && name[0] <= 'z') || name[0] == '_')) return false;
  return std::all_of(name.begin(), name.end(),
                     [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; });
}

void check_plugin_name(const std::string &name, const std::string &context) {
  if (is_plugin_name(name)) return;
  throw PluginError(
      (context.empty() ? "" : context + ": ") + "plugin name " + aidrl::quoted(name) +
      " is not an identifier: a plugin name is lower case letters, digits and '_', not starting "
      "with a digit, at most " +
      std::to_string(kMaxPluginName) +
      " characters (its file is aidrl_<name>.so in a folder of the plugin search path)");
}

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
  const bool numeric =
      p->type == AIDRL_PARAM_REAL || p->type == AIDRL_PARAM_INT || p->type == AIDRL_PARAM_BOOL;
  if (p->type < AIDRL_PARAM_REAL || p->type > AIDRL_PARAM_INT_LIST)
    throw PluginError(at + " (" + p->name + "): unknown type " + std::to_string(p->type));
  if (numeric && !(p->flags & AIDRL_PARAM_FLAG_OPTIONAL) &&
      (std::isnan(p->default_value) || p->default_value < p->min_value || p->default_value > p->max_value))
    throw PluginError(at + " (" + p->name + "): default is outside [min, max]");
  if (p->doc == nullptr || p->unit == nullptr)
    throw PluginError(at + " (" + p->name + "): doc and unit must not be NULL (use \"\" for no unit)");
}

// ------------------------------------------------------------ trust
//
// dlopen() runs a library's constructors before aidrl can look at its
// descriptor, so loading a file is running it. A plugin is therefore loaded
// only when nobody but this process's user and root could have put it there
// or changed it: the file, its folder and every folder above it must be
// owned by the effective user or root and not writable by others (or by a
// group other than the owner's private group). A folder above may be
// writable when it has the sticky bit (/tmp): then only an entry's owner can
// rename or remove it.
//
// Time of check and time of use: the walk opens each folder with
// openat(parent, name, O_NOFOLLOW | O_DIRECTORY) from '/' down the canonical
// path and checks it with fstat(), so every check is of the folder actually
// walked into; the file is opened the same way (O_NOFOLLOW: a symbolic link
// is refused) and fstat()ed. dlopen() then opens the same canonical path
// again. Between the two, only someone who can write one of the folders just
// checked could swap the file or a folder for another, and the check has
// established that nobody but this user and root can. Loading through
// /proc/self/fd/N instead would need /proc and has a worse flaw: glibc
// matches an already loaded library by the path string first, so a reused
// descriptor number would hand back a different, earlier plugin.

struct Fd {
  int fd = -1;
  explicit Fd(int f) : fd(f) {}
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
  Fd(const Fd &) = delete;
  Fd &operator=(const Fd &) = delete;
  Fd(Fd &&o) noexcept : fd(o.fd) { o.fd = -1; }
  Fd &operator=(Fd &&o) noexcept {
    std::swap(fd, o.fd);
    return *this;
  }
};

// A path as messages show it: control bytes escaped, long paths kept whole.
std::string shown(const std::string &path) { return printable(path, PATH_MAX); }

std::string user_name(uid_t uid) {
  std::vector<char> buf(16384);
  passwd pw{};
  passwd *found = nullptr;
  if (getpwuid_r(uid, &pw, buf.data(), buf.size(), &found) == 0 && found != nullptr) return pw.pw_name;
  return "uid " + std::to_string(uid);
}

std::string group_name(gid_t gid) {
  std::vector<char> buf(65536);
  group gr{};
  group *found = nullptr;
  if (getgrgid_r(gid, &gr, buf.data(), buf.size(), &found) == 0 && found != nullptr) return gr.gr_name;
  return "gid " + std::to_string(gid);
}

// A user private group (the usual Linux scheme: umask 002, each user's own
// group) lets nobody else write: it is the owner's primary group, has the
// owner's name and no member but the owner.
bool is_private_group(uid_t owner, gid_t gid) {
  std::vector<char> pbuf(16384), gbuf(65536);
  passwd pw{};
  passwd *user = nullptr;
  group gr{};
  group *grp = nullptr;
  if (getpwuid_r(owner, &pw, pbuf.data(), pbuf.size(), &user) != 0 || user == nullptr) return false;
  if (getgrgid_r(gid, &gr, gbuf.data(), gbuf.size(), &grp) != 0 || grp == nullptr) return false;
  if (user->pw_gid != gid || std::strcmp(grp->gr_name, user->pw_name) != 0) return false;
  for (char **m = grp->gr_mem; m != nullptr && *m != nullptr; ++m)
    if (std::strcmp(*m, user->pw_name) != 0) return false;
  return true;
}

std::string mode_text(mode_t mode) {
  char text[8];
  std::snprintf(text, sizeof text, "%04o", static_cast<unsigned>(mode & 07777));
  return text;
}

// What a checked object is, for the message: "the file", "the folder /x",
// "the folder /x above it".
enum class Level { file, folder, above };

std::string subject(Level level, const std::string &path) {
  switch (level) {
    case Level::file: return "the file";
    case Level::folder: return "the folder " + shown(path);
    default: return "the folder " + shown(path) + " above it";
  }
}

// Throws unless st (of path, at level) is owned by the effective user or
// root and writable by nobody else. plugin is the file being loaded.
void check_owner_and_mode(const struct stat &st, Level level, const std::string &path,
                          const std::string &plugin) {
  const std::string refuse = "refusing to load " + shown(plugin) + ": " + subject(level, path);
  const uid_t me = geteuid();
  if (st.st_uid != me && st.st_uid != 0)
    throw PluginError(
        refuse + " is owned by " + user_name(st.st_uid) + ", not by you (" + user_name(me) +
        ") or root, so its owner can change what aidrl runs; move the plugin to a folder you own, "
        "or have it owned by you or root (chown " +
        user_name(me) + " " + shown(path) + ")");
  // Above the plugin's folder, a sticky folder (/tmp) is safe to write to:
  // others cannot rename or remove the entries they do not own.
  const bool sticky_above = level == Level::above && (st.st_mode & S_ISVTX) != 0;
  if ((st.st_mode & S_IWOTH) != 0 && !sticky_above)
    throw PluginError(refuse + " is writable by others (mode " + mode_text(st.st_mode) + "); chmod o-w " +
                      shown(path));
  if ((st.st_mode & S_IWGRP) != 0 && !sticky_above && !is_private_group(st.st_uid, st.st_gid))
    throw PluginError(refuse + " is writable by its group " + group_name(st.st_gid) + " (mode " +
                      mode_text(st.st_mode) + "); chmod g-w " + shown(path));
}

[[noreturn]] void fail_open(const std::string &plugin, const std::string &what, int err) {
  std::string why;
  if (err == ENOENT)
    why = "does not exist";
  else if (err == ELOOP)
    why =
        "is a symbolic link (or was replaced by one while it was checked); aidrl loads a plugin only from "
        "where it really is: copy the file there, or name the folder the link points to";
  else if (err == ENOTDIR)
    why = "is not a folder";
  else
    why = std::string("cannot be opened (") + std::strerror(err) + ")";
  throw PluginError("cannot load plugin '" + shown(plugin) + "': " + what + " " + why);
}

// O_PATH: a folder is walked through and fstat()ed, never read, so one that
// lets us search but not list (mode 0711) is walked as well.
#ifdef O_PATH
constexpr int kWalkFlags = O_PATH | O_DIRECTORY | O_CLOEXEC;
#else
constexpr int kWalkFlags = O_RDONLY | O_DIRECTORY | O_CLOEXEC;
#endif

// Opens the canonical folder dir from '/' down, checking each folder on the
// way (see above); returns a descriptor of dir.
Fd open_trusted_folder(const fs::path &dir, const std::string &plugin) {
  Fd current(::open("/", kWalkFlags));
  if (current.fd < 0) fail_open(plugin, "the root folder", errno);
  fs::path walked = "/";
  std::vector<fs::path> parts(std::next(dir.begin()), dir.end());  // dir is absolute: skip the root
  auto check = [&](const Fd &fd, Level level) {
    struct stat st {};
    if (::fstat(fd.fd, &st) != 0) fail_open(plugin, "the folder " + shown(walked.string()), errno);
    check_owner_and_mode(st, level, walked.string(), plugin);
  };
  check(current, parts.empty() ? Level::folder : Level::above);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    walked /= parts[i];
    Fd next(::openat(current.fd, parts[i].c_str(), kWalkFlags | O_NOFOLLOW));
    if (next.fd < 0) fail_open(plugin, "the folder " + shown(walked.string()), errno);
    check(next, i + 1 == parts.size() ? Level::folder : Level::above);
    current = std::move(next);
  }
  return current;
}

// The checked path dlopen() is to load (canonical folder + file name).
std::string trusted_plugin_file(const std::string &path) {
  const fs::path given(path);
  const std::string file = given.filename().string();
  if (file.empty() || file == "." || file == "..")
    throw PluginError("cannot load plugin '" + shown(path) + "': it names a folder, not a file");
  const fs::path parent = given.has_parent_path() ? given.parent_path() : fs::path(".");
  std::error_code ec;
  const fs::path dir = fs::canonical(parent, ec);
  if (ec) fail_open(path, "its folder " + shown(parent.string()), ec.value());
  const Fd folder = open_trusted_folder(dir, path);
  // O_NONBLOCK: a FIFO planted under the plugin's name must not hang the open.
  const Fd fd(::openat(folder.fd, file.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC));
  if (fd.fd < 0) fail_open(path, "the file", errno);
  struct stat st {};
  if (::fstat(fd.fd, &st) != 0) fail_open(path, "the file", errno);
  if (!S_ISREG(st.st_mode))
    throw PluginError("cannot load plugin '" + shown(path) + "': it is not a regular file");
  const std::string checked = (dir / file).string();
  check_owner_and_mode(st, Level::file, checked, path);
  return checked;
}

}  // namespace

void check_trusted_plugin(const std::string &path) { trusted_plugin_file(path); }

namespace {

// The library's entry point; a library without one is told apart from one
// built for another ABI major (it exports another version's entry).
aidrl_plugin_entry_fn find_entry(void *handle, const std::string &path) {
  auto entry = reinterpret_cast<aidrl_plugin_entry_fn>(dlsym(handle, AIDRL_PLUGIN_ENTRY_SYMBOL));
  if (entry != nullptr) return entry;
  for (int major = 2; major <= 9; ++major) {
    const std::string other = "aidrl_plugin_entry_v" + std::to_string(major);
    if (dlsym(handle, other.c_str()) != nullptr)
      throw PluginError("plugin '" + path + "' was built for aidrl plugin ABI " + std::to_string(major) +
                        " (it exports " + other + "), but this host speaks ABI " +
                        std::to_string(AIDRL_ABI_MAJOR) +
                        "; rebuild the plugin against this aidrl's plugin.h");
  }
  throw PluginError("'" + path +
                    "' is not an aidrl plugin: it exports no " AIDRL_PLUGIN_ENTRY_SYMBOL
                    " symbol (a plugin is built with aidrl_add_plugin() from aidrl's CMake package)");
}

// The descriptor the entry serves this host, if its size and ABI major fit.
const aidrl_plugin_descriptor *served_descriptor(aidrl_plugin_entry_fn entry, const std::string &path) {
  const aidrl_plugin_descriptor *d = entry(AIDRL_ABI_MINOR);
  if (d == nullptr)
    throw PluginError("plugin '" + path + "' refused to serve this host (its entry returned NULL for ABI " +
                      std::to_string(AIDRL_ABI_MAJOR) + "." + std::to_string(AIDRL_ABI_MINOR) + ")");
  if (d->struct_size < kDescriptorV1)
    throw PluginError("plugin '" + path + "': descriptor struct_size " + std::to_string(d->struct_size) +
                      " is smaller than ABI 1.0's " + std::to_string(kDescriptorV1) +
                      "; the plugin is broken");
  if (d->abi_major != AIDRL_ABI_MAJOR)
    throw PluginError("plugin '" + path + "' declares ABI major " + std::to_string(d->abi_major) +
                      ", this host speaks " + std::to_string(AIDRL_ABI_MAJOR) +
                      "; rebuild it against this aidrl");
  return d;
}

// Checks the descriptor's name, kind and texts; returns how errors name the
// plugin from here on: "plugin 'name' (path)".
std::string check_identity(const aidrl_plugin_descriptor &d, const std::string &path) {
  if (!valid_identifier(d.name))
    throw PluginError("plugin '" + path + "': its name must be lower case letters, digits and '_'");
  const std::string where = "plugin '" + std::string(d.name) + "' (" + path + ")";
  if (d.kind != AIDRL_KIND_PLANT && d.kind != AIDRL_KIND_PRIOR && d.kind != AIDRL_KIND_LEARNER)
    throw PluginError(where + ": unknown kind " + std::to_string(d.kind));
  if (d.version == nullptr || d.description == nullptr)
    throw PluginError(where + ": version and description must not be NULL");
  if (d.n_params > 0 && d.params == nullptr) throw PluginError(where + ": n_params > 0 but params is NULL");
  return where;
}

// The kind's function table: at least ABI 1.0's size, every mandatory
// function present.
void check_api_table(const aidrl_plugin_descriptor &d, const std::string &where) {
  if (d.api == nullptr) throw PluginError(where + ": api is NULL");
  const uint32_t api_size = *static_cast<const uint32_t *>(d.api);
  const uint32_t need = d.kind == AIDRL_KIND_PLANT   ? kPlantApiV1
                        : d.kind == AIDRL_KIND_PRIOR ? kPriorApiV1
                                                     : kLearnerApiV1;
  if (api_size < need)
    throw PluginError(where + ": its " + kind_name(d.kind) + " table has struct_size " +
                      std::to_string(api_size) + ", smaller than ABI 1.0's " + std::to_string(need));
  bool complete = true;
  if (d.kind == AIDRL_KIND_PLANT) {
    auto *a = static_cast<const aidrl_plant_api *>(d.api);
    complete = a->create && a->destroy && a->last_error && a->info && a->reset && a->step;
  } else if (d.kind == AIDRL_KIND_PRIOR) {
    auto *a = static_cast<const aidrl_prior_api *>(d.api);
    complete = a->create && a->destroy && a->last_error && a->reset && a->compute;
  } else {
    auto *a = static_cast<const aidrl_learner_api *>(d.api);
    complete = a->create && a->destroy && a->last_error && a->act && a->observe && a->update &&
               a->state_size && a->save_state && a->load_state;
  }
  if (!complete) throw PluginError(where + ": a mandatory function of its table is NULL");
}

}  // namespace

std::shared_ptr<PluginLibrary> PluginLibrary::open(const std::string &path) {
  const std::string checked = trusted_plugin_file(path);
  dlerror();
  void *handle = dlopen(checked.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char *why = dlerror();
    throw PluginError("cannot load plugin '" + path + "': " + (why ? why : "dlopen failed"));
  }
  std::shared_ptr<PluginLibrary> lib(new PluginLibrary());  // from here on it closes the handle on a throw
  lib->path_ = path;
  lib->handle_ = handle;
  const aidrl_plugin_descriptor *d = served_descriptor(find_entry(handle, path), path);
  const std::string where = check_identity(*d, path);
  lib->schema_.owner = std::string("plugin ") + d->name;
  for (uint32_t i = 0; i < d->n_params; ++i) {
    check_param(where, d->params[i], i);
    lib->schema_.params.push_back(d->params[i]);
  }
  check_api_table(*d, where);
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

PluginSearchPath PluginSearchPath::standard(const std::vector<std::string> &command_line,
                                            const std::vector<std::string> &manifest) {
  PluginSearchPath p;
  for (const std::string &d : command_line) p.append(d, PluginOrigin::command_line);
  for (const std::string &d : manifest) p.append(d, PluginOrigin::manifest);
  if (const char *env = std::getenv("AIDRL_PLUGIN_PATH")) {
    const std::string s(env);
    for (std::size_t start = 0; start <= s.size();) {
      std::size_t end = s.find(':', start);
      if (end == std::string::npos) end = s.size();
      const std::string item = s.substr(start, end - start);
      if (!item.empty()) p.append(item, PluginOrigin::environment);
      start = end + 1;
    }
  }
  const std::string lib_dir = core_library_dir();
  std::error_code ec;
  const bool in_build_tree =
      !lib_dir.empty() && *AIDRL_BUILD_CORE_DIR && fs::equivalent(lib_dir, AIDRL_BUILD_CORE_DIR, ec);
  if (in_build_tree && *AIDRL_BUILD_PLUGIN_DIR) p.append(AIDRL_BUILD_PLUGIN_DIR, PluginOrigin::build_tree);
  // The install's own folder is found from where this library lies, never
  // from a path compiled in: an install elsewhere (a scratch prefix, a
  // moved tree) must not pick up /usr/local's plugins, nor /usr's its.
  if (!in_build_tree && !lib_dir.empty())
    p.append((fs::path(lib_dir) / "aidrl" / "plugins").string(), PluginOrigin::install_prefix);
  return p;
}

std::vector<std::string> PluginSearchPath::dirs() const {
  std::vector<std::string> out;
  for (const PluginFolder &f : folders_) out.push_back(f.dir);
  return out;
}

void PluginSearchPath::append(const std::string &dir, PluginOrigin origin) {
  const bool known =
      std::any_of(folders_.begin(), folders_.end(), [&](const PluginFolder &f) { return f.dir == dir; });
  if (!known) folders_.push_back({dir, origin});
}

FoundPlugin PluginSearchPath::find(const std::string &name) const {
  check_plugin_name(name, "");
  const std::string file = plugin_file_name(name);
  for (const PluginFolder &folder : folders_) {
    const fs::path candidate = fs::path(folder.dir) / file;
    // symlink_status: a link or a non-file under the name is found here and
    // refused with its reason by PluginLibrary::open, not skipped silently.
    std::error_code ec;
    if (fs::exists(fs::symlink_status(candidate, ec))) return {candidate.string(), folder};
  }
  std::string msg =
      "plugin " + aidrl::quoted(name) + " not found: no " + printable(file) + " in the search path:";
  for (const PluginFolder &folder : folders_) {
    // A folder that is not there is the usual cause (a typo, an install elsewhere): say so.
    std::error_code ec;
    const fs::file_status st = fs::status(folder.dir, ec);
    const char *state = fs::is_directory(st) ? "" : fs::exists(st) ? "; not a directory" : "; does not exist";
    msg += "\n  " + shown(folder.dir) + "  (" + origin_name(folder.origin) + state + ")";
  }
  if (folders_.empty()) msg += "\n  (no folders)";
  std::vector<std::string> known;
  for (const FoundPlugin &f : list()) known.push_back(fs::path(f.path).stem().string().substr(6));
  const std::string hint = closest_match(name, known);
  if (!hint.empty()) msg += "\nDid you mean '" + hint + "'?";
  msg +=
      "\nThe manifest's folder is not searched: add a folder with --plugin-path DIR on the aidrl command line "
      "(repeatable), AIDRL_PLUGIN_PATH=DIR1:DIR2 in the environment or the manifest's [plugins] path = "
      "[\"DIR\"] (relative to the manifest), or install " +
      printable(file) + " into one of the folders above. 'aidrl plugins' lists the plugins found.";
  throw PluginError(msg);
}

std::vector<FoundPlugin> PluginSearchPath::list() const {
  std::vector<FoundPlugin> out;
  std::set<std::string> seen;
  for (const PluginFolder &folder : folders_) {
    std::error_code ec;
    std::vector<fs::path> files;
    for (fs::directory_iterator it(folder.dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string f = it->path().filename().string();
      const bool plugin_file = f.size() > 9 && f.rfind("aidrl_", 0) == 0 && it->path().extension() == ".so" &&
                               is_plugin_name(f.substr(6, f.size() - 9));
      if (plugin_file) files.push_back(it->path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path &f : files)
      if (seen.insert(f.filename().string()).second) out.push_back({f.string(), folder});
  }
  return out;
}

std::vector<std::string> manifest_plugin_dirs(const Manifest &manifest) {
  std::vector<std::string> dirs;
  if (!manifest.has_section("plugins")) return dirs;
  for (const std::string &key : manifest.keys("plugins"))
    if (key != "path")
      throw ManifestError(
          manifest.location("plugins", key) + ": [plugins] unknown key " + aidrl::quoted(key) +
          (closest_match(key, {"path"}).empty() ? "" : "; did you mean 'path'?") +
          " [plugins] takes one key: path = [\"folder\", ...], folders relative to the manifest");
  for (const std::string &dir : manifest.strings("plugins", "path")) {
    if (dir.empty())
      throw ManifestError(
          manifest.location("plugins", "path") +
          ": [plugins] path: an entry is empty; name a folder (\".\" for the manifest's own)");
    dirs.push_back(manifest.resolve_path(dir));
  }
  return dirs;
}

std::shared_ptr<PluginLibrary> load_plugin(const PluginSearchPath &path, const std::string &name,
                                           int32_t expected_kind, const std::string &context) {
  check_plugin_name(name, context);
  std::shared_ptr<PluginLibrary> lib;
  try {
    lib = PluginLibrary::open(path.find(name).path);
  } catch (const PluginError &e) {
    throw PluginError(context + ": " + e.what());
  }
  if (lib->name() != name)
    throw PluginError(context + ": file " + lib->path() + " calls itself '" + lib->name() + "', not '" +
                      name + "'; rename the file or fix the plugin's descriptor");
  if (expected_kind != 0 && lib->kind() != expected_kind)
    throw PluginError(context + ": plugin '" + name + "' is a " + kind_name(lib->kind()) +
                      ", but this section needs a " + kind_name(expected_kind));
  return lib;
}

}  // namespace aidrl
