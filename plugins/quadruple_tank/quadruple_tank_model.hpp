/**
 * @file quadruple_tank_model.hpp
 * The quadruple-tank process of K. H. Johansson, "The quadruple-tank
 * process: a multivariable laboratory process with an adjustable zero",
 * IEEE Trans. Control Systems Technology 8(3), 2000, as a plain C++ model
 * free of the plugin ABI, so tests drive it directly (docs/quadruple-tank.md):
 *
 *     dh1/dt = -a1/A1 sqrt(2 g h1) + a3/A1 sqrt(2 g h3) + gamma1 k1/A1 v1
 *     dh2/dt = -a2/A2 sqrt(2 g h2) + a4/A2 sqrt(2 g h4) + gamma2 k2/A2 v2
 *     dh3/dt = -a3/A3 sqrt(2 g h3) + (1 - gamma2) k2/A3 v2
 *     dh4/dt = -a4/A4 sqrt(2 g h4) + (1 - gamma1) k1/A4 v1
 *
 * Tanks 1 and 2 are the lower tanks (the outputs), tank 3 drains into
 * tank 1 and tank 4 into tank 2. Pump 1 feeds tanks 1 and 4, pump 2 tanks
 * 2 and 3; the valves split each pump's flow by gamma1, gamma2.
 *
 * One sample: saturate v, integrate with classic RK4 over `substeps` equal
 * substeps (levels clamped at 0 and, if enabled, overflow spilled after
 * every substep), then add process noise and clamp/spill again; the
 * measured outputs are h1, h2 plus optional measurement noise.
 */
#ifndef AIDRL_QUADRUPLE_TANK_MODEL_HPP
#define AIDRL_QUADRUPLE_TANK_MODEL_HPP

#include <aidrl/sdk/seeded_random.hpp>

#include <array>
#include <cstddef>
#include <cstdint>

namespace aidrl::quadruple_tank {

using sdk::SeededRandom;  // noise and start states come from the SDK generator

/** Number of tanks (states) and pumps (inputs); the outputs are tanks 1, 2. */
constexpr std::size_t kTankCount = 4, kPumpCount = 2, kOutputCount = 2;

/** Water levels h1..h4 (cm). */
using Levels = std::array<double, kTankCount>;
/** Pump voltages v1, v2 (V). */
using Voltages = std::array<double, kPumpCount>;

/** One of the paper's two operating points (its Table II): the pump
 *  constants and valve settings, and the levels and voltages the paper
 *  linearises at. */
struct OperatingPoint {
  const char *name;       ///< the `setting` value that selects it
  double k1, k2;          ///< pump constants (cm^3/(V*s))
  double gamma1, gamma2;  ///< valve splits (1)
  Levels h0;              ///< the paper's levels (cm)
  Voltages v0;            ///< the paper's voltages (V)
};

/** P-: gamma1 + gamma2 = 1.3 > 1, both zeros in the left half plane. */
inline constexpr OperatingPoint kMinimumPhase{"minimum_phase",        3.33,        3.35, 0.70, 0.60,
                                              {12.4, 12.7, 1.8, 1.4}, {3.00, 3.00}};
/** P+: gamma1 + gamma2 = 0.77 < 1, one zero in the right half plane. */
inline constexpr OperatingPoint kNonMinimumPhase{"non_minimum_phase",    3.14,        3.29, 0.43, 0.34,
                                                 {12.6, 13.0, 4.8, 4.9}, {3.15, 3.15}};

/** Physical and numerical parameters. The defaults are the paper's Table I
 *  and its minimum-phase setting; member names match the manifest keys. */
struct Parameters {
  /** Tank cross-sections A1..A4 (cm^2). */
  std::array<double, kTankCount> A{28.0, 32.0, 28.0, 32.0};
  /** Outlet hole cross-sections a1..a4 (cm^2). */
  std::array<double, kTankCount> a{0.071, 0.057, 0.071, 0.057};
  /** Gravitational acceleration (cm/s^2). */
  double g = 981.0;
  /** Pump constants (cm^3/(V*s)). */
  double k1 = kMinimumPhase.k1, k2 = kMinimumPhase.k2;
  /** Fraction of pump 1's flow into tank 1 (the rest into tank 4) and of
   *  pump 2's into tank 2 (the rest into tank 3). */
  double gamma1 = kMinimumPhase.gamma1, gamma2 = kMinimumPhase.gamma2;
  /** Pump voltage range the plant applies (V). */
  double u_min = 0.0, u_max = 10.0;
  /** Sample period (s). */
  double sample_time = 5.0;
  /** RK4 substeps per sample period. */
  std::int64_t substeps = 10;
  /** Standard deviation of the noise added to each level once per sample (cm). */
  double process_noise_std = 0.0;
  /** Standard deviation of the noise added to each measured output (cm). */
  double measurement_noise_std = 0.0;
  /** Level at which a tank overflows (cm); 0 turns the overflow model off. */
  double overflow_level = 20.0;
  /** Fraction of an upper tank's overflow that falls into the lower tank below it (1). */
  double overflow_to_lower = 0.5;
  /** Upper end of the nominal level range [0, level_max_nominal] of every tank (cm). */
  double level_max_nominal = 20.0;
  /** Nominal range of the outputs h1, h2 (cm): set points the pumps hold at steady state. */
  double output_min_nominal = 8.0, output_max_nominal = 16.0;
  /** Pump voltage that leaves the process safe (V). */
  double safe_input = 0.0;
};

/** Throws std::invalid_argument, with a message naming the manifest key, if
 *  p cannot describe a quadruple-tank process (non-positive areas, a valve
 *  split outside [0, 1], u_min >= u_max, an output range outside the level
 *  range, ...). */
void validate(const Parameters &p);

/** Result of one sample period. */
struct SampleResult {
  Levels levels;       ///< levels at the end of the sample period (cm)
  Voltages u_applied;  ///< the inputs actually applied, after saturation (V)
};

/** The quadruple-tank process: stateless, so one model serves any number of
 *  trajectories; the caller owns the levels and the generator. */
class QuadrupleTankModel {
 public:
  /** A model with parameters p (validated; throws std::invalid_argument). */
  explicit QuadrupleTankModel(const Parameters &p = Parameters{});

