/**
 * @file rig_physics.cpp
 * Sample and tick integration, overflow latching and sensor noise.
 */
#include "rig_physics.hpp"

#include "rig_protocol.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace aidrl::serial_rig::emulator {
namespace {

using double_tank::Parameters;

Parameters for_sample(Parameters p) {
  // Initial levels are given, not drawn, but the model insists that its
  // nominal range fits under the tank height.
  if (p.overflow_level > 0.0) p.level_max_nominal = std::min(p.level_max_nominal, p.overflow_level);
  return p;
}

/** The same process over one tick, one RK4 step per tick. Process noise
 *  per sample is spread over the ticks so that its variance per sample
 *  stays the same. */
Parameters for_tick(const Parameters &sample, double tick_s) {
  Parameters p = for_sample(sample);
  p.sample_time = tick_s;
  p.substeps = 1;
  p.process_noise_std = sample.process_noise_std * std::sqrt(tick_s / sample.sample_time);
  return p;
}

void require(bool ok, const std::string &message) {
  if (!ok) throw std::invalid_argument(message);
}

}  // namespace

RigPhysics::RigPhysics(const PhysicsSettings &s)
    : sample_model_(for_sample(s.model)),
      tick_model_(for_tick(s.model, s.tick_s > 0.0 ? s.tick_s : 0.02)),
      sensors_(s.sensors),
      tick_s_(s.tick_s),
      process_noise_(s.seed),
      // An independent second stream from the same seed, so that sensor
      // noise does not shift when process noise is switched on.
      sensor_noise_(sdk::splitmix64(s.seed)),
      x_(sample_model_.constrain(s.initial)) {
  require(s.tick_s > 0.0 && std::isfinite(s.tick_s), "--tick must be > 0 s");
  require(std::isfinite(s.initial.x1) && std::isfinite(s.initial.x2) && s.initial.x1 >= 0.0 &&
              s.initial.x2 >= 0.0,
          "--x1 and --x2 must be levels >= 0 cm");
  for (std::size_t i = 0; i < 2; ++i)
    require(std::isfinite(s.sensors.gain_v_per_cm[i]) && std::isfinite(s.sensors.offset_v[i]),
            "sensor gains and offsets must be finite");
  require(s.sensors.noise_v >= 0.0 && std::isfinite(s.sensors.noise_v), "--sensor-noise must be >= 0 V");
  require(s.sensors.max_v > 0.0 && std::isfinite(s.sensors.max_v), "--sensor-max must be > 0 V");
  latch_overflow();
}

void RigPhysics::latch_overflow() noexcept {
  const double rim = sample_model_.parameters().overflow_level;
  if (rim <= 0.0) return;
  // constrain() caps a spilling tank exactly at the rim; the tolerance
  // only absorbs rounding.
  const double at_rim = rim * (1.0 - 1e-12);
  if (x_.x1 >= at_rim) overflow_ |= status_bit::overflow_upper;
  if (x_.x2 >= at_rim) overflow_ |= status_bit::overflow_lower;
}

void RigPhysics::advance_sample(double u) {
  x_ = sample_model_.step(x_, u, process_noise_).levels;
  t_ += sample_model_.parameters().sample_time;
  ++samples_;
  latch_overflow();
}

void RigPhysics::advance_to(double elapsed_s, double u) {
  // Whole ticks since the start; counting ticks (not adding dt to t_)
  // keeps the grid free of accumulated rounding.
  while (static_cast<double>(ticks_ + 1) * tick_s_ <= elapsed_s) {
    x_ = tick_model_.step(x_, u, process_noise_).levels;
    ++ticks_;
    t_ = static_cast<double>(ticks_) * tick_s_;
    latch_overflow();
  }
}

SensorReading RigPhysics::read_sensors() {
  SensorReading r;
  const double level[2] = {x_.x1, x_.x2};
  for (std::size_t i = 0; i < 2; ++i) {
    double v = sensors_.offset_v[i] + sensors_.gain_v_per_cm[i] * level[i];
    if (sensors_.noise_v > 0.0) v += sensors_.noise_v * sensor_noise_.normal();
    r.saturated[i] = v < 0.0 || v > sensors_.max_v;
    r.volts[i] = std::min(std::max(v, 0.0), sensors_.max_v);
  }
  return r;
}

std::uint32_t RigPhysics::take_overflow_flags() noexcept {
  const std::uint32_t f = overflow_;
  overflow_ = 0;
  return f;
}

}  // namespace aidrl::serial_rig::emulator
