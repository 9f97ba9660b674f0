/// @file export_verification.cpp
/// verify_deployed() and sample_control_steps(): the evaluation loop of
/// evaluation.cpp, once with a deployed controller in the loop and the
/// toolkit's control step beside it, once recording the toolkit's own.
#include <aidrl/core/closed_loop.hpp>
#include <aidrl/core/errors.hpp>
#include <aidrl/core/export_verification.hpp>
#include <aidrl/core/stop_request.hpp>

#include <cmath>

namespace aidrl {
namespace {

/// The figures of one episode into result, as evaluate() forms them.
void add_episode(EvalResult &result, double ret, const std::vector<double> &abs_error_sums, int steps) {
  double summed = 0.0;
  for (std::size_t j = 0; j < abs_error_sums.size(); ++j) {
    summed += abs_error_sums[j];
    result.output_abs_errors[j].push_back(abs_error_sums[j] / steps);
  }
  result.returns.push_back(ret);
  result.mean_abs_errors.push_back(summed / steps);
}

void finish(EvalResult &result) {
  result.return_spread = spread_of(result.returns);
  result.abs_error_spread = spread_of(result.mean_abs_errors);
  for (const std::vector<double> &per_episode : result.output_abs_errors)
    result.output_abs_error_spread.push_back(spread_of(per_episode));
}

uint64_t eval_seed(Session &session) { return static_cast<uint64_t>(session.evaluation().integer("seed")); }

}  // namespace

ExportVerification verify_deployed(Session &session, DeployedController &deployed) {
  Plant &plant = session.plant();
  const PlantInfo &info = plant.info();
  const Task &task = session.task();
  const int steps = task.episode_steps;
  ClosedLoop toolkit(plant, session.prior(), session.learner(), task);
  std::vector<double> x(info.n_state), y(info.n_output), u_dep(info.n_input), u_ref(info.n_input),
      u_applied(info.n_input);
  ExportVerification v;
  v.deployed.steps_per_episode = steps;
  v.deployed.output_abs_errors.assign(info.n_output, {});
  for (const EvalEpisode &e : session.eval_episodes()) {
    plant.reset(eval_seed(session) + static_cast<uint64_t>(e.index),
                info.simulator ? e.initial.data() : nullptr, x.data(), y.data());
    toolkit.reset_control();
    deployed.reset();
    const double *r = e.setpoint.data();
    std::vector<double> abs_error_sums(info.n_output, 0.0);
    double ret = 0.0;
    for (int t = 0; t < steps; ++t) {
      throw_if_stop_requested(session.stop_flag(), "during the export's verification");
      toolkit.control_at(x.data(), y.data(), r, u_ref.data());
      deployed.step(x.data(), y.data(), r, u_dep.data());
      for (uint32_t k = 0; k < info.n_input; ++k) {
        const double d = std::fabs(u_dep[k] - u_ref[k]);
        if (!(d <= v.max_input_difference)) {  // also catches NaN
          v.max_input_difference = std::isnan(d) ? HUGE_VAL : d;
          v.worst_episode = e.index;
          v.worst_step = t;
          v.worst_input = k;
        }
      }
      plant.step(u_dep.data(), x.data(), y.data(), u_applied.data());
      ret += task.reward_of(y.data(), r, info.n_output);
      for (uint32_t j = 0; j < info.n_output; ++j) abs_error_sums[j] += std::fabs(r[j] - y[j]);
      ++v.samples;
    }
    add_episode(v.deployed, ret, abs_error_sums, steps);
  }
  finish(v.deployed);
  return v;
}

std::vector<ControlSample> sample_control_steps(Session &session, int max_episodes, int stride) {
  const PlantInfo &info = session.plant().info();
  const Task &task = session.task();
  ClosedLoop loop(session.plant(), session.prior(), session.learner(), task);
  std::vector<ControlSample> out;
  int episodes = 0;
  for (const EvalEpisode &e : session.eval_episodes()) {
    if (episodes++ >= max_episodes) break;
    loop.start(eval_seed(session) + static_cast<uint64_t>(e.index),
               info.simulator ? e.initial.data() : nullptr, e.setpoint.data());
    for (int t = 0; t < task.episode_steps; ++t) {
      throw_if_stop_requested(session.stop_flag(), "while sampling the toolkit's control steps");
      ControlSample s{loop.x(), loop.y(), loop.r(), loop.z(), {}, {}};
      loop.step(false, false, t == task.episode_steps - 1);
      if (t % stride != 0) continue;
      s.u = loop.u();
      s.u_residual.assign(info.n_input, 0.0);
      if (loop.has_learner())
        for (uint32_t k = 0; k < info.n_input; ++k) s.u_residual[k] = task.action_scale[k] * loop.action()[k];
      out.push_back(std::move(s));
    }
  }
  return out;
}

}  // namespace aidrl