  const Parameters &parameters() const noexcept { return p_; }

  /** Time derivative of the levels (cm/s) for pump voltages v (not
   *  saturated here). Square roots take max(level, 0): an intermediate RK4
   *  stage may dip below zero. */
  Levels derivative(const Levels &h, const Voltages &v) const noexcept;

  /** v limited to [u_min, u_max]. */
  Voltages saturate(const Voltages &v) const noexcept;

  /** Levels clamped at 0 and, with the overflow model on, capped at
   *  overflow_level: tank 3's excess goes to tank 1 and tank 4's to tank 2
   *  with fraction overflow_to_lower (the rest is lost), then the lower
   *  tanks' excess is lost. */
  Levels constrain(const Levels &h) const noexcept;

  /** Integrates one sample period from h with the already saturated
   *  voltages: RK4 over `substeps` substeps, constrain() after each. */
  Levels integrate_sample(const Levels &h, const Voltages &u_applied) const noexcept;

  /** One full sample period: saturate v, integrate, then add process noise
   *  N(0, process_noise_std) to each level (h1 first, drawn from noise)
   *  and constrain again. noise is not touched when the std is 0. */
  SampleResult step(const Levels &h, const Voltages &v, SeededRandom &noise) const;

  /** The measured outputs h1, h2 plus N(0, measurement_noise_std) each
   *  (drawn from noise, h1 first; not touched when the std is 0). Not
   *  clamped: a noisy sensor may read below zero. */
  std::array<double, kOutputCount> measure(const Levels &h, SeededRandom &noise) const;

  /** The equilibrium of the equations for constant voltages v (no
   *  saturation, no overflow): sqrt(2 g h_i) a_i equals the inflow of tank i. */
  Levels steady_state(const Voltages &v) const noexcept;

  /** The paper's time constants T_i = A_i/a_i sqrt(2 h_i / g) (s) of the
   *  linearisation at levels h. */
  std::array<double, kTankCount> time_constants(const Levels &h) const noexcept;

  /** Initial levels drawn uniformly in [0, level_max_nominal), h1 first. */
  Levels draw_initial_levels(SeededRandom &random) const;

 private:
  Parameters p_;
};

}  // namespace aidrl::quadruple_tank

#endif  // AIDRL_QUADRUPLE_TANK_MODEL_HPP
