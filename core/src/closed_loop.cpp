#include <aidrl/core/closed_loop.hpp>
#include <aidrl/core/errors.hpp>

namespace aidrl {

ClosedLoop::ClosedLoop(Plant &plant, Prior *prior, Learner *learner, const Task &task)
    : plant_(plant),
      prior_(prior),
      learner_(learner),
      task_(task),
      nx_(plant.info().n_state),
      ny_(plant.info().n_output),
      nu_(plant.info().n_input),
      x_(nx_),
      y_(ny_),
      r_(ny_),
      u_(nu_),
      u_applied_(nu_),
      u_prior_(nu_),
      action_(nu_),
      obs_(nx_ + ny_),
      next_obs_(nx_ + ny_) {
  if (learner_ != nullptr && (learner_->n_obs() != nx_ + ny_ || learner_->n_action() != nu_))
    throw Error("learner sizes do not match the plant: it was created for " + std::to_string(learner_->n_obs()) +
                " observations and " + std::to_string(learner_->n_action()) + " actions");
}

void ClosedLoop::start(uint64_t plant_seed, const double *x0, const double *r) {
  plant_.reset(plant_seed, x0, x_.data(), y_.data());
  if (prior_ != nullptr) prior_->reset();
  r_.assign(r, r + ny_);
  task_.observe(x_.data(), r_.data(), nx_, ny_, obs_.data());
}

void ClosedLoop::set_setpoint(const double *r) {
  r_.assign(r, r + ny_);
  task_.observe(x_.data(), r_.data(), nx_, ny_, obs_.data());
}

double ClosedLoop::step(bool explore, bool learn, bool last) {
  if (prior_ != nullptr)
    prior_->compute(x_.data(), y_.data(), r_.data(), u_prior_.data());
  else
    u_prior_.assign(nu_, task_.action_offset);
  if (learner_ != nullptr) {
    learner_->act(obs_.data(), explore, action_.data());
    for (uint32_t i = 0; i < nu_; ++i) u_[i] = u_prior_[i] + task_.action_scale * action_[i];
  } else {
    u_ = u_prior_;
  }
  plant_.step(u_.data(), x_.data(), y_.data(), u_applied_.data());
  const double reward = task_.reward_of(y_.data(), r_.data(), ny_);
  task_.observe(x_.data(), r_.data(), nx_, ny_, next_obs_.data());
  if (learn && learner_ != nullptr) learner_->observe(reward, next_obs_.data(), false, last);
  obs_.swap(next_obs_);
  return reward;
}

}  // namespace aidrl
