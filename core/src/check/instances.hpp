// Instances for the checks that call a plugin's table: created through the
// one host (a failed create FAILs the row with the plugin's message), and
// the stand-ins the host would otherwise provide (the plant info a prior is
// created for, the config of a learner).
#pragma once

#include "check_support.hpp"

#include <aidrl/core/plugin_host.hpp>
#include <aidrl/sdk/seeded_random.hpp>

#include <vector>

namespace aidrl::check {

/// The plant a prior is checked against: a single-loop plant with two
/// states in [0, 30] m, one output in [0, 30] m and one input in
/// [0, 12] A (safe 0 A), sampled every second: the double tank's shape in
/// units of no shipped plant, so no prior can lean on them.
const aidrl_plant_info &reference_plant_info();

/// The learner config of every check: 3 observations, 1 action, residual,
/// 64 steps per update, the given seed.
aidrl_learner_config reference_learner_config(uint64_t seed);

/// A plant, prior or learner; Finding (with create's status and message)
/// when create fails.
PlantInstance make_plant(PluginHost &host, Probe &probe);
PriorInstance make_prior(PluginHost &host, Probe &probe);
LearnerInstance make_learner(PluginHost &host, Probe &probe, uint64_t seed);

/// A plant instance with its info checked enough to size the vectors of
/// every call (Finding otherwise), and those vectors.
class CheckedPlant {
 public:
  CheckedPlant(PluginHost &host, Probe &probe);
  const aidrl_plant_info &info() const { return *info_; }
  bool realtime() const { return (info_->flags & AIDRL_PLANT_FLAG_REALTIME) != 0; }
  /// x0 = the midpoint of state_min and state_max.
  std::vector<double> nominal_start() const;
  /// reset into x and y (phase "reset"); x0 may be NULL.
  aidrl_status reset(uint64_t seed, const double *x0);
  /// step with u into x, y, u_applied (phase "step").
  aidrl_status step(const std::vector<double> &u);
  /// reset() or step() that must succeed: Finding otherwise.
  void must_reset(uint64_t seed, const double *x0);
  void must_step(const std::vector<double> &u);
  /// The plugin's last_error().
  std::string last_error() const { return instance_.last_error(); }
  const aidrl_plant_api &api() const { return instance_.api(); }
  aidrl_plant *get() const { return instance_.get(); }
  /// Destroys the instance now (phase "destroy").
  void destroy();

  std::vector<double> x, y, u_applied;

 private:
  Probe &probe_;
  PlantInstance instance_;
  const aidrl_plant_info *info_ = nullptr;
};

/// A learner instance with the calls the checks make, each of which must
/// succeed (Finding otherwise), and the raw table for those that must not.
class CheckedLearner {
 public:
  CheckedLearner(PluginHost &host, Probe &probe, uint64_t seed);
  /// The action for obs (phase "act").
  std::vector<double> act(const std::vector<double> &obs, bool explore);
  void observe(double reward, const std::vector<double> &next_obs);
  /// update with stats; the statistics by value, names in *names.
  std::vector<double> update(std::vector<std::string> *names = nullptr);
  /// The whole state as save_state() writes it.
  std::vector<unsigned char> save();
  /// load_state's status for the first len bytes of blob.
  aidrl_status load(const std::vector<unsigned char> &blob, std::size_t len);
  std::string last_error() const { return instance_.last_error(); }
  const aidrl_learner_api &api() const { return instance_.api(); }
  aidrl_learner *get() const { return instance_.get(); }
  Probe &probe() { return probe_; }

 private:
  Probe &probe_;
  LearnerInstance instance_;
};

/// Random numbers of the checks: one generator, seeded by the subject.
class Draws {
 public:
  explicit Draws(uint64_t seed);
  double uniform(double lo, double hi);
  std::vector<double> uniform(const double *lo, const double *hi, uint32_t n);
  std::vector<double> uniform(uint32_t n, double lo, double hi);

 private:
  aidrl::sdk::SeededRandom random_;
};

}  // namespace aidrl::check
