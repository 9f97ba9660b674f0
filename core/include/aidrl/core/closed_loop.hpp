/// @file closed_loop.hpp
/// One closed loop: plant, optional prior, optional learner, the task that
/// connects them and the safety supervisor. Evaluation, training and
/// simulation all step it, so the control law u = sat(u_prior + scale * a)
/// exists in one place.
#pragma once

#include <aidrl/core/components.hpp>
#include <aidrl/core/safety.hpp>
#include <aidrl/core/task.hpp>

#include <vector>

namespace aidrl {

/// A closed loop with preallocated buffers (no allocation per step).
class ClosedLoop {
 public:
  /// Connects the parts (prior, learner and safety may be null; the plant
  /// not). All must outlive the loop.
  ClosedLoop(Plant &plant, Prior *prior, Learner *learner, const Task &task,
             SafetySupervisor *safety = nullptr);

  /// Starts an episode from x0 (nullptr: the plant's own choice) with set
  /// point r (n_output values); clears the integrated error.
  void start(uint64_t plant_seed, const double *x0, const double *r);
  /// Changes the set point mid-episode (tracking runs); the prior and the
  /// integrated error keep their state.
  void set_setpoint(const double *r);
  /// One sample: control, supervisor, plant step, reward. With explore the
  /// learner samples its action; with learn it is told the transition
  /// (truncated when last). Returns the reward.
  double step(bool explore, bool learn, bool last);
  /// One sample with the learner's action given by the caller (an
  /// environment API driving the loop from outside): the same law as step()
  /// with `action` (n_input values) in place of the learner's, then the
  /// plant step and the reward. The learner is neither asked nor told.
  /// Returns the reward.
  double step_with_action(const double *action);
  /// One control step for a loop owned by the caller (MATLAB, a C program):
  /// takes the measured state x and output y and the set point r, returns
  /// the input u (prior + learner mean, through the supervisor) without
  /// stepping the plant. The integrated error advances by one sample from
  /// the second call on; start() or reset_control() clears it.
  void control_at(const double *x, const double *y, const double *r, double *u);
  /// Clears the controller's memory for a caller-owned loop.
  void reset_control();

  const std::vector<double> &x() const { return x_; }                  ///< state
  const std::vector<double> &y() const { return y_; }                  ///< output
  const std::vector<double> &r() const { return r_; }                  ///< set point
  const std::vector<double> &z() const { return z_; }                  ///< integrated error
  const std::vector<double> &u() const { return u_; }                  ///< input asked for
  const std::vector<double> &u_applied() const { return u_applied_; }  ///< input applied
  const std::vector<double> &u_prior() const { return u_prior_; }      ///< prior's part
  const std::vector<double> &action() const { return action_; }        ///< learner's action
  const std::vector<double> &observation() const { return obs_; }      ///< learner's input
  /// The plant.
  Plant &plant() { return plant_; }
  /// The task.
  const Task &task() const { return task_; }
  /// Whether a learner is connected.
  bool has_learner() const { return learner_ != nullptr; }
  /// The supervisor, or nullptr.
  const SafetySupervisor *safety() const { return safety_; }

 private:
  void compute_input(bool explore);
  void prior_input();
  void add_action();
  double advance(bool learn, bool last);
  void integrate_error();

  Plant &plant_;
  Prior *prior_;
  Learner *learner_;
  const Task &task_;
  SafetySupervisor *safety_;
  uint32_t nx_, ny_, nu_;
  double ts_;
  std::vector<double> x_, y_, r_, z_, u_, u_applied_, u_prior_, action_, obs_, next_obs_;
  bool control_started_ = false;
};

}  // namespace aidrl
