// The safety supervisor, the integrated-error observation, model ensembles
// and prior tuning: the core features between controller and plant.
#include <aidrl/core/errors.hpp>
#include <aidrl/core/safety.hpp>
#include <aidrl/core/session.hpp>
#include <aidrl/core/trainer.hpp>
#include <aidrl/core/tuning.hpp>

#include <catch2/catch.hpp>

#include <cmath>

#include "test_support.hpp"

using namespace aidrl;
using aidrl_test::CapturingLogger;
using aidrl_test::TempDir;

namespace {

PlantInfo rig_like_plant() {
  PlantInfo p;
  p.realtime = true;
  p.n_state = 2;
  p.n_output = 1;
  p.n_input = 1;
  p.sample_time_s = 2.0;
  p.input_min = {0.0};
  p.input_max = {10.0};
  p.input_safe = {0.0};
  p.state_min = {0.0, 0.0};
  p.state_max = {10.0, 10.0};
  p.output_min = {0.0};
  p.output_max = {10.0};
  return p;
}

ParamSet safety_values(std::initializer_list<std::pair<const char *, double>> reals,
                       const char *enabled = "auto") {
  ParamSet s = ParamSet::defaults(safety_schema());
  ParamValue mode = s.at("enabled");
  mode.text = enabled;
  s.set("enabled", mode);
  for (const auto &[name, v] : reals) {
    ParamValue pv;
    pv.type = safety_schema().find(name)->type;
    pv.number = v;
    s.set(name, pv);
  }
  return s;
}

const char *kPriorManifest = R"(
[plant]
plugin = "double_tank"
[prior]
plugin = "p_controller"
)";

}  // namespace

TEST_CASE("safety: on by default for a real-time plant, off for a simulator", "[safety]") {
  CapturingLogger log;
  PlantInfo rig = rig_like_plant();
  CHECK(SafetySupervisor(safety_values({}), rig, &log).enabled());
  PlantInfo sim = rig;
  sim.realtime = false;
  sim.simulator = true;
  CHECK_FALSE(SafetySupervisor(safety_values({}), sim, &log).enabled());
  CHECK(SafetySupervisor(safety_values({}, "on"), sim, &log).enabled());
  CHECK_FALSE(SafetySupervisor(safety_values({}, "off"), rig, &log).enabled());
}

TEST_CASE("safety: clamp, rate limit and level cut-off, counted", "[safety]") {
  CapturingLogger log;
  SafetySupervisor s(safety_values({{"input_max", 8.0}, {"max_rate", 1.5}, {"cutoff_level", 9.0}}),
                     rig_like_plant(), &log);
  double x[2] = {1.0, 1.0};
  double u = 12.0;
  s.filter(x, &u);  // clamped to 8; no previous input, so no rate limit yet
  CHECK(u == 8.0);
  u = 2.0;
  s.filter(x, &u);  // 8 -> 2 is limited to 8 - 1.5
  CHECK(u == 6.5);
  u = 6.0;
  s.filter(x, &u);  // within the rate
  CHECK(u == 6.0);
  x[0] = 9.0;  // the upper tank at the cut-off level
  u = 7.0;
  s.filter(x, &u);
  CHECK(u == 0.0);  // the safe input, whatever the rate limit
  u = std::nan("");
  x[0] = 1.0;
  s.filter(x, &u);  // NaN never reaches the plant: safe input, then rate limit from 0
  CHECK(u == 0.0);
  CHECK(s.counts().clamped == 1);
  CHECK(s.counts().rate_limited == 1);
  CHECK(s.counts().cutoffs == 1);
  bool warned_cutoff = false;
  for (const std::string &m : log.messages(AIDRL_LOG_WARNING))
    warned_cutoff |= m.find("cut-off") != std::string::npos;
  CHECK(warned_cutoff);
  s.reset();  // a new episode: no rate limit against the last episode's input
  u = 5.0;
  s.filter(x, &u);
  CHECK(u == 5.0);
}

