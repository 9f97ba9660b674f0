/**
 * @file calibration.hpp
 * Sensor reading to tank level: one affine map per channel.
 */
#ifndef AIDRL_SERIAL_RIG_CALIBRATION_HPP
#define AIDRL_SERIAL_RIG_CALIBRATION_HPP

namespace aidrl::serial_rig {

/** level_cm = gain * reading + offset. The reading is in whatever unit the
 *  firmware reports (V for the aidrl dialect, ADC counts for some Arduino
 *  firmware); gain carries the unit (cm/V, cm/count). Fitted per channel
 *  by filling the tank to known marks (docs/real-rig.md). */
struct ChannelCalibration {
  /** Level per unit of reading (cm/V). */
  double gain = 2.5;
  /** Level at a zero reading (cm). */
  double offset = -1.25;

  /** The level for a reading. Not clamped at 0: a reading just below the
   *  empty mark is sensor noise, and clamping it would bias the average. */
  double level(double reading) const noexcept { return gain * reading + offset; }
};

}  // namespace aidrl::serial_rig

#endif  // AIDRL_SERIAL_RIG_CALIBRATION_HPP
