#include "closed_loop_eval.hpp"

#include <double_tank_model.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pi_test {

ClosedLoopFigures evaluate(PriorInstance &prior, const std::vector<Episode> &episodes, uint32_t steps) {
  const aidrl::double_tank::DoubleTankModel model;
  aidrl::sdk::SeededRandom unused_noise(0);  // noise-free: never drawn
  ClosedLoopFigures f;
  for (const Episode &e : episodes) {
    if (prior.reset() != AIDRL_OK) throw std::runtime_error("reset: " + prior.last_error());
    aidrl::double_tank::Levels x{e.x1, e.x2};
    const double direction = e.setpoint > x.x2 ? 1.0 : (e.setpoint < x.x2 ? -1.0 : 0.0);
    double abs_error = 0.0, variation = 0.0, overshoot = 0.0, u_previous = 0.0;
    for (uint32_t t = 0; t < steps; ++t) {
      const double u = prior.compute(x.x2, e.setpoint);
      if (prior.last_status() != AIDRL_OK) throw std::runtime_error("compute: " + prior.last_error());
      const aidrl::double_tank::SampleResult s = model.step(x, u, unused_noise);
      x = s.levels;
      abs_error += std::fabs(e.setpoint - x.x2);
      overshoot = std::max(overshoot, direction * (x.x2 - e.setpoint));
      if (t > 0) variation += std::fabs(s.u_applied - u_previous);
      u_previous = s.u_applied;
    }
    f.mean_abs_error += abs_error / steps;
    f.input_variation += variation / steps;
    f.overshoot += overshoot;
  }
  const auto n = static_cast<double>(episodes.size());
  f.mean_abs_error /= n;
  f.input_variation /= n;
  f.overshoot /= n;
  return f;
}

double mean_abs_error(PriorInstance &prior, const std::vector<Episode> &episodes, uint32_t steps) {
  return evaluate(prior, episodes, steps).mean_abs_error;
}

}  // namespace pi_test
