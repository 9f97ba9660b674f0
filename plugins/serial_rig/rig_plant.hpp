/**
 * @file rig_plant.hpp
 * The real double-tank rig as a plant: real-time pacing on the host's
 * monotonic clock, calibration of the sensor readings to levels, reset
 * from the measured state (optionally after draining the tanks), and the
 * safe input on every exit path. Free of the ABI tables: the plugin
 * (serial_rig_plugin.cpp) hands it to the SDK's function table, which
 * checks the arguments and maps its exceptions to status codes.
 */
#ifndef AIDRL_SERIAL_RIG_RIG_PLANT_HPP
#define AIDRL_SERIAL_RIG_RIG_PLANT_HPP

#include "calibration.hpp"
#include "host_hooks.hpp"
#include "physical_range.hpp"
#include "rig_client.hpp"
#include "rig_dialect.hpp"
#include "serial_port.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace aidrl::serial_rig {

/** Plant-level settings (the manifest's timing, calibration, input and
 *  drain parameters). */
struct PlantSettings {
  /** Sample period (s). */
  double sample_time_s = 2.0;
  /** No real-time pacing: for an emulator in lock-step mode, whose time
   *  advances by one sample per SET/GET cycle. */
  bool lockstep = false;
  /** Per-channel calibration, [0] -> x1, [1] -> x2. */
  std::array<ChannelCalibration, 2> calibration{};
  /** Lowest pump voltage (V); inputs are saturated to [u_min, u_max]. */
  double u_min = 0.0;
  /** Highest pump voltage (V). */
  double u_max = 10.0;
  /** The input that leaves the rig safe (V); 0 is sent as STOP. */
  double safe_input = 0.0;
  /** Upper end of the nominal level range (cm), for normalisation. */
  double level_max_nominal = 10.0;
  /** Physical range of each measured level (cm), [0] -> x1, [1] -> x2: a
   *  level outside it (or not finite) fails the step, it is never passed on. */
  std::array<PhysicalRange, 2> level_range{};
  /** Drain the tanks (pump at the safe input) at every reset. */
  bool drain_on_reset = false;
  /** Draining ends when both levels are below this (cm). */
  double drain_level_cm = 1.0;
  /** Draining fails after this long (s). */
  double drain_timeout_s = 600.0;
};

/** Everything the plant needs, as read from a manifest (rig_config.hpp). */
struct RigConfig {
  /** Serial line. */
  PortSettings port;
  /** Wire format. */
  Dialect dialect = make_dialect("aidrl");
  /** Timeouts, retries, identity, watchdog. */
  ClientSettings client;
  /** Timing, calibration, input, drain. */
  PlantSettings plant;
};

/** One sample: the levels and the rig's status word. */
struct Measurement {
  double x1 = 0.0;           ///< upper tank level (cm)
  double x2 = 0.0;           ///< lower tank level (cm)
  std::uint32_t status = 0;  ///< status_bit flags
};

/** Result of one step. */
struct StepResult {
  Measurement measurement;  ///< levels at the end of the sample period
  double u_applied = 0.0;   ///< the voltage the rig applied (V)
};

/** Plant-level counters, summed over the plant's life. */
struct PlantCounters {
  std::uint64_t steps = 0;              ///< completed steps
  std::uint64_t resets = 0;             ///< completed resets
  std::uint64_t overruns = 0;           ///< steps that came a sample period or more late
  std::uint64_t watchdog_trips = 0;     ///< samples the rig's watchdog cut short
  std::uint64_t overflow_samples = 0;   ///< samples with a tank at its rim
  std::uint64_t saturated_samples = 0;  ///< samples with a clipped sensor reading
  std::int64_t worst_latency_ns = 0;    ///< longest delay from sample instant to step()
};

/** The rig. Connecting happens in the constructor, which leaves the pump
 *  off; the destructor leaves it at the safe input. Every failing call
 *  first tries to set the safe input and says in its message whether that
 *  worked. Methods throw aidrl::sdk::Error. */
class RigPlant {
 public:
  /** Opens the device, checks the rig's identity, configures its watchdog
   *  and stops the pump. */
  RigPlant(const RigConfig &config, HostHooks hooks);
  ~RigPlant();
  RigPlant(const RigPlant &) = delete;
  RigPlant &operator=(const RigPlant &) = delete;

  /** Starts an episode from whatever state the rig is in: optionally
   *  drains, then waits for the next sample instant and measures. */
  Measurement reset();

  /** Applies u (saturated to [u_min, u_max]) for one sample period and
   *  measures at its end. Blocks until the next sample instant unless in
   *  lock-step. A level outside its physical range (level_range) or an
   *  applied voltage the rig reports outside [u_min, u_max] fails the step
   *  with AIDRL_E_IO after the safe input was set; reset() checks its
   *  measurement the same way. */
  StepResult step(double u);

  /** Sets the safe input now and confirms it with the rig. Repeatable. */
  void safe_stop();

  /** Plant counters. */
  const PlantCounters &counters() const noexcept { return counters_; }
  /** Link counters. */
  const LinkCounters &link_counters() const noexcept { return client_.counters(); }
  /** The rig's identity. */
  const RigIdentity &identity() const noexcept { return client_.identity(); }
  /** All counters in one line, for the log. */
  std::string summary() const;

 private:
  template <class Body>
  auto guarded(Body &&body) -> decltype(body());
  [[noreturn]] void fail_safe(const aidrl::sdk::Error &e);
  std::string watchdog_note() const;
  void apply_safe_input(Reconnect policy);
  Measurement measure(bool in_reset);
  void require_plausible_level(std::size_t channel, double reading, double level) const;
  double plausible_applied_input(const ReplyFields &reply, double commanded) const;
  void note_status(std::uint32_t status, bool has_status, bool in_reset);
  Measurement drain();

  PlantSettings settings_;
  std::int64_t watchdog_ms_;
  HostHooks hooks_;
  SerialPort port_;
  RigClient client_;
  PlantCounters counters_;
  std::int64_t period_ns_;
  std::optional<std::int64_t> last_sample_ns_;
  std::uint32_t last_status_ = 0;
  bool lockstep_warned_ = false;
};

}  // namespace aidrl::serial_rig

#endif  // AIDRL_SERIAL_RIG_RIG_PLANT_HPP
