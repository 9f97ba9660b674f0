/**
 * @file quadruple_tank_model.cpp
 * The quadruple-tank equations, the RK4 sample step and the parameter checks.
 */
#include "quadruple_tank_model.hpp"

#include <aidrl/sdk/format.hpp>
#include <aidrl/sdk/value_checks.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace aidrl::quadruple_tank {
namespace {

using sdk::format_number;  // the shortest text that reads back to the same double
using sdk::reject;
using sdk::require_at_least;
using sdk::require_finite;
using sdk::require_fraction;
using sdk::require_positive;

/** "cross_section1".."cross_section4" or "a1".."a4": the manifest key of
 *  tank i's cross-section A_i or outlet hole a_i. */
std::string tank_key(const char *stem, std::size_t i) { return stem + std::to_string(i + 1); }

void validate_tanks(const Parameters &p) {
  for (std::size_t i = 0; i < kTankCount; ++i) {
    require_positive(tank_key("cross_section", i), p.A[i], "cm^2");
    require_at_least(tank_key("a", i), p.a[i], 0.0, "cm^2");
  }
  require_at_least("g", p.g, 0.0, "cm/s^2");
  require_at_least("k1", p.k1, 0.0, "cm^3/(V*s)");
  require_at_least("k2", p.k2, 0.0, "cm^3/(V*s)");
  require_fraction("gamma1", p.gamma1);
  require_fraction("gamma2", p.gamma2);
}

void validate_inputs(const Parameters &p) {
  require_finite("u_min", p.u_min, "V");
  require_finite("u_max", p.u_max, "V");
  if (!(p.u_min < p.u_max))
    reject("u_min (" + format_number(p.u_min) + " V) must be below u_max (" + format_number(p.u_max) + " V)");
  require_finite("safe_input", p.safe_input, "V");
  if (p.safe_input < p.u_min || p.safe_input > p.u_max)
    reject("safe_input (" + format_number(p.safe_input) + " V) must lie in [u_min, u_max] = [" +
           format_number(p.u_min) + ", " + format_number(p.u_max) + "] V");
}

void validate_ranges(const Parameters &p) {
  require_at_least("overflow_level", p.overflow_level, 0.0, "cm");
  require_fraction("overflow_to_lower", p.overflow_to_lower);
  require_positive("level_max_nominal", p.level_max_nominal, "cm");
  // Initial states are drawn in the nominal range; above the overflow level
  // they would spill before the first step, so such a range is a mistake.
  if (p.overflow_level > 0.0 && p.level_max_nominal > p.overflow_level)
    reject("level_max_nominal (" + format_number(p.level_max_nominal) + " cm) exceeds overflow_level (" +
           format_number(p.overflow_level) + " cm); lower it or raise overflow_level");
  require_finite("output_min_nominal", p.output_min_nominal, "cm");
  require_finite("output_max_nominal", p.output_max_nominal, "cm");
  if (!(p.output_min_nominal >= 0.0 && p.output_min_nominal < p.output_max_nominal &&
        p.output_max_nominal <= p.level_max_nominal))
    reject("the output range [output_min_nominal, output_max_nominal] = [" +
           format_number(p.output_min_nominal) + ", " + format_number(p.output_max_nominal) +
           "] cm must be a non-empty part of the level range [0, " + format_number(p.level_max_nominal) +
           "] cm");
}

/** x + h*d, component-wise: one RK4 stage's argument. */
Levels advance(const Levels &x, double h, const Levels &d) noexcept {
  Levels r;
  for (std::size_t i = 0; i < kTankCount; ++i) r[i] = x[i] + h * d[i];
  return r;
}

}  // namespace

void validate(const Parameters &p) {
  validate_tanks(p);
  validate_inputs(p);
  require_positive("sample_time", p.sample_time, "s");
  if (p.substeps < 1) reject("substeps must be >= 1, got " + std::to_string(p.substeps));
  require_at_least("process_noise_std", p.process_noise_std, 0.0, "cm");
  require_at_least("measurement_noise_std", p.measurement_noise_std, 0.0, "cm");
  validate_ranges(p);
}

QuadrupleTankModel::QuadrupleTankModel(const Parameters &p) : p_(p) { validate(p_); }

