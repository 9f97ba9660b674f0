/**
 * @file pi_law.hpp
 * The discrete PI law of the pi_controller prior, free of the plugin ABI so
 * that compute() and the tuner's closed loop run exactly the same code.
 *
 * One loop per input i, each with its own gains, driven by the error of
 * the output pairing[i] (e = r_j - y_j, j = pairing[i]); at sample t, with
 * sample period Ts:
 *
 *     q_t = q_{t-1} + ki*Ts*e_t        (integral term, in the input's unit)
 *     v_t = kp*e_t + q_t + u0          (the loop's output)
 *
 * i.e. u = kp*e + ki*sum(e*Ts) + u0 with the current error included in the
 * sum (backward Euler). The integral term is kept in the input's unit (V on
 * the double tank), not in output unit*s, so that back-calculation needs no
 * division by ki (ki may be 0) and a change of ki between episodes (after
 * tuning) does not make the output jump.
 *
 * Anti-windup, against the plant's input bounds [u_min, u_max]:
 *  - conditional: the step's integration is skipped when the output with it
 *    would lie beyond a bound and ki*e pushes it further out.
 *  - back_calculation: dq/dt = ki*e + kt*(sat(v) - v), discretised with
 *    implicit Euler. Because sat() is piecewise linear the implicit step has
 *    a closed form: with w the output after plain integration and a = kt*Ts,
 *    v = w inside the bounds and v = (w + a*bound)/(1 + a) beyond one. Unlike
 *    the usual explicit form it is stable for every kt >= 0 (kt -> infinity
 *    is clamping the output at the bound) and needs no one-step delay.
 *  - none: plain integration.
 */
#ifndef AIDRL_PI_CONTROLLER_PI_LAW_HPP
#define AIDRL_PI_CONTROLLER_PI_LAW_HPP

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aidrl::pi_controller {

/** How the integrator is kept from winding up at the input bounds. */
enum class AntiWindup {
  /** Stop integrating while saturated in the direction of the error. */
  conditional,
  /** Feed the saturation excess back into the integrator. */
  back_calculation,
  /** Plain integration. */
  none,
};

/** Every scheme's manifest text, '|'-separated: the choices of the schema's
 *  anti_windup. */
inline constexpr char kAntiWindupChoices[] = "conditional|back_calculation|none";

/** The manifest text of a scheme ("conditional", ...). */
const char *anti_windup_name(AntiWindup scheme) noexcept;

/** The scheme called name; std::nullopt for an unknown name. */
std::optional<AntiWindup> parse_anti_windup(const std::string &name);

/** The gains of one loop of the PI law (units: the loop's input unit per
 *  its output unit; V/cm on the double tank). */
struct Gains {
  /** Proportional gain (input unit per output unit). */
  double kp = 0.0;
  /** Integral gain (input unit per output unit and second). */
  double ki = 0.0;
  /** Output at zero error and empty integrator (input unit). */
  double u0 = 0.0;
};

/** The gains of every loop, loop i driving input i. */
using LoopGains = std::vector<Gains>;

/** Everything about the law except its gains. */
struct LawSettings {
  /** Anti-windup scheme. */
  AntiWindup anti_windup = AntiWindup::conditional;
  /** Back-calculation tracking gain kt (1/s); unused by the other schemes. */
  double tracking_gain = 0.0;
  /** Whether compute() limits its output to the input bounds. Off by
   *  default so that a residual learner can still move the applied input
   *  past the prior's bound; anti-windup works either way. */
  bool clamp_output = false;
  /** When set (one value per input), the first compute() after reset()
   *  sets each integrator so that the output equals this input: a bumpless
   *  start from a known input. */
  std::optional<std::vector<double>> start_input;
};

/** One PI loop per input, each with its own gains and integrator. Not
 *  thread-safe; one object per closed loop. */
class PiLaw {
 public:
  /** A law for u_min.size() inputs (u_max, gains and pairing the same
   *  length) with sample period ts (s); pairing[i] is the output whose error
   *  drives input i. The caller has validated the arguments. */
  PiLaw(const LawSettings &settings, LoopGains gains, std::vector<uint32_t> pairing, double ts,
        std::vector<double> u_min, std::vector<double> u_max);

  /** Replaces the gains (one per loop); the integrators keep their values. */
  void set_gains(const LoopGains &gains) { gains_ = gains; }
  /** The gains in use, one per loop. */
  const LoopGains &gains() const noexcept { return gains_; }
  /** The settings in use. */
  const LawSettings &settings() const noexcept { return settings_; }
  /** pairing()[i]: the output whose error drives input i. */
  const std::vector<uint32_t> &pairing() const noexcept { return pairing_; }
  /** Number of loops (= inputs = outputs). */
  std::size_t channels() const noexcept { return q_.size(); }
  /** The bounds anti-windup and clamping compare with, one per loop. */
  const std::vector<double> &u_min() const noexcept { return u_min_; }
  /** Upper bounds, as u_min(). */
  const std::vector<double> &u_max() const noexcept { return u_max_; }
  /** The sample period Ts the integrator uses (s). */
  double sample_time_s() const noexcept { return ts_; }

  /** Starts an episode: integrators to zero; with a start input set, the
   *  next compute() starts bumplessly from it. */
  void reset() noexcept;

  /** One sample: reads y and r (channels() values each) and writes u. */
  void compute(const double *y, const double *r, double *u) noexcept;

  /** Integral term of loop i (input unit), for tests and logs. */
  double integral(std::size_t i) const { return q_.at(i); }

 private:
  double step_channel(std::size_t i, double e) noexcept;

  LawSettings settings_;
  LoopGains gains_;
  std::vector<uint32_t> pairing_;
  double ts_;
  std::vector<double> u_min_, u_max_;
  std::vector<double> q_;
  bool first_after_reset_ = true;
};

}  // namespace aidrl::pi_controller

#endif  // AIDRL_PI_CONTROLLER_PI_LAW_HPP
