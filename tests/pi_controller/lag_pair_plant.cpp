#include "lag_pair_plant.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace pi_test {
namespace {

constexpr double kTau[2] = {5.0, 20.0}, kGain[2] = {1.0, 0.5};

const char *const kOutputNames[] = {"fast", "slow"};
const char *const kOutputUnits[] = {"cm", "cm"};
const char *const kInputNames[] = {"u_a", "u_b"};
const char *const kInputUnits[] = {"V", "V"};

}  // namespace

std::vector<PairEpisode> draw_pair_episodes(uint32_t n, uint64_t seed) {
  std::mt19937_64 engine(seed);
  const auto uniform = [&engine](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(engine() >> 11) * 0x1.0p-53;
  };
  std::vector<PairEpisode> episodes(n);
  for (PairEpisode &e : episodes) {
    e.setpoint[0] = uniform(1.0, 9.0);
    e.setpoint[1] = uniform(0.5, 4.5);
    e.initial[0] = uniform(0.0, 10.0);
    e.initial[1] = uniform(0.0, 5.0);
  }
  return episodes;
}

LagPairPlant::LagPairPlant(const std::vector<PairEpisode> &episodes, uint32_t steps, uint64_t seed,
                           bool crossed)
    : crossed_(crossed) {
  for (const PairEpisode &e : episodes) {
    setpoints_.insert(setpoints_.end(), {e.setpoint[0], e.setpoint[1]});
    initial_states_.insert(initial_states_.end(), {e.initial[0], e.initial[1]});
  }
  info_.struct_size = sizeof(aidrl_plant_info);
  info_.flags = AIDRL_PLANT_FLAG_SIMULATOR;
  info_.n_state = info_.n_output = info_.n_input = 2;
  info_.sample_time_s = 1.0;
  info_.input_min = u_min_;
  info_.input_max = u_max_;
  info_.input_safe = u_safe_;
  info_.state_min = info_.output_min = y_min_;
  info_.state_max = info_.output_max = y_max_;
  info_.state_names = info_.output_names = kOutputNames;
  info_.state_units = info_.output_units = kOutputUnits;
  info_.input_names = kInputNames;
  info_.input_units = kInputUnits;

  plant_.struct_size = sizeof(aidrl_tuning_plant);
  plant_.ctx = this;
  plant_.info = &info_;
  plant_.reset = &LagPairPlant::on_reset;
  plant_.step = &LagPairPlant::on_step;
  plant_.n_episodes = static_cast<uint32_t>(episodes.size());
  plant_.episode_steps = steps;
  plant_.setpoints = setpoints_.data();
  plant_.initial_states = initial_states_.data();
  plant_.seed = seed;
}

aidrl_status LagPairPlant::on_reset(void *ctx, uint64_t /*seed*/, const double *x0, double *x, double *y) {
  auto *self = static_cast<LagPairPlant *>(ctx);
  for (int j = 0; j < 2; ++j) x[j] = y[j] = self->y_[j] = x0[j];
  return AIDRL_OK;
}

aidrl_status LagPairPlant::on_step(void *ctx, const double *u, double *x, double *y, double *u_applied) {
  auto *self = static_cast<LagPairPlant *>(ctx);
  ++self->steps_taken_;
  for (int i = 0; i < 2; ++i) u_applied[i] = std::clamp(u[i], self->u_min_[i], self->u_max_[i]);
  for (int j = 0; j < 2; ++j) {
    const double a = std::exp(-self->info_.sample_time_s / kTau[j]);
    const double drive = u_applied[self->crossed_ ? 1 - j : j];
    self->y_[j] = a * self->y_[j] + (1.0 - a) * kGain[j] * drive;
    x[j] = y[j] = self->y_[j];
  }
  return AIDRL_OK;
}

std::vector<double> LagPairPlant::mean_abs_errors(PriorInstance &prior) {
  std::vector<double> sums(2, 0.0);
  double x[2], y[2], u[2], u_applied[2];
  for (uint32_t ep = 0; ep < plant_.n_episodes; ++ep) {
    const double *r = &setpoints_[2 * ep];
    on_reset(this, 0, &initial_states_[2 * ep], x, y);
    if (prior.reset() != AIDRL_OK) throw std::runtime_error("reset failed: " + prior.last_error());
    for (uint32_t t = 0; t < plant_.episode_steps; ++t) {
      if (prior.api().compute(prior.get(), x, 2, y, 2, r, 2, u, 2) != AIDRL_OK)
        throw std::runtime_error("compute failed: " + prior.last_error());
      on_step(this, u, x, y, u_applied);
      for (int j = 0; j < 2; ++j) sums[j] += std::fabs(r[j] - y[j]);
    }
  }
  const double samples = static_cast<double>(plant_.n_episodes) * plant_.episode_steps;
  return {sums[0] / samples, sums[1] / samples, (sums[0] + sums[1]) / samples};
}

}  // namespace pi_test
