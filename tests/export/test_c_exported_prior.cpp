// The exported_c prior: a compiled C export in the loop of a Session, its
// evaluation against the runner-driven loop, its refusals, `aidrl check`.
#include "test_c_support.hpp"

#include <aidrl/core/c_export_build.hpp>
#include <aidrl/core/controller_export.hpp>
#include <aidrl/core/errors.hpp>
#include <aidrl/core/session.hpp>

#include <support/child_process.hpp>
#include <support/files.hpp>

#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdio>

using namespace aidrl;
using namespace c_export_test;
using Catch::Matchers::Contains;

namespace {

SessionOptions options() {
  SessionOptions o;
  o.plugin_dirs = {AIDRL_TEST_BUILD_PLUGIN_DIR};
  o.use_manifest_plugin_path = false;
  return o;
}

Session session_of(const std::string &text, const std::string &dir) {
  return Session(Manifest::parse(text, dir + "/test.toml", dir), options());
}

const char *kTank = "[plant]\nplugin = \"double_tank\"\n[evaluation]\ncount = 6\n";

std::string exported_prior(const std::string &library) {
  return std::string(kTank) + "[prior]\nplugin = \"exported_c\"\nlibrary = \"" + library + "\"\n";
}

// A PI + policy controller for the plant and task of session s.
ControllerModel model_for(Session &s) {
  const PlantInfo &info = s.plant().info();
  ControllerModel m;
  for (uint32_t i = 0; i < info.n_state; ++i)
    m.states.push_back({info.state_names[i], info.state_units[i], info.state_min[i], info.state_max[i]});
  for (uint32_t j = 0; j < info.n_output; ++j)
    m.outputs.push_back({info.output_names[j], info.output_units[j], info.output_min[j], info.output_max[j]});
  for (uint32_t k = 0; k < info.n_input; ++k)
    m.inputs.push_back({info.input_names[k], info.input_units[k], info.input_min[k], info.input_max[k]});
  m.sample_time_s = info.sample_time_s;
  m.prior = pi_law(AntiWindupScheme::Conditional, info.sample_time_s);
  m.prior->u_min = {info.input_min[0]};
  m.prior->u_max = {info.input_max[0]};
  m.observation = s.task().observation_layout(info);
  m.action_scale = s.task().action_scale;
  m.action_offset = s.task().action_offset;
  m.policy = random_policy(m.n_obs(), {8, 8}, 1, LayerActivation::Tanh, LayerActivation::Tanh, 21);
  m.provenance.plant_plugin = "double_tank";
  return m;
}

// The evaluation of session s's episodes with the runner as the controller.
EvalResult runner_evaluation(Session &s, const ControllerModel &m) {
  ControllerModelRunner runner(m);
  const PlantInfo &info = s.plant().info();
  std::vector<double> x(info.n_state), y(info.n_output), u(info.n_input), ua(info.n_input);
  EvalResult result;
  const uint64_t seed = static_cast<uint64_t>(s.evaluation().integer("seed"));
  for (const EvalEpisode &e : s.eval_episodes()) {
    s.plant().reset(seed + static_cast<uint64_t>(e.index), e.initial.data(), x.data(), y.data());
    runner.reset();
    double ret = 0.0, abs_error = 0.0;
    for (int t = 0; t < s.task().episode_steps; ++t) {
      runner.step(x.data(), y.data(), e.setpoint.data(), u.data());
      s.plant().step(u.data(), x.data(), y.data(), ua.data());
      ret += s.task().reward_of(y.data(), e.setpoint.data(), info.n_output);
      abs_error += std::fabs(e.setpoint[0] - y[0]);
    }
    result.returns.push_back(ret);
    result.mean_abs_errors.push_back(abs_error / s.task().episode_steps);
  }
  result.return_spread = spread_of(result.returns);
  result.abs_error_spread = spread_of(result.mean_abs_errors);
  return result;
}

std::string built_export(Session &plain, const std::string &dir, double ts_scale = 1.0) {
  ControllerModel m = model_for(plain);
  m.sample_time_s *= ts_scale;
  return export_and_build(m, dir, "aidrl_controller");
}

}  // namespace

