// pi_controller with several loops: each loop's gains against hand
// computations on a 2x2 plant, a single value for every loop, the pairing,
// the per-loop values and pairings create() refuses, and tune() searching
// every loop at once on the summed cost of the lag pair (lag_pair_plant.hpp).
#include "lag_pair_plant.hpp"
#include "prior_instance.hpp"

#include <aidrl/plugin.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

using aidrl::PluginHost;
using pi_test::FakePlantInfo;
using pi_test::LagPairPlant;
using pi_test::PriorInstance;

namespace {

/** u of a two-loop prior (2 states, 2 outputs, 2 inputs). */
std::vector<double> compute2(PriorInstance &prior, const std::vector<double> &y,
                             const std::vector<double> &r) {
  const double x[2] = {0.0, 0.0};
  std::vector<double> u(2, std::nan(""));
  REQUIRE(prior.api().compute(prior.get(), x, 2, y.data(), 2, r.data(), 2, u.data(), 2) == AIDRL_OK);
  return u;
}

/** The hand-computation gains: loop 0 kp 1, ki 0.1, u0 1; loop 1 kp 2,
 *  ki 0.2, u0 2; no anti-windup. */
void set_two_loops(PluginHost &host) {
  host.set("kp", "[1.0, 2.0]");
  host.set("ki", "[0.1, 0.2]");
  host.set("u0", "[1.0, 2.0]");
  host.set("anti_windup", "none");
}

/** create()'s message for a prior that must be refused on a 2x2 plant. */
std::string refused(PluginHost &host) {
  const FakePlantInfo plant(2, 2);
  PriorInstance prior(host, plant.info);
  CHECK(prior.create_status() == AIDRL_E_INVALID_ARG);
  CHECK(prior.get() == nullptr);
  return prior.create_error();
}

}  // namespace

TEST_CASE("pi_controller loops: each loop integrates its own error with its own gains",
          "[pi_controller][loops]") {
  // Ts = 2 s; y = (1, 4), r = (3, 1): e = (2, -3).
  const FakePlantInfo plant(2, 2);
  const std::vector<double> y = {1.0, 4.0}, r = {3.0, 1.0};
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  set_two_loops(host);

  SECTION("identity pairing") {
    PriorInstance prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    std::vector<double> u = compute2(prior, y, r);
    CHECK(u[0] == Approx(1.0 * 2 + 0.1 * 2 * 2 + 1.0));          // 3.4
    CHECK(u[1] == Approx(2.0 * -3 + 0.2 * 2 * -3 + 2.0));        // -5.2
    u = compute2(prior, y, r);                                   // the integrals grow per loop
    CHECK(u[0] == Approx(1.0 * 2 + 2 * (0.1 * 2 * 2) + 1.0));    // 3.8
    CHECK(u[1] == Approx(2.0 * -3 + 2 * (0.2 * 2 * -3) + 2.0));  // -6.4
    CHECK(prior.param("kp") == 1.0);                             // loop 0
    CHECK(prior.param("kp[1]") == 2.0);
    CHECK(prior.param("ki[1]") == 0.2);
    CHECK(prior.param("u0[1]") == 2.0);
    CHECK(prior.param("ki[0]") == 0.1);
  }
  SECTION("pairing = [1, 0]: input 0 from output 1's error, input 1 from output 0's") {
    host.set("pairing", "[1, 0]");
    PriorInstance prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    const std::vector<double> u = compute2(prior, y, r);
    CHECK(u[0] == Approx(1.0 * -3 + 0.1 * 2 * -3 + 1.0));  // -2.6: loop 0's gains, e = -3
    CHECK(u[1] == Approx(2.0 * 2 + 0.2 * 2 * 2 + 2.0));    // 6.8: loop 1's gains, e = 2
  }
  SECTION("a single value is every loop's") {
    host.set("kp", 1.5);
    host.set("ki", 0.0);
    host.set("u0", 0.5);
    PriorInstance prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    const std::vector<double> u = compute2(prior, y, r);
    CHECK(u[0] == 1.5 * 2 + 0.5);
    CHECK(u[1] == 1.5 * -3 + 0.5);
    CHECK(prior.param("kp[1]") == 1.5);
  }
  SECTION("start_input per input: the first output after reset is each loop's start") {
    host.set("start_input", "[3.0, 7.0]");
    PriorInstance prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    CHECK(compute2(prior, y, r) == std::vector<double>{3.0, 7.0});
    // Then the loops go on from there: u1 = 3 + kp*0 + ki*Ts*e for an unchanged e.
    const std::vector<double> u = compute2(prior, y, r);
    CHECK(u[0] == Approx(3.0 + 0.1 * 2 * 2));
    CHECK(u[1] == Approx(7.0 + 0.2 * 2 * -3));
  }
}

