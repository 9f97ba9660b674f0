// The C export against ControllerModelRunner (the spec): every law, with
// and without a policy and the integrated error, compiled as C99 and C89.
#include "test_c_support.hpp"

#include <aidrl/core/c_export_build.hpp>
#include <aidrl/core/controller_export.hpp>
#include <aidrl/core/errors.hpp>

#include <compiled_controller.hpp>
#include <support/files.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace aidrl;
using namespace c_export_test;
using Catch::Matchers::Contains;

namespace {

constexpr int kSteps = 2100;

ControllerModel with_policy(ControllerModel m, bool integral, LayerActivation out_act, uint32_t seed) {
  observe_states_and_setpoint(m, integral);
  m.policy = random_policy(m.n_obs(), {8, 8}, 1, LayerActivation::Tanh, out_act, seed);
  return m;
}

std::string read_all(const std::string &path) { return aidrl_test::read_text(path); }

}  // namespace

TEST_CASE("the C export of each law matches the runner over 2100 steps", "[c_export]") {
  aidrl_test::TempDir dir("c-export");
  struct Case {
    const char *what;
    ControllerModel model;
  };
  std::vector<Case> cases;
  ControllerModel m = tank_model();
  m.prior = p_law();
  cases.push_back({"P prior alone", m});
  for (auto scheme :
       {AntiWindupScheme::None, AntiWindupScheme::Conditional, AntiWindupScheme::BackCalculation}) {
    m.prior = pi_law(scheme);
    cases.push_back({"PI prior alone", m});
  }
  m.prior = pi_law(AntiWindupScheme::Conditional);
  m.prior->start_input = std::vector<double>{7.5};
  m.prior->clamp = true;
  cases.push_back({"PI, bumpless start, clamped", m});
  ControllerModel p = tank_model();
  p.prior = p_law();
  cases.push_back({"P + tanh policy + integral error", with_policy(p, true, LayerActivation::Identity, 1)});
  p.prior = pi_law(AntiWindupScheme::BackCalculation);
  p.policy = std::nullopt;
  ControllerModel relu = with_policy(p, false, LayerActivation::Tanh, 2);
  relu.policy->layers[0].activation = LayerActivation::Relu;
  cases.push_back({"PI + relu/tanh-output policy", relu});
  ControllerModel none = tank_model();
  cases.push_back({"no prior, no policy", none});
  cases.push_back({"no prior + policy + integral error", with_policy(none, true, LayerActivation::Tanh, 3)});
  for (const Case &c : cases) {
    INFO(c.what);
    const std::string so = export_and_build(c.model, dir.path(), "aidrl_controller");
    const double diff = max_difference(c.model, so, "aidrl_controller", kSteps);
    std::printf("c export, double memory, %-36s max |u_export - u_runner| = %.3g V\n", c.what, diff);
    CHECK(diff < 1e-5);
  }
}

TEST_CASE("float memory drifts more than double, the unrounded runner differs by the inputs' rounding",
          "[c_export][measure]") {
  aidrl_test::TempDir dir("c-export-float");
  ControllerModel m = tank_model();
  m.prior = pi_law(AntiWindupScheme::Conditional);
  m = with_policy(m, true, LayerActivation::Identity, 4);
  const std::string so_double = export_and_build(m, dir.path(), "aidrl_controller");
  const double d_double = max_difference(m, so_double, "aidrl_controller", 20000);
  const double d_unrounded = max_difference(m, so_double, "aidrl_controller", 20000, false);
  const char *old = std::getenv("CC");
  const std::string saved = old ? old : "";
  const std::string float_cc = (saved.empty() ? std::string("cc") : saved) + " -DAIDRL_CONTROLLER_REAL=float";
  setenv("CC", float_cc.c_str(), 1);
  const std::string so_float = export_and_build(m, dir.path(), "aidrl_controller");
  old ? setenv("CC", saved.c_str(), 1) : unsetenv("CC");
  const double d_float = max_difference(m, so_float, "aidrl_controller", 20000);
  std::printf(
      "c export, PI + policy + z, 20000 steps: max diff double memory %.3g, float memory %.3g, "
      "double memory with unrounded runner inputs %.3g\n",
      d_double, d_float, d_unrounded);
  CHECK(d_double < 1e-5);
  CHECK(d_float > d_double);
  CHECK(d_unrounded < 1e-4);
}

