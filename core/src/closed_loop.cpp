#include <aidrl/core/closed_loop.hpp>
#include <aidrl/core/errors.hpp>

#include <cmath>

namespace aidrl {

ClosedLoop::ClosedLoop(Plant &plant, Prior *prior, Learner *learner, const Task &task,
                       SafetySupervisor *safety)
    : plant_(plant),
      prior_(prior),
      learner_(learner),
      task_(task),
      safety_(safety != nullptr && safety->enabled() ? safety : nullptr),
      nx_(plant.info().n_state),
      ny_(plant.info().n_output),
      nu_(plant.info().n_input),
      ts_(plant.info().sample_time_s),
      x_(nx_),
      y_(ny_),
      r_(ny_),
      z_(ny_),
      u_(nu_),
      u_applied_(nu_),
      u_prior_(nu_),
      action_(nu_),
      obs_(task.n_obs(plant.info())),
      next_obs_(task.n_obs(plant.info())) {
  if (learner_ != nullptr && (learner_->n_obs() != obs_.size() || learner_->n_action() != nu_))
    throw Error("learner sizes do not match the plant and task: it was created for " +
                std::to_string(learner_->n_obs()) + " observations and " +
                std::to_string(learner_->n_action()) + " actions, the loop has " +
                std::to_string(obs_.size()) + " and " + std::to_string(nu_));
}

void ClosedLoop::start(uint64_t plant_seed, const double *x0, const double *r) {
  plant_.reset(plant_seed, x0, x_.data(), y_.data());
  if (prior_ != nullptr) prior_->reset();
  if (safety_ != nullptr) safety_->reset();
  r_.assign(r, r + ny_);
  z_.assign(ny_, 0.0);
  u_applied_ = plant_.info().input_safe;
  task_.observe(x_.data(), r_.data(), z_.data(), nx_, ny_, obs_.data());
}

void ClosedLoop::set_setpoint(const double *r) {
  r_.assign(r, r + ny_);
  task_.observe(x_.data(), r_.data(), z_.data(), nx_, ny_, obs_.data());
}

void ClosedLoop::prior_input() {
  if (prior_ != nullptr)
    prior_->compute(x_.data(), y_.data(), r_.data(), u_prior_.data());
  else
    u_prior_ = task_.action_offset;
  u_ = u_prior_;
}

void ClosedLoop::add_action() {
  bool finite = true;
  for (uint32_t i = 0; i < nu_; ++i) finite &= std::isfinite(action_[i]);
  if (!finite && safety_ != nullptr && safety_->fallback()) {
    safety_->note_fallback();  // u stays the prior's input; with no prior, the safe input
    if (prior_ == nullptr) u_ = plant_.info().input_safe;
  } else {
    for (uint32_t i = 0; i < nu_; ++i) u_[i] = u_prior_[i] + task_.action_scale[i] * action_[i];
  }
}

void ClosedLoop::compute_input(bool explore) {
  prior_input();
  if (learner_ != nullptr) {
    learner_->act(obs_.data(), explore, action_.data());
    add_action();
  }
  if (safety_ != nullptr) safety_->filter(x_.data(), u_.data());
}

void ClosedLoop::integrate_error() {
  // Conditional integration (anti-windup): with one input per output, stop
  // integrating while the applied input sits at a bound and the error would
  // push it further into that bound.
  const PlantInfo &info = plant_.info();
  for (uint32_t j = 0; j < ny_; ++j) {
    const double e = r_[j] - y_[j];
    if (nu_ == ny_) {
      const bool at_max = u_applied_[j] >= info.input_max[j] && e > 0;
      const bool at_min = u_applied_[j] <= info.input_min[j] && e < 0;
      if (at_max || at_min) continue;
    }
    z_[j] += e * ts_;
  }
}

void ClosedLoop::reset_control() {
  if (prior_ != nullptr) prior_->reset();
  if (safety_ != nullptr) safety_->reset();
  z_.assign(ny_, 0.0);
  u_applied_ = plant_.info().input_safe;
  control_started_ = false;
}

void ClosedLoop::control_at(const double *x, const double *y, const double *r, double *u) {
  x_.assign(x, x + nx_);
  y_.assign(y, y + ny_);
  r_.assign(r, r + ny_);
  if (task_.integral_error && control_started_) integrate_error();
  task_.observe(x_.data(), r_.data(), z_.data(), nx_, ny_, obs_.data());
  compute_input(false);
  // The caller's plant saturates; assume it saturates like the declared bounds.
  const PlantInfo &info = plant_.info();
  for (uint32_t k = 0; k < nu_; ++k) {
    u[k] = u_[k];
    u_applied_[k] = std::fmin(std::fmax(u_[k], info.input_min[k]), info.input_max[k]);
  }
  control_started_ = true;
}

double ClosedLoop::step(bool explore, bool learn, bool last) {
  compute_input(explore);
  return advance(learn, last);
}

double ClosedLoop::step_with_action(const double *action) {
  prior_input();
  action_.assign(action, action + nu_);
  add_action();
  if (safety_ != nullptr) safety_->filter(x_.data(), u_.data());
  return advance(false, false);
}

double ClosedLoop::advance(bool learn, bool last) {
  plant_.step(u_.data(), x_.data(), y_.data(), u_applied_.data());
  const double reward = task_.reward_of(y_.data(), r_.data(), ny_);
  if (task_.integral_error) integrate_error();
  task_.observe(x_.data(), r_.data(), z_.data(), nx_, ny_, next_obs_.data());
  if (learn && learner_ != nullptr) learner_->observe(reward, next_obs_.data(), false, last);
  obs_.swap(next_obs_);
  return reward;
}

}  // namespace aidrl