TEST_CASE("pi_controller loops: per-loop values of the wrong length and bad pairings are refused",
          "[pi_controller][loops]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  SECTION("three gains for two inputs") {
    host.set("ki", "[0.1, 0.2, 0.3]");
    CHECK(refused(host) ==
          "ki has 3 values, but the plant has n_input = 2: give one value per loop (input), or a "
          "single value for all loops");
  }
  SECTION("a search range of the wrong length") {
    host.set("kp_max", "[5.0, 6.0, 7.0]");
    CHECK(refused(host) ==
          "kp_max has 3 values, but the plant has n_input = 2: give one value per loop (input), or a "
          "single value for all loops");
  }
  SECTION("start_input of the wrong length") {
    host.set("start_input", "[1.0, 2.0, 3.0]");
    CHECK(refused(host) ==
          "start_input has 3 values, but the plant has n_input = 2: give one value per loop (input), "
          "or a single value for all loops");
  }
  SECTION("one loop's search range reversed names that loop") {
    host.set("kp_min", "[0.0, 5.0]");
    host.set("kp_max", "[10.0, 1.0]");
    CHECK(refused(host) ==
          "kp_min[1] (5) must be below kp_max[1] (1): the tuner searches in [kp_min[1], kp_max[1]]");
  }
  SECTION("an output driving two inputs") {
    host.set("pairing", "[0, 0]");
    CHECK(refused(host) ==
          "pairing = [0, 0] drives 2 inputs from output 0 and none from output 1: each output must "
          "drive exactly one input (a permutation of 0 to 1)");
  }
  SECTION("an output that does not exist") {
    host.set("pairing", "[3, 0]");
    CHECK(refused(host) ==
          "pairing[0] = 3 is not an output index: the plant has n_output = 2 (indices 0 to 1)");
  }
  SECTION("a pairing of the wrong length") {
    host.set("pairing", "[1, 0, 2]");
    CHECK(refused(host) ==
          "pairing has 3 entries, but the plant has n_input = 2: give one output index per input, or [] "
          "for output k driving input k");
  }
}

namespace {

/** A prior on the lag pair from kp 1, ki 0 in both loops (u0 0), with a
 *  budget of 150 sbplx evaluations over both loops' kp and ki. */
void start_two_loops(PluginHost &host) {
  host.set("kp", 1.0);
  host.set("ki", 0.0);
  host.set("u0", 0.0);
  host.set("kp_max", 20.0);
  host.set("ki_max", 2.0);
  host.set("tune_max_evaluations", 150.0);
}

struct LoopResult {
  std::vector<double> gains;   ///< kp[0], ki[0], kp[1], ki[1]
  std::vector<double> errors;  ///< mean |e| of output 0, 1 and their sum, after tuning
};

LoopResult tune_pair(uint64_t seed) {
  LagPairPlant plant(pi_test::draw_pair_episodes(6, 11), 120, seed);
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  start_two_loops(host);
  PriorInstance prior(host, plant.info());
  REQUIRE(prior.create_status() == AIDRL_OK);
  REQUIRE(prior.tune(plant.get()) == AIDRL_OK);
  return {{prior.param("kp[0]"), prior.param("ki[0]"), prior.param("kp[1]"), prior.param("ki[1]")},
          plant.mean_abs_errors(prior)};
}

/** The number after the first "summed mean |e| " of the log: the tuner's
 *  cost term for the start gains. */
double logged_start_error(const PluginHost &host) {
  const std::string text = host.log().text();
  const std::size_t at = text.find("summed mean |e| ");
  return at == std::string::npos ? std::nan("") : std::strtod(text.c_str() + at + 16, nullptr);
}

}  // namespace

