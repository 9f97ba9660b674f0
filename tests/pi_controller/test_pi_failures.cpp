// Failure paths of tune() and anti-windup in closed loop, through the C
// table: a search box the plugin refuses, closed-loop costs that are not
// finite, an exhausted evaluation budget, and an out-of-reach set point
// followed by a reachable one with each anti-windup scheme.

#include "episodes.hpp"
#include "prior_instance.hpp"
#include "tank_tuning_plant.hpp"

#include <aidrl/plugin.h>

#include <catch2/catch.hpp>

#include <double_tank_model.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

using aidrl::PluginHost;
using pi_test::Episode;
using pi_test::FakePlantInfo;
using pi_test::PriorInstance;
using pi_test::TankTuningPlant;

namespace {

constexpr uint32_t kSteps = 200;

std::vector<Episode> eval_subset(std::size_t n) {
  const std::vector<Episode> all = pi_test::read_eval_episodes(AIDRL_EVAL_EPISODES_CSV);
  return {all.begin(), all.begin() + static_cast<std::ptrdiff_t>(n)};
}

/** A one-tank-output tuning plant whose step() hands back a non-finite level:
 *  from the `bad_after`-th step of every episode on (counting from 1), or,
 *  with bad_after = 0, whenever the requested input exceeds u_limit. The
 *  levels otherwise follow the double-tank model. */
class BrokenPlant {
 public:
  BrokenPlant(const std::vector<Episode> &episodes, uint32_t steps, double bad_value, int64_t bad_after,
              double u_limit = std::numeric_limits<double>::infinity())
      : bad_value_(bad_value), bad_after_(bad_after), u_limit_(u_limit) {
    for (const Episode &e : episodes) {
      setpoints_.push_back(e.setpoint);
      initial_states_.push_back(e.x1);
      initial_states_.push_back(e.x2);
    }
    info_.struct_size = sizeof(aidrl_plant_info);
    info_.flags = AIDRL_PLANT_FLAG_SIMULATOR;
    info_.n_state = 2;
    info_.n_output = 1;
    info_.n_input = 1;
    info_.sample_time_s = 2.0;
    info_.input_min = &u_min_;
    info_.input_max = &u_max_;
    plant_.struct_size = sizeof(aidrl_tuning_plant);
    plant_.ctx = this;
    plant_.info = &info_;
    plant_.reset = &BrokenPlant::on_reset;
    plant_.step = &BrokenPlant::on_step;
    plant_.n_episodes = static_cast<uint32_t>(episodes.size());
    plant_.episode_steps = steps;
    plant_.setpoints = setpoints_.data();
    plant_.initial_states = initial_states_.data();
    plant_.seed = 1;
  }
  BrokenPlant(const BrokenPlant &) = delete;
  BrokenPlant &operator=(const BrokenPlant &) = delete;

  const aidrl_tuning_plant *get() const { return &plant_; }
  const aidrl_plant_info &info() const { return info_; }
  /** Steps that returned a non-finite level. */
  int64_t bad_steps() const { return bad_steps_; }

 private:
  static aidrl_status on_reset(void *ctx, uint64_t seed, const double *x0, double *x, double *y) {
    (void)seed;
    auto *self = static_cast<BrokenPlant *>(ctx);
    self->step_in_episode_ = 0;
    self->levels_ = self->model_.constrain({x0[0], x0[1]});
    x[0] = self->levels_.x1;
    x[1] = self->levels_.x2;
    y[0] = self->levels_.x2;
    return AIDRL_OK;
  }
  static aidrl_status on_step(void *ctx, const double *u, double *x, double *y, double *u_applied) {
    auto *self = static_cast<BrokenPlant *>(ctx);
    ++self->step_in_episode_;
    const bool bad =
        self->bad_after_ > 0 ? self->step_in_episode_ >= self->bad_after_ : u[0] > self->u_limit_;
    // A NaN request (after a NaN level) is simulated as the safe 0 V, so the
    // trajectory itself stays finite; only the reported levels are broken.
    const double request = std::isnan(u[0]) ? 0.0 : u[0];
    const aidrl::double_tank::SampleResult s = self->model_.step(self->levels_, request, self->noise_);
    self->levels_ = s.levels;
    x[0] = s.levels.x1;
    x[1] = s.levels.x2;
    y[0] = s.levels.x2;
    u_applied[0] = s.u_applied;
    if (bad) {
      ++self->bad_steps_;
      x[0] = x[1] = y[0] = self->bad_value_;
    }
    return AIDRL_OK;
  }

