#include <aidrl/core/components.hpp>
#include <aidrl/core/errors.hpp>
#include <aidrl/core/manifest.hpp>
#include <aidrl/core/plugin_host.hpp>

#include <algorithm>
#include <cstdio>

namespace aidrl {

// ---------------------------------------------------------------- log

void LogRecorder::log(int level, const std::string &, const std::string &message) {
  std::lock_guard<std::mutex> lock(mutex_);
  lines_.push_back({level, message});
}

std::vector<LogLine> LogRecorder::lines() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return lines_;
}

std::string LogRecorder::text() const {
  std::string all;
  for (const LogLine &line : lines()) all += line.text + "\n";
  return all;
}

bool LogRecorder::contains(const std::string &needle) const {
  const std::vector<LogLine> all = lines();
  return std::any_of(all.begin(), all.end(),
                     [&](const LogLine &line) { return line.text.find(needle) != std::string::npos; });
}

void LogRecorder::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  lines_.clear();
}

// ---------------------------------------------------------------- services

namespace detail {

// The core's HostServices (parameter lookup, the logger, the clock), behind
// an aidrl_host of its own whose callbacks forward to it: only
// stop_requested() differs, to count the polls and to stop after n of them.
class InstanceServices {
 public:
  explicit InstanceServices(PluginHost &owner)
      : owner_(owner), core_(owner.library().name(), owner.params(), &owner.log(), &owner.stop_) {
    host_ = *core_.host();
    host_.ctx = this;
    host_.log = &log;
    host_.param_real = &param_real;
    host_.param_text = &param_text;
    host_.param_list = &param_list;
    host_.monotonic_ns = &monotonic_ns;
    host_.stop_requested = &stop_requested;
  }
  const aidrl_host *host() const { return &host_; }

 private:
  static const aidrl_host &core(void *ctx) { return *static_cast<InstanceServices *>(ctx)->core_.host(); }
  static void log(void *ctx, int32_t level, const char *message) {
    core(ctx).log(core(ctx).ctx, level, message);
  }
  static aidrl_status param_real(void *ctx, const char *name, double *value) {
    return core(ctx).param_real(core(ctx).ctx, name, value);
  }
  static aidrl_status param_text(void *ctx, const char *name, char *buf, uint32_t cap, uint32_t *needed) {
    return core(ctx).param_text(core(ctx).ctx, name, buf, cap, needed);
  }
  static aidrl_status param_list(void *ctx, const char *name, double *values, uint32_t cap, uint32_t *count) {
    return core(ctx).param_list(core(ctx).ctx, name, values, cap, count);
  }
  static int64_t monotonic_ns(void *ctx) { return core(ctx).monotonic_ns(core(ctx).ctx); }
  static int32_t stop_requested(void *ctx) {
    PluginHost &owner = static_cast<InstanceServices *>(ctx)->owner_;
    const int64_t polls = ++owner.stop_polls_;
    const int64_t after = owner.stop_after_polls_.load();
    if (after > 0 && polls >= after) return 1;
    return core(ctx).stop_requested(core(ctx).ctx);
  }

  PluginHost &owner_;
  HostServices core_;
  aidrl_host host_{};
};

void InstanceServicesDeleter::operator()(InstanceServices *services) const noexcept { delete services; }

const aidrl_host *host_of(const InstanceServices &services) noexcept { return services.host(); }

}  // namespace detail

// ---------------------------------------------------------------- host

PluginHost::PluginHost(const std::string &path)
    : lib_(PluginLibrary::open(path)), params_(ParamSet::defaults(lib_->schema())) {}

static std::shared_ptr<PluginLibrary> find_in(const std::string &name,
                                              const std::vector<std::string> &folders) {
  PluginSearchPath path;
  for (const std::string &folder : folders) path.append(folder, PluginOrigin::command_line);
  return load_plugin(path, name, 0, "plugin host");
}

PluginHost::PluginHost(const std::string &name, const std::vector<std::string> &folders)
    : lib_(find_in(name, folders)), params_(ParamSet::defaults(lib_->schema())) {}

PluginHost::~PluginHost() = default;

template <class Api>
static const Api &table_of(const PluginLibrary &lib, int32_t kind) {
  if (lib.kind() != kind)
    throw PluginError("plugin '" + lib.name() + "' (" + lib.path() + ") is a " + kind_name(lib.kind()) +
                      ", not a " + kind_name(kind));
  return *static_cast<const Api *>(lib.descriptor().api);
}

const aidrl_plant_api &PluginHost::plant_api() const {
  return table_of<aidrl_plant_api>(*lib_, AIDRL_KIND_PLANT);
}
const aidrl_prior_api &PluginHost::prior_api() const {
  return table_of<aidrl_prior_api>(*lib_, AIDRL_KIND_PRIOR);
}
const aidrl_learner_api &PluginHost::learner_api() const {
  return table_of<aidrl_learner_api>(*lib_, AIDRL_KIND_LEARNER);
}

// ---------------------------------------------------------------- parameters

