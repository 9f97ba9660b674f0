// The report's own closed-loop runs: each controller's deterministic policy
// on the evaluation set and on the tracking run, recorded sample by sample
// so that metrics.hpp can measure them. Simulation only.
#include <aidrl/core/errors.hpp>
#include <aidrl/core/report.hpp>
#include <aidrl/core/session.hpp>
#include <aidrl/core/trainer.hpp>

#include <cmath>

namespace aidrl {

MetricOptions report_metric_options(double setpoint_range) {
  MetricOptions o;
  o.min_step = 0.1 * setpoint_range;
  return o;
}

namespace {

void check_stop(const StopFlag *stop) {
  if (stop != nullptr && stop->load()) throw Error("report stopped on request");
}

// Steps the loop `steps` times and records the first output and input.
void record(ClosedLoop &loop, int steps, bool ends_episode, Trajectory &t, double &abs_error_sum) {
  for (int k = 0; k < steps; ++k) {
    loop.step(false, false, ends_episode && k == steps - 1);
    for (std::size_t j = 0; j < loop.r().size(); ++j) abs_error_sum += std::fabs(loop.r()[j] - loop.y()[j]);
    t.add(loop.r()[0], loop.u_applied()[0], loop.y()[0]);
  }
}

Trajectory tracking_run(Session &s, const TrackingPlan &plan) {
  const PlantInfo &info = s.plant().info();
  ClosedLoop &loop = s.loop();
  Trajectory t;
  t.sample_time_s = info.sample_time_s;
  const std::vector<double> empty_tanks(info.n_state, 0.0);
  double unused = 0.0;
  for (std::size_t i = 0; i < plan.setpoints.size(); ++i) {
    const std::vector<double> r(info.n_output, plan.setpoints[i]);
    if (i == 0) {
      loop.start(0, empty_tanks.data(), r.data());
      t.initial_output = loop.y()[0];
    } else {
      loop.set_setpoint(r.data());
    }
    record(loop, plan.steps_each, false, t, unused);
  }
  return t;
}

SessionOptions report_session_options(const ControllerRunOptions &o) {
  SessionOptions so;
  so.logger = o.logger;
  so.stop = o.stop;
  so.plugin_dirs = o.plugin_dirs;
  so.use_manifest_plugin_path = false;  // trust: a run folder's manifest does not choose the code (issue 10)
  return so;
}

// A report runs in simulation only; a policy with a checkpoint gets its
// learner state.
void prepare_policy(const std::string &label, const PolicySource &src, Session &s) {
  const PlantInfo &info = s.plant().info();
  if (info.realtime || !info.simulator)
    throw Error(label + ": the plant of " + src.manifest +
                " is a real-time device; a report runs controllers in simulation only");
  if (!src.checkpoint.empty()) {
    if (s.learner() == nullptr)
      throw Error(label + ": " + src.manifest + " has no [learner] to load " + src.checkpoint);
    load_learner_from_checkpoint(s, src.checkpoint);
  }
}

// What the first policy's plant tells about all of them: the metric options,
// the input bounds and the names and units of the signals measured.
void describe_plant(const std::string &label, Session &s, const ControllerRunOptions &o,
                    ControllerRuns &out) {
  const PlantInfo &info = s.plant().info();
  const Task &task = s.task();
  out.metrics = o.metrics ? *o.metrics : report_metric_options(task.setpoint_max[0] - task.setpoint_min[0]);
  out.input_bounds = {info.input_min[0], info.input_max[0]};
  out.output_name = info.output_names[0];
  out.input_name = info.input_names[0];
  out.output_unit = info.output_units[0];
  out.input_unit = info.input_units[0];
  if (info.n_output != 1 || info.n_input != 1)
    out.notes.push_back(label + ": the plant has " + std::to_string(info.n_output) + " outputs and " +
                        std::to_string(info.n_input) +
                        " inputs; the control metrics are of the first of each (" + out.output_name + ", " +
                        out.input_name + ")");
}

// The evaluation set exactly as Session::evaluate runs it (same plant
// seeds, same order of sums), so the mean |e| can be checked bit for bit.
void run_evaluation_set(Session &s, const PolicySource &src, const StopFlag *stop, ControllerRuns &out) {
  const int steps = s.task().episode_steps;
  const auto seed = static_cast<uint64_t>(s.evaluation().integer("seed"));
  std::vector<TrajectoryMetrics> episodes;
  std::vector<double> mean_abs_errors;
  for (const EvalEpisode &e : s.eval_episodes()) {
    check_stop(stop);
    s.loop().start(seed + static_cast<uint64_t>(e.index), e.initial.data(), e.setpoint.data());
    Trajectory t;
    t.sample_time_s = s.plant().info().sample_time_s;
    t.initial_output = s.loop().y()[0];
    double abs_error = 0.0;
    record(s.loop(), steps, true, t, abs_error);
    mean_abs_errors.push_back(abs_error / steps);
    episodes.push_back(trajectory_metrics(t, out.input_bounds, out.metrics));
  }
  out.evaluation_seeds.push_back(src.seed);
  out.evaluation.push_back(average_over_episodes(episodes));
  out.evaluation_mean_abs_error_cm.push_back(spread_of(mean_abs_errors).mean);
}

}  // namespace

ControllerRuns run_controller(const std::string &label, const std::vector<PolicySource> &sources,
                              std::size_t tracking_index, const ControllerRunOptions &o) {
  if (sources.empty()) throw Error(label + ": no policy to run");
  if (o.tracking.setpoints.empty() || o.tracking.steps_each <= 0)
    throw Error(label + ": the tracking run needs at least one set point and tracking_steps_each > 0");
  if (tracking_index >= sources.size()) tracking_index = 0;
  ControllerRuns out;
  out.label = label;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const PolicySource &src = sources[i];
    Session s(Manifest::load(src.manifest), report_session_options(o));
    prepare_policy(label, src, s);
    if (i == 0) describe_plant(label, s, o, out);
    s.restore_nominal_plant();
    run_evaluation_set(s, src, o.stop, out);
    if (i == tracking_index) {
      check_stop(o.stop);
      out.tracking = tracking_run(s, o.tracking);
      out.tracking_metrics = trajectory_metrics(out.tracking, out.input_bounds, out.metrics);
      if (!src.checkpoint.empty()) out.tracking_seed = src.seed;
    }
  }
  return out;
}

}  // namespace aidrl