TEST_CASE("the header documents the interface and the export carries its provenance", "[c_export]") {
  aidrl_test::TempDir dir("c-export-text");
  ControllerModel m = with_policy(tank_model(), true, LayerActivation::Identity, 5);
  m.prior = p_law();
  const auto files = write_c_export(m, dir.path(), "pump_ctl");
  REQUIRE(files == std::vector<std::string>{dir.file("pump_ctl.h"), dir.file("pump_ctl.c")});
  const std::string h = read_all(files[0]), c = read_all(files[1]);
  for (
      const char *s :
      {"#define PUMP_CTL_N_STATE 2", "#define PUMP_CTL_N_OUTPUT 1", "#define PUMP_CTL_N_INPUT 1",
       "#define PUMP_CTL_SAMPLE_TIME_S 2.0", "typedef struct pump_ctl_state",
       "void pump_ctl_step(pump_ctl_state *s, const float x[], const float y[], const float r[], float u[]);",
       "unsigned long pump_ctl_state_size(void);", "const char *pump_ctl_metadata(void);",
       "x[1]  x2: measured state, nominal range, cm, 0.0 to 20.0", "u[0]  u: input asked for, bounds, V",
       "manifest lag.toml (hash abc123)", "bytes of flash", "Stack:", "pump_ctl_reset(&s);"})
    CHECK_THAT(h, Contains(s));
  CHECK(h.find("aidrl_controller") == std::string::npos);
  CHECK(c.find("aidrl_controller") == std::string::npos);
  CHECK(c.find("//") == std::string::npos);
  CHECK(c.find("double_tank") == std::string::npos);
  CHECK_THAT(c, Contains("static const float pump_ctl_w0[32]"));
  const std::string so = build_c_export(dir.path(), "pump_ctl", dir.path()).shared_object;
  compiled_controller::CompiledController loaded(so, "pump_ctl");
  CHECK(loaded.metadata_value("manifest_hash") == "abc123");
  CHECK(loaded.metadata_value("plant") == "lag_plant");
  CHECK(loaded.metadata_value("prior") == "none");
  CHECK(loaded.metadata_value("input_0") == "u [V] 0.0 to 10.0");
  CHECK(loaded.sample_time_s() == 2.0);
}

TEST_CASE("signal names that would break a C comment or string still compile and read back", "[c_export]") {
  aidrl_test::TempDir dir("c-export-names");
  ControllerModel m = tank_model();
  m.prior = p_law();
  m.states[0].name = "a*/b/*c?\?/\"d'\\";
  m.inputs[0].unit =
      "\xC2\xB0"
      "C";
  m.provenance.manifest_path = std::string(700, 'm');  // longer than C89's 509-character literals
  const std::string so = export_and_build(m, dir.path(), "aidrl_controller");
  compiled_controller::CompiledController loaded(so, "aidrl_controller");
  CHECK(loaded.metadata_value("state_0") == "a*/b/*c?\?/\"d'\\ [cm] 0.0 to 20.0");
  CHECK(loaded.metadata_value("input_0") ==
        "u [\xC2\xB0"
        "C] 0.0 to 10.0");
  CHECK(loaded.metadata_value("manifest") == std::string(700, 'm'));
}

TEST_CASE("weights are printed exactly", "[c_export]") {
  aidrl_test::TempDir dir("c-export-digits");
  ControllerModel m = tank_model();
  observe_states_and_setpoint(m, false);
  m.policy = random_policy(3, {}, 1, LayerActivation::Identity, LayerActivation::Identity, 6);
  m.policy->layers[0].weights = {0.1, 1.0, -3.0e-39};
  m.policy->layers[0].bias = {16777217.0};
  write_c_export(m, dir.path(), "aidrl_controller");
  const std::string c = read_all(dir.file("aidrl_controller.c"));
  CHECK_THAT(c, Contains("0.100000001f, 1.0f,"));
  CHECK_THAT(c, Contains("16777216.0f"));
}

TEST_CASE("models the C export cannot write are refused with the reason", "[c_export]") {
  aidrl_test::TempDir dir("c-export-refused");
  ControllerModel m = with_policy(tank_model(), false, LayerActivation::Identity, 7);
  CHECK_THROWS_WITH(write_c_export(m, dir.path(), "Bad-Name"),
                    Contains("the export name 'Bad-Name' must start with a lower-case letter"));
  ControllerModel nan = m;
  nan.policy->layers[1].weights[3] = std::nan("");
  CHECK_THROWS_WITH(write_c_export(nan, dir.path(), "x"), Contains("policy layer 1's weights[3] is"));
  ControllerModel short_scale = m;
  short_scale.action_scale.clear();
  CHECK_THROWS_WITH(write_c_export(short_scale, dir.path(), "x"),
                    Contains("action_scale has 0 entries, the model needs 1"));
  ControllerModel bad_pairing = m;
  bad_pairing.prior = p_law();
  bad_pairing.prior->pairing = {3};
  CHECK_THROWS_WITH(write_c_export(bad_pairing, dir.path(), "x"),
                    Contains("pairs an input with output 3 of 1"));
  ControllerModel wrong_obs = m;
  wrong_obs.observation[0].of = 9;
  CHECK_THROWS_WITH(write_c_export(wrong_obs, dir.path(), "x"), Contains("refers to signal 9 of 2"));
  ControllerModel empty_range = m;
  empty_range.observation[1].hi = empty_range.observation[1].lo;
  CHECK_THROWS_WITH(write_c_export(empty_range, dir.path(), "x"), Contains("has an empty range"));
  ControllerModel no_ts = m;
  no_ts.sample_time_s = 0.0;
  CHECK_THROWS_WITH(write_c_export(no_ts, dir.path(), "x"), Contains("sample time must be positive"));
  ControllerModel no_layers = m;
  no_layers.policy->layers.clear();
  CHECK_THROWS_WITH(write_c_export(no_layers, dir.path(), "x"), Contains("the policy has no layer"));
  CHECK_THROWS_AS(write_c_export(m, dir.file("missing/folder"), "x"), IoError);
}
