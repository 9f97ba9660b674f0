// describe_controller() and ControllerModelRunner against the toolkit's
// own control step (ClosedLoop::control_at), in closed loop with the
// double tank: the model is a complete description of the controller
// exactly when the runner reproduces the toolkit, for every prior and
// learner that can describe itself.
#include <aidrl/core/closed_loop.hpp>
#include <aidrl/core/controller_model.hpp>
#include <aidrl/core/errors.hpp>
#include <aidrl/core/session.hpp>
#include <aidrl/core/trainer.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "test_support.hpp"

using namespace aidrl;

namespace {

/// A session of an example manifest, its learner trained for steps samples.
std::unique_ptr<Session> trained(const std::string &example, int steps, aidrl_test::CapturingLogger &log,
                                 const std::vector<std::pair<std::string, std::string>> &sets = {}) {
  Manifest m = Manifest::load(aidrl_test::source_dir() + "/examples/" + example);
  for (const auto &[key, value] : sets) {
    const auto dot = key.find('.');
    m.set_override(key.substr(0, dot), key.substr(dot + 1), value);
  }
  if (steps > 0) {
    m.set_override("training", "total_steps", std::to_string(steps));
    m.set_override("training", "eval_every", std::to_string(steps));
  }
  auto s = std::make_unique<Session>(std::move(m), aidrl_test::fixture_options(&log));
  if (steps > 0) Trainer(*s, "").run();
  return s;
}

/// The largest |u_runner - u_toolkit| over the first n evaluation
/// episodes, the plant driven by the toolkit.
double max_difference(Session &s, const ControllerModel &model, int n) {
  ClosedLoop loop(s.plant(), s.prior(), s.learner(), s.task());
  ControllerModelRunner runner(model);
  const PlantInfo &info = s.plant().info();
  std::vector<double> x(info.n_state), y(info.n_output), u(info.n_input), u_model(info.n_input),
      applied(info.n_input);
  double worst = 0.0;
  int done = 0;
  for (const EvalEpisode &e : s.eval_episodes()) {
    if (done++ == n) break;
    s.plant().reset(1000 + static_cast<uint64_t>(e.index), e.initial.data(), x.data(), y.data());
    loop.reset_control();
    runner.reset();
    for (int t = 0; t < s.task().episode_steps; ++t) {
      loop.control_at(x.data(), y.data(), e.setpoint.data(), u.data());
      runner.step(x.data(), y.data(), e.setpoint.data(), u_model.data());
      for (uint32_t k = 0; k < info.n_input; ++k) worst = std::fmax(worst, std::fabs(u[k] - u_model[k]));
      s.plant().step(u.data(), x.data(), y.data(), applied.data());
    }
  }
  return worst;
}

ControllerModel model_of(Session &s) {
  return describe_controller(s.plant(), s.prior(), s.learner(), s.task(), {});
}

}  // namespace

TEST_CASE("the P prior's model is the P prior, to the last bit", "[export]") {
  aidrl_test::CapturingLogger log;
  auto s = trained("p_prior.toml", 0, log);
  const ControllerModel m = model_of(*s);
  REQUIRE(m.prior.has_value());
  CHECK_FALSE(m.policy.has_value());
  CHECK_FALSE(m.prior->has_memory());
  CHECK(m.prior->kp == std::vector<double>{2.0});
  CHECK(m.prior->u0 == std::vector<double>{5.0});
  CHECK(m.n_obs() == 0);
  CHECK(max_difference(*s, m, 100) == 0.0);
}

TEST_CASE("the PI prior's model reproduces its law with anti-windup", "[export]") {
  aidrl_test::CapturingLogger log;
  for (const char *scheme : {"\"conditional\"", "\"back_calculation\"", "\"none\""}) {
    auto s = trained("pi_prior.toml", 0, log,
                     {{"prior.ki", "0.05"}, {"prior.anti_windup", scheme}, {"prior.tracking_gain", "0.5"}});
    const ControllerModel m = model_of(*s);
    REQUIRE(m.prior.has_value());
    CHECK(m.prior->has_memory());
    INFO(scheme);
    CHECK(max_difference(*s, m, 100) < 1e-12);
  }
}

TEST_CASE("ResidualPPO's model matches the toolkit to float rounding, P and PI with integral error",
          "[export]") {
  aidrl_test::CapturingLogger log;
  for (const char *example : {"residual_ppo.toml", "residual_ppo_pi_integral.toml"}) {
    auto s = trained(example, 2000, log, {{"learner.critic_warmup_updates", "0"}});
    const ControllerModel m = model_of(*s);
    REQUIRE(m.policy.has_value());
    CHECK(m.policy->float32);
    CHECK(m.n_obs() == s->learner()->n_obs());
    CHECK(m.integral_error == s->task().integral_error);
    // PPO's GEMM kernel computes tanh with Eigen's rational approximation,
    // the runner with std::tanh: they differ by float rounding only.
    const double d = max_difference(*s, m, 100);
    INFO(example << ": max |du| = " << d);
    CHECK(d < 1e-5);
    CHECK(d > 0.0);  // the learner did act: its residual is not zero any more
  }
}

TEST_CASE("SAC and TD3 describe their deterministic policies", "[export]") {
  aidrl_test::CapturingLogger log;
  for (const char *example : {"residual_sac.toml", "residual_td3.toml"}) {
    // Small networks: the point is the description, and the suite runs under ASan too.
    auto s = trained(example, 400, log,
                     {{"learner.learning_starts", "200"}, {"learner.hidden_sizes", "[32, 32]"}});
    const ControllerModel m = model_of(*s);
    REQUIRE(m.policy.has_value());
    CHECK(m.policy->layers.back().activation == LayerActivation::Tanh);
    const double d = max_difference(*s, m, 20);
    INFO(example << ": max |du| = " << d);
    CHECK(d < 1e-5);
  }
}