  aidrl::double_tank::DoubleTankModel model_;
  aidrl::sdk::SeededRandom noise_{1};
  aidrl::double_tank::Levels levels_;
  double bad_value_;
  int64_t bad_after_;
  double u_limit_;
  int64_t step_in_episode_ = 0, bad_steps_ = 0;
  std::vector<double> setpoints_, initial_states_;
  double u_min_ = 0.0, u_max_ = 10.0;
  aidrl_plant_info info_{};
  aidrl_tuning_plant plant_{};
};

bool finite_gains(const PriorInstance &prior) {
  return std::isfinite(prior.param("kp")) && std::isfinite(prior.param("ki")) &&
         std::isfinite(prior.param("u0"));
}

}  // namespace

TEST_CASE("pi_controller failures: an invalid search box is refused, naming the bound",
          "[pi_controller][failures]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  const FakePlantInfo plant;

  SECTION("kp_min > kp_max") {
    host.set("kp_min", 5.0);
    host.set("kp_max", 1.0);
    PriorInstance prior(host, plant.info);
    CHECK(prior.create_status() == AIDRL_E_INVALID_ARG);
    CHECK(prior.get() == nullptr);
    CHECK(prior.create_error() ==
          "kp_min (5) must be below kp_max (1): the tuner searches in [kp_min, kp_max]");
  }
  SECTION("ki_min == ki_max (an empty box)") {
    host.set("ki_min", 0.05);
    host.set("ki_max", 0.05);
    PriorInstance prior(host, plant.info);
    CHECK(prior.create_status() == AIDRL_E_INVALID_ARG);
    CHECK_THAT(prior.create_error(), Catch::Contains("ki_min") && Catch::Contains("ki_max"));
  }
  SECTION("a start outside the box is not refused: it is clipped, and never the result") {
    host.set("kp", 50.0);  // kp_max is 10
    host.set("tune_max_evaluations", 5.0);
    TankTuningPlant tank(eval_subset(2), kSteps, 1);
    PriorInstance prior(host, tank.info());
    REQUIRE(prior.create_status() == AIDRL_OK);
    REQUIRE(prior.tune(tank.get()) == AIDRL_OK);
    CHECK(prior.param("kp") >= 0.0);
    CHECK(prior.param("kp") <= 10.0);
  }
}

