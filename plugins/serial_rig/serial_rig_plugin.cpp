/**
 * @file serial_rig_plugin.cpp
 * The serial_rig plant as the SDK's function table sees it: one rig
 * connection (RigPlant) and the info the host reads. The SDK wrapper checks
 * every pointer and length and the order of calls; the driver lives in
 * rig_plant.cpp and below.
 */
#include "double_tank_signals.hpp"
#include "rig_config.hpp"
#include "rig_plant.hpp"
#include "rig_schema.hpp"

#include <aidrl/plugin.h>
#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/plugin_table.hpp>

#include <cstdint>

namespace aidrl::serial_rig {
namespace {

/** One rig connection. Its destruction (the SDK's destroy) destroys the
 *  RigPlant, which leaves the pump at the safe input: STOP on every exit
 *  path, including a host that never calls safe_stop. */
class SerialRigPlant {
 public:
  explicit SerialRigPlant(const aidrl_host *host) : SerialRigPlant(host, read_config(host)) {}

  const aidrl_plant_info &info() const { return info_.info; }

  void reset(std::uint64_t seed, const double *x0, double *x, double *y) {
    (void)seed;  // nothing random: the rig is measured, not drawn
    if (x0 != nullptr)
      throw sdk::Error(AIDRL_E_INVALID_ARG,
                       "a real rig cannot be put into a given state (x0 must be NULL); it starts from "
                       "whatever state the process is in");
    const Measurement m = rig_.reset();
    x[0] = m.x1;
    x[1] = m.x2;
    y[0] = m.x2;
  }

  void step(const double *u, double *x, double *y, double *u_applied) {
    const StepResult r = rig_.step(u[0]);
    x[0] = r.measurement.x1;
    x[1] = r.measurement.x2;
    y[0] = r.measurement.x2;
    u_applied[0] = r.u_applied;
  }

  void safe_stop() { rig_.safe_stop(); }

 private:
  SerialRigPlant(const aidrl_host *host, const RigConfig &config) : rig_(config, HostHooks(host)) {
    const PlantSettings &p = config.plant;
    info_.input_min[0] = p.u_min;
    info_.input_max[0] = p.u_max;
    info_.input_safe[0] = p.safe_input;
    info_.state_max[0] = info_.state_max[1] = p.level_max_nominal;
    info_.output_max[0] = p.level_max_nominal;
    info_.link(AIDRL_PLANT_FLAG_REALTIME, p.sample_time_s, double_tank::kSignalNames);
  }

  /** What info() returns: the double tank's signals, this rig's ranges. */
  double_tank::DoubleTankInfo info_;
  /** The driver; connected in the constructor, pump off in its destructor. */
  RigPlant rig_;
};

constexpr aidrl_plant_api kApi = sdk::plant_api<SerialRigPlant>();

constexpr aidrl_plugin_descriptor kDescriptor = sdk::make_descriptor(
    AIDRL_KIND_PLANT, "serial_rig", "0.1.0",
    "A real double-tank rig on a serial line (termios): real-time sampling, calibrated level sensors, "
    "retries and reconnects, pump stopped on every exit path",
    kRigSchema, &kApi);

}  // namespace
}  // namespace aidrl::serial_rig

AIDRL_SDK_ENTRY(aidrl::serial_rig::kDescriptor)
