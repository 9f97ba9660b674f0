// The PI law through the C table, step by step against hand computations:
// with Ts = 2 s and input bounds [0, 10] V,
//     q_k = q_{k-1} + ki*Ts*e_k,   u_k = kp*e_k + q_k + u0,
// and the two anti-windup schemes at both bounds, reset, the bumpless start,
// clamping, get_param and rejected calls.
#include "prior_instance.hpp"

#include <aidrl/plugin.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

using aidrl::PluginHost;
using pi_test::FakePlantInfo;
using pi_test::PriorInstance;

namespace {

constexpr double kTs = 2.0;  // FakePlantInfo's sample period (s)

/** Hand values in these tests are sums of a few decimals, exact to a few
 *  units in the last place. */
Approx near(double v) { return Approx(v).epsilon(1e-12).margin(1e-12); }

/** A host with kp = 1 V/cm, ki = 0.1 V/(cm*s), u0 = 2 V and the scheme. */
void set_hand_gains(PluginHost &host, const char *scheme) {
  host.set("kp", 1.0);
  host.set("ki", 0.1);
  host.set("u0", 2.0);
  host.set("anti_windup", scheme);
}

}  // namespace

TEST_CASE("pi_controller: the integrator sums ki*e*Ts and reset() empties it", "[pi_controller][law]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  const FakePlantInfo plant;
  const char *scheme = GENERATE("none", "conditional", "back_calculation");
  INFO("anti_windup = " << scheme);  // inside the bounds all three agree
  set_hand_gains(host, scheme);
  PriorInstance prior(host, plant.info);
  REQUIRE(prior.create_status() == AIDRL_OK);
  REQUIRE(prior.reset() == AIDRL_OK);

  // e = 2: q = 0.1*2*2 = 0.4, u = 1*2 + 0.4 + 2
  CHECK(prior.compute(3.0, 5.0) == near(2.0 + 0.4 + 2.0));
  // e = 1: q = 0.4 + 0.2 = 0.6, u = 1 + 0.6 + 2
  CHECK(prior.compute(4.0, 5.0) == near(1.0 + 0.6 + 2.0));
  // e = -1: q = 0.6 - 0.2 = 0.4, u = -1 + 0.4 + 2
  CHECK(prior.compute(6.0, 5.0) == near(-1.0 + 0.4 + 2.0));
  // e = 0: the integral term alone holds the input
  CHECK(prior.compute(5.0, 5.0) == near(0.4 + 2.0));

  REQUIRE(prior.reset() == AIDRL_OK);
  // e = 1 after reset: q = 0.2 only
  CHECK(prior.compute(4.0, 5.0) == near(1.0 + 0.2 + 2.0));
  CHECK(prior.last_status() == AIDRL_OK);
  // More level error gives more pump voltage.
  REQUIRE(prior.reset() == AIDRL_OK);
  const double small = prior.compute(4.0, 5.0);
  REQUIRE(prior.reset() == AIDRL_OK);
  CHECK(prior.compute(3.0, 5.0) > small);
}

TEST_CASE("pi_controller: without anti-windup the integrator winds up at saturation",
          "[pi_controller][law]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  const FakePlantInfo plant;
  set_hand_gains(host, "none");
  PriorInstance prior(host, plant.info);
  REQUIRE(prior.create_status() == AIDRL_OK);
  // e = 20 for three steps: q grows by 0.1*2*20 = 4 each time, far past 10 V.
  CHECK(prior.compute(0.0, 20.0) == near(20.0 + 4.0 + 2.0));
  CHECK(prior.compute(0.0, 20.0) == near(20.0 + 8.0 + 2.0));
  CHECK(prior.compute(0.0, 20.0) == near(20.0 + 12.0 + 2.0));
  // The error reverses, but the wound-up integrator keeps u far above 10 V.
  CHECK(prior.compute(6.0, 5.0) == near(-1.0 + (12.0 - 0.2) + 2.0));
}

TEST_CASE("pi_controller: conditional integration stops while the error drives u past a bound",
          "[pi_controller][law]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  const FakePlantInfo plant;
  set_hand_gains(host, "conditional");

  SECTION("upper bound") {
    PriorInstance prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    // e = 20: with integration u would be 20 + 4 + 2 = 26 > 10 and ki*e > 0,
    // so q stays 0 and u = 20 + 0 + 2, step after step.
    CHECK(prior.compute(0.0, 20.0) == near(22.0));
    CHECK(prior.compute(0.0, 20.0) == near(22.0));
    CHECK(prior.compute(0.0, 20.0) == near(22.0));
    // The error reverses: inside the bounds again, q = 0 - 0.2.
    CHECK(prior.compute(6.0, 5.0) == near(-1.0 - 0.2 + 2.0));
    // and integration goes on from there: q = -0.2 + 0.2.
    CHECK(prior.compute(4.0, 5.0) == near(1.0 + 0.0 + 2.0));
  }
  SECTION("lower bound") {
    PriorInstance prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    // e = -20: u would be -20 - 4 + 2 < 0 with ki*e < 0: q stays 0.
    CHECK(prior.compute(20.0, 0.0) == near(-18.0));
    CHECK(prior.compute(20.0, 0.0) == near(-18.0));
    // e = 1: q = 0.2.
    CHECK(prior.compute(4.0, 5.0) == near(1.0 + 0.2 + 2.0));
  }
  SECTION("beyond a bound but with the error pulling back, it integrates") {
    host.set("u0", 12.0);
    PriorInstance prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    // e = -1: u = -1 - 0.2 + 12 = 10.8 > 10, but ki*e < 0 unwinds: q = -0.2.
    CHECK(prior.compute(6.0, 5.0) == near(-1.0 - 0.2 + 12.0));
    CHECK(prior.compute(6.0, 5.0) == near(-1.0 - 0.4 + 12.0));
  }
}

