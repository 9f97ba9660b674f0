// Tuning through the C table on a test-side aidrl_tuning_plant built on the
// double-tank model, with episodes of the task's evaluation CSV: the cost
// falls, the tuned PI beats the required figure on the full evaluation set,
// a seed gives the same gains, a stop request returns the best gains so far,
// and broken tuning plants or failing plants give clear errors.
//
// Budgets are coarse (tens of evaluations) to keep the suite fast. Two
// hidden test cases at the end print the figures of the docs: "[.full]"
// tunes with the default budget (about 1 s), "[.defaults]" repeats the run
// the default gains come from (about 12 s). Run them with
//     test_pi_controller "[.full]" -s

#include "closed_loop_eval.hpp"
#include "episodes.hpp"
#include "prior_instance.hpp"
#include "tank_tuning_plant.hpp"

#include <aidrl/plugin.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

using aidrl::PluginHost;
using pi_test::Episode;
using pi_test::PriorInstance;
using pi_test::TankTuningPlant;

namespace {

constexpr uint32_t kSteps = 200;  // docs/canonical-task.md: T = 200 steps per episode

const std::vector<Episode> &eval_episodes() {
  static const std::vector<Episode> all = pi_test::read_eval_episodes(AIDRL_EVAL_EPISODES_CSV);
  return all;
}

/** The first n evaluation episodes: the tuning set of these tests. */
std::vector<Episode> first_episodes(std::size_t n) {
  return {eval_episodes().begin(), eval_episodes().begin() + static_cast<std::ptrdiff_t>(n)};
}

/** Starts from the P prior's gains (kp 2, ki 0, u0 5) with a coarse local
 *  budget, so that tuning has something to do. */
void start_from_p_prior(PluginHost &host) {
  host.set("kp", 2.0);
  host.set("ki", 0.0);
  host.set("u0", 5.0);
  host.set("tune_u0", 1.0);
  host.set("tune_max_evaluations", 60.0);
}

struct TunedGains {
  double kp, ki, u0;
};

TunedGains gains_of(const PriorInstance &prior) {
  return {prior.param("kp"), prior.param("ki"), prior.param("u0")};
}

/** The number after the last "mean |e| " in the summary line: the tuner's
 *  own figure for the gains it returns. */
double logged_mean_abs_error(const PluginHost &host) {
  const std::string text = host.log().text();
  const std::size_t at = text.rfind("mean |e| ");
  if (at == std::string::npos) return std::nan("");
  return std::strtod(text.c_str() + at + 9, nullptr);
}

}  // namespace

TEST_CASE("pi_controller: the evaluation CSV holds the 100 episodes of docs/canonical-task.md",
          "[pi_controller][tune]") {
  REQUIRE(eval_episodes().size() == 100);
  CHECK(eval_episodes()[0].setpoint == 3.797369);
  CHECK(eval_episodes()[0].x1 == 8.276772);
  CHECK(eval_episodes()[0].x2 == 0.767284);
}

TEST_CASE("pi_controller: the default gains score the figure their doc gives", "[pi_controller][tune]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  TankTuningPlant plant(first_episodes(1), kSteps, 1);  // only for its plant info
  PriorInstance prior(host, plant.info());
  REQUIRE(prior.create_status() == AIDRL_OK);
  // schema.cpp: 0.444 cm per step on the evaluation set (P prior 1.858).
  CHECK(pi_test::mean_abs_error(prior, eval_episodes()) == Approx(0.444).margin(5e-4));
}

