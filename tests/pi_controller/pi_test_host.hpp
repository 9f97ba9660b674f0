// A tiny aidrl host for the pi_controller tests: loads the plugin with
// dlopen, as the core does, and answers parameter reads from maps filled
// with the schema's defaults. Unlike the double-tank tests' host it serves
// STRING parameters, records log levels and can raise a stop request after
// a given number of polls.
#ifndef AIDRL_TESTS_PI_TEST_HOST_HPP
#define AIDRL_TESTS_PI_TEST_HOST_HPP

#include <aidrl/plugin.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace pi_test {

/** A loaded plugin shared object; unloads it when destroyed. */
class PluginLibrary {
 public:
  /** dlopen()s path and resolves the entry symbol; throws std::runtime_error
   *  with dlerror()'s text on failure. */
  explicit PluginLibrary(const std::string &path);
  ~PluginLibrary();
  PluginLibrary(const PluginLibrary &) = delete;
  PluginLibrary &operator=(const PluginLibrary &) = delete;

  /** The descriptor the entry returns for this ABI minor. */
  const aidrl_plugin_descriptor &descriptor() const;
  /** The descriptor's prior table. */
  const aidrl_prior_api &prior_api() const;

 private:
  void *handle_ = nullptr;
  aidrl_plugin_entry_fn entry_ = nullptr;
};

/** One logged message. */
struct LogLine {
  /** AIDRL_LOG_* level. */
  int32_t level;
  /** The text. */
  std::string text;
};

/** Host services whose parameter values come from maps. */
class TestHost {
 public:
  /** Starts from the default of every non-optional schema entry; optional
   *  ones are absent, which the host reports as AIDRL_E_DISCARD (as the
   *  core does). */
  explicit TestHost(const aidrl_plugin_descriptor &descriptor);
  TestHost(const TestHost &) = delete;
  TestHost &operator=(const TestHost &) = delete;

  /** Sets a REAL, INT or BOOL parameter. */
  void set(const std::string &name, double value) { numbers_[name] = value; }
  /** Sets a STRING parameter. */
  void set_text(const std::string &name, const std::string &value) { texts_[name] = value; }
  /** Removes a parameter, so that reading it fails as for an unset one. */
  void erase(const std::string &name) {
    numbers_.erase(name);
    texts_.erase(name);
  }
  /** stop_requested() answers 1 from its n-th call on (n >= 1); n = 0
   *  never stops (the default). */
  void stop_after_polls(int64_t n) { stop_after_ = n; }
  /** How often stop_requested() was called. */
  int64_t polls() const { return polls_; }
  /** The services to hand to create(). */
  const aidrl_host *services() const { return &host_; }
  /** Every message logged, in order. */
  const std::vector<LogLine> &log() const { return log_; }
  /** Every logged text joined with newlines (for Catch::Contains). */
  std::string log_text() const;

 private:
  static void on_log(void *ctx, int32_t level, const char *message);
  static aidrl_status on_param_real(void *ctx, const char *name, double *value);
  static aidrl_status on_param_text(void *ctx, const char *name, char *buf, uint32_t cap,
                                    uint32_t *needed);
  static aidrl_status on_param_list(void *ctx, const char *name, double *values, uint32_t cap,
                                    uint32_t *count);
  static int64_t on_monotonic_ns(void *ctx);
  static int32_t on_stop_requested(void *ctx);

  std::map<std::string, double> numbers_;
  std::map<std::string, std::string> texts_;
  std::vector<LogLine> log_;
  int64_t stop_after_ = 0;
  int64_t polls_ = 0;
  aidrl_host host_{};
};

}  // namespace pi_test

#endif  // AIDRL_TESTS_PI_TEST_HOST_HPP
