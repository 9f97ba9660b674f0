// The report's own closed-loop runs: each controller's deterministic policy
// on the evaluation set and on the tracking run (run_tracking, the plan of
// its manifest), recorded sample by sample, every output and input, so that
// metrics.hpp can measure them. Simulation only.
#include <aidrl/core/errors.hpp>
#include <aidrl/core/report.hpp>
#include <aidrl/core/session.hpp>
#include <aidrl/core/tracking.hpp>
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

// The plan a controller's tracking run follows: its manifest's, with the
// set points of an experiment file's override.
TrackingPlan plan_for(Session &s, const ControllerRunOptions &o) {
  TrackingPlan plan = s.tracking();
  if (!o.tracking) return plan;
  plan.setpoints.clear();
  // One value per segment (the old single-output keys) holds for every output.
  const std::size_t n_output = s.plant().info().n_output;
  for (const std::vector<double> &r : o.tracking->setpoints)
    plan.setpoints.push_back(r.size() == 1 ? std::vector<double>(n_output, r.front()) : r);
  if (o.tracking->steps_each > 0) plan.steps_each = o.tracking->steps_each;
  return plan;
}

MultiTrajectory tracking_run(Session &s, const TrackingPlan &plan, const StopFlag *stop) {
  const PlantInfo &info = s.plant().info();
  MultiTrajectory t(info.n_output, info.n_input, info.sample_time_s);
  run_tracking(s.loop(), info, plan, 0, stop, [&](const ClosedLoop &loop, const TrackingSample &sample) {
    if (sample.step == 0)
      t.initial_output = loop.y();
    else
      t.add(loop.r().data(), loop.u_applied().data(), loop.y().data());
  });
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

// What the first policy's plant tells about all of them: the metric options
// (per output, from its set-point range), the input bounds and the names and
// units of the signals measured.
void describe_plant(Session &s, const ControllerRunOptions &o, ControllerRuns &out) {
  const PlantInfo &info = s.plant().info();
  const Task &task = s.task();
  for (uint32_t i = 0; i < info.n_output; ++i) {
    out.metrics.push_back(o.metrics ? *o.metrics
                                    : report_metric_options(task.setpoint_max[i] - task.setpoint_min[i]));
    out.outputs.push_back({info.output_names[i], info.output_units[i]});
  }
  for (uint32_t j = 0; j < info.n_input; ++j) {
    out.input_bounds.push_back({info.input_min[j], info.input_max[j]});
    out.inputs.push_back({info.input_names[j], info.input_units[j]});
  }
}

// One evaluation episode, recorded; abs_error_sums[i] += |r_i - y_i| per
// step, in the order Session::evaluate adds them.
MultiTrajectory evaluation_episode(Session &s, const EvalEpisode &e, uint64_t seed,
                                   std::vector<double> &abs_error_sums) {
  const PlantInfo &info = s.plant().info();
  ClosedLoop &loop = s.loop();
  const int steps = s.task().episode_steps;
  loop.start(seed + static_cast<uint64_t>(e.index), e.initial.data(), e.setpoint.data());
  MultiTrajectory t(info.n_output, info.n_input, info.sample_time_s);
  t.initial_output = loop.y();
  for (int k = 0; k < steps; ++k) {
    loop.step(false, false, k == steps - 1);
    for (std::size_t i = 0; i < abs_error_sums.size(); ++i)
      abs_error_sums[i] += std::fabs(loop.r()[i] - loop.y()[i]);
    t.add(loop.r().data(), loop.u_applied().data(), loop.y().data());
  }
  return t;
}

// The evaluation set exactly as Session::evaluate runs it (same plant
// seeds, same order of sums), so the mean |e| can be checked bit for bit.
void run_evaluation_set(Session &s, const PolicySource &src, const StopFlag *stop, ControllerRuns &out) {
  const int steps = s.task().episode_steps;
  const auto seed = static_cast<uint64_t>(s.evaluation().integer("seed"));
  std::vector<MultiTrajectoryMetrics> episodes;
  std::vector<double> mean_abs_errors;
  for (const EvalEpisode &e : s.eval_episodes()) {
    check_stop(stop);
    std::vector<double> sums(out.outputs.size(), 0.0);
    const MultiTrajectory t = evaluation_episode(s, e, seed, sums);
    double summed = 0.0;
    for (double sum : sums) summed += sum;
    mean_abs_errors.push_back(summed / steps);
    episodes.push_back(multi_trajectory_metrics(t, out.input_bounds, out.metrics));
  }
  out.evaluation_seeds.push_back(src.seed);
  out.evaluation.push_back(average_over_episodes_by_output(episodes));
  out.evaluation_mean_abs_error.push_back(spread_of(mean_abs_errors).mean);
}

}  // namespace

ControllerRuns run_controller(const std::string &label, const std::vector<PolicySource> &sources,
                              std::size_t tracking_index, const ControllerRunOptions &o) {
  if (sources.empty()) throw Error(label + ": no policy to run");
  if (o.tracking && o.tracking->setpoints.empty())
    throw Error(label + ": the tracking run needs at least one set point");
  if (tracking_index >= sources.size()) tracking_index = 0;
  ControllerRuns out;
  out.label = label;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const PolicySource &src = sources[i];
    Session s(Manifest::load(src.manifest), report_session_options(o));
    prepare_policy(label, src, s);
    if (i == 0) describe_plant(s, o, out);
    s.restore_nominal_plant();
    run_evaluation_set(s, src, o.stop, out);
    if (i == tracking_index) {
      check_stop(o.stop);
      out.tracking_plan = plan_for(s, o);
      out.tracking = tracking_run(s, out.tracking_plan, o.stop);
      out.tracking_metrics = multi_trajectory_metrics(out.tracking, out.input_bounds, out.metrics);
      if (!src.checkpoint.empty()) out.tracking_seed = src.seed;
    }
  }
  return out;
}

}  // namespace aidrl