TEST_CASE("pi_controller failures: non-finite closed-loop costs never become the gains",
          "[pi_controller][failures]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  host.set("tune_max_evaluations", 20.0);

  SECTION("every cost is NaN or infinite: tune() fails and keeps the gains") {
    const double bad = GENERATE(std::nan(""), std::numeric_limits<double>::infinity());
    BrokenPlant plant(eval_subset(2), 50, bad, 5);  // non-finite from step 5 of every episode
    PriorInstance prior(host, plant.info());
    REQUIRE(prior.create_status() == AIDRL_OK);
    CHECK(prior.tune(plant.get()) == AIDRL_E_INTERNAL);
    INFO(host.log().text());
    CHECK_THAT(prior.last_error(), Catch::StartsWith("the closed-loop cost was not finite at any of the ") &&
                                       Catch::Contains("the gains are unchanged"));
    CHECK(plant.bad_steps() > 0);
    CHECK(finite_gains(prior));
    CHECK(prior.param("kp") == 1.7);
    CHECK(prior.param("ki") == 0.012);
    CHECK(prior.param("u0") == 0.85);
    // The instance stays usable.
    CHECK(prior.reset() == AIDRL_OK);
    CHECK(std::isfinite(prior.compute(3.0, 5.0)));
  }

  SECTION("a NaN cost at the start does not hide the finite points found later") {
    // r = 5, both levels 4, ki = 0: the start's first u = 2*1 + 8 = 10 V
    // makes the plant report NaN levels (limit 9.5 V), while a lower kp or u0
    // keeps every reported level finite.
    host.set("kp", 2.0);
    host.set("ki", 0.0);
    host.set("u0", 8.0);
    host.set("tune_u0", 1.0);
    host.set("clamp", 0.0);
    host.set("ki_max", 1e-3);  // a NaN error winds a nonzero integrator up for good
    BrokenPlant plant({{5.0, 4.0, 4.0}}, 50, std::nan(""), 0, 9.5);
    PriorInstance prior(host, plant.info());
    REQUIRE(prior.create_status() == AIDRL_OK);
    REQUIRE(prior.tune(plant.get()) == AIDRL_OK);
    INFO(host.log().text());
    CHECK(plant.bad_steps() > 0);
    CHECK(finite_gains(prior));
    CHECK_FALSE((prior.param("kp") == 2.0 && prior.param("u0") == 8.0));
    // The summary's cost after tuning is a finite figure.
    const std::string text = host.log().text();
    const std::size_t arrow = text.rfind("-> ");
    REQUIRE(arrow != std::string::npos);
    CHECK(std::isfinite(std::strtod(text.c_str() + arrow + 3, nullptr)));
  }
}

TEST_CASE("pi_controller failures: an exhausted budget returns the best of its evaluations",
          "[pi_controller][failures]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  host.set("kp", 2.0);
  host.set("ki", 0.0);
  host.set("u0", 5.0);
  host.set("tune_max_evaluations", 3.0);
  host.set("tune_log_every", 1.0);
  const std::vector<Episode> episodes = eval_subset(3);
  TankTuningPlant plant(episodes, kSteps, 1);
  PriorInstance prior(host, plant.info());
  REQUIRE(prior.create_status() == AIDRL_OK);
  REQUIRE(prior.tune(plant.get()) == AIDRL_OK);
  const std::string text = host.log().text();
  INFO(text);
  // The start measurement plus exactly 3 search evaluations ran.
  CHECK(plant.resets() == 4 * 3);
  CHECK_THAT(text, Catch::Contains("sbplx: evaluation budget used, 3 evaluations"));
  CHECK_THAT(text, Catch::Contains("3/3 evaluations, best cost"));
  // The gains installed are the ones the last progress line calls the best.
  const std::size_t at = text.rfind("3/3 evaluations, best cost ");
  REQUIRE(at != std::string::npos);
  const std::string line = text.substr(at, text.find('\n', at) - at);
  const std::size_t kp_at = line.find(" at kp ");
  REQUIRE(kp_at != std::string::npos);
  CHECK(prior.param("kp") == Approx(std::strtod(line.c_str() + kp_at + 7, nullptr)).epsilon(1e-5));
  // ... and the best of the 3 is no worse than every progress line before it.
  double previous = std::numeric_limits<double>::infinity();
  for (int n = 1; n <= 3; ++n) {
    const std::string key = std::to_string(n) + "/3 evaluations, best cost ";
    const std::size_t k = text.find(key);
    REQUIRE(k != std::string::npos);
    const double best = std::strtod(text.c_str() + k + key.size(), nullptr);
    CHECK(best <= previous);
    previous = best;
  }
  CHECK(finite_gains(prior));
}

