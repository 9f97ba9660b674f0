// The task's maps between plant and learner (docs/canonical-task.md "Policy input and
// output", docs/observation.md): observation = each nominal range mapped
// linearly onto [-1, 1], not clipped; reward = -sum_i w_i |r_i - y_i| (or
// squared); the control law u = u_prior + scale * a with a prior,
// u = offset + scale * a without, scale and offset per input.
// The action-side checks go through the closed loop with test_learner set
// to a known deterministic action.
#include "test_support.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/session.hpp>
#include <aidrl/core/task.hpp>

#include <catch2/catch.hpp>

using namespace aidrl;
using namespace aidrl_test;

namespace {

// The double tank's declared sizes and ranges ([0, 10] cm everywhere).
PlantInfo tank_info() {
  PlantInfo p;
  p.n_state = 2;
  p.n_output = 1;
  p.n_input = 1;
  p.sample_time_s = 2.0;
  p.state_min = {0.0, 0.0};
  p.state_max = {10.0, 10.0};
  p.output_min = {0.0};
  p.output_max = {10.0};
  p.input_min = {0.0};
  p.input_max = {10.0};
  p.state_names = {"x1", "x2"};
  return p;
}

// A [task] value as the manifest gives it: a list (one number is a list of one).
ParamValue real_value(double v) {
  ParamValue p;
  p.type = AIDRL_PARAM_REAL_LIST;
  p.list = {v};
  return p;
}

// A session over text with the fixtures on the path; the text is a manifest
// in a fresh folder.
struct FixtureSession {
  explicit FixtureSession(const std::string &text)
      : session(parse_manifest(text, dir.path()), fixture_options(&log)) {}
  TempDir dir;
  CapturingLogger log;
  Session session;
};

}  // namespace

TEST_CASE("the default observation is v/5 - 1 for [x1, x2, r], not clipped", "[task]") {
  const PlantInfo info = tank_info();
  const Task task = Task::from_params(ParamSet::defaults(task_schema()), info);
  CHECK(task.episode_steps == 200);
  CHECK(task.action_scale == std::vector<double>{5.0});   // half the input range [0, 10]
  CHECK(task.action_offset == std::vector<double>{5.0});  // its middle
  CHECK(task.error_weights == std::vector<double>{1.0});
  REQUIRE(task.n_obs(info) == 3);
  const double cases[][3] = {{0, 5, 10}, {2.5, 7.5, 3.797369}, {12, -1, 0.1}, {8.276772, 0.767284, 9.99}};
  for (const auto &c : cases) {
    const double x[2] = {c[0], c[1]}, r[1] = {c[2]};
    double obs[3];
    task.observe(x, r, nullptr, 2, 1, obs);
    for (int i = 0; i < 3; ++i) CHECK(obs[i] == Approx(c[i] / 5.0 - 1.0).margin(1e-15));
  }
}

TEST_CASE("the observation follows [task] set-point ranges and the plant's declared ranges", "[task]") {
  ParamSet p = ParamSet::defaults(task_schema());
  p.set("setpoint_min", real_value(2.0));
  p.set("setpoint_max", real_value(4.0));
  const Task task = Task::from_params(p, tank_info());
  const double x[2] = {5.0, 5.0}, r[1] = {3.5};
  double obs[3];
  task.observe(x, r, nullptr, 2, 1, obs);
  CHECK(obs[0] == 0.0);
  CHECK(obs[1] == 0.0);
  CHECK(obs[2] == Approx(0.5).margin(1e-15));  // 2 * (3.5 - 2) / 2 - 1

  // A plant that declares [-10, 30]: obs = 2 (v + 10) / 40 - 1, through the learner.
  FixtureSession fs(
      "[plant]\nplugin = \"lag_plant\"\nrange_min = -10.0\nrange_max = 30.0\n\n"
      "[learner]\nplugin = \"test_learner\"\ninit_weight = 1.0\n");
  ClosedLoop &loop = fs.session.loop();
  const double x0[2] = {0.0, 20.0}, r0[1] = {30.0};
  loop.start(0, x0, r0);
  loop.step(false, false, false);  // deterministic: a = sum(obs) = -0.5 + 0.5 + 1
  CHECK(loop.action()[0] == Approx(1.0).margin(1e-15));
}

TEST_CASE("with integral_error the observation ends with the clipped, scaled integrated error", "[task]") {
  ParamSet p = ParamSet::defaults(task_schema());
  ParamValue on;
  on.type = AIDRL_PARAM_BOOL;
  on.number = 1.0;
  p.set("integral_error", on);
  const PlantInfo info = tank_info();
  const Task task = Task::from_params(p, info);
  REQUIRE(task.n_obs(info) == 4);
  const double x[2] = {5.0, 5.0}, r[1] = {5.0};
  double obs[4];
  for (const auto &c : {std::pair<double, double>{150.0, 1.5}, {-250.0, -2.5}, {1000.0, 3.0}, {-1e6, -3.0}}) {
    const double z[1] = {c.first};
    task.observe(x, r, z, 2, 1, obs);
    CHECK(obs[3] == c.second);  // z / 100, clipped to +-3
  }
}

TEST_CASE("an empty set-point range is a ManifestError", "[task]") {
  ParamSet p = ParamSet::defaults(task_schema());
  p.set("setpoint_min", real_value(4.0));
  p.set("setpoint_max", real_value(4.0));
  REQUIRE_THROWS_AS(Task::from_params(p, tank_info()), ManifestError);
  REQUIRE_THROWS_WITH(Task::from_params(p, tank_info()),
                      Catch::Contains("setpoint_min must be below setpoint_max"));
  REQUIRE_THROWS_WITH(Task::from_params(p, tank_info()),
                      Catch::Contains("the range [4, 4] of output 1 is empty"));
}

