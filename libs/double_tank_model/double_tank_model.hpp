/**
 * @file double_tank_model.hpp
 * The double-tank process of docs/canonical-task.md as a plain C++ model, free of
 * the plugin ABI so that tests can drive it directly.
 *
 *     dx1/dt = -c1*sqrt(2*g*x1) + k*u
 *     dx2/dt =  c1*sqrt(2*g*x1) - c2*sqrt(2*g*x2)
 *
 * One sample: saturate u, integrate with classic RK4 over `substeps` equal
 * substeps (levels clamped at 0 and, if enabled, overflow spilled after
 * every substep), then add process noise and clamp/spill again.
 */
#ifndef AIDRL_DOUBLE_TANK_MODEL_HPP
#define AIDRL_DOUBLE_TANK_MODEL_HPP

#include <aidrl/sdk/seeded_random.hpp>

#include <cstdint>
#include <string>

namespace aidrl::double_tank {

using sdk::SeededRandom;  // the model draws its noise and start states from the SDK generator

/** Physical and numerical parameters. The defaults reproduce docs/canonical-task.md; the
 *  member names match the manifest keys. */
struct Parameters {
  /** Outlet hole area over tank cross-section, upper tank (1). */
  double c1 = 0.0019;
  /** Outlet hole area over tank cross-section, lower tank (1). */
  double c2 = 0.0019;
  /** Gravitational acceleration (cm/s^2). */
  double g = 981.0;
  /** Pump constant over tank cross-section (cm/(V*s)). */
  double k = 0.12;
  /** Lowest pump voltage the plant applies (V). */
  double u_min = 0.0;
  /** Highest pump voltage the plant applies (V). */
  double u_max = 10.0;
  /** Sample period (s). */
  double sample_time = 2.0;
  /** RK4 substeps per sample period. */
  std::int64_t substeps = 10;
  /** Standard deviation of the noise added to each level once per sample (cm). */
  double process_noise_std = 0.0;
  /** Level at which a tank overflows (cm); 0 turns the overflow model off. */
  double overflow_level = 0.0;
  /** Fraction of the upper tank's overflow that falls into the lower tank (1). */
  double overflow_to_lower = 0.5;
  /** Upper end of the nominal level range [0, level_max_nominal] (cm). */
  double level_max_nominal = 10.0;
  /** Pump voltage that leaves the process safe (V). */
  double safe_input = 0.0;
};

/** Throws std::invalid_argument, with a message naming the manifest key, if
 *  p cannot describe a double-tank process (non-finite or negative
 *  coefficients, u_min >= u_max, safe_input outside [u_min, u_max], ...). */
void validate(const Parameters &p);

/** Water levels of the two tanks (cm). */
struct Levels {
  /** Upper tank level x1 (cm). */
  double x1 = 0.0;
  /** Lower tank level x2 (cm). */
  double x2 = 0.0;
};

/** Result of one sample period. */
struct SampleResult {
  /** Levels at the end of the sample period (cm). */
  Levels levels;
  /** The input actually applied, after saturation (V). */
  double u_applied = 0.0;
};

/** The double-tank process: stateless, so one model serves any number of
 *  trajectories; the caller owns the levels and the generator. */
class DoubleTankModel {
 public:
  /** A model with parameters p (validated; throws std::invalid_argument). */
  explicit DoubleTankModel(const Parameters &p = Parameters{});

  /** The parameters in use. */
  const Parameters &parameters() const noexcept { return p_; }

  /** Time derivative of the levels (cm/s) for input u (V, not saturated
   *  here). Square roots take max(level, 0): an intermediate RK4 stage may
   *  dip below zero. */
  Levels derivative(const Levels &x, double u) const noexcept;

  /** u limited to [u_min, u_max]. */
  double saturate(double u) const noexcept;

  /** Levels clamped at 0 and, with the overflow model on, capped at
   *  overflow_level: the upper tank's excess goes to the lower tank with
   *  fraction overflow_to_lower (the rest is lost), then the lower tank's
   *  excess is lost. */
  Levels constrain(const Levels &x) const noexcept;

  /** Integrates one sample period from x with the already saturated input
   *  u_applied: RK4 over `substeps` substeps, constrain() after each. */
  Levels integrate_sample(const Levels &x, double u_applied) const noexcept;

  /** One full sample period: saturate u, integrate, then add process noise
   *  N(0, process_noise_std) to each level (x1 first, drawn from noise) and
   *  constrain again. noise is not touched when process_noise_std is 0. */
  SampleResult step(const Levels &x, double u, SeededRandom &noise) const;

  /** Initial levels drawn uniformly in [0, level_max_nominal), x1 first. */
  Levels draw_initial_levels(SeededRandom &random) const;

 private:
  Parameters p_;
};

}  // namespace aidrl::double_tank

#endif  // AIDRL_DOUBLE_TANK_MODEL_HPP