Levels QuadrupleTankModel::derivative(const Levels &h, const Voltages &v) const noexcept {
  Levels outflow;  // a_i sqrt(2 g h_i), cm^3/s
  for (std::size_t i = 0; i < kTankCount; ++i)
    outflow[i] = p_.a[i] * std::sqrt(2.0 * p_.g * std::max(h[i], 0.0));
  const double pump1 = p_.k1 * v[0], pump2 = p_.k2 * v[1];
  return {(-outflow[0] + outflow[2] + p_.gamma1 * pump1) / p_.A[0],
          (-outflow[1] + outflow[3] + p_.gamma2 * pump2) / p_.A[1],
          (-outflow[2] + (1.0 - p_.gamma2) * pump2) / p_.A[2],
          (-outflow[3] + (1.0 - p_.gamma1) * pump1) / p_.A[3]};
}

Voltages QuadrupleTankModel::saturate(const Voltages &v) const noexcept {
  return {std::min(std::max(v[0], p_.u_min), p_.u_max), std::min(std::max(v[1], p_.u_min), p_.u_max)};
}

Levels QuadrupleTankModel::constrain(const Levels &h) const noexcept {
  Levels c;
  for (std::size_t i = 0; i < kTankCount; ++i) c[i] = std::max(h[i], 0.0);
  if (p_.overflow_level > 0.0) {
    // Tank 3 sits above tank 1 and tank 4 above tank 2.
    for (std::size_t upper = 2; upper < kTankCount; ++upper) {
      const std::size_t lower = upper - 2;
      if (c[upper] > p_.overflow_level) {
        c[lower] += p_.overflow_to_lower * (c[upper] - p_.overflow_level);
        c[upper] = p_.overflow_level;
      }
    }
    c[0] = std::min(c[0], p_.overflow_level);
    c[1] = std::min(c[1], p_.overflow_level);
  }
  return c;
}

Levels QuadrupleTankModel::integrate_sample(const Levels &h, const Voltages &u_applied) const noexcept {
  const double dt = p_.sample_time / static_cast<double>(p_.substeps);
  Levels y = h;
  for (std::int64_t s = 0; s < p_.substeps; ++s) {
    const Levels k1 = derivative(y, u_applied);
    const Levels k2 = derivative(advance(y, 0.5 * dt, k1), u_applied);
    const Levels k3 = derivative(advance(y, 0.5 * dt, k2), u_applied);
    const Levels k4 = derivative(advance(y, dt, k3), u_applied);
    for (std::size_t i = 0; i < kTankCount; ++i)
      y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    // Clamping (and spilling) after every substep, not once per sample,
    // keeps the next substep's stages on physical levels.
    y = constrain(y);
  }
  return y;
}

SampleResult QuadrupleTankModel::step(const Levels &h, const Voltages &v, SeededRandom &noise) const {
  SampleResult r;
  r.u_applied = saturate(v);
  r.levels = integrate_sample(h, r.u_applied);
  if (p_.process_noise_std > 0.0) {
    for (double &level : r.levels) level += p_.process_noise_std * noise.normal();
    r.levels = constrain(r.levels);
  }
  return r;
}

std::array<double, kOutputCount> QuadrupleTankModel::measure(const Levels &h, SeededRandom &noise) const {
  std::array<double, kOutputCount> y{h[0], h[1]};
  if (p_.measurement_noise_std > 0.0)
    for (double &level : y) level += p_.measurement_noise_std * noise.normal();
  return y;
}

Levels QuadrupleTankModel::steady_state(const Voltages &v) const noexcept {
  // Each tank's outflow a_i sqrt(2 g h_i) equals its inflow; the upper
  // tanks first, since their outflow feeds the lower ones.
  const double pump1 = p_.k1 * v[0], pump2 = p_.k2 * v[1];
  const double inflow3 = (1.0 - p_.gamma2) * pump2, inflow4 = (1.0 - p_.gamma1) * pump1;
  const double inflow1 = p_.gamma1 * pump1 + inflow3, inflow2 = p_.gamma2 * pump2 + inflow4;
  const auto level_for = [&](double inflow, std::size_t i) {
    const double speed = inflow / p_.a[i];  // sqrt(2 g h), cm/s
    return speed * speed / (2.0 * p_.g);
  };
  return {level_for(inflow1, 0), level_for(inflow2, 1), level_for(inflow3, 2), level_for(inflow4, 3)};
}

std::array<double, kTankCount> QuadrupleTankModel::time_constants(const Levels &h) const noexcept {
  std::array<double, kTankCount> t;
  for (std::size_t i = 0; i < kTankCount; ++i) t[i] = p_.A[i] / p_.a[i] * std::sqrt(2.0 * h[i] / p_.g);
  return t;
}

Levels QuadrupleTankModel::draw_initial_levels(SeededRandom &random) const {
  Levels h;
  for (double &level : h) level = random.uniform(0.0, p_.level_max_nominal);
  return h;
}

}  // namespace aidrl::quadruple_tank