// text as TOML value text: a bare STRING gets quotes (escaped as a TOML
// basic string), a bare list gets brackets; anything else is taken as TOML.
static std::string toml_value_text(const aidrl_param_info *p, const std::string &text) {
  if (p == nullptr) return text;
  const bool quoted = !text.empty() && (text.front() == '"' || text.front() == '\'');
  if (p->type == AIDRL_PARAM_STRING && !quoted) {
    std::string out = "\"";
    for (const char c : text) {
      if (c == '"' || c == '\\') {
        out += '\\';
        out += c;
      } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
        char escaped[8];
        std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
        out += escaped;
      } else {
        out += c;
      }
    }
    return out + "\"";
  }
  const bool list = p->type == AIDRL_PARAM_REAL_LIST || p->type == AIDRL_PARAM_INT_LIST;
  if (list && (text.empty() || text.front() != '[')) return "[" + text + "]";
  return text;
}

void PluginHost::set(const std::string &name, const std::string &text) {
  auto previous_overrides = overrides_;
  auto previous_erased = erased_;
  overrides_.emplace_back(name, toml_value_text(lib_->schema().find(name), text));
  erased_.erase(std::remove(erased_.begin(), erased_.end(), name), erased_.end());
  try {
    resolve_overrides();
  } catch (...) {
    overrides_ = std::move(previous_overrides);  // a refused value leaves the others as they were
    erased_ = std::move(previous_erased);
    throw;
  }
}

void PluginHost::set(const std::string &name, double value) {
  const aidrl_param_info *p = lib_->schema().find(name);
  if (p != nullptr && p->type == AIDRL_PARAM_BOOL) {
    set(name, std::string(value != 0.0 ? "true" : "false"));
    return;
  }
  char text[32];
  if (p != nullptr && p->type == AIDRL_PARAM_INT)
    std::snprintf(text, sizeof text, "%lld", static_cast<long long>(value));
  else
    std::snprintf(text, sizeof text, "%.17g", value);
  // TOML reads "2" as an integer, which a REAL parameter refuses: %.17g
  // writes 2.0 so, hence the ".0" ("inf", "nan" and "1e+30" are reals).
  std::string toml(text);
  if (p != nullptr && p->type == AIDRL_PARAM_REAL && toml.find_first_of(".eEn") == std::string::npos)
    toml += ".0";
  set(name, toml);
}

void PluginHost::erase(const std::string &name) {
  if (std::find(erased_.begin(), erased_.end(), name) == erased_.end()) erased_.push_back(name);
  resolve_overrides();
}

// The values are resolved as a manifest section holding the overrides, so
// they are validated (and their messages worded) exactly as a manifest's.
void PluginHost::resolve_overrides() {
  const std::string section = kind_name(lib_->kind());
  Manifest manifest = Manifest::parse("", "plugin '" + lib_->name() + "'", ".");
  for (const auto &[name, text] : overrides_) manifest.set_override(section, name, text);
  ParamSet resolved = manifest.resolve(section, lib_->schema(), {});
  ParamSet kept;
  for (const auto &[name, value] : resolved.values())
    if (std::find(erased_.begin(), erased_.end(), name) == erased_.end()) kept.set(name, value);
  params_ = std::move(kept);
}

// ---------------------------------------------------------------- instances

detail::InstanceServicesPtr PluginHost::make_services() {
  return detail::InstanceServicesPtr(new detail::InstanceServices(*this));
}

namespace {

constexpr uint32_t kCreateErrorCapacity = 1024;

// The outcome of a create() call as a PluginInstance: success without an
// instance is a broken plugin, reported as AIDRL_E_INTERNAL.
template <class Api, class Handle>
PluginInstance<Api, Handle> created(const Api &api, detail::InstanceServicesPtr services, aidrl_status status,
                                    Handle *handle, const char *error) {
  if (status < 0)
    return {api, std::move(services), status, nullptr, error[0] != '\0' ? error : "(no message)"};
  if (handle == nullptr)
    return {api, std::move(services), AIDRL_E_INTERNAL, nullptr, "create returned success but no instance"};
  return {api, std::move(services), status, handle, ""};
}

}  // namespace

PlantInstance PluginHost::create_plant() {
  const aidrl_plant_api &api = plant_api();
  detail::InstanceServicesPtr services = make_services();
  char error[kCreateErrorCapacity] = "";
  aidrl_plant *handle = nullptr;
  const aidrl_status status = api.create(detail::host_of(*services), &handle, error, sizeof error);
  return created(api, std::move(services), status, handle, error);
}

PriorInstance PluginHost::create_prior(const aidrl_plant_info &plant) {
  const aidrl_prior_api &api = prior_api();
  detail::InstanceServicesPtr services = make_services();
  char error[kCreateErrorCapacity] = "";
  aidrl_prior *handle = nullptr;
  const aidrl_status status = api.create(detail::host_of(*services), &plant, &handle, error, sizeof error);
  return created(api, std::move(services), status, handle, error);
}

LearnerInstance PluginHost::create_learner(const aidrl_learner_config &config) {
  const aidrl_learner_api &api = learner_api();
  detail::InstanceServicesPtr services = make_services();
  char error[kCreateErrorCapacity] = "";
  aidrl_learner *handle = nullptr;
  const aidrl_status status = api.create(detail::host_of(*services), &config, &handle, error, sizeof error);
  return created(api, std::move(services), status, handle, error);
}

}  // namespace aidrl
