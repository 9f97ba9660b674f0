#include "gae.hpp"

namespace aidrl::ppo {

void compute_gae(long n, const double* rewards, const double* values, const double* next_values,
                 const uint8_t* terminated, const uint8_t* truncated, const GaeConfig& config,
                 double* advantages, double* returns) {
  const double gamma = config.gamma, lambda = config.lambda;
  double last = 0.0;
  for (long t = n - 1; t >= 0; --t) {
    const bool done = terminated[t] || truncated[t];
    double reward = rewards[t];
    if (truncated[t] && !terminated[t]) reward += gamma * next_values[t];
    const double not_done = done ? 0.0 : 1.0;
    const double next_value = t == n - 1 ? next_values[t] : values[t + 1];
    // A finished episode contributes nothing after t (not_done = 0), which
    // also keeps an unused next_value out of the sum.
    const double delta = reward + (done ? 0.0 : gamma * next_value) - values[t];
    last = delta + gamma * lambda * not_done * last;
    advantages[t] = last;
    returns[t] = last + values[t];
  }
}

}  // namespace aidrl::ppo