TEST_CASE("pi_controller: tune() lowers the cost and the tuned PI beats 0.55 cm on the evaluation set",
          "[pi_controller][tune]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  start_from_p_prior(host);
  const std::vector<Episode> tuning_set = first_episodes(20);
  TankTuningPlant plant(tuning_set, kSteps, 1);
  PriorInstance prior(host, plant.info());
  REQUIRE(prior.create_status() == AIDRL_OK);

  const double before_tuning_set = pi_test::mean_abs_error(prior, tuning_set);
  const double before_full = pi_test::mean_abs_error(prior, eval_episodes());
  CHECK(before_full == Approx(1.858258).margin(5e-7));  // the P prior's figure of docs/canonical-task.md

  REQUIRE(prior.tune(plant.get()) == AIDRL_OK);
  INFO(host.log().text());
  const TunedGains g = gains_of(prior);
  CHECK((g.kp >= 0.0 && g.kp <= 10.0));
  CHECK((g.ki > 0.0 && g.ki <= 0.2));  // integral action was found useful
  CHECK((g.u0 >= 0.0 && g.u0 <= 10.0));

  const double after_tuning_set = pi_test::mean_abs_error(prior, tuning_set);
  const double after_full = pi_test::mean_abs_error(prior, eval_episodes());
  CHECK(after_tuning_set < before_tuning_set);
  CHECK(after_full < 0.55);
  // The tuner's closed loop is compute()'s closed loop: same figure.
  CHECK(logged_mean_abs_error(host) == Approx(after_tuning_set).epsilon(1e-5));
  // Each evaluation ran every tuning episode on the lent plant: the budget
  // plus the measurement of the gains before tuning.
  CHECK(plant.resets() % 20 == 0);
  CHECK(plant.resets() <= (60 + 1) * 20);
  CHECK(plant.steps_taken() == plant.resets() * kSteps);

  // compute() runs with the new gains: e = 2, first step after reset.
  REQUIRE(prior.reset() == AIDRL_OK);
  CHECK(prior.compute(3.0, 5.0) == Approx(g.kp * 2.0 + g.ki * 2.0 * 2.0 + g.u0).epsilon(1e-12));
}

TEST_CASE("pi_controller: without tune_u0 only kp and ki change, within their bounds",
          "[pi_controller][tune]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  start_from_p_prior(host);
  host.set("tune_u0", 0.0);
  host.set("u0", 1.0);
  host.set("kp_max", 3.0);
  host.set("ki_min", 0.005);
  host.set("ki_max", 0.05);
  host.set("tune_max_evaluations", 40.0);
  TankTuningPlant plant(first_episodes(10), kSteps, 1);
  PriorInstance prior(host, plant.info());
  REQUIRE(prior.create_status() == AIDRL_OK);
  REQUIRE(prior.tune(plant.get()) == AIDRL_OK);
  const TunedGains g = gains_of(prior);
  CHECK(g.u0 == 1.0);
  CHECK((g.kp >= 0.0 && g.kp <= 3.0));
  CHECK((g.ki >= 0.005 && g.ki <= 0.05));
  CHECK(g.kp != 2.0);
}

TEST_CASE("pi_controller: a global algorithm with a local polish improves on the start",
          "[pi_controller][tune]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  start_from_p_prior(host);
  host.set("tune_algorithm", "direct_l");
  host.set("tune_max_evaluations", 80.0);
  const std::vector<Episode> tuning_set = first_episodes(10);
  TankTuningPlant plant(tuning_set, kSteps, 1);
  PriorInstance prior(host, plant.info());
  REQUIRE(prior.create_status() == AIDRL_OK);
  const double before = pi_test::mean_abs_error(prior, tuning_set);
  REQUIRE(prior.tune(plant.get()) == AIDRL_OK);
  INFO(host.log().text());
  CHECK(pi_test::mean_abs_error(prior, tuning_set) < 0.6 * before);
  CHECK_THAT(host.log().text(), Catch::Contains("direct_l + sbplx") && Catch::Contains("direct_l: ") &&
                                    Catch::Contains("; sbplx: "));
}

TEST_CASE("pi_controller: every algorithm runs and never returns worse gains than it started from",
          "[pi_controller][tune]") {
  const char *algorithm =
      GENERATE("sbplx", "neldermead", "bobyqa", "cobyla", "direct", "direct_l", "crs2", "isres");
  INFO("tune_algorithm = " << algorithm);
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  host.set("tune_algorithm", algorithm);
  host.set("tune_max_evaluations", 12.0);
  const std::vector<Episode> tuning_set = first_episodes(3);
  TankTuningPlant plant(tuning_set, kSteps, 1);
  PriorInstance prior(host, plant.info());
  REQUIRE(prior.create_status() == AIDRL_OK);
  const double before = pi_test::mean_abs_error(prior, tuning_set);
  REQUIRE(prior.tune(plant.get()) == AIDRL_OK);
  CHECK(pi_test::mean_abs_error(prior, tuning_set) <= before);
  CHECK(plant.resets() <= (12 + 1) * 3);  // the budget holds
}

