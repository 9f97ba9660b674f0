/**
 * @file pi_law.cpp
 * The PI step of pi_law.hpp, per loop.
 */
#include "pi_law.hpp"

#include <algorithm>
#include <utility>

namespace aidrl::pi_controller {

const char *anti_windup_name(AntiWindup scheme) noexcept {
  switch (scheme) {
    case AntiWindup::conditional: return "conditional";
    case AntiWindup::back_calculation: return "back_calculation";
    case AntiWindup::none: return "none";
  }
  return "none";
}

std::optional<AntiWindup> parse_anti_windup(const std::string &name) {
  for (AntiWindup s : {AntiWindup::conditional, AntiWindup::back_calculation, AntiWindup::none})
    if (name == anti_windup_name(s)) return s;
  return std::nullopt;
}

PiLaw::PiLaw(const LawSettings &settings, LoopGains gains, std::vector<uint32_t> pairing, double ts,
             std::vector<double> u_min, std::vector<double> u_max)
    : settings_(settings),
      gains_(std::move(gains)),
      pairing_(std::move(pairing)),
      ts_(ts),
      u_min_(std::move(u_min)),
      u_max_(std::move(u_max)),
      q_(u_min_.size(), 0.0) {}

void PiLaw::reset() noexcept {
  std::fill(q_.begin(), q_.end(), 0.0);
  first_after_reset_ = true;
}

void PiLaw::compute(const double *y, const double *r, double *u) noexcept {
  const bool bumpless = first_after_reset_ && settings_.start_input.has_value();
  for (std::size_t i = 0; i < q_.size(); ++i) {
    const uint32_t j = pairing_[i];
    const double e = r[j] - y[j];
    double v;
    if (bumpless) {
      // The integrator absorbs whatever the proportional part and the offset
      // do not give, so the loop takes over from the start input smoothly.
      v = (*settings_.start_input)[i];
      q_[i] = v - gains_[i].kp * e - gains_[i].u0;
    } else {
      v = step_channel(i, e);
    }
    u[i] = settings_.clamp_output ? std::clamp(v, u_min_[i], u_max_[i]) : v;
  }
  first_after_reset_ = false;
}

double PiLaw::step_channel(std::size_t i, double e) noexcept {
  const Gains &g = gains_[i];
  const double p = g.kp * e;
  // Without integral action there is no integrator to protect: back-
  // calculation would otherwise turn q into a lag on the saturation excess
  // and make a P law (ki = 0) differ from the P prior.
  if (g.ki == 0.0) return p + q_[i] + g.u0;
  const double dq = g.ki * ts_ * e;
  const double w = p + q_[i] + dq + g.u0;  // output after plain integration
  switch (settings_.anti_windup) {
    case AntiWindup::none: q_[i] += dq; return w;
    case AntiWindup::conditional: {
      const bool winds_up = (w > u_max_[i] && dq > 0.0) || (w < u_min_[i] && dq < 0.0);
      if (winds_up) return p + q_[i] + g.u0;
      q_[i] += dq;
      return w;
    }
    case AntiWindup::back_calculation: {
      if (w >= u_min_[i] && w <= u_max_[i]) {  // unsaturated: plain integration
        q_[i] += dq;
        return w;
      }
      const double a = settings_.tracking_gain * ts_;
      const double bound = w > u_max_[i] ? u_max_[i] : u_min_[i];
      const double v = (w + a * bound) / (1.0 + a);
      q_[i] = v - p - g.u0;
      return v;
    }
  }
  return w;
}

}  // namespace aidrl::pi_controller