namespace {

/** What one anti-windup run measured. */
struct WindupRun {
  /** Largest |q| (V) during the unreachable phase; q = u - kp*e - u0. */
  double max_abs_integral = 0.0;
  /** Largest q (V) of the unreachable phase. */
  double max_integral = -HUGE_VAL;
  /** Level when the set point switched (cm). */
  double y_at_switch = 0.0;
  /** Largest y - r2 after the switch (cm, 0 if y never passes r2). */
  double overshoot = 0.0;
};

constexpr double kUMax = 3.0;          // V: the pump is capped at 3 V
constexpr double kUnreachable = 30.0;  // cm: steady state at 3 V is about 18.3 cm
constexpr double kReachable = 10.0;    // cm
constexpr int kHold = 40;              // steps at the unreachable set point
constexpr int kAfter = 400;            // steps at the reachable one

WindupRun run_windup(const std::string &scheme) {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  host.set("anti_windup", scheme);
  host.set("clamp", 0.0);  // the law's raw output, so q can be read back from u
  FakePlantInfo info;
  info.u_max[0] = kUMax;
  PriorInstance prior(host, info.info);
  REQUIRE(prior.create_status() == AIDRL_OK);
  const double kp = prior.param("kp"), u0 = prior.param("u0");

  aidrl::double_tank::Parameters p;
  p.u_max = kUMax;
  const aidrl::double_tank::DoubleTankModel model(p);
  aidrl::sdk::SeededRandom noise(1);
  aidrl::double_tank::Levels x{0.0, 0.0};
  REQUIRE(prior.reset() == AIDRL_OK);
  WindupRun run;
  for (int t = 0; t < kHold + kAfter; ++t) {
    const double r = t < kHold ? kUnreachable : kReachable;
    if (t == kHold) run.y_at_switch = x.x2;
    const double u = prior.compute(x.x2, r);
    REQUIRE(prior.last_status() == AIDRL_OK);
    if (t < kHold) {
      const double q = u - kp * (r - x.x2) - u0;
      run.max_abs_integral = std::max(run.max_abs_integral, std::fabs(q));
      run.max_integral = std::max(run.max_integral, q);
    }
    x = model.step(x, u, noise).levels;
    if (t >= kHold) run.overshoot = std::max(run.overshoot, x.x2 - kReachable);
  }
  return run;
}

}  // namespace

TEST_CASE("pi_controller failures: anti-windup bounds the integral at an unreachable set point",
          "[pi_controller][failures]") {
  // Hand figures with the default gains kp 1.7, ki 0.012, u0 0.85, Ts 2 s,
  // tracking_gain 0.01: the pump saturates (kp*e alone exceeds 3 V while
  // e > 1.3 cm, and e stays above 20 cm in the first phase).
  const WindupRun none = run_windup("none");
  const WindupRun conditional = run_windup("conditional");
  const WindupRun back = run_windup("back_calculation");
  WARN("anti-windup: y at switch none "
       << none.y_at_switch << ", conditional " << conditional.y_at_switch << ", back_calculation "
       << back.y_at_switch << " cm; max |q| none " << none.max_abs_integral << ", conditional "
       << conditional.max_abs_integral << ", back_calculation " << back.max_abs_integral
       << " V; overshoot none " << none.overshoot << ", conditional " << conditional.overshoot
       << ", back_calculation " << back.overshoot << " cm");

  // The set point is out of reach and the loop saturated throughout, so
  // every run reaches the same level at the switch, below the new set point.
  CHECK(conditional.y_at_switch == Approx(none.y_at_switch));
  CHECK(back.y_at_switch == Approx(none.y_at_switch));
  CHECK(none.y_at_switch < kReachable);

  // Conditional integration never integrates while kp*e + q + u0 > 3 V, so
  // q stays at 0 (it would need e < (3 - 0.85)/1.7 = 1.26 cm).
  CHECK(conditional.max_abs_integral <= 1e-12);
  // Back-calculation pulls q towards q* = e*(ki/tt - kp) + u_max - u0,
  // |q*| <= 0.5*30 + 2.15 cm; one step of ki*Ts*e_max = 0.72 V slack.
  CHECK(back.max_abs_integral <= 0.5 * kUnreachable + (kUMax - 0.85) + 0.012 * 2.0 * kUnreachable);
  // Without anti-windup q is the plain sum ki*Ts*sum(e) with e > 20 cm:
  // at least 0.024*20*40 = 19.2 V.
  CHECK(none.max_integral >= 0.012 * 2.0 * 20.0 * kHold);

  // After the switch the wound-up integrator holds the pump on far past r.
  CHECK(none.overshoot > 3.0 * conditional.overshoot + 0.5);
  CHECK(none.overshoot > 3.0 * back.overshoot + 0.5);
}
