// The tuning plant a host would lend the PI prior, built here on the
// double-tank model library (aidrl_double_tank_model) so that the tests do
// not depend on the core.
#ifndef AIDRL_TESTS_TANK_TUNING_PLANT_HPP
#define AIDRL_TESTS_TANK_TUNING_PLANT_HPP

#include "episodes.hpp"

#include <aidrl/plugin.h>

#include <double_tank_model.hpp>

#include <cstdint>
#include <vector>

namespace pi_test {

/** An aidrl_tuning_plant over the double-tank model for given episodes. */
class TankTuningPlant {
 public:
  /** Episodes of `steps` steps; seed goes to the struct's seed field. */
  TankTuningPlant(const std::vector<Episode> &episodes, uint32_t steps, uint64_t seed);
  TankTuningPlant(const TankTuningPlant &) = delete;
  TankTuningPlant &operator=(const TankTuningPlant &) = delete;

  /** The struct to hand to tune(). */
  const aidrl_tuning_plant *get() const { return &plant_; }
  /** The struct, writable, to test how tune() treats a broken one. */
  aidrl_tuning_plant &raw() { return plant_; }
  /** The plant info (sizes, Ts = 2 s, input bounds [0, 10] V). */
  const aidrl_plant_info &info() const { return info_; }
  /** Sample periods simulated so far. */
  int64_t steps_taken() const { return steps_taken_; }
  /** Episodes started so far. */
  int64_t resets() const { return resets_; }
  /** Makes the n-th step from now on (counting from 1) fail with AIDRL_E_IO. */
  void fail_at_step(int64_t n) { fail_at_ = steps_taken_ + n; }

 private:
  static aidrl_status on_reset(void *ctx, uint64_t seed, const double *x0, double *x, double *y);
  static aidrl_status on_step(void *ctx, const double *u, double *x, double *y, double *u_applied);

  aidrl::double_tank::DoubleTankModel model_;
  aidrl::sdk::SeededRandom noise_;
  aidrl::double_tank::Levels levels_;
  std::vector<double> setpoints_, initial_states_;
  double u_min_ = 0.0, u_max_ = 10.0, u_safe_ = 0.0;
  double x_min_[2] = {0.0, 0.0}, x_max_[2] = {10.0, 10.0};
  aidrl_plant_info info_{};
  aidrl_tuning_plant plant_{};
  int64_t steps_taken_ = 0, resets_ = 0, fail_at_ = -1;
};

}  // namespace pi_test

#endif  // AIDRL_TESTS_TANK_TUNING_PLANT_HPP
