#include "pi_test_host.hpp"

#include <chrono>
#include <cstring>
#include <dlfcn.h>
#include <stdexcept>

namespace pi_test {

PluginLibrary::PluginLibrary(const std::string &path) {
  // RTLD_LOCAL, as the core loads plugins.
  handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle_ == nullptr) throw std::runtime_error(std::string("dlopen: ") + dlerror());
  void *symbol = dlsym(handle_, AIDRL_PLUGIN_ENTRY_SYMBOL);
  if (symbol == nullptr) {
    const std::string message = std::string("dlsym: ") + dlerror();
    dlclose(handle_);
    throw std::runtime_error(message);
  }
  // POSIX lets a data pointer from dlsym become a function pointer; the copy
  // avoids the cast ISO C++ warns about.
  static_assert(sizeof symbol == sizeof entry_, "function and data pointers differ in size");
  std::memcpy(&entry_, &symbol, sizeof entry_);
}

PluginLibrary::~PluginLibrary() {
  if (handle_ != nullptr) dlclose(handle_);
}

const aidrl_plugin_descriptor &PluginLibrary::descriptor() const {
  const aidrl_plugin_descriptor *d = entry_(AIDRL_ABI_MINOR);
  if (d == nullptr) throw std::runtime_error("the plugin's entry returned NULL");
  return *d;
}

const aidrl_prior_api &PluginLibrary::prior_api() const {
  return *static_cast<const aidrl_prior_api *>(descriptor().api);
}

TestHost::TestHost(const aidrl_plugin_descriptor &descriptor) {
  for (uint32_t i = 0; i < descriptor.n_params; ++i) {
    const aidrl_param_info &p = *descriptor.params[i];
    if (p.flags & AIDRL_PARAM_FLAG_OPTIONAL) continue;
    if (p.type == AIDRL_PARAM_STRING)
      texts_[p.name] = p.default_text != nullptr ? p.default_text : "";
    else if (p.type == AIDRL_PARAM_REAL || p.type == AIDRL_PARAM_INT || p.type == AIDRL_PARAM_BOOL)
      numbers_[p.name] = p.default_value;
  }
  host_.struct_size = sizeof(aidrl_host);
  host_.abi_minor = AIDRL_ABI_MINOR;
  host_.ctx = this;
  host_.log = &TestHost::on_log;
  host_.param_real = &TestHost::on_param_real;
  host_.param_text = &TestHost::on_param_text;
  host_.param_list = &TestHost::on_param_list;
  host_.monotonic_ns = &TestHost::on_monotonic_ns;
  host_.stop_requested = &TestHost::on_stop_requested;
}

std::string TestHost::log_text() const {
  std::string all;
  for (const LogLine &line : log_) all += line.text + "\n";
  return all;
}

void TestHost::on_log(void *ctx, int32_t level, const char *message) {
  static_cast<TestHost *>(ctx)->log_.push_back({level, message});
}

aidrl_status TestHost::on_param_real(void *ctx, const char *name, double *value) {
  const auto &numbers = static_cast<TestHost *>(ctx)->numbers_;
  const auto it = numbers.find(name);
  if (it == numbers.end()) return AIDRL_E_DISCARD;
  *value = it->second;
  return AIDRL_OK;
}

aidrl_status TestHost::on_param_text(void *ctx, const char *name, char *buf, uint32_t cap,
                                     uint32_t *needed) {
  const auto &texts = static_cast<TestHost *>(ctx)->texts_;
  const auto it = texts.find(name);
  if (it == texts.end()) return AIDRL_E_DISCARD;
  const std::string &s = it->second;
  const auto n = static_cast<uint32_t>(s.size());
  if (needed != nullptr) *needed = n;
  if (buf == nullptr || cap == 0) return AIDRL_INCOMPLETE;
  const uint32_t copy = n < cap - 1 ? n : cap - 1;
  std::memcpy(buf, s.data(), copy);
  buf[copy] = '\0';
  return copy < n ? AIDRL_INCOMPLETE : AIDRL_OK;
}

aidrl_status TestHost::on_param_list(void *, const char *, double *, uint32_t, uint32_t *) {
  return AIDRL_E_DISCARD;  // the PI prior has no list parameters
}

int64_t TestHost::on_monotonic_ns(void *) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

int32_t TestHost::on_stop_requested(void *ctx) {
  auto *self = static_cast<TestHost *>(ctx);
  ++self->polls_;
  return self->stop_after_ > 0 && self->polls_ >= self->stop_after_ ? 1 : 0;
}

}  // namespace pi_test
