/**
 * @file double_tank_model.cpp
 * The double-tank equations, the RK4 sample step and the parameter checks.
 */
#include "double_tank_model.hpp"

#include <aidrl/sdk/format.hpp>
#include <aidrl/sdk/value_checks.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aidrl::double_tank {
namespace {

using sdk::format_number;  // the shortest text that reads back to the same double
using sdk::reject;
using sdk::require_at_least;
using sdk::require_finite;
using sdk::require_fraction;
using sdk::require_positive;

/** x + h*d, component-wise: one RK4 stage's argument. */
Levels advance(const Levels &x, double h, const Levels &d) noexcept {
  return {x.x1 + h * d.x1, x.x2 + h * d.x2};
}

}  // namespace

void validate(const Parameters &p) {
  require_fraction("c1", p.c1);
  require_fraction("c2", p.c2);
  require_at_least("g", p.g, 0.0, "cm/s^2");
  require_at_least("k", p.k, 0.0, "cm/(V*s)");
  require_finite("u_min", p.u_min, "V");
  require_finite("u_max", p.u_max, "V");
  if (!(p.u_min < p.u_max))
    reject("u_min (" + format_number(p.u_min) + " V) must be below u_max (" + format_number(p.u_max) + " V)");
  require_positive("sample_time", p.sample_time, "s");
  if (p.substeps < 1) reject("substeps must be >= 1, got " + std::to_string(p.substeps));
  require_at_least("process_noise_std", p.process_noise_std, 0.0, "cm");
  require_at_least("overflow_level", p.overflow_level, 0.0, "cm");
  require_fraction("overflow_to_lower", p.overflow_to_lower);
  require_positive("level_max_nominal", p.level_max_nominal, "cm");
  // Initial states are drawn in the nominal range; above the overflow level
  // they would spill before the first step, so such a range is a mistake.
  if (p.overflow_level > 0.0 && p.level_max_nominal > p.overflow_level)
    reject("level_max_nominal (" + format_number(p.level_max_nominal) + " cm) exceeds overflow_level (" +
           format_number(p.overflow_level) + " cm)");
  require_finite("safe_input", p.safe_input, "V");
  if (p.safe_input < p.u_min || p.safe_input > p.u_max)
    reject("safe_input (" + format_number(p.safe_input) + " V) must lie in [u_min, u_max] = [" +
           format_number(p.u_min) + ", " + format_number(p.u_max) + "] V");
}

DoubleTankModel::DoubleTankModel(const Parameters &p) : p_(p) { validate(p_); }

Levels DoubleTankModel::derivative(const Levels &x, double u) const noexcept {
  const double outflow_upper = p_.c1 * std::sqrt(2.0 * p_.g * std::max(x.x1, 0.0));
  const double outflow_lower = p_.c2 * std::sqrt(2.0 * p_.g * std::max(x.x2, 0.0));
  return {-outflow_upper + p_.k * u, outflow_upper - outflow_lower};
}

double DoubleTankModel::saturate(double u) const noexcept {
  return std::min(std::max(u, p_.u_min), p_.u_max);
}

Levels DoubleTankModel::constrain(const Levels &x) const noexcept {
  Levels c{std::max(x.x1, 0.0), std::max(x.x2, 0.0)};
  if (p_.overflow_level > 0.0) {
    if (c.x1 > p_.overflow_level) {
      c.x2 += p_.overflow_to_lower * (c.x1 - p_.overflow_level);
      c.x1 = p_.overflow_level;
    }
    c.x2 = std::min(c.x2, p_.overflow_level);
  }
  return c;
}

Levels DoubleTankModel::integrate_sample(const Levels &x, double u_applied) const noexcept {
  const double h = p_.sample_time / static_cast<double>(p_.substeps);
  Levels y = x;
  for (std::int64_t i = 0; i < p_.substeps; ++i) {
    const Levels k1 = derivative(y, u_applied);
    const Levels k2 = derivative(advance(y, 0.5 * h, k1), u_applied);
    const Levels k3 = derivative(advance(y, 0.5 * h, k2), u_applied);
    const Levels k4 = derivative(advance(y, h, k3), u_applied);
    y.x1 += h / 6.0 * (k1.x1 + 2.0 * k2.x1 + 2.0 * k3.x1 + k4.x1);
    y.x2 += h / 6.0 * (k1.x2 + 2.0 * k2.x2 + 2.0 * k3.x2 + k4.x2);
    // Clamping (and spilling) after every substep, not once per sample,
    // keeps the next substep's stages on physical levels.
    y = constrain(y);
  }
  return y;
}

SampleResult DoubleTankModel::step(const Levels &x, double u, SeededRandom &noise) const {
  SampleResult r;
  r.u_applied = saturate(u);
  r.levels = integrate_sample(x, r.u_applied);
  if (p_.process_noise_std > 0.0) {
    r.levels.x1 += p_.process_noise_std * noise.normal();
    r.levels.x2 += p_.process_noise_std * noise.normal();
    r.levels = constrain(r.levels);
  }
  return r;
}

Levels DoubleTankModel::draw_initial_levels(SeededRandom &random) const {
  Levels x;
  x.x1 = random.uniform(0.0, p_.level_max_nominal);
  x.x2 = random.uniform(0.0, p_.level_max_nominal);
  return x;
}

}  // namespace aidrl::double_tank