TEST_CASE("exported_c in a Session evaluates like the runner-driven loop", "[c_export][exported_c]") {
  aidrl_test::TempDir dir("c-prior");
  Session plain = session_of(kTank, dir.path());
  const ControllerModel m = model_for(plain);
  const std::string so = export_and_build(m, dir.path(), "aidrl_controller");
  Session deployed = session_of(exported_prior(so), dir.path());
  const EvalResult got = deployed.evaluate();
  const EvalResult want = runner_evaluation(plain, m);
  std::printf("exported_c on double_tank: mean return %.9g (runner %.9g), mean |e| %.9g (runner %.9g)\n",
              got.return_spread.mean, want.return_spread.mean, got.abs_error_spread.mean,
              want.abs_error_spread.mean);
  REQUIRE(got.returns.size() == 6);
  CHECK(std::fabs(got.return_spread.mean - want.return_spread.mean) < 1e-4);
  CHECK(std::fabs(got.abs_error_spread.mean - want.abs_error_spread.mean) < 1e-4);
  CHECK(got.abs_error_spread.mean > 0.01);  // a real run, not a trivial zero
}

TEST_CASE("exported_c refuses an empty library, other sizes and another sample time",
          "[c_export][exported_c]") {
  aidrl_test::TempDir dir("c-prior-refused");
  Session plain = session_of(kTank, dir.path());
  CHECK_THROWS_WITH(session_of(std::string(kTank) + "[prior]\nplugin = \"exported_c\"\n", dir.path()),
                    Contains("parameter 'library' is empty"));
  const std::string so = built_export(plain, dir.path());
  const std::string quad =
      "[plant]\nplugin = \"quadruple_tank\"\n[prior]\nplugin = \"exported_c\"\nlibrary = \"" + so + "\"\n";
  CHECK_THROWS_WITH(
      session_of(quad, dir.path()),
      Contains("was built for 2 states, 1 output, 1 input, the plant has 4 states, 2 outputs, 2 inputs"));
  try {
    session_of(quad, dir.path());
  } catch (const PluginCallError &e) {
    CHECK(e.status() == AIDRL_E_INVALID_ARG);
  }
  const std::string slow = built_export(plain, dir.path(), 2.5);
  CHECK_THROWS_WITH(session_of(exported_prior(slow), dir.path()), Contains("was built for a sample time of"));
  CHECK_THROWS_WITH(session_of(exported_prior(so) + "name = \"pump\"\n", dir.path()),
                    Contains("has no function pump_init"));
}

TEST_CASE("exported_c's relative library is relative to the manifest's folder", "[c_export][exported_c]") {
  aidrl_test::TempDir dir("c-prior-relative");
  Session plain = session_of(kTank, dir.path());
  const std::string so = built_export(plain, dir.path());
  const std::string relative = so.substr(dir.path().size() + 1);
  // From another folder: the host resolves the path against the manifest's
  // (AIDRL_PARAM_FLAG_PATH), not the current one.
  char old[4096];
  REQUIRE(getcwd(old, sizeof old) != nullptr);
  REQUIRE(chdir("/") == 0);
  std::string error;
  try {
    Session s = session_of(exported_prior(relative), dir.path());
    CHECK(s.evaluate().returns.size() == 6);
  } catch (const std::exception &e) {
    error = e.what();
  }
  REQUIRE(chdir(old) == 0);
  CHECK(error.empty());
}

TEST_CASE("aidrl check passes on exported_c", "[c_export][exported_c][check]") {
  aidrl_test::TempDir dir("c-prior-check");
  ControllerModel m = tank_model();  // the checker's reference plant: 2 states, 1 output, 1 input, Ts 1 s
  m.sample_time_s = 1.0;
  m.prior = pi_law(AntiWindupScheme::BackCalculation, 1.0);
  observe_states_and_setpoint(m, true);
  m.policy = random_policy(4, {8}, 1, LayerActivation::Tanh, LayerActivation::Tanh, 31);
  const std::string so = export_and_build(m, dir.path(), "aidrl_controller");
  aidrl_test::ChildProcess check(
      AIDRL_TEST_CLI,
      {"check", "exported_c", "--plugin-path", AIDRL_TEST_BUILD_PLUGIN_DIR, "--set", "library=" + so},
      dir.file("out.txt"), dir.file("err.txt"));
  const auto status = check.wait_for(120.0);
  REQUIRE(status.has_value());
  const std::string out =
      aidrl_test::read_text(dir.file("out.txt")) + aidrl_test::read_text(dir.file("err.txt"));
  INFO(out);
  CHECK(status->exited);
  CHECK(status->code == 0);
  CHECK(out.find("FAIL") == std::string::npos);
}
