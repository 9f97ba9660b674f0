/// @file closed_loop.hpp
/// One closed loop: plant, optional prior, optional learner and the task
/// that connects them. Evaluation, training and simulation all step it, so
/// the control law u = sat(u_prior + scale * a) exists in one place.
#pragma once

#include <aidrl/core/components.hpp>
#include <aidrl/core/task.hpp>

#include <vector>

namespace aidrl {

/// A closed loop with preallocated buffers (no allocation per step).
class ClosedLoop {
 public:
  /// Connects the parts (prior and learner may be null; the plant not).
  ClosedLoop(Plant &plant, Prior *prior, Learner *learner, const Task &task);

  /// Starts an episode from x0 (nullptr: the plant's own choice) with set
  /// point r (n_output values).
  void start(uint64_t plant_seed, const double *x0, const double *r);
  /// Changes the set point mid-episode (tracking runs); the prior keeps its state.
  void set_setpoint(const double *r);
  /// One sample: control, plant step, reward. With explore the learner
  /// samples its action; with learn it is told the transition (truncated
  /// when last). Returns the reward.
  double step(bool explore, bool learn, bool last);

  const std::vector<double> &x() const { return x_; }            ///< state
  const std::vector<double> &y() const { return y_; }            ///< output
  const std::vector<double> &r() const { return r_; }            ///< set point
  const std::vector<double> &u() const { return u_; }            ///< input asked for
  const std::vector<double> &u_applied() const { return u_applied_; }  ///< input applied
  const std::vector<double> &u_prior() const { return u_prior_; }      ///< prior's part
  const std::vector<double> &action() const { return action_; }        ///< learner's action
  /// The plant.
  Plant &plant() { return plant_; }
  /// The task.
  const Task &task() const { return task_; }
  /// Whether a learner is connected.
  bool has_learner() const { return learner_ != nullptr; }

 private:
  Plant &plant_;
  Prior *prior_;
  Learner *learner_;
  const Task &task_;
  uint32_t nx_, ny_, nu_;
  std::vector<double> x_, y_, r_, u_, u_applied_, u_prior_, action_, obs_, next_obs_;
};

}  // namespace aidrl
