/**
 * @file rig_plant.cpp
 * Pacing, measuring, draining and the safe input.
 */
#include "rig_plant.hpp"

#include <aidrl/sdk/format.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

namespace aidrl::serial_rig {
namespace {

using aidrl::sdk::Error;
using aidrl::sdk::format_number;

/** Rounding of an applied voltage in a SET reply, with a margin (V). */
constexpr double kAppliedInputTolerance = 1e-3;

/** A duration measured on the host clock, to 0.1 ms. */
std::string ms_text(std::int64_t ns) { return format_fixed(static_cast<double>(ns) / 1e6, 1) + " ms"; }

/** Measured levels to 0.001 cm: a fixed precision for measurements, whose
 *  shortest round-trip text would show the noise digits of a calibration. */
std::string levels_text(const Measurement &m) {
  return "x1 = " + format_fixed(m.x1, 3) + " cm, x2 = " + format_fixed(m.x2, 3) + " cm";
}

}  // namespace

RigPlant::RigPlant(const RigConfig &config, HostHooks hooks)
    : settings_(config.plant),
      watchdog_ms_(config.client.watchdog_ms),
      hooks_(hooks),
      port_(config.port, [hooks] { return hooks.now_ns(); }),
      client_(port_, config.dialect, config.client, hooks),
      period_ns_(static_cast<std::int64_t>(std::llround(config.plant.sample_time_s * 1e9))) {
  client_.connect();  // a device we do not know gets nothing but ID
  // The pump is off before anything else happens, whatever the rig was
  // doing when we arrived.
  guarded([&] { apply_safe_input(Reconnect::never); });
}

RigPlant::~RigPlant() {
  try {
    apply_safe_input(Reconnect::once);
  } catch (const Error &e) {
    hooks_.log(AIDRL_LOG_ERROR, "at shutdown, could not confirm that the pump is off: " +
                                    std::string(e.what()) + watchdog_note());
  } catch (...) {
    hooks_.log(AIDRL_LOG_ERROR, "at shutdown, could not confirm that the pump is off" + watchdog_note());
  }
  try {
    hooks_.log(AIDRL_LOG_INFO, summary());
  } catch (...) {
  }
}

template <class Body>
auto RigPlant::guarded(Body &&body) -> decltype(body()) {
  try {
    return body();
  } catch (const Error &e) {
    fail_safe(e);
  }
}

void RigPlant::fail_safe(const Error &e) {
  std::string note;
  if (client_.identity_confirmed()) {
    try {
      // One open attempt at most: after a lost link the reopen timeout has
      // just been spent, and the caller should hear about it now.
      apply_safe_input(Reconnect::once);
      note = "; the pump was set to the safe input (" + format_number(settings_.safe_input) + " V)";
    } catch (const std::exception &s) {
      note =
          "; the pump could not be set to the safe input (" + std::string(s.what()) + ")" + watchdog_note();
    }
  }
  const std::string message = e.what() + note;
  hooks_.log(AIDRL_LOG_ERROR, message);
  throw Error(e.code(), message);
}

std::string RigPlant::watchdog_note() const {
  if (watchdog_ms_ > 0)
    return "; the rig's watchdog stops the pump " + std::to_string(watchdog_ms_) +
           " ms after the last command";
  return "; the rig's watchdog is off: check that the pump has stopped";
}

void RigPlant::apply_safe_input(Reconnect policy) {
  if (settings_.safe_input == 0.0 && client_.supports(Op::stop)) {
    client_.transact(Op::stop, {}, policy);
    return;
  }
  RequestValues v;
  v.u = settings_.safe_input;
  client_.transact(Op::set_pump, v, policy);
}

void RigPlant::safe_stop() {
  try {
    apply_safe_input(client_.link_given_up() ? Reconnect::once : Reconnect::full);
  } catch (const Error &e) {
    throw Error(e.code(),
                "could not confirm that the pump is off: " + std::string(e.what()) + watchdog_note());
  }
}

Measurement RigPlant::measure(bool in_reset) {
  const ReplyFields f = client_.transact(Op::read_sensors);
  // make_dialect() guarantees that the GET template captures v1 and v2.
  const std::array<double, 2> readings{f.v1.value_or(0.0), f.v2.value_or(0.0)};
  std::array<double, 2> levels{};
  for (std::size_t i = 0; i < levels.size(); ++i) {
    levels[i] = settings_.calibration[i].level(readings[i]);
    require_plausible_level(i, readings[i], levels[i]);
  }
  Measurement m;
  m.x1 = levels[0];
  m.x2 = levels[1];
  m.status = f.status.value_or(0);
  note_status(m.status, f.status.has_value(), in_reset);
  return m;
}

void RigPlant::require_plausible_level(std::size_t channel, double reading, double level) const {
  const PhysicalRange &range = settings_.level_range[channel];
  if (range.admits(level)) return;
  // The CRC only says the line delivered what the rig sent; whether the
  // rig's value can be true is a separate question, asked here.
  const std::string x = "x" + std::to_string(channel + 1);
  const std::string what = "sensor " + std::to_string(channel + 1) + " reads " + format_number(reading) +
                           ", that is " + x + " = " + format_number(level) + " cm";
  const std::string limits = "[" + format_number(range.lowest()) + ", " + format_number(range.highest()) +
                             "] cm (" + x + "_level_min = " + format_number(range.min) + ", " + x +
                             "_level_max = " + format_number(range.max) +
                             ", level_tolerance = " + format_number(range.tolerance) + " cm)";
  throw Error(AIDRL_E_IO, "implausible reading from '" + client_.path() + "': " + what +
                              ", outside the physical range " + limits +
                              "; the sample was not used. Check the sensor and its calibration (" + x +
                              "_gain, " + x + "_offset)");
}

double RigPlant::plausible_applied_input(const ReplyFields &reply, double commanded) const {
  if (!reply.u) return commanded;  // the dialect's SET reply does not say
  // The rig clamps to its own range, which may be narrower than ours but
  // never wider: what it applied lies in [u_min, u_max] up to the rounding
  // of the reply ({u} has 4 decimals, {u_mv} whole mV).
  const PhysicalRange range{settings_.u_min, settings_.u_max, kAppliedInputTolerance};
  if (range.admits(*reply.u)) return *reply.u;
  const std::string range_text =
      "[" + format_number(settings_.u_min) + ", " + format_number(settings_.u_max) + "]";
  // The request is quoted as sent: format_fixed is the wire's formatter.
  throw Error(AIDRL_E_IO, "implausible reply from '" + client_.path() + "' to SET " +
                              format_fixed(commanded, 4) + " V: the rig reports applying " +
                              format_number(*reply.u) + " V, outside [u_min, u_max] = " + range_text +
                              " V; check that the rig's pump range and firmware match u_min and u_max");
}

void RigPlant::note_status(std::uint32_t status, bool has_status, bool in_reset) {
  if ((status & status_bit::watchdog) != 0) {
    ++counters_.watchdog_trips;
    if (in_reset)
      hooks_.log(AIDRL_LOG_INFO,
                 "the rig's watchdog stopped the pump while the host was idle "
                 "between episodes");
    else
      hooks_.log(AIDRL_LOG_WARNING,
                 "the rig's watchdog stopped the pump during the last sample: the "
                 "host was silent for longer than " +
                     std::to_string(watchdog_ms_) +
                     " ms, so the sample is not what the controller asked for");
  }
  constexpr std::uint32_t overflow = status_bit::overflow_upper | status_bit::overflow_lower;
  if ((status & overflow) != 0) {
    ++counters_.overflow_samples;
    if ((last_status_ & overflow) == 0)
      hooks_.log(AIDRL_LOG_INFO, std::string((status & status_bit::overflow_upper) != 0 ? "upper" : "lower") +
                                     " tank at its rim (overflowing)");
  }
  constexpr std::uint32_t saturated = status_bit::saturated1 | status_bit::saturated2;
  if ((status & saturated) != 0) {
    ++counters_.saturated_samples;
    if ((last_status_ & saturated) == 0)
      hooks_.log(AIDRL_LOG_WARNING, "a level sensor is at the end of its range: its reading is clipped");
  }
  const bool rig_lockstep = (status & status_bit::lockstep) != 0;
  if (has_status && rig_lockstep != settings_.lockstep && !lockstep_warned_) {
    lockstep_warned_ = true;
    hooks_.log(AIDRL_LOG_WARNING, rig_lockstep
                                      ? "the rig is an emulator in lock-step mode but "
                                        "lockstep = false: samples are paced in real time for nothing"
                                      : "lockstep = true but the rig runs in real time: "
                                        "samples are not paced and the sample period is meaningless");
  }
  last_status_ = status;
}

Measurement RigPlant::reset() {
  return guarded([&] {
    Measurement m;
    if (settings_.drain_on_reset) {
      m = drain();
    } else {
      // "Waits for the next sample": the previous episode's last input
      // holds for a full period, as every other input did.
      if (!settings_.lockstep && last_sample_ns_) {
        const std::int64_t next = *last_sample_ns_ + period_ns_;
        if (hooks_.now_ns() < next) hooks_.sleep_until(next, false);
      }
      const std::int64_t t = hooks_.now_ns();
      m = measure(true);
      last_sample_ns_ = t;
    }
    ++counters_.resets;
    return m;
  });
}

Measurement RigPlant::drain() {
  const double level = settings_.drain_level_cm;
  apply_safe_input(Reconnect::full);
  std::int64_t t = hooks_.now_ns();
  Measurement m = measure(true);
  const auto max_samples =
      static_cast<std::int64_t>(std::ceil(settings_.drain_timeout_s / settings_.sample_time_s - 1e-9));
  std::int64_t samples = 0;
  if (!(m.x1 < level && m.x2 < level))
    hooks_.log(AIDRL_LOG_INFO, "draining with the pump off until both levels are below " +
                                   format_number(level) + " cm (" + levels_text(m) + ")");
  while (!(m.x1 < level && m.x2 < level)) {
    if (samples >= max_samples)
      throw Error(AIDRL_E_TIMEOUT,
                  "the tanks did not drain below " + format_number(level) +
                      " cm within drain_timeout = " + format_number(settings_.drain_timeout_s) + " s (" +
                      levels_text(m) + "); check the outlets");
    if (hooks_.stop_requested())
      throw Error(AIDRL_E_DISCARD,
                  "reset interrupted by a stop request while draining (" + levels_text(m) + ")");
    // Re-sending the safe input once per sample feeds the rig's watchdog,
    // and in lock-step it is what lets the next GET advance one sample.
    RequestValues v;
    v.u = settings_.safe_input;
    client_.transact(Op::set_pump, v);
    if (!settings_.lockstep) {
      t += period_ns_;
      if (!hooks_.sleep_until(t, true)) continue;  // the loop head reports the stop
    }
    m = measure(true);
    ++samples;
  }
  if (samples > 0)
    hooks_.log(AIDRL_LOG_INFO,
               "drained after " + std::to_string(samples) + " sample(s) (" + levels_text(m) + ")");
  last_sample_ns_ = settings_.lockstep ? hooks_.now_ns() : t;
  return m;
}

StepResult RigPlant::step(double u) {
  if (!std::isfinite(u))
    throw Error(AIDRL_E_INVALID_ARG, "u = " + format_number(u) + " V is not finite; nothing was sent");
  const double u_sat = std::min(std::max(u, settings_.u_min), settings_.u_max);
  return guarded([&] {
    std::int64_t instant = 0;
    if (!settings_.lockstep) {
      const std::int64_t now = hooks_.now_ns();
      if (!last_sample_ns_) last_sample_ns_ = now;
      const std::int64_t late = now - *last_sample_ns_;
      counters_.worst_latency_ns = std::max(counters_.worst_latency_ns, late);
      if (late > period_ns_) {
        // The input of this period is already a period late: keeping the
        // old grid would shorten this sample to catch up, so restart it.
        ++counters_.overruns;
        hooks_.log(AIDRL_LOG_WARNING, "overrun: step() came " + ms_text(late) +
                                          " after the sample instant, more than the sample period (" +
                                          ms_text(period_ns_) + "); the sample clock restarts now");
        last_sample_ns_ = now;
      }
    }
    RequestValues v;
    v.u = u_sat;
    const ReplyFields f = client_.transact(Op::set_pump, v);
    StepResult r;
    r.u_applied = plausible_applied_input(f, u_sat);
    if (!settings_.lockstep) {
      instant = *last_sample_ns_ + period_ns_;
      hooks_.sleep_until(instant, false);
    }
    r.measurement = measure(false);
    // The planned instant, not the time the reply came: the grid must not
    // drift by the reply latency every sample.
    last_sample_ns_ = settings_.lockstep ? hooks_.now_ns() : instant;
    ++counters_.steps;
    return r;
  });
}

std::string RigPlant::summary() const {
  const PlantCounters &p = counters_;
  const LinkCounters &l = client_.counters();
  char buf[640];
  std::snprintf(
      buf, sizeof buf,
      "%llu steps, %llu resets, %llu overruns (worst step latency %s), %llu watchdog trips, "
      "%llu overflow samples, %llu saturated samples; link: %llu exchanges, %llu retries, %llu timeouts, "
      "%llu corrupt, %llu out of sequence, %llu rig checksum errors, %llu disconnects, %llu reconnects, "
      "%llu stale bytes",
      static_cast<unsigned long long>(p.steps), static_cast<unsigned long long>(p.resets),
      static_cast<unsigned long long>(p.overruns), ms_text(p.worst_latency_ns).c_str(),
      static_cast<unsigned long long>(p.watchdog_trips), static_cast<unsigned long long>(p.overflow_samples),
      static_cast<unsigned long long>(p.saturated_samples), static_cast<unsigned long long>(l.exchanges),
      static_cast<unsigned long long>(l.retries), static_cast<unsigned long long>(l.timeouts),
      static_cast<unsigned long long>(l.corrupt_replies), static_cast<unsigned long long>(l.out_of_sequence),
      static_cast<unsigned long long>(l.rig_checksum_errors), static_cast<unsigned long long>(l.disconnects),
      static_cast<unsigned long long>(l.reconnects), static_cast<unsigned long long>(l.stale_bytes));
  return buf;
}

}  // namespace aidrl::serial_rig