TEST_CASE("pi_controller: back-calculation feeds kt*(u_sat - u) back into the integrator",
          "[pi_controller][law]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  const FakePlantInfo plant;
  set_hand_gains(host, "back_calculation");

  SECTION("kt = 0.25 1/s at both bounds (a = kt*Ts = 0.5)") {
    host.set("tracking_gain", 0.25);
    PriorInstance prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    const double a = 0.25 * kTs;
    // Implicit Euler: u = w + a*(sat(u) - u)  =>  u = (w + a*bound)/(1 + a)
    // with w the output after plain integration.
    // Step 1, e = 20: w = 20 + 0 + 4 + 2 = 26.
    const double u1 = (26.0 + a * 10.0) / (1.0 + a);
    CHECK(prior.compute(0.0, 20.0) == near(u1));
    const double q1 = u1 - 20.0 - 2.0;
    CHECK(u1 == near(26.0 + a * (10.0 - u1)));  // the fixed point holds
    // Step 2, e = 20: w = 20 + q1 + 4 + 2.
    const double u2 = (20.0 + q1 + 4.0 + 2.0 + a * 10.0) / (1.0 + a);
    CHECK(prior.compute(0.0, 20.0) == near(u2));
    const double q2 = u2 - 20.0 - 2.0;
    CHECK(q2 < q1);  // still saturated: the integrator is pulled down
    // Step 3, e = -8: w = -8 + q2 - 1.6 + 2 < 0: the lower bound.
    const double w3 = -8.0 + q2 - 1.6 + 2.0;
    REQUIRE(w3 < 0.0);
    const double u3 = (w3 + a * 0.0) / (1.0 + a);
    CHECK(prior.compute(13.0, 5.0) == near(u3));
    const double q3 = u3 + 8.0 - 2.0;
    // Step 4, e = 3: inside the bounds, plain integration from q3.
    const double w4 = 3.0 + q3 + 0.6 + 2.0;
    REQUIRE((w4 > 0.0 && w4 < 10.0));
    CHECK(prior.compute(2.0, 5.0) == near(w4));
  }
  SECTION("kt = 0 is no anti-windup") {
    host.set("tracking_gain", 0.0);
    PriorInstance prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    CHECK(prior.compute(0.0, 20.0) == near(26.0));
    CHECK(prior.compute(0.0, 20.0) == near(30.0));
  }
  SECTION("a very large kt holds the output at the bound") {
    host.set("tracking_gain", 1e12);
    PriorInstance prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    CHECK(prior.compute(0.0, 20.0) == Approx(10.0).margin(1e-9));
    CHECK(prior.compute(20.0, 0.0) == Approx(0.0).margin(1e-9));
  }
  SECTION("with ki = 0 there is no integrator: the P law") {
    host.set("ki", 0.0);
    host.set("tracking_gain", 0.25);
    PriorInstance prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    CHECK(prior.compute(0.0, 20.0) == 22.0);
    CHECK(prior.compute(0.0, 20.0) == 22.0);
    CHECK(prior.compute(4.0, 5.0) == 3.0);
  }
}

TEST_CASE("pi_controller: clamp limits the output, anti-windup or not", "[pi_controller][law]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  const FakePlantInfo plant;
  set_hand_gains(host, GENERATE("none", "conditional", "back_calculation"));
  host.set("clamp", 1.0);
  PriorInstance prior(host, plant.info);
  REQUIRE(prior.create_status() == AIDRL_OK);
  CHECK(prior.compute(0.0, 20.0) == 10.0);
  CHECK(prior.compute(20.0, 0.0) == 0.0);
  REQUIRE(prior.reset() == AIDRL_OK);
  CHECK(prior.compute(3.0, 5.0) == near(4.4));
}

TEST_CASE("pi_controller: start_input gives a bumpless start after each reset", "[pi_controller][law]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  const FakePlantInfo plant;
  set_hand_gains(host, "conditional");

  SECTION("with start_input = 3 V") {
    host.set("start_input", 3.0);
    PriorInstance prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    // First output is the start input; q = 3 - kp*e - u0 = 3 - 3 - 2 = -2.
    CHECK(prior.compute(2.0, 5.0) == 3.0);
    // Then the law runs on: q = -2 + 0.6, u = 3 + q + 2.
    CHECK(prior.compute(2.0, 5.0) == near(3.0 + (-2.0 + 0.6) + 2.0));
    REQUIRE(prior.reset() == AIDRL_OK);
    CHECK(prior.compute(8.0, 5.0) == 3.0);  // whatever the error
  }
  SECTION("without it the first output is the plain law") {
    PriorInstance prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    CHECK(prior.compute(2.0, 5.0) == near(3.0 + 0.6 + 2.0));
  }
}