TEST_CASE("pi_controller: the same seed gives the same gains", "[pi_controller][tune]") {
  const auto tune_once = [&](const char *algorithm, uint64_t seed) {
    PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
    start_from_p_prior(host);
    host.set("tune_algorithm", algorithm);
    host.set("tune_max_evaluations", 40.0);
    TankTuningPlant plant(first_episodes(5), kSteps, seed);
    PriorInstance prior(host, plant.info());
    REQUIRE(prior.create_status() == AIDRL_OK);
    REQUIRE(prior.tune(plant.get()) == AIDRL_OK);
    return gains_of(prior);
  };
  SECTION("a stochastic algorithm (crs2): same seed, same gains; another seed, others") {
    const TunedGains a = tune_once("crs2", 7), b = tune_once("crs2", 7), c = tune_once("crs2", 8);
    CHECK(a.kp == b.kp);
    CHECK(a.ki == b.ki);
    CHECK(a.u0 == b.u0);
    CHECK((a.kp != c.kp || a.ki != c.ki || a.u0 != c.u0));  // the seed is really used
  }
  SECTION("the default local algorithm") {
    const TunedGains a = tune_once("sbplx", 7), b = tune_once("sbplx", 7);
    CHECK(a.kp == b.kp);
    CHECK(a.ki == b.ki);
    CHECK(a.u0 == b.u0);
  }
}

TEST_CASE("pi_controller: a stop request ends tuning early with the best gains so far",
          "[pi_controller][tune]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  start_from_p_prior(host);
  host.set("tune_max_evaluations", 1000.0);
  const std::vector<Episode> tuning_set = first_episodes(4);
  TankTuningPlant plant(tuning_set, kSteps, 1);

  SECTION("during the search") {
    // stop_requested() is polled before every episode: 4 polls measure the
    // gains before tuning, then 4 per evaluation; stop inside the 7th.
    host.stop_after_polls(4 + 6 * 4 + 2);
    PriorInstance prior(host, plant.info());
    REQUIRE(prior.create_status() == AIDRL_OK);
    const double before = pi_test::mean_abs_error(prior, tuning_set);
    REQUIRE(prior.tune(plant.get()) == AIDRL_OK);
    INFO(host.log().text());
    CHECK(host.stop_polls() == 4 + 6 * 4 + 2);  // nothing ran after the request
    CHECK(plant.resets() == 4 + 6 * 4 + 1);
    CHECK_THAT(host.log().text(), Catch::Contains("stopped by request after 6 evaluations"));
    bool warned = false;
    for (const aidrl::LogLine &line : host.log().lines())
      warned = warned || (line.level == AIDRL_LOG_WARNING &&
                          line.text.find("keeping the best gains so far") != std::string::npos);
    CHECK(warned);
    // The best of the six full evaluations, not the abandoned seventh.
    CHECK(pi_test::mean_abs_error(prior, tuning_set) < before);
    CHECK(logged_mean_abs_error(host) == Approx(pi_test::mean_abs_error(prior, tuning_set)).epsilon(1e-5));
  }
  SECTION("before the first evaluation: the gains stay") {
    host.stop_after_polls(1);
    PriorInstance prior(host, plant.info());
    REQUIRE(prior.create_status() == AIDRL_OK);
    REQUIRE(prior.tune(plant.get()) == AIDRL_OK);
    CHECK(prior.param("kp") == 2.0);
    CHECK(prior.param("ki") == 0.0);
    CHECK(prior.param("u0") == 5.0);
    CHECK(plant.resets() == 0);
    CHECK_THAT(host.log().text(), Catch::Contains("stopped by request before the first evaluation"));
  }
  SECTION("during a global search: no polish follows") {
    host.set("tune_algorithm", "direct_l");
    host.stop_after_polls(4 + 10 * 4 + 1);
    PriorInstance prior(host, plant.info());
    REQUIRE(prior.create_status() == AIDRL_OK);
    REQUIRE(prior.tune(plant.get()) == AIDRL_OK);
    CHECK(host.stop_polls() == 4 + 10 * 4 + 1);
    CHECK_THAT(host.log().text(),
               Catch::Contains("direct_l: stopped by request") && !Catch::Contains("; sbplx: "));
  }
}

