// What every check shares: the plugin under check, the way a check reports
// a finding (a Finding exception FAILs the row, NotApplicable SKIPs it) and
// the helpers that compare a call's status with the one plugin.h documents.
#pragma once

#include "check_report.hpp"
#include "isolation.hpp"

#include <aidrl/core/plugin_host.hpp>
#include <aidrl/plugin.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace aidrl::check {

/// The plugin under check and how to run it.
struct Subject {
  std::string path;                                            ///< the .so
  std::vector<std::pair<std::string, std::string>> overrides;  ///< --set name=value
  uint64_t seed = 1;                                           ///< of every random draw of the checks
  double timeout_s = 30.0;  ///< per check: a real-time plant steps within it
};

/// Thrown by a check for what the plugin does wrong: the row FAILs with it.
class Finding : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown by a check that does not apply to the plugin: the row SKIPs.
class NotApplicable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws Finding(what).
[[noreturn]] void fail(const std::string &what);

/// Throws Finding unless got == want and, for an error, the message is not
/// empty. call names the call as the detail shows it ("step before reset").
void expect_status_text(const std::string &call, aidrl_status got, aidrl_status want,
                        const std::string &message);
/// Throws Finding unless got is an error (< 0) with a message.
void expect_error_text(const std::string &call, aidrl_status got, const std::string &message);

// The instance's last_error() is read inside these, after got was computed:
// a function's arguments are evaluated in no fixed order, so reading it as
// an argument next to the call could read it before the call.
template <class Instance>
void expect_status(const std::string &call, aidrl_status got, aidrl_status want, const Instance &instance) {
  expect_status_text(call, got, want, instance.last_error());
}
template <class Instance>
void expect_ok(const std::string &call, aidrl_status got, const Instance &instance) {
  expect_status_text(call, got, AIDRL_OK, instance.last_error());
}
template <class Instance>
void expect_error(const std::string &call, aidrl_status got, const Instance &instance) {
  expect_error_text(call, got, instance.last_error());
}

/// Whether text is snake case: [a-z][a-z0-9_]*, no "__", not ending in '_'.
bool is_snake_case(const char *text);

/// The plugin loaded by the one host, with --set applied (phase "loading
/// the plugin"). Throws what PluginHost throws.
std::unique_ptr<PluginHost> open_host(const Subject &subject, Probe &probe);

/// A number as messages show it (shortest text that reads back).
std::string number(double value);
/// A measured value with 3 significant digits ("0.00309").
std::string rounded(double value);
/// "1 state", "2 states".
std::string counted(uint32_t n, const std::string &noun);
/// values as "[a, b, c]".
std::string numbers(const std::vector<double> &values);

}  // namespace aidrl::check