TEST_CASE("pi_controller: channels have their own integrators", "[pi_controller][law]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  const FakePlantInfo plant(4, 2);
  set_hand_gains(host, "conditional");
  PriorInstance prior(host, plant.info);
  REQUIRE(prior.create_status() == AIDRL_OK);
  const double x[4] = {0, 0, 0, 0};
  const double y[2] = {3.0, 0.0}, r[2] = {5.0, 20.0};
  double u[2];
  REQUIRE(prior.api().compute(prior.get(), x, 4, y, 2, r, 2, u, 2) == AIDRL_OK);
  CHECK(u[0] == near(4.4));   // integrates
  CHECK(u[1] == near(22.0));  // saturated: does not
  REQUIRE(prior.api().compute(prior.get(), x, 4, y, 2, r, 2, u, 2) == AIDRL_OK);
  CHECK(u[0] == near(2.0 + 0.8 + 2.0));
  CHECK(u[1] == near(22.0));
}

TEST_CASE("pi_controller: get_param reads the gains in use", "[pi_controller][law]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  const FakePlantInfo plant;
  SECTION("defaults") {
    PriorInstance prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    CHECK(prior.param("kp") == 1.7);
    CHECK(prior.param("ki") == 0.012);
    CHECK(prior.param("u0") == 0.85);
    CHECK(prior.param("tracking_gain") == 0.01);
  }
  SECTION("manifest values, and unknown names") {
    set_hand_gains(host, "back_calculation");
    host.set("tracking_gain", 0.25);
    PriorInstance prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    CHECK(prior.param("kp") == 1.0);
    CHECK(prior.param("ki") == 0.1);
    CHECK(prior.param("u0") == 2.0);
    CHECK(prior.param("tracking_gain") == 0.25);
    double v = 0.0;
    CHECK(prior.api().get_param(prior.get(), "anti_windup", &v) == AIDRL_E_INVALID_ARG);
    CHECK(prior.last_error() ==
          "no real parameter 'anti_windup' to read; get_param knows kp, ki, u0 (loop 0; kp[k], ki[k], "
          "u0[k] for loop k) and tracking_gain");
    CHECK(prior.param("kp[0]") == 1.0);  // the one loop by its index
    CHECK(prior.api().get_param(prior.get(), "ki[1]", &v) == AIDRL_E_INVALID_ARG);
    CHECK(prior.last_error() == "no loop 1 in 'ki[1]': the prior has 1 loops (ki[0] to ki[0])");
    CHECK(prior.api().get_param(prior.get(), nullptr, &v) == AIDRL_E_INVALID_ARG);
    CHECK(prior.last_error() == "name is NULL");
    CHECK(prior.api().get_param(prior.get(), "kp", &v) == AIDRL_OK);
    CHECK(prior.last_error().empty());  // a good call clears the message
  }
}

TEST_CASE("pi_controller: a rejected compute() leaves the integrator unchanged", "[pi_controller][law]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  const FakePlantInfo plant;
  set_hand_gains(host, "conditional");
  PriorInstance prior(host, plant.info);
  REQUIRE(prior.create_status() == AIDRL_OK);
  CHECK(prior.compute(3.0, 5.0) == near(4.4));  // q = 0.4

  prior.compute(std::nan(""), 5.0);
  CHECK(prior.last_status() == AIDRL_E_INVALID_ARG);
  CHECK(prior.last_error() == "channel 0: y = nan, r = 5 must be finite");
  prior.compute(3.0, std::numeric_limits<double>::infinity());
  CHECK(prior.last_status() == AIDRL_E_INVALID_ARG);
  CHECK(prior.last_error() == "channel 0: y = 3, r = inf must be finite");

  const double x[2] = {0, 0}, y[1] = {3.0}, r[1] = {5.0};
  double u[2];
  CHECK(prior.api().compute(prior.get(), x, 2, y, 1, r, 1, u, 2) == AIDRL_E_INVALID_ARG);
  CHECK(prior.last_error() == "u: length 2, expected 1");
  CHECK(prior.api().compute(prior.get(), x, 1, y, 1, r, 1, u, 1) == AIDRL_E_INVALID_ARG);
  CHECK(prior.last_error() == "x: length 1, expected 2");
  CHECK(prior.api().compute(prior.get(), x, 2, nullptr, 1, r, 1, u, 1) == AIDRL_E_INVALID_ARG);
  CHECK(prior.last_error() == "y is NULL");

  // e = 2 again: q = 0.4 + 0.4, as if the bad calls had not happened.
  CHECK(prior.compute(3.0, 5.0) == near(2.0 + 0.8 + 2.0));
}
