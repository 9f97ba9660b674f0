/**
 * @file rig_physics.hpp
 * The emulated process: the double tank of docs/canonical-task.md with overflow (the
 * double_tank plugin's model, RK4) and noisy level sensors. No protocol and
 * no I/O: the firmware (rig_firmware.hpp) drives it.
 */
#ifndef AIDRL_SERIAL_RIG_EMULATOR_RIG_PHYSICS_HPP
#define AIDRL_SERIAL_RIG_EMULATOR_RIG_PHYSICS_HPP

#include "double_tank_model.hpp"
#include <aidrl/sdk/seeded_random.hpp>

#include <array>
#include <cstdint>

namespace aidrl::serial_rig::emulator {

/** Level sensors: volts = offset + gain * level + noise, clipped to
 *  [0, max_v] like an ADC input. */
struct SensorSettings {
  /** Volts per cm of each sensor (channel 1 = upper tank). */
  std::array<double, 2> gain_v_per_cm{0.4, 0.4};
  /** Volts at an empty tank of each sensor. */
  std::array<double, 2> offset_v{0.5, 0.5};
  /** Standard deviation of the Gaussian noise on each reading (V). */
  double noise_v = 0.004;
  /** Top of the sensor's range (V); readings are clipped to [0, max_v]. */
  double max_v = 5.0;
};

/** Everything that defines the emulated process. */
struct PhysicsSettings {
  /** Tank, pump and integration parameters; overflow_level is the tank
   *  height (0: no overflow). Defaults: docs/canonical-task.md with 10 cm tanks. */
  double_tank::Parameters model = default_model();
  /** Initial levels (cm). */
  double_tank::Levels initial{};
  /** Sensors. */
  SensorSettings sensors{};
  /** Seed of the sensor and process noise. */
  std::uint64_t seed = 1;
  /** Integration step of the real-time mode (s): inputs change on this
   *  grid. */
  double tick_s = 0.02;

  /** docs/canonical-task.md's process with a 10 cm tank height (the sensors' full scale
   *  on the Uppsala rigs) and half of the upper tank's spill reaching the
   *  lower tank. */
  static double_tank::Parameters default_model() {
    double_tank::Parameters p;
    p.overflow_level = 10.0;
    p.overflow_to_lower = 0.5;
    return p;
  }
};

/** Sensor readings of one GET. */
struct SensorReading {
  /** Voltage of each sensor (V). */
  std::array<double, 2> volts{};
  /** Whether each reading was clipped to the sensor's range. */
  std::array<bool, 2> saturated{};
};

/** The process state and its time. */
class RigPhysics {
 public:
  /** Throws std::invalid_argument for settings the model refuses (the
   *  message names the option). */
  explicit RigPhysics(const PhysicsSettings &settings);

  /** Lock-step: one whole sample period with input u (V, saturated). */
  void advance_sample(double u);

  /** Real time: integrates whole ticks with input u until the simulated
   *  time reaches elapsed_s. */
  void advance_to(double elapsed_s, double u);

  /** Reads both sensors (draws noise). */
  SensorReading read_sensors();

  /** Overflow bits (status_bit::overflow_*) latched since the last call,
   *  then cleared. */
  std::uint32_t take_overflow_flags() noexcept;

  /** True levels (cm). */
  const double_tank::Levels &levels() const noexcept { return x_; }

  /** Simulated time (s). */
  double time_s() const noexcept { return t_; }

  /** Number of whole sample periods simulated in lock-step. */
  std::uint64_t samples() const noexcept { return samples_; }

  /** Saturates u to the pump's range. */
  double saturate(double u) const noexcept { return sample_model_.saturate(u); }

 private:
  void latch_overflow() noexcept;

  double_tank::DoubleTankModel sample_model_;
  double_tank::DoubleTankModel tick_model_;
  SensorSettings sensors_;
  double tick_s_;
  sdk::SeededRandom process_noise_;
  sdk::SeededRandom sensor_noise_;
  double_tank::Levels x_;
  double t_ = 0.0;
  std::uint64_t ticks_ = 0;
  std::uint64_t samples_ = 0;
  std::uint32_t overflow_ = 0;
};

}  // namespace aidrl::serial_rig::emulator

#endif  // AIDRL_SERIAL_RIG_EMULATOR_RIG_PHYSICS_HPP