TEST_CASE("safety: bad [safety] values are manifest errors", "[safety]") {
  CapturingLogger log;
  CHECK_THROWS_AS(
      SafetySupervisor(safety_values({{"input_min", 5.0}, {"input_max", 1.0}}), rig_like_plant(), &log),
      ManifestError);
  CHECK_THROWS_AS(
      SafetySupervisor(safety_values({{"cutoff_level", 9.0}, {"cutoff_state", 7}}), rig_like_plant(), &log),
      ManifestError);
}

TEST_CASE("safety: a non-finite learner action falls back to the prior's input", "[safety]") {
  TempDir dir;
  CapturingLogger log;
  Session s(aidrl_test::parse_manifest(std::string(kPriorManifest) + R"(
[learner]
plugin = "test_learner"
init_bias = inf
[safety]
enabled = "on"
)",
                                       dir.path()),
            aidrl_test::fixture_options(&log));
  const double x0[2] = {1.0, 2.0}, r[1] = {5.0};
  s.loop().start(1, x0, r);
  s.loop().step(false, false, false);
  // P prior: 2 * (5 - 2) + 5 = 11 V, clamped by the supervisor to 10 V.
  CHECK(s.loop().u_prior()[0] == 11.0);
  CHECK(s.loop().u()[0] == 10.0);
  CHECK(s.safety().counts().fallbacks == 1);
  CHECK(std::isinf(s.loop().action()[0]));
}

TEST_CASE("integral error: observed scaled and clipped, frozen while the input saturates", "[task]") {
  TempDir dir;
  CapturingLogger log;
  Session s(aidrl_test::parse_manifest(std::string(kPriorManifest) + R"(
[learner]
plugin = "test_learner"
[task]
integral_error = true
integral_scale = 50.0
integral_clip = 2.0
)",
                                       dir.path()),
            aidrl_test::fixture_options(&log));
  REQUIRE(s.task().n_obs(s.plant().info()) == 4);
  const double x0[2] = {0.0, 0.0}, r[1] = {5.0};
  ClosedLoop &loop = s.loop();
  loop.start(1, x0, r);
  CHECK(loop.observation()[3] == 0.0);
  double z = 0.0;
  bool saw_saturated = false, saw_free = false;
  for (int t = 0; t < 200; ++t) {
    loop.step(false, false, false);
    const double e = 5.0 - loop.y()[0];
    const bool frozen = (loop.u_applied()[0] >= 10.0 && e > 0) || (loop.u_applied()[0] <= 0.0 && e < 0);
    if (!frozen) z += e * 2.0;
    saw_saturated |= frozen;
    saw_free |= !frozen;
    REQUIRE(loop.z()[0] == Approx(z).margin(1e-12));
    REQUIRE(loop.observation()[3] == Approx(std::clamp(z / 50.0, -2.0, 2.0)).margin(1e-12));
  }
  CHECK(saw_saturated);  // the P prior asks 15 V from empty tanks
  CHECK(saw_free);
}

TEST_CASE("ensemble: names must be parameters the plant lets vary", "[task]") {
  TempDir dir;
  CapturingLogger log;
  try {
    Session s(aidrl_test::parse_manifest(std::string(kPriorManifest) + R"(
[task]
ensemble = { u_max = [8.0, 10.0] }
)",
                                         dir.path()),
              aidrl_test::fixture_options(&log));
    FAIL("no error");
  } catch (const ManifestError &e) {
    const std::string m = e.what();
    CHECK(m.find("test.toml:") != std::string::npos);
    CHECK(m.find("u_max") != std::string::npos);
    CHECK(m.find("c1") != std::string::npos);  // lists what may vary
  }
  CHECK_THROWS_AS(Session(aidrl_test::parse_manifest(std::string(kPriorManifest) + R"(
[task]
ensemble = { k = [0.2, 0.1] }
)",
                                                     dir.path()),
                          aidrl_test::fixture_options(&log)),
                  ManifestError);
}

