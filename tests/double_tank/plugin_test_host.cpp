#include "plugin_test_host.hpp"

#include <dlfcn.h>

#include <chrono>
#include <cstring>
#include <stdexcept>

namespace aidrl_test {

PluginLibrary::PluginLibrary(const std::string &path) {
  // RTLD_LOCAL, as the core loads plugins: nothing a plugin defines can
  // satisfy another's references.
  handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle_ == nullptr) throw std::runtime_error(std::string("dlopen: ") + dlerror());
  void *symbol = dlsym(handle_, AIDRL_PLUGIN_ENTRY_SYMBOL);
  if (symbol == nullptr) {
    const std::string message = std::string("dlsym: ") + dlerror();
    dlclose(handle_);
    throw std::runtime_error(message);
  }
  // POSIX guarantees that a data pointer from dlsym converts to a function
  // pointer; the copy avoids the cast ISO C++ warns about.
  static_assert(sizeof symbol == sizeof entry_, "function and data pointers differ in size");
  std::memcpy(&entry_, &symbol, sizeof entry_);
}

PluginLibrary::~PluginLibrary() {
  if (handle_ != nullptr) dlclose(handle_);
}

const aidrl_plugin_descriptor *PluginLibrary::descriptor() const { return entry_(AIDRL_ABI_MINOR); }

TestHost::TestHost(const aidrl_plugin_descriptor &descriptor) {
  for (uint32_t i = 0; i < descriptor.n_params; ++i) {
    const aidrl_param_info &p = *descriptor.params[i];
    if (p.type == AIDRL_PARAM_REAL || p.type == AIDRL_PARAM_INT || p.type == AIDRL_PARAM_BOOL)
      values_[p.name] = p.default_value;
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

void TestHost::on_log(void *ctx, int32_t level, const char *message) {
  static_cast<TestHost *>(ctx)->log_.push_back(std::to_string(level) + ": " + message);
}

aidrl_status TestHost::on_param_real(void *ctx, const char *name, double *value) {
  const auto &values = static_cast<TestHost *>(ctx)->values_;
  const auto it = values.find(name);
  if (it == values.end()) return AIDRL_E_INVALID_ARG;
  *value = it->second;
  return AIDRL_OK;
}

aidrl_status TestHost::on_param_text(void *, const char *, char *, uint32_t, uint32_t *) {
  return AIDRL_E_INVALID_ARG;  // the plugins under test have no string parameters
}

aidrl_status TestHost::on_param_list(void *, const char *, double *, uint32_t, uint32_t *) {
  return AIDRL_E_INVALID_ARG;  // nor list parameters
}

int64_t TestHost::on_monotonic_ns(void *) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

int32_t TestHost::on_stop_requested(void *) { return 0; }

}  // namespace aidrl_test
