// A host for the serial_rig tests: parameter values of every type from
// maps (filled with the schema's defaults, like a manifest section with no
// keys), a captured log, a settable stop flag and the steady clock.
// tests/double_tank's TestHost has no string parameters, which this plugin
// needs for its device path and dialect.
#ifndef AIDRL_TESTS_SERIAL_RIG_RIG_TEST_HOST_HPP
#define AIDRL_TESTS_SERIAL_RIG_RIG_TEST_HOST_HPP

#include <aidrl/plugin.h>

#include <map>
#include <string>
#include <vector>

namespace rig_test {

/** Host services whose parameters come from maps. */
class RigTestHost {
 public:
  /** Starts from the default of every schema entry. */
  RigTestHost(const aidrl_param_info *const *schema, uint32_t count);
  RigTestHost(const RigTestHost &) = delete;
  RigTestHost &operator=(const RigTestHost &) = delete;

  /** Sets a REAL, INT or BOOL parameter. */
  RigTestHost &set(const std::string &name, double value);
  /** Sets a STRING parameter. */
  RigTestHost &set(const std::string &name, const std::string &text);
  /** Sets a STRING parameter. */
  RigTestHost &set(const std::string &name, const char *text) { return set(name, std::string(text)); }
  /** Raises or clears the stop flag. */
  void request_stop(bool on = true) { stop_ = on; }
  /** The services to hand to create(). */
  const aidrl_host *services() const { return &host_; }
  /** Every message logged, as "LEVEL: text". */
  const std::vector<std::string> &log() const { return log_; }
  /** True if some logged message contains needle. */
  bool logged(const std::string &needle) const;
  /** The whole log, one message per line, for failure output. */
  std::string log_text() const;

 private:
  static void on_log(void *ctx, int32_t level, const char *message);
  static aidrl_status on_real(void *ctx, const char *name, double *value);
  static aidrl_status on_text(void *ctx, const char *name, char *buf, uint32_t cap, uint32_t *needed);
  static aidrl_status on_list(void *ctx, const char *name, double *values, uint32_t cap, uint32_t *count);
  static int64_t on_clock(void *ctx);
  static int32_t on_stop(void *ctx);

  std::map<std::string, double> numbers_;
  std::map<std::string, std::string> texts_;
  std::vector<std::string> log_;
  bool stop_ = false;
  aidrl_host host_{};
};

}  // namespace rig_test

#endif  // AIDRL_TESTS_SERIAL_RIG_RIG_TEST_HOST_HPP
