#include "tank_tuning_plant.hpp"

namespace pi_test {

TankTuningPlant::TankTuningPlant(const std::vector<Episode> &episodes, uint32_t steps, uint64_t seed) {
  for (const Episode &e : episodes) {
    setpoints_.push_back(e.setpoint);
    initial_states_.push_back(e.x1);
    initial_states_.push_back(e.x2);
  }
  const aidrl::double_tank::Parameters &p = model_.parameters();
  u_min_ = p.u_min;
  u_max_ = p.u_max;
  u_safe_ = p.safe_input;
  info_.struct_size = sizeof(aidrl_plant_info);
  info_.flags = AIDRL_PLANT_FLAG_SIMULATOR;
  info_.n_state = 2;
  info_.n_output = 1;
  info_.n_input = 1;
  info_.sample_time_s = p.sample_time;
  info_.input_min = &u_min_;
  info_.input_max = &u_max_;
  info_.input_safe = &u_safe_;
  info_.state_min = x_min_;
  info_.state_max = x_max_;
  info_.output_min = &x_min_[1];
  info_.output_max = &x_max_[1];
  // The names and units the double-tank plugin gives, which the tuner's
  // log prints.
  static const char *const kStateNames[] = {"x1", "x2"}, *const kStateUnits[] = {"cm", "cm"};
  static const char *const kInputNames[] = {"u"}, *const kInputUnits[] = {"V"};
  info_.state_names = kStateNames;
  info_.state_units = kStateUnits;
  info_.output_names = &kStateNames[1];
  info_.output_units = &kStateUnits[1];
  info_.input_names = kInputNames;
  info_.input_units = kInputUnits;

  plant_.struct_size = sizeof(aidrl_tuning_plant);
  plant_.ctx = this;
  plant_.info = &info_;
  plant_.reset = &TankTuningPlant::on_reset;
  plant_.step = &TankTuningPlant::on_step;
  plant_.n_episodes = static_cast<uint32_t>(episodes.size());
  plant_.episode_steps = steps;
  plant_.setpoints = setpoints_.data();
  plant_.initial_states = initial_states_.data();
  plant_.seed = seed;
}

aidrl_status TankTuningPlant::on_reset(void *ctx, uint64_t seed, const double *x0, double *x, double *y) {
  auto *self = static_cast<TankTuningPlant *>(ctx);
  ++self->resets_;
  self->noise_ = aidrl::sdk::SeededRandom(seed);
  self->levels_ = self->model_.constrain({x0[0], x0[1]});
  x[0] = self->levels_.x1;
  x[1] = self->levels_.x2;
  y[0] = self->levels_.x2;
  return AIDRL_OK;
}

aidrl_status TankTuningPlant::on_step(void *ctx, const double *u, double *x, double *y, double *u_applied) {
  auto *self = static_cast<TankTuningPlant *>(ctx);
  if (++self->steps_taken_ == self->fail_at_) return AIDRL_E_IO;
  const aidrl::double_tank::SampleResult s = self->model_.step(self->levels_, u[0], self->noise_);
  self->levels_ = s.levels;
  x[0] = s.levels.x1;
  x[1] = s.levels.x2;
  y[0] = s.levels.x2;
  u_applied[0] = s.u_applied;
  return AIDRL_OK;
}

}  // namespace pi_test
