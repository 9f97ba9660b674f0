#include <aidrl/core/components.hpp>
#include <aidrl/core/errors.hpp>

#include <chrono>
#include <cmath>
#include <cstring>

namespace aidrl {

// ---------------------------------------------------------------- services

HostServices::HostServices(std::string source, ParamSet params, Logger *logger, const StopFlag *stop)
    : source_(std::move(source)), params_(std::move(params)), logger_(logger), stop_(stop) {
  host_.struct_size = sizeof(aidrl_host);
  host_.abi_minor = AIDRL_ABI_MINOR;
  host_.ctx = this;
  host_.log = &log_cb;
  host_.param_real = &real_cb;
  host_.param_text = &text_cb;
  host_.param_list = &list_cb;
  host_.monotonic_ns = &clock_cb;
  host_.stop_requested = &stop_cb;
}

void HostServices::log_cb(void *ctx, int32_t level, const char *message) {
  auto *self = static_cast<HostServices *>(ctx);
  if (self->logger_ != nullptr && message != nullptr) {
    try {
      self->logger_->log(level, self->source_, message);
    } catch (...) {  // a callback never throws into a plugin
    }
  }
}

static const ParamValue *lookup(void *ctx, const char *name) {
  if (name == nullptr) return nullptr;
  auto &values = static_cast<HostServices *>(ctx)->params().values();
  auto it = values.find(name);
  return it == values.end() ? nullptr : &it->second;
}

aidrl_status HostServices::real_cb(void *ctx, const char *name, double *value) {
  if (value == nullptr) return AIDRL_E_INVALID_ARG;
  const ParamValue *v = lookup(ctx, name);
  if (v == nullptr) return AIDRL_E_DISCARD;
  if (v->type != AIDRL_PARAM_REAL && v->type != AIDRL_PARAM_INT && v->type != AIDRL_PARAM_BOOL)
    return AIDRL_E_INVALID_ARG;
  *value = v->number;
  return AIDRL_OK;
}

aidrl_status HostServices::text_cb(void *ctx, const char *name, char *buf, uint32_t cap, uint32_t *needed) {
  const ParamValue *v = lookup(ctx, name);
  if (v == nullptr) return AIDRL_E_DISCARD;
  if (v->type != AIDRL_PARAM_STRING) return AIDRL_E_INVALID_ARG;
  const auto n = static_cast<uint32_t>(v->text.size());
  if (needed != nullptr) *needed = n;
  if (buf == nullptr || cap == 0) return AIDRL_INCOMPLETE;
  const uint32_t copy = n < cap - 1 ? n : cap - 1;
  std::memcpy(buf, v->text.data(), copy);
  buf[copy] = '\0';
  return copy < n ? AIDRL_INCOMPLETE : AIDRL_OK;
}

aidrl_status HostServices::list_cb(void *ctx, const char *name, double *values, uint32_t cap,
                                   uint32_t *count) {
  const ParamValue *v = lookup(ctx, name);
  if (v == nullptr) return AIDRL_E_DISCARD;
  if (v->type != AIDRL_PARAM_REAL_LIST && v->type != AIDRL_PARAM_INT_LIST) return AIDRL_E_INVALID_ARG;
  const auto n = static_cast<uint32_t>(v->list.size());
  if (count != nullptr) *count = n;
  const uint32_t copy = n < cap ? n : cap;
  if (values != nullptr)
    for (uint32_t i = 0; i < copy; ++i) values[i] = v->list[i];
  return copy < n ? AIDRL_INCOMPLETE : AIDRL_OK;
}

int64_t HostServices::clock_cb(void *) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

int32_t HostServices::stop_cb(void *ctx) {
  const StopFlag *stop = static_cast<HostServices *>(ctx)->stop_;
  return stop != nullptr && stop->load(std::memory_order_relaxed) ? 1 : 0;
}

// ---------------------------------------------------------------- helpers

namespace {

// The one prefix of a plugin's error text: "<kind> '<name>': <call> failed
// with <STATUS>: <text>". Plugins write only what is wrong and how to fix it
// (plugin.h); everything else wraps this message without prefixing it again.
std::string describe_failure(const PluginLibrary &lib, const char *call, aidrl_status s, const char *text) {
  std::string msg = std::string(kind_name(lib.kind())) + " '" + lib.name() + "': " + call + " failed with " +
                    status_name(s);
  if (text != nullptr && *text) msg += ": " + std::string(text);
  return msg;
}

std::vector<double> copy_array(const double *p, uint32_t n) {
  return p == nullptr ? std::vector<double>(n, 0.0) : std::vector<double>(p, p + n);
}

std::vector<std::string> copy_names(const char *const *p, uint32_t n, const char *fallback) {
  std::vector<std::string> out;
  for (uint32_t i = 0; i < n; ++i)
    out.push_back(p != nullptr && p[i] != nullptr ? p[i] : std::string(fallback) + std::to_string(i + 1));
  return out;
}

// The nominal start state: declared by an ABI 1.1 plant (state_start), else
// the middle of each nominal state range, a state the plant admits that is
// not a guess at "empty" or "zero" (0 °C is no start for a heater).
bool declares_start_state(const aidrl_plant_info &raw) {
  return AIDRL_STRUCT_HAS(&raw, aidrl_plant_info, state_start) && raw.state_start != nullptr;
}

std::vector<double> start_state_of(const aidrl_plant_info &raw) {
  if (declares_start_state(raw)) return copy_array(raw.state_start, raw.n_state);
  std::vector<double> middle(raw.n_state, 0.0);
  if (raw.state_min != nullptr && raw.state_max != nullptr)
    for (uint32_t i = 0; i < raw.n_state; ++i) middle[i] = 0.5 * (raw.state_min[i] + raw.state_max[i]);
  return middle;
}

// An error status is negative; unknown negative codes are errors too.
inline bool failed(aidrl_status s) { return s < 0; }

constexpr uint32_t kErrCap = 1024;

// A create() that fails must not hand back an instance; one that succeeds
// must. The instance is adopted before anything else can throw.
template <class Owner, class Instance>
void adopt_created(Owner &owner, const PluginLibrary &lib, aidrl_status s, Instance *created,
                   const char *err) {
  if (!failed(s)) owner.adopt(created);
  if (failed(s) || created == nullptr) {
    const aidrl_status code = failed(s) ? s : AIDRL_E_INTERNAL;
    throw PluginCallError(code, describe_failure(lib, "create", code, err));
  }
}

}  // namespace

namespace detail {

void close_instance(const aidrl_plant_api &api, const HostServices &services,
                    aidrl_plant *instance) noexcept {
  if (api.safe_stop != nullptr) {
    const aidrl_status s = api.safe_stop(instance);
    if (failed(s) && services.logger() != nullptr) {
      try {
        const char *why = api.last_error(instance);
        services.logger()->log(AIDRL_LOG_ERROR, services.source(),
                               std::string("safe_stop failed while closing the plant (") + status_name(s) +
                                   ")" + (why != nullptr && *why ? ": " + std::string(why) : std::string()));
      } catch (...) {  // closing never throws
      }
    }
  }
  api.destroy(instance);
}

void close_instance(const aidrl_prior_api &api, const HostServices &, aidrl_prior *instance) noexcept {
  api.destroy(instance);
}

void close_instance(const aidrl_learner_api &api, const HostServices &, aidrl_learner *instance) noexcept {
  api.destroy(instance);
}

}  // namespace detail

// ---------------------------------------------------------------- plant

Plant::Plant(std::shared_ptr<PluginLibrary> lib, ParamSet params, Logger *logger, const StopFlag *stop)
    : lib_(std::move(lib)),
      api_(static_cast<const aidrl_plant_api *>(lib_->descriptor().api)),
      services_(std::make_unique<HostServices>(lib_->name(), std::move(params), logger, stop)),
      inst_(api_, services_.get()) {
  char err[kErrCap] = "";
  aidrl_plant *created = nullptr;
  const aidrl_status s = api_->create(services_->host(), &created, err, kErrCap);
  adopt_created(inst_, *lib_, s, created, err);
  // From here on inst_ owns the instance: a throw below stops and destroys it.
  const aidrl_plant_info *raw = api_->info(inst_.get());
  if (raw == nullptr || raw->struct_size < offsetof(aidrl_plant_info, input_units) + sizeof(void *)) {
    throw PluginError("plant '" + lib_->name() +
                      "': info() returned NULL or a struct smaller than ABI 1.0's");
  }
  info_.raw = raw;
  info_.simulator = (raw->flags & AIDRL_PLANT_FLAG_SIMULATOR) != 0;
  info_.realtime = (raw->flags & AIDRL_PLANT_FLAG_REALTIME) != 0;
  info_.n_state = raw->n_state;
  info_.n_output = raw->n_output;
  info_.n_input = raw->n_input;
  info_.sample_time_s = raw->sample_time_s;
  info_.input_min = copy_array(raw->input_min, raw->n_input);
  info_.input_max = copy_array(raw->input_max, raw->n_input);
  info_.input_safe = copy_array(raw->input_safe, raw->n_input);
  info_.state_min = copy_array(raw->state_min, raw->n_state);
  info_.state_max = copy_array(raw->state_max, raw->n_state);
  info_.output_min = copy_array(raw->output_min, raw->n_output);
  info_.output_max = copy_array(raw->output_max, raw->n_output);
  info_.state_start = start_state_of(*raw);
  info_.state_start_declared = declares_start_state(*raw);
  info_.state_names = copy_names(raw->state_names, raw->n_state, "x");
  info_.state_units = copy_names(raw->state_units, raw->n_state, "");
  info_.output_names = copy_names(raw->output_names, raw->n_output, "y");
  info_.output_units = copy_names(raw->output_units, raw->n_output, "");
  info_.input_names = copy_names(raw->input_names, raw->n_input, "u");
  info_.input_units = copy_names(raw->input_units, raw->n_input, "");
  if (info_.n_state == 0 || info_.n_output == 0 || info_.n_input == 0 || !(info_.sample_time_s > 0.0)) {
    throw PluginError("plant '" + lib_->name() +
                      "': info() declares an empty state, output or input, or a sample time <= 0");
  }
}

void Plant::fail(const char *call, aidrl_status s) const {
  throw PluginCallError(s, describe_failure(*lib_, call, s, api_->last_error(inst_.get())));
}

void Plant::reset(uint64_t seed, const double *x0, double *x, double *y) {
  if (x0 != nullptr && !info_.simulator)
    throw PluginCallError(AIDRL_E_INVALID_ARG,
                          "plant '" + lib_->name() +
                              "' is not a simulator: it cannot start from a given state; "
                              "it starts from whatever state the process is in");
  const aidrl_status s = api_->reset(inst_.get(), seed, x0, x0 ? info_.n_state : 0, x, y);
  if (failed(s)) fail("reset", s);
  started_ = true;
}

void Plant::step(const double *u, double *x, double *y, double *u_applied) {
  if (!started_) throw PluginCallError(AIDRL_E_BAD_STATE, "plant '" + lib_->name() + "': step before reset");
  const aidrl_status s = api_->step(inst_.get(), u, info_.n_input, x, y, u_applied);
  if (failed(s)) fail("step", s);
}

void Plant::safe_stop() noexcept {
  if (inst_.get() != nullptr && api_->safe_stop != nullptr) api_->safe_stop(inst_.get());
}

bool Plant::can_vary(const std::string &name) const {
  const aidrl_param_info *p = lib_->schema().find(name);
  return p != nullptr && (p->flags & AIDRL_PARAM_FLAG_VARIES) && p->type == AIDRL_PARAM_REAL &&
         api_->set_param != nullptr;
}

void Plant::set_param(const std::string &name, double value) {
  if (!can_vary(name))
    throw PluginCallError(AIDRL_E_UNSUPPORTED, "plant '" + lib_->name() + "' does not let parameter '" +
                                                   name + "' vary between episodes");
  const aidrl_status s = api_->set_param(inst_.get(), name.c_str(), value);
  if (failed(s)) fail("set_param", s);
}

// ---------------------------------------------------------------- prior

Prior::Prior(std::shared_ptr<PluginLibrary> lib, ParamSet params, const PlantInfo &plant, Logger *logger,
             const StopFlag *stop)
    : lib_(std::move(lib)),
      api_(static_cast<const aidrl_prior_api *>(lib_->descriptor().api)),
      services_(std::make_unique<HostServices>(lib_->name(), std::move(params), logger, stop)),
      inst_(api_, services_.get()),
      nx_(plant.n_state),
      ny_(plant.n_output),
      nu_(plant.n_input) {
  char err[kErrCap] = "";
  aidrl_prior *created = nullptr;
  const aidrl_status s = api_->create(services_->host(), plant.raw, &created, err, kErrCap);
  adopt_created(inst_, *lib_, s, created, err);
}

void Prior::fail(const char *call, aidrl_status s) const {
  throw PluginCallError(s, describe_failure(*lib_, call, s, api_->last_error(inst_.get())));
}

void Prior::reset() {
  const aidrl_status s = api_->reset(inst_.get());
  if (failed(s)) fail("reset", s);
}

void Prior::compute(const double *x, const double *y, const double *r, double *u) {
  const aidrl_status s = api_->compute(inst_.get(), x, nx_, y, ny_, r, ny_, u, nu_);
  if (failed(s)) fail("compute", s);
}

void Prior::tune(const aidrl_tuning_plant &plant) {
  if (api_->tune == nullptr)
    throw PluginCallError(AIDRL_E_UNSUPPORTED,
                          "prior '" + lib_->name() + "' cannot be tuned (it has no tune())");
  const aidrl_status s = api_->tune(inst_.get(), &plant);
  if (failed(s)) fail("tune", s);
}

double Prior::get_param(const std::string &name) {
  if (api_->get_param == nullptr)
    throw PluginCallError(AIDRL_E_UNSUPPORTED, "prior '" + lib_->name() + "' cannot report its parameters");
  double v = 0.0;
  const aidrl_status s = api_->get_param(inst_.get(), name.c_str(), &v);
  if (failed(s)) fail("get_param", s);
  return v;
}

bool Prior::can_describe_law() const {
  return AIDRL_STRUCT_HAS(api_, aidrl_prior_api, describe_law) && api_->describe_law != nullptr;
}

void Prior::describe_law(aidrl_prior_law &law) {
  if (!can_describe_law())
    throw PluginCallError(AIDRL_E_UNSUPPORTED, "prior '" + lib_->name() +
                                                   "' cannot describe its law for export (it has no "
                                                   "describe_law, which came with plugin ABI 1.2; its "
                                                   "plugin implements ABI 1." +
                                                   std::to_string(lib_->descriptor().abi_minor) + ")");
  law = aidrl_prior_law{};
  law.struct_size = sizeof law;
  const aidrl_status s = api_->describe_law(inst_.get(), &law);
  if (failed(s)) fail("describe_law", s);
}

// ---------------------------------------------------------------- learner

Learner::Learner(std::shared_ptr<PluginLibrary> lib, ParamSet params, const aidrl_learner_config &config,
                 Logger *logger, const StopFlag *stop)
    : lib_(std::move(lib)),
      api_(static_cast<const aidrl_learner_api *>(lib_->descriptor().api)),
      services_(std::make_unique<HostServices>(lib_->name(), std::move(params), logger, stop)),
      inst_(api_, services_.get()),
      n_obs_(config.n_obs),
      n_action_(config.n_action) {
  char err[kErrCap] = "";
  aidrl_learner *created = nullptr;
  const aidrl_status s = api_->create(services_->host(), &config, &created, err, kErrCap);
  adopt_created(inst_, *lib_, s, created, err);
}

void Learner::fail(const char *call, aidrl_status s) const {
  throw PluginCallError(s, describe_failure(*lib_, call, s, api_->last_error(inst_.get())));
}

void Learner::act(const double *obs, bool explore, double *action) {
  // An exploring act with a transition still open (an episode aborted by a
  // plant error) drops that transition, as plugin.h specifies.
  const aidrl_status s = api_->act(inst_.get(), obs, n_obs_, explore ? 1 : 0, action, n_action_);
  if (failed(s)) fail("act", s);
  pending_ = explore;
}

void Learner::observe(double reward, const double *next_obs, bool terminated, bool truncated) {
  if (!pending_)
    throw PluginCallError(AIDRL_E_BAD_STATE,
                          "learner '" + lib_->name() + "': observe without an exploring act");
  const aidrl_status s =
      api_->observe(inst_.get(), reward, next_obs, n_obs_, terminated ? 1 : 0, truncated ? 1 : 0);
  if (failed(s)) fail("observe", s);
  pending_ = false;
}

LearnerStats Learner::update() {
  aidrl_learner_stats raw{};
  raw.struct_size = sizeof raw;
  const aidrl_status s = api_->update(inst_.get(), &raw);
  if (failed(s)) fail("update", s);
  LearnerStats out;
  for (uint32_t i = 0; i < raw.count; ++i) {
    out.names.emplace_back(raw.names && raw.names[i] ? raw.names[i] : "stat" + std::to_string(i));
    out.values.push_back(raw.values ? raw.values[i] : std::nan(""));
  }
  return out;
}

std::vector<uint8_t> Learner::save() const {
  uint64_t size = 0;
  aidrl_status s = api_->state_size(inst_.get(), &size);
  if (failed(s)) fail("state_size", s);
  std::vector<uint8_t> blob(size);
  uint64_t written = 0;
  s = api_->save_state(inst_.get(), blob.data(), size, &written);
  if (failed(s)) fail("save_state", s);
  blob.resize(written);
  return blob;
}

bool Learner::can_describe_policy() const {
  return AIDRL_STRUCT_HAS(api_, aidrl_learner_api, describe_policy) && api_->describe_policy != nullptr;
}

void Learner::describe_policy(aidrl_policy_network &policy) {
  if (!can_describe_policy())
    throw PluginCallError(AIDRL_E_UNSUPPORTED, "learner '" + lib_->name() +
                                                   "' cannot describe its policy for export (it has no "
                                                   "describe_policy, which came with plugin ABI 1.2; its "
                                                   "plugin implements ABI 1." +
                                                   std::to_string(lib_->descriptor().abi_minor) + ")");
  policy = aidrl_policy_network{};
  policy.struct_size = sizeof policy;
  const aidrl_status s = api_->describe_policy(inst_.get(), &policy);
  if (failed(s)) fail("describe_policy", s);
}

void Learner::load(const std::vector<uint8_t> &blob) {
  const aidrl_status s = api_->load_state(inst_.get(), blob.data(), blob.size());
  if (failed(s)) fail("load_state", s);
  pending_ = false;
}

}  // namespace aidrl