TEST_CASE("ensemble: training draws plant models, evaluation uses the nominal plant", "[task]") {
  TempDir dir;
  CapturingLogger log;
  const std::string eval = aidrl_test::write_small_eval_set(dir.path());
  auto make = [&](const std::string &extra) {
    return std::make_unique<Session>(aidrl_test::parse_manifest(std::string(kPriorManifest) + R"(
[learner]
plugin = "test_learner"
update_rule = "none"
[training]
total_steps = 2000
eval_every = 0
[evaluation]
episodes = ")" + eval + "\"\n" + extra,
                                                                dir.path()),
                                     aidrl_test::fixture_options(&log));
  };
  auto nominal = make("");
  auto ensemble = make("[task]\nensemble = { k = [0.07, 0.17], c1 = [0.0015, 0.0024] }\n");
  const EvalResult before = nominal->evaluate();
  CHECK(ensemble->evaluate().returns == before.returns);
  struct LastStats : TrainObserver {
    LearnerStats stats;
    void on_update(const TrainProgress &, const LearnerStats &s) override { stats = s; }
  } seen_nominal, seen_ensemble;
  Trainer t_nominal(*nominal, ""), t_ensemble(*ensemble, "");
  t_nominal.run(&seen_nominal);
  t_ensemble.run(&seen_ensemble);
  // The learner does not learn (update_rule none) and both runs draw the same
  // set points and initial states, so a different mean reward comes from the
  // plant models the ensemble drew.
  auto mean_reward = [](const LearnerStats &s) {
    for (std::size_t i = 0; i < s.names.size(); ++i)
      if (s.names[i] == "mean_reward") return s.values[i];
    FAIL("test_learner reports no mean_reward");
    return 0.0;
  };
  CHECK(mean_reward(seen_nominal.stats) != mean_reward(seen_ensemble.stats));
  ensemble->plant().set_param("k", 0.07);  // left drawn by the last episode, say
  CHECK(ensemble->evaluate().returns == before.returns);
  CHECK(ensemble->resolved_manifest().find("ensemble = { c1 = [0.0015, 0.0024], k = [0.07, 0.17] }") !=
        std::string::npos);
}

TEST_CASE("tuning: a PI prior tuned on the plant improves its cost and reports its gains", "[tuning]") {
  TempDir dir;
  CapturingLogger log;
  const std::string eval = aidrl_test::write_small_eval_set(dir.path());
  Session s(aidrl_test::parse_manifest(R"(
[evaluation]
episodes = ")" + eval + R"("
[plant]
plugin = "double_tank"
[prior]
plugin = "pi_controller"
kp = 2.0
ki = 0.0
u0 = 5.0
tune_u0 = true
tune_max_evaluations = 40
[tuning]
episodes = 5
)",
                                       dir.path()),
            aidrl_test::fixture_options(&log));
  const TuneReport r = tune_prior(s);
  CHECK(r.before.at("kp") == std::vector<double>{2.0});  // kp is a list: one value per loop
  CHECK(r.cost_after < r.cost_before);
  CHECK(r.eval_after->abs_error_spread.mean < r.eval_before->abs_error_spread.mean);
  CHECK(r.after.at("kp").at(0) == s.prior()->get_param("kp"));
  const std::string tuned = s.resolved_manifest_with_prior(r.after);
  aidrl_test::write_text(dir.file("tuned.toml"), tuned);
  Session again(Manifest::load(dir.file("tuned.toml")), aidrl_test::fixture_options(&log));
  CHECK(again.evaluate().returns == s.evaluate().returns);  // the tuned gains were written back
}

TEST_CASE("tuning: a prior without tune() is refused with a clear message", "[tuning]") {
  TempDir dir;
  CapturingLogger log;
  Session s(aidrl_test::parse_manifest(kPriorManifest, dir.path()), aidrl_test::fixture_options(&log));
  try {
    tune_prior(s);
    FAIL("no error");
  } catch (const PluginCallError &e) {
    CHECK(e.status() == AIDRL_E_UNSUPPORTED);
    CHECK(std::string(e.what()).find("pi_controller") != std::string::npos);
  }
}
