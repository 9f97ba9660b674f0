#include "gae.hpp"

#include <limits>

namespace aidrl::ppo {

void compute_gae(long n, const double *rewards, const double *values, const double *next_values,
                 const uint8_t *terminated, const uint8_t *truncated, const GaeConfig &config,
                 double *advantages, double *returns) {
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

namespace {

// Mean and population variance, two passes, summed in index order.
struct Moments {
  double mean = 0.0, variance = 0.0;
};

template <class At>
Moments moments(long n, At at) {
  double sum = 0.0;
  for (long i = 0; i < n; ++i) sum += at(i);
  Moments m;
  m.mean = sum / static_cast<double>(n);
  double squares = 0.0;
  for (long i = 0; i < n; ++i) {
    const double d = at(i) - m.mean;
    squares += d * d;
  }
  m.variance = squares / static_cast<double>(n);
  return m;
}

}  // namespace

double explained_variance(long n, const double *values, const double *returns) {
  const double var_returns = moments(n, [returns](long i) { return returns[i]; }).variance;
  if (!(var_returns != 0.0)) return std::numeric_limits<double>::quiet_NaN();
  const double var_error = moments(n, [values, returns](long i) { return returns[i] - values[i]; }).variance;
  return 1.0 - var_error / var_returns;
}

}  // namespace aidrl::ppo
