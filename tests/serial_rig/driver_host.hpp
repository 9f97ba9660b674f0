// The one plugin host (aidrl::PluginHost) with the serial_rig plugin loaded,
// for tests that link the driver's classes directly (RigPlant, RigClient,
// read_config) and so make no plugin instance: services() gives them what
// the host gives an instance at create(), the core's own HostServices with
// the parameters as validated now, the host's log and a stop flag.
#ifndef AIDRL_TESTS_SERIAL_RIG_DRIVER_HOST_HPP
#define AIDRL_TESTS_SERIAL_RIG_DRIVER_HOST_HPP

#include <aidrl/core/components.hpp>
#include <aidrl/core/logging.hpp>
#include <aidrl/core/plugin_host.hpp>
#include <aidrl/plugin.h>

#include <list>
#include <string>

namespace rig_test {

/** aidrl::PluginHost on AIDRL_SERIAL_RIG_PLUGIN, plus host services for the
 *  driver linked into the test. */
class DriverHost : public aidrl::PluginHost {
 public:
  DriverHost() : aidrl::PluginHost(AIDRL_SERIAL_RIG_PLUGIN) {}

  /** PluginHost::set (validated as a manifest's value), chainable. */
  DriverHost &set(const std::string &name, double value) {
    aidrl::PluginHost::set(name, value);
    return *this;
  }
  DriverHost &set(const std::string &name, const std::string &text) {
    aidrl::PluginHost::set(name, text);
    return *this;
  }
  DriverHost &set(const std::string &name, const char *text) { return set(name, std::string(text)); }

  /** Raises (or clears) the stop flag of every services() handed out. */
  void request_stop(bool on = true) {
    aidrl::PluginHost::request_stop(on);
    stop_ = on;
  }

  /** True if some logged message, written "LEVEL: text" (as "ERROR: no valid
   *  reply"), contains needle. */
  bool logged(const std::string &needle) const {
    for (const aidrl::LogLine &line : log().lines())
      if ((level_name(line.level) + ": " + line.text).find(needle) != std::string::npos) return true;
    return false;
  }

  /** Services with a snapshot of the current parameters, as create() gets
   *  them; valid as long as this object. */
  const aidrl_host *services() {
    snapshots_.emplace_back("serial_rig", params(), &log(), &stop_);
    return snapshots_.back().host();
  }

 private:
  static std::string level_name(int32_t level) {
    static const char *const names[] = {"DEBUG", "INFO", "WARNING", "ERROR"};
    return level >= AIDRL_LOG_DEBUG && level <= AIDRL_LOG_ERROR ? names[level - AIDRL_LOG_DEBUG] : "?";
  }

  aidrl::StopFlag stop_{false};
  std::list<aidrl::HostServices> snapshots_;  // a list: handed-out pointers stay valid
};

}  // namespace rig_test

#endif  // AIDRL_TESTS_SERIAL_RIG_DRIVER_HOST_HPP