TEST_CASE("pi_controller loops: tune() searches both loops at once and lowers the summed cost",
          "[pi_controller][loops][tune]") {
  LagPairPlant plant(pi_test::draw_pair_episodes(6, 11), 120, 3);
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  start_two_loops(host);
  PriorInstance prior(host, plant.info());
  REQUIRE(prior.create_status() == AIDRL_OK);
  const std::vector<double> before = plant.mean_abs_errors(prior);
  REQUIRE(prior.tune(plant.get()) == AIDRL_OK);
  const std::vector<double> after = plant.mean_abs_errors(prior);
  INFO("summed mean |e| " << before[2] << " -> " << after[2]);
  CHECK(after[2] < 0.8 * before[2]);
  // Each loop got its own gains: the slow lag (tau 20 s, gain 0.5) wants more.
  CHECK(prior.param("kp[0]") != 1.0);
  CHECK(prior.param("kp[1]") != 1.0);
  CHECK(prior.param("kp[0]") != prior.param("kp[1]"));
  CHECK(prior.param("ki[1]") > 0.0);
  CHECK(prior.param("kp") == prior.param("kp[0]"));
  CHECK(prior.param("u0[1]") == 0.0);  // not tuned without tune_u0
  for (const char *name : {"kp[0]", "kp[1]"}) {
    CHECK(prior.param(name) >= 0.0);
    CHECK(prior.param(name) <= 20.0);
  }
  // The cost is the sum over outputs, as the host's "mean |e|" is.
  CHECK(logged_start_error(host) == Approx(before[2]).epsilon(1e-12));
  const std::string log = host.log().text();
  CHECK_THAT(log, Catch::Contains("(2 loops tuned together on the summed cost)"));
  CHECK_THAT(log, Catch::Contains("tuning starts from loop 0 (u_a from fast): kp 1 V/cm, ki 0 V/(cm*s), "
                                  "u0 0 V; loop 1 (u_b from slow): kp 1 V/cm"));
  CHECK_THAT(log, Catch::Contains(" cm (fast "));  // the per-output figures, named from the plant
  CHECK_THAT(log, Catch::Contains(", slow "));
}

TEST_CASE("pi_controller loops: tuning several loops is deterministic", "[pi_controller][loops][tune]") {
  const LoopResult a = tune_pair(5), b = tune_pair(5);
  CHECK(a.gains == b.gains);
  CHECK(a.errors == b.errors);
}

TEST_CASE("pi_controller loops: on a crossed plant only the crossed pairing controls",
          "[pi_controller][loops]") {
  // Input 0 drives output 1 and input 1 output 0: pairing = [1, 0] closes
  // each loop through its own lag; the identity pairs each input with an
  // output it does not move.
  LagPairPlant plant(pi_test::draw_pair_episodes(4, 21), 150, 1, true);
  const auto summed_error = [&](const char *pairing) {
    PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
    host.set("kp", 2.0);
    host.set("ki", 0.1);
    host.set("u0", 0.0);
    host.set("pairing", pairing);
    PriorInstance prior(host, plant.info());
    REQUIRE(prior.create_status() == AIDRL_OK);
    return plant.mean_abs_errors(prior)[2];
  };
  const double crossed = summed_error("[1, 0]"), identity = summed_error("[]");
  INFO("summed mean |e|: crossed pairing " << crossed << ", identity " << identity);
  CHECK(crossed < 0.5 * identity);
}

TEST_CASE("pi_controller loops: tune() with a pairing tunes each loop through its own output",
          "[pi_controller][loops][tune]") {
  LagPairPlant plant(pi_test::draw_pair_episodes(6, 11), 120, 3, true);
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  start_two_loops(host);
  host.set("pairing", "[1, 0]");
  PriorInstance prior(host, plant.info());
  REQUIRE(prior.create_status() == AIDRL_OK);
  const double before = plant.mean_abs_errors(prior)[2];
  REQUIRE(prior.tune(plant.get()) == AIDRL_OK);
  const double after = plant.mean_abs_errors(prior)[2];
  INFO("summed mean |e| " << before << " -> " << after);
  CHECK(after < 0.8 * before);
  CHECK_THAT(host.log().text(), Catch::Contains("loop 0 (u_a from slow): kp 1 V/cm") &&
                                    Catch::Contains("loop 1 (u_b from fast): kp 1 V/cm"));
}