TEST_CASE("pi_controller: progress is logged every tune_log_every evaluations", "[pi_controller][tune]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  start_from_p_prior(host);
  host.set("tune_max_evaluations", 30.0);
  host.set("tune_xtol_rel", 0.0);  // use the whole budget
  host.set("tune_ftol_rel", 0.0);
  host.set("tune_log_every", 10.0);
  TankTuningPlant plant(first_episodes(2), kSteps, 1);
  PriorInstance prior(host, plant.info());
  REQUIRE(prior.create_status() == AIDRL_OK);
  REQUIRE(prior.tune(plant.get()) == AIDRL_OK);
  const std::string log = host.log().text();
  INFO(log);
  CHECK_THAT(log, Catch::Contains("10/30 evaluations, best cost") && Catch::Contains("20/30 evaluations") &&
                      Catch::Contains("30/30 evaluations"));
  CHECK_THAT(log, Catch::Contains("tuning starts from kp 2 V/cm, ki 0 V/(cm*s), u0 5 V, cost "));
  CHECK_THAT(log, Catch::Contains("done (sbplx: evaluation budget used, 30 evaluations"));
  CHECK_THAT(log, Catch::Contains("kp 2 V/cm, ki 0 V/(cm*s), u0 5 V -> kp "));
  for (const aidrl::LogLine &line : host.log().lines()) CHECK(line.level == AIDRL_LOG_INFO);
  // The host names the plugin in front of each line; the plugin does not.
  for (const aidrl::LogLine &line : host.log().lines())
    CHECK_THAT(line.text, !Catch::StartsWith("pi_controller") && !Catch::StartsWith("tune:"));
  CHECK_THAT(log, Catch::StartsWith("tuning with sbplx: kp in [0, 10], ki in [0, 0.2], u0 in [0, 10], "
                                    "budget 30 evaluations of 2 episodes x 200 steps\n"));
}

TEST_CASE("pi_controller: the penalties trade tracking for a calmer input and less overshoot",
          "[pi_controller][tune]") {
  const std::vector<Episode> tuning_set = first_episodes(10);
  const auto tuned = [&](double tv_weight, double overshoot_weight) {
    PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
    start_from_p_prior(host);
    host.set("tune_tv_weight", tv_weight);
    host.set("tune_overshoot_weight", overshoot_weight);
    TankTuningPlant plant(tuning_set, kSteps, 1);
    PriorInstance prior(host, plant.info());
    REQUIRE(prior.create_status() == AIDRL_OK);
    REQUIRE(prior.tune(plant.get()) == AIDRL_OK);
    return pi_test::evaluate(prior, tuning_set);
  };
  const pi_test::ClosedLoopFigures plain = tuned(0.0, 0.0);
  const pi_test::ClosedLoopFigures calm = tuned(20.0, 0.0);
  const pi_test::ClosedLoopFigures damped = tuned(0.0, 5.0);
  INFO("plain: mean |e| " << plain.mean_abs_error << " cm, variation " << plain.input_variation
                          << " V/step, overshoot " << plain.overshoot << " cm");
  INFO("calm: mean |e| " << calm.mean_abs_error << " cm, variation " << calm.input_variation
                         << " V/step, overshoot " << calm.overshoot << " cm");
  INFO("damped: mean |e| " << damped.mean_abs_error << " cm, variation " << damped.input_variation
                           << " V/step, overshoot " << damped.overshoot << " cm");
  CHECK(calm.input_variation < 0.8 * plain.input_variation);
  CHECK(damped.overshoot < 0.9 * plain.overshoot);
  CHECK(plain.mean_abs_error <= calm.mean_abs_error);
  CHECK(plain.mean_abs_error <= damped.mean_abs_error);
}

TEST_CASE("pi_controller: a broken tuning plant is refused and the gains stay", "[pi_controller][tune]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  TankTuningPlant plant(first_episodes(2), kSteps, 1);
  PriorInstance prior(host, plant.info());
  REQUIRE(prior.create_status() == AIDRL_OK);
  aidrl_tuning_plant &raw = plant.raw();
  aidrl_plant_info other = plant.info();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> bad_setpoints = {3.0, nan};

  const auto refused = [&](const std::string &message) {
    CHECK(prior.tune(&raw) == AIDRL_E_INVALID_ARG);
    CHECK(prior.last_error() == message);
    CHECK(prior.param("kp") == 1.7);
    CHECK(prior.param("ki") == 0.012);
    CHECK(plant.resets() == 0);
  };
  SECTION("NULL") {
    CHECK(prior.tune(nullptr) == AIDRL_E_INVALID_ARG);
    CHECK(prior.last_error() == "tuning plant is NULL");
  }
  SECTION("no episodes") {
    raw.n_episodes = 0;
    refused("tuning needs at least one episode of at least one step, got 0 episodes of 200 steps");
  }
  SECTION("no steps") {
    raw.episode_steps = 0;
    refused("tuning needs at least one episode of at least one step, got 2 episodes of 0 steps");
  }
  SECTION("sizes of another plant") {
    other.n_state = 3;
    raw.info = &other;
    refused("the tuning plant's n_state is 3, but the prior was created for 2");
  }
  SECTION("an older, shorter struct") {
    raw.struct_size = 16;
    refused("aidrl_tuning_plant has struct_size 16, below the " +
            std::to_string(AIDRL_TUNING_PLANT_SIZE_V1_0) +
            " bytes of ABI 1.0 (a host sets it to its own sizeof)");
  }
  SECTION("missing callbacks") {
    raw.step = nullptr;
    refused("the tuning plant lacks info, reset or step");
  }
  SECTION("a non-finite set point") {
    raw.setpoints = bad_setpoints.data();
    refused("the tuning plant's setpoints[1] = nan is not finite");
  }
}