TEST_CASE("reward is -|r - y| by default and -(r - y)^2 when squared", "[task]") {
  ParamSet p = ParamSet::defaults(task_schema());
  const Task abs_task = Task::from_params(p, tank_info());
  const double y[1] = {3.0}, r[1] = {5.0};
  CHECK(abs_task.reward_of(y, r, 1) == -2.0);
  CHECK_THROWS_AS(abs_task.reward_of(y, r, 2), std::logic_error);  // one weight per output
  ParamValue sq;
  sq.type = AIDRL_PARAM_STRING;
  sq.text = "squared_error";
  p.set("reward", sq);
  const Task sq_task = Task::from_params(p, tank_info());
  CHECK(sq_task.reward_of(y, r, 1) == -4.0);

  // In the loop: the reward of a step is that of the output it reached.
  FixtureSession fs(
      "[plant]\nplugin = \"double_tank\"\n\n[prior]\nplugin = \"p_controller\"\n\n"
      "[task]\nreward = \"squared_error\"\n");
  ClosedLoop &loop = fs.session.loop();
  const double x0[2] = {8.276772, 0.767284}, r0[1] = {3.797369};
  loop.start(0, x0, r0);
  for (int t = 0; t < 5; ++t) {
    const double reward = loop.step(false, false, false);
    const double e = r0[0] - loop.y()[0];
    CHECK(reward == -(e * e));
  }
}

TEST_CASE("with a prior the plant gets u = u_prior + scale a", "[task]") {
  // lag_plant does not saturate, so the input asked for is the input applied.
  FixtureSession fs(
      "[plant]\nplugin = \"lag_plant\"\n\n[prior]\nplugin = \"p_controller\"\n\n"
      "[learner]\nplugin = \"test_learner\"\ninit_bias = 0.1\n\n[task]\naction_scale = 5.0\n");
  ClosedLoop &loop = fs.session.loop();
  const double x0[2] = {1.0, 2.0}, r[1] = {3.0};
  loop.start(0, x0, r);
  loop.step(false, false, false);
  CHECK(loop.action()[0] == 0.1);
  CHECK(loop.u_prior()[0] == 7.0);  // 2 * (3 - 2) + 5
  CHECK(loop.u()[0] == 7.0 + 5.0 * 0.1);
  CHECK(loop.u_applied()[0] == loop.u()[0]);
  // The next step's prior sees the new output.
  const double y1 = loop.y()[0];
  loop.step(false, false, false);
  CHECK(loop.u_prior()[0] == Approx(2.0 * (3.0 - y1) + 5.0).margin(1e-12));
  CHECK(loop.u()[0] == Approx(loop.u_prior()[0] + 0.5).margin(1e-12));
}

TEST_CASE("without a prior the plant gets u = offset + scale a, by default from the input range", "[task]") {
  const std::string base =
      "[plant]\nplugin = \"lag_plant\"\n\n[learner]\nplugin = \"test_learner\"\ninit_bias = -0.3\n";
  const double x0[2] = {1.0, 2.0}, r[1] = {3.0};
  {
    // lag_plant declares the input range [-1000, 1000]: offset 0, scale 1000.
    FixtureSession fs(base);
    fs.session.loop().start(0, x0, r);
    fs.session.loop().step(false, false, false);
    CHECK(fs.session.loop().u()[0] == 0.0 + 1000.0 * -0.3);
    CHECK(fs.session.loop().u_applied()[0] == 1000.0 * -0.3);
  }
  {
    FixtureSession fs(base + "\n[task]\naction_scale = 2.0\naction_offset = 1.0\n");
    fs.session.loop().start(0, x0, r);
    fs.session.loop().step(false, false, false);
    CHECK(fs.session.loop().u()[0] == 1.0 + 2.0 * -0.3);
  }
}

TEST_CASE("the plant saturates u_prior + 5 a and reports the applied input", "[task]") {
  FixtureSession fs(
      "[plant]\nplugin = \"double_tank\"\n\n[prior]\nplugin = \"p_controller\"\n\n"
      "[learner]\nplugin = \"test_learner\"\ninit_bias = 2.0\n");
  ClosedLoop &loop = fs.session.loop();
  const double x0[2] = {1.0, 2.0}, r[1] = {3.0};
  loop.start(0, x0, r);
  loop.step(false, false, false);
  CHECK(loop.u()[0] == 17.0);  // 7 + 5 * 2
  CHECK(loop.u_applied()[0] == 10.0);
}

TEST_CASE("the learner is told whether it is a residual, and its sizes", "[task]") {
  const std::string plant = "[plant]\nplugin = \"double_tank\"\n\n";
  const std::string learner = "[learner]\nplugin = \"test_learner\"\n";
  auto stat = [](const LearnerStats &s, const std::string &name) {
    for (std::size_t i = 0; i < s.names.size(); ++i)
      if (s.names[i] == name) return s.values[i];
    FAIL("no statistic " << name);
    return 0.0;
  };
  FixtureSession with_prior(plant + "[prior]\nplugin = \"p_controller\"\n\n" + learner);
  const LearnerStats a = with_prior.session.learner()->update();
  CHECK(stat(a, "residual") == 1.0);
  CHECK(stat(a, "n_obs") == 3.0);
  CHECK(stat(a, "steps_per_update") == 1000.0);  // M * T = 5 * 200
  FixtureSession plain(plant + learner + "\n[training]\nepisodes_per_update = 2\n");
  const LearnerStats b = plain.session.learner()->update();
  CHECK(stat(b, "residual") == 0.0);
  CHECK(stat(b, "steps_per_update") == 400.0);
}
