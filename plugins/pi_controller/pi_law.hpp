/**
 * @file pi_law.hpp
 * The discrete PI law of the pi_controller prior, free of the plugin ABI so
 * that compute() and the tuner's closed loop run exactly the same code.
 *
 * Per channel, with e_k = r_k - y_k and sample period Ts:
 *
 *     q_k = q_{k-1} + ki*Ts*e_k        (integral term, in volts)
 *     v_k = kp*e_k + q_k + u0          (the controller's output)
 *
 * i.e. u = kp*e + ki*sum(e*Ts) + u0 with the current error included in the
 * sum (backward Euler). The integral term is kept in volts, not in cm*s, so
 * that back-calculation needs no division by ki (ki may be 0) and a change
 * of ki between episodes (after tuning) does not make the output jump.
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

/** The gains of the PI law. */
struct Gains {
  /** Proportional gain (V/cm). */
  double kp = 0.0;
  /** Integral gain (V/(cm*s)). */
  double ki = 0.0;
  /** Output at zero error and empty integrator (V). */
  double u0 = 0.0;
};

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
  /** When set, the first compute() after reset() sets the integrator so that
   *  the output equals this input (V): a bumpless start from a known input. */
  std::optional<double> start_input;
};

/** One PI loop per channel with a shared set of gains. Not thread-safe; one
 *  object per closed loop. */
class PiLaw {
 public:
  /** A law for u_min.size() channels (u_max the same length) with sample
   *  period ts (s). The caller has validated the arguments. */
  PiLaw(const LawSettings &settings, const Gains &gains, double ts, std::vector<double> u_min,
        std::vector<double> u_max);

  /** Replaces the gains; the integrator keeps its value in volts. */
  void set_gains(const Gains &gains) noexcept { gains_ = gains; }
  /** The gains in use. */
  const Gains &gains() const noexcept { return gains_; }
  /** The settings in use. */
  const LawSettings &settings() const noexcept { return settings_; }
  /** Number of channels. */
  std::size_t channels() const noexcept { return q_.size(); }

  /** Starts an episode: integrators to zero; with a start input set, the
   *  next compute() starts bumplessly from it. */
  void reset() noexcept;

  /** One sample: reads y and r (channels() values each) and writes u. */
  void compute(const double *y, const double *r, double *u) noexcept;

  /** Integral term of channel i (V), for tests and logs. */
  double integral(std::size_t i) const { return q_.at(i); }

 private:
  double step_channel(std::size_t i, double e) noexcept;

  LawSettings settings_;
  Gains gains_;
  double ts_;
  std::vector<double> u_min_, u_max_;
  std::vector<double> q_;
  bool first_after_reset_ = true;
};

}  // namespace aidrl::pi_controller

#endif  // AIDRL_PI_CONTROLLER_PI_LAW_HPP