TEST_CASE("pi_controller: a failing plant fails tune() with its status and keeps the gains",
          "[pi_controller][tune]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  TankTuningPlant plant(first_episodes(4), kSteps, 1);
  PriorInstance prior(host, plant.info());
  REQUIRE(prior.create_status() == AIDRL_OK);

  SECTION("while measuring the start") {
    plant.fail_at_step(2 * kSteps + 100);  // episode 2, step 99 of the first evaluation
    CHECK(prior.tune(plant.get()) == AIDRL_E_IO);
    CHECK(prior.last_error() == "the tuning plant's step failed with status -6 in episode 2, step 99");
  }
  SECTION("during the search") {
    plant.fail_at_step(4 * kSteps * 5 + 1);  // first step of the 5th search evaluation
    CHECK(prior.tune(plant.get()) == AIDRL_E_IO);
    CHECK(prior.last_error() == "the tuning plant's step failed with status -6 in episode 0, step 0");
  }
  CHECK(prior.param("kp") == 1.7);
  CHECK(prior.param("ki") == 0.012);
  CHECK(prior.param("u0") == 0.85);
  // The instance is still usable: the next call succeeds and clears the message.
  CHECK(prior.reset() == AIDRL_OK);
  CHECK(prior.last_error().empty());
}

// Not run by ctest (hidden tag): the full tuning with the default budget,
// from the P prior's gains, and the figures of the report.
TEST_CASE("pi_controller: full tuning run with the default budget", "[.full]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  host.set("kp", 2.0);
  host.set("ki", 0.0);
  host.set("u0", 5.0);
  host.set("tune_u0", 1.0);
  const std::vector<Episode> tuning_set = first_episodes(20);
  TankTuningPlant plant(tuning_set, kSteps, 1);
  PriorInstance prior(host, plant.info());
  REQUIRE(prior.create_status() == AIDRL_OK);
  const auto t0 = std::chrono::steady_clock::now();
  REQUIRE(prior.tune(plant.get()) == AIDRL_OK);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const pi_test::ClosedLoopFigures full = pi_test::evaluate(prior, eval_episodes());
  for (const aidrl::LogLine &line : host.log().lines()) WARN(line.text);
  WARN("tune took " << seconds << " s; kp " << prior.param("kp") << " V/cm, ki " << prior.param("ki")
                    << " V/(cm*s), u0 " << prior.param("u0") << " V; evaluation set: mean |e| "
                    << full.mean_abs_error << " cm, input variation " << full.input_variation
                    << " V/step, overshoot " << full.overshoot << " cm");
  CHECK(full.mean_abs_error < 0.5);
}

// Not run by ctest (hidden tag, about 12 s): the run the schema's default
// gains come from, kept off the evaluation set: direct_l + sbplx over 100
// episodes drawn like the training task, from the P prior's gains.
TEST_CASE("pi_controller: the tuning run behind the default gains", "[.defaults]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  host.set("kp", 2.0);
  host.set("ki", 0.0);
  host.set("u0", 5.0);
  host.set("tune_u0", 1.0);
  host.set("tune_algorithm", "direct_l");
  host.set("tune_max_evaluations", 800.0);
  const std::vector<Episode> training_like = pi_test::draw_episodes(100, 12345);
  TankTuningPlant plant(training_like, kSteps, 1);
  PriorInstance prior(host, plant.info());
  REQUIRE(prior.create_status() == AIDRL_OK);
  REQUIRE(prior.tune(plant.get()) == AIDRL_OK);
  WARN("kp " << prior.param("kp") << " V/cm, ki " << prior.param("ki") << " V/(cm*s), u0 "
             << prior.param("u0") << " V; evaluation set: mean |e| "
             << pi_test::mean_abs_error(prior, eval_episodes()) << " cm");
  // schema.cpp rounds these to kp 1.7, ki 0.012, u0 0.85.
  CHECK(prior.param("kp") == Approx(1.7).margin(0.05));
  CHECK(prior.param("ki") == Approx(0.012).margin(0.001));
  CHECK(prior.param("u0") == Approx(0.85).margin(0.05));
}
