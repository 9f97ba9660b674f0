/**
 * @file closed_loop_cost.cpp
 * The closed-loop objective of closed_loop_cost.hpp.
 */
#include "closed_loop_cost.hpp"

#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/format.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

namespace aidrl::pi_controller {
namespace {

using aidrl::sdk::Error;

[[noreturn]] void reject(const std::string &message) { throw Error(AIDRL_E_INVALID_ARG, message); }

void require_size(const char *what, uint32_t got, uint32_t want) {
  if (got != want)
    reject(std::string("the tuning plant's ") + what + " is " + std::to_string(got) +
           ", but the prior was created for " + std::to_string(want));
}

void require_finite(const char *what, const double *values, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(values[i]))
      reject(std::string("the tuning plant's ") + what + "[" + std::to_string(i) +
             "] = " + aidrl::sdk::format_number(values[i]) + " is not finite");
}

}  // namespace

void check_tuning_plant(const aidrl_tuning_plant &plant, const aidrl_plant_info &prior_plant) {
  if (plant.info == nullptr || plant.reset == nullptr || plant.step == nullptr)
    reject("the tuning plant lacks info, reset or step");
  require_size("n_state", plant.info->n_state, prior_plant.n_state);
  require_size("n_output", plant.info->n_output, prior_plant.n_output);
  require_size("n_input", plant.info->n_input, prior_plant.n_input);
  if (plant.n_episodes == 0 || plant.episode_steps == 0)
    reject("tuning needs at least one episode of at least one step, got " + std::to_string(plant.n_episodes) +
           " episodes of " + std::to_string(plant.episode_steps) + " steps");
  if (plant.setpoints == nullptr || plant.initial_states == nullptr)
    reject("the tuning plant's setpoints or initial_states are NULL");
  require_finite("setpoints", plant.setpoints, std::size_t{plant.n_episodes} * plant.info->n_output);
  require_finite("initial_states", plant.initial_states, std::size_t{plant.n_episodes} * plant.info->n_state);
}

ClosedLoopCost::ClosedLoopCost(const aidrl_tuning_plant &plant, const PiLaw &law, const CostWeights &weights)
    : plant_(plant),
      law_(law),
      weights_(weights),
      x_(plant.info->n_state),
      y_(plant.info->n_output),
      u_(plant.info->n_input),
      u_applied_(plant.info->n_input),
      u_previous_(plant.info->n_input),
      direction_(plant.info->n_output),
      max_overshoot_(plant.info->n_output) {}

std::optional<CostTerms> ClosedLoopCost::evaluate(const LoopGains &gains, const std::function<bool()> &stop) {
  Sums sums;
  sums.abs_error.assign(y_.size(), 0.0);
  law_.set_gains(gains);
  for (uint32_t ep = 0; ep < plant_.n_episodes; ++ep) {
    if (stop()) return std::nullopt;
    run_episode(ep, sums);
  }
  return terms(sums);
}

void ClosedLoopCost::run_episode(uint32_t ep, Sums &sums) {
  const std::size_t ny = y_.size(), nx = x_.size();
  const double *r = plant_.setpoints + std::size_t{ep} * ny;
  const double *x0 = plant_.initial_states + std::size_t{ep} * nx;
  // The same seed for an episode in every evaluation (common random
  // numbers): a noisy plant then compares gains on the same noise, and
  // the tuning is deterministic.
  const uint64_t seed = plant_.seed + ep;
  const aidrl_status s = plant_.reset(plant_.ctx, seed, x0, x_.data(), y_.data());
  if (s < 0)
    throw Error(s, "the tuning plant's reset failed with status " + std::to_string(s) + " in episode " +
                       std::to_string(ep));
  law_.reset();
  for (std::size_t j = 0; j < ny; ++j) {
    direction_[j] = r[j] > y_[j] ? 1.0 : (r[j] < y_[j] ? -1.0 : 0.0);
    max_overshoot_[j] = 0.0;
  }
  for (uint32_t t = 0; t < plant_.episode_steps; ++t) step(ep, t, r, sums);
  for (std::size_t j = 0; j < ny; ++j) sums.overshoot += max_overshoot_[j];
}

void ClosedLoopCost::step(uint32_t ep, uint32_t t, const double *r, Sums &sums) {
  law_.compute(y_.data(), r, u_.data());
  const aidrl_status s = plant_.step(plant_.ctx, u_.data(), x_.data(), y_.data(), u_applied_.data());
  if (s < 0)
    throw Error(s, "the tuning plant's step failed with status " + std::to_string(s) + " in episode " +
                       std::to_string(ep) + ", step " + std::to_string(t));
  for (std::size_t j = 0; j < y_.size(); ++j) {
    sums.abs_error[j] += std::fabs(r[j] - y_[j]);
    max_overshoot_[j] = std::max(max_overshoot_[j], direction_[j] * (y_[j] - r[j]));
  }
  if (t > 0)
    for (std::size_t i = 0; i < u_.size(); ++i) sums.variation += std::fabs(u_applied_[i] - u_previous_[i]);
  u_previous_ = u_applied_;
}

CostTerms ClosedLoopCost::terms(const Sums &sums) const {
  const double episodes = static_cast<double>(plant_.n_episodes);
  const double samples = episodes * plant_.episode_steps;
  CostTerms c;
  for (const double output_sum : sums.abs_error) {
    c.output_abs_error.push_back(output_sum / samples);
    c.mean_abs_error += output_sum / samples;
  }
  c.input_variation = sums.variation / samples;
  c.overshoot = sums.overshoot / episodes;
  c.total =
      c.mean_abs_error + weights_.input_variation * c.input_variation + weights_.overshoot * c.overshoot;
  return c;
}

}  // namespace aidrl::pi_controller
