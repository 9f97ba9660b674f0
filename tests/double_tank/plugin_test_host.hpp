// A tiny aidrl host for the plugin ABI tests: loads a plugin .so with
// dlopen and answers its parameter reads from a std::map filled with the
// schema's defaults. It stands in for the core, which these tests must not
// depend on.
#ifndef AIDRL_TESTS_PLUGIN_TEST_HOST_HPP
#define AIDRL_TESTS_PLUGIN_TEST_HOST_HPP

#include <aidrl/plugin.h>

#include <map>
#include <string>
#include <vector>

namespace aidrl_test {

/** A loaded plugin shared object; unloads it when destroyed. */
class PluginLibrary {
 public:
  /** dlopen()s path and resolves the entry symbol; throws std::runtime_error
   *  with dlerror()'s text on failure. */
  explicit PluginLibrary(const std::string &path);
  ~PluginLibrary();
  PluginLibrary(const PluginLibrary &) = delete;
  PluginLibrary &operator=(const PluginLibrary &) = delete;

  /** The descriptor the entry returns for this ABI minor (may be NULL). */
  const aidrl_plugin_descriptor *descriptor() const;

 private:
  void *handle_ = nullptr;
  aidrl_plugin_entry_fn entry_ = nullptr;
};

/** Host services whose parameter values come from a map. */
class TestHost {
 public:
  /** Starts from the default of every REAL, INT and BOOL schema entry. */
  explicit TestHost(const aidrl_plugin_descriptor &descriptor);
  TestHost(const TestHost &) = delete;
  TestHost &operator=(const TestHost &) = delete;

  /** Sets (or adds, to test unknown keys) a scalar parameter. */
  void set(const std::string &name, double value) { values_[name] = value; }
  /** Removes a parameter, so that reading it fails as for an unknown name. */
  void erase(const std::string &name) { values_.erase(name); }
  /** The services to hand to create(). */
  const aidrl_host *services() const { return &host_; }
  /** Every message logged through the services, in order. */
  const std::vector<std::string> &log() const { return log_; }

 private:
  static void on_log(void *ctx, int32_t level, const char *message);
  static aidrl_status on_param_real(void *ctx, const char *name, double *value);
  static aidrl_status on_param_text(void *ctx, const char *name, char *buf, uint32_t cap,
                                    uint32_t *needed);
  static aidrl_status on_param_list(void *ctx, const char *name, double *values, uint32_t cap,
                                    uint32_t *count);
  static int64_t on_monotonic_ns(void *ctx);
  static int32_t on_stop_requested(void *ctx);

  std::map<std::string, double> values_;
  std::vector<std::string> log_;
  aidrl_host host_{};
};

}  // namespace aidrl_test

#endif  // AIDRL_TESTS_PLUGIN_TEST_HOST_HPP
