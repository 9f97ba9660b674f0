// The fmu plugin's model-exchange events beyond state events, on the event
// models of tests/fmu: a time event stepped to exactly (nextEventTime), a
// step event (fmi2CompletedIntegratorStep asking for event mode), an FMU
// asking to terminate (both ways), the caps on event iterations that never
// settle, and an input without bounds in the model description.
#include "test_fmu_support.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using Catch::Matchers::Contains;
using fmu_test::FmuHost;
using fmu_test::Plant;
namespace tf = aidrl::test_fmus;

namespace {

/** A host for one of the scalar event models (input u, state x). */
void scalar_model(FmuHost &f, const std::string &outputs) {
  f.host.set("inputs", "u");
  f.host.set("outputs", outputs);
  f.host.set("states", "x");
}

/** Seconds since start. */
double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TEST_CASE("a time event is stepped to exactly, whatever the substeps", "[fmu][events]") {
  namespace te = tf::time_event;
  const struct {
    int substeps;
    double u, x0, t_e;
  } cases[] = {{4, 0.0, 0.0, te::kSwitchTime},
               {10, 0.0, 0.0, te::kSwitchTime},
               {7, 0.5, 1.5, te::kSwitchTime},
               {3, -0.25, -2.0, 2.05},
               {4, 0.0, 0.0, 3.0} /* on a sample boundary */};
  for (const auto &c : cases) {
    INFO("substeps " << c.substeps << ", u " << c.u << ", x0 " << c.x0 << ", t_e " << c.t_e);
    FmuHost f(tf::kTimeEventMe2, false);
    scalar_model(f, "y, a");
    f.host.set("substeps", static_cast<double>(c.substeps));
    if (c.t_e != te::kSwitchTime) f.host.set("parameters", "t_e = " + std::to_string(c.t_e));
    Plant p(f.host);
    REQUIRE(p.ok());
    for (int episode = 0; episode < 2; ++episode) {  // the event comes again after fmi2Reset
      const std::vector<double> x0{c.x0};
      REQUIRE(p.reset(&x0) == AIDRL_OK);
      CHECK(p.y[1] == 1.0);
      double worst = 0.0;
      for (int k = 1; k <= 6; ++k) {
        REQUIRE(p.step({c.u}) == AIDRL_OK);
        const double exact = te::x_at(c.x0, c.u, c.t_e, k);
        worst = std::fmax(worst, std::fabs(p.x[0] - exact));
        CHECK(p.x[0] == Approx(exact).margin(1e-9));
        CHECK(p.y[0] == p.x[0]);
        // From the sample at the event on (the event's right limit there).
        CHECK(p.y[1] == (k >= c.t_e ? -1.0 : 1.0));
      }
      if (episode == 0)
        std::printf("fmu: time event at t_e = %g s with %d substeps: largest error of x %.3g\n", c.t_e,
                    c.substeps, worst);
    }
  }
}

TEST_CASE("a step event from fmi2CompletedIntegratorStep switches the mode at that step", "[fmu][events]") {
  SECTION("the 25th integrator step, inside the 3rd sample (t = 2.5 s)") {
    FmuHost f(tf::kStepEventMe2, false);
    scalar_model(f, "mode, steps");
    Plant p(f.host);
    REQUIRE(p.ok());
    REQUIRE(p.reset() == AIDRL_OK);
    CHECK(p.y[0] == 0.0);
    CHECK(p.y[1] == 0.0);
    for (int k = 1; k <= 5; ++k) {
      INFO("sample " << k);
      REQUIRE(p.step({0.0}) == AIDRL_OK);
      CHECK(p.y[1] == 10.0 * k);  // one fmi2CompletedIntegratorStep per substep
      CHECK(p.y[0] == (k >= 3 ? 1.0 : 0.0));
      // Rate 1, then 2 from the event: late by one substep would give 0.1 less.
      CHECK(p.x[0] == Approx(k + std::fmax(k - 2.5, 0.0)).margin(1e-9));
    }
  }
  SECTION("the 30th, at the end of the 3rd sample: handled before the sample's outputs are read") {
    FmuHost f(tf::kStepEventMe2, false);
    scalar_model(f, "mode, steps");
    f.host.set("parameters", "n = 30");
    Plant p(f.host);
    REQUIRE(p.ok());
    REQUIRE(p.reset() == AIDRL_OK);
    for (int k = 1; k <= 4; ++k) REQUIRE(p.step({0.0}) == AIDRL_OK);
    CHECK(p.x[0] == Approx(3.0 + 2.0).margin(1e-9));
    CHECK(p.y[0] == 1.0);
  }
}

TEST_CASE("an FMU asking to terminate is a clear error of step, and a reset starts again", "[fmu][events]") {
  const struct {
    const char *via_step;
    const char *call;
  } cases[] = {{"0", "fmi2NewDiscreteStates"}, {"1", "fmi2CompletedIntegratorStep"}};
  for (const auto &c : cases) {
    INFO("via_step = " << c.via_step);
    FmuHost f(tf::kTerminateMe2, false);
    scalar_model(f, "y");
    f.host.set("parameters", std::string("via_step = ") + c.via_step);
    Plant p(f.host);
    REQUIRE(p.ok());
    for (int episode = 0; episode < 2; ++episode) {
      INFO("episode " << episode);
      REQUIRE(p.reset() == AIDRL_OK);
      for (int k = 1; k <= 3; ++k) {
        REQUIRE(p.step({1.0}) == AIDRL_OK);
        CHECK(p.x[0] == Approx(k).margin(1e-12));
      }
      CHECK(p.step({1.0}) == AIDRL_E_INTERNAL);  // t_stop = 3.5 s lies in the 4th sample
      const std::string e = p.last_error();
      INFO("message: " << e);
      CHECK_THAT(e, Contains("the FMU asked to terminate the simulation at t = 3.5 s"));
      CHECK_THAT(e, Contains("(the FMU logged: [logEvents] terminate_me2: " + std::string(c.call) +
                             ": the model asks to terminate the simulation at t = 3.5)"));
      CHECK_THAT(e, Contains("shorten the episode"));
    }
    CHECK(f.host.log().contains("FMU: [logEvents] terminate_me2: " + std::string(c.call)));
  }
}

TEST_CASE("event iterations that never settle end with a clear error, not a hang", "[fmu][events]") {
  SECTION("newDiscreteStatesNeeded forever: the cap on fmi2NewDiscreteStates calls") {
    FmuHost f(tf::kEndlessEventsMe2, false);
    scalar_model(f, "y");
    Plant p(f.host);
    REQUIRE(p.ok());
    for (int attempt = 0; attempt < 2; ++attempt) {  // the instance stays usable: the same error again
      const auto start = std::chrono::steady_clock::now();
      CHECK(p.reset() == AIDRL_E_INTERNAL);
      CHECK(seconds_since(start) < 5.0);
      CHECK_THAT(p.last_error(), Contains("the FMU's event iteration at t = 0 s did not settle after 1000 "
                                          "fmi2NewDiscreteStates calls"));
      CHECK_THAT(p.last_error(), Contains("fix the model"));
    }
  }
  SECTION("the current time announced as the next time event forever") {
    FmuHost f(tf::kStaleTimeEventMe2, false);
    scalar_model(f, "y");
    Plant p(f.host);
    REQUIRE(p.ok());
    REQUIRE(p.reset() == AIDRL_OK);
    const auto start = std::chrono::steady_clock::now();
    CHECK(p.step({0.0}) == AIDRL_E_INTERNAL);
    CHECK(seconds_since(start) < 5.0);
    CHECK_THAT(p.last_error(), Contains("the FMU announced its next time event at t = 0 s, not after the "
                                        "current time t = 0 s, 1000 times in a row"));
    CHECK_THAT(p.last_error(), Contains("nextEventTime must lie in the future"));
    REQUIRE(p.reset() == AIDRL_OK);  // a new episode starts; its first step fails the same way
    CHECK(p.step({0.0}) == AIDRL_E_INTERNAL);
  }
}

TEST_CASE("an input without min/max needs input_min and input_max in the manifest", "[fmu][faults]") {
  SECTION("neither given") {
    FmuHost f(tf::kNoInputBoundsCs2);
    Plant p(f.host);
    REQUIRE_FALSE(p.ok());
    CHECK_THAT(p.create_error(),
               Contains("input 'u' has no min in modelDescription.xml; give input_min in [plant]"));
  }
  SECTION("only input_min given") {
    FmuHost f(tf::kNoInputBoundsCs2);
    f.host.set("input_min", "0");
    Plant p(f.host);
    REQUIRE_FALSE(p.ok());
    CHECK_THAT(p.create_error(),
               Contains("input 'u' has no max in modelDescription.xml; give input_max in [plant]"));
  }
  SECTION("both given: the double tank CS2, saturated at the manifest's bounds") {
    FmuHost f(tf::kNoInputBoundsCs2), reference(tf::kDoubleTankCs2);
    f.host.set("input_min", "0");
    f.host.set("input_max", "10");
    Plant p(f.host), r(reference.host);
    REQUIRE(p.ok());
    REQUIRE(r.ok());
    CHECK(p.info().input_min[0] == 0.0);
    CHECK(p.info().input_max[0] == 10.0);
    REQUIRE(p.reset() == AIDRL_OK);
    REQUIRE(r.reset() == AIDRL_OK);
    for (const double u : {5.0, 12.0, -3.0, 7.5}) {
      REQUIRE(p.step({u}) == AIDRL_OK);
      REQUIRE(r.step({u}) == AIDRL_OK);
      CHECK(p.u_applied == r.u_applied);
      CHECK(p.x == r.x);
      CHECK(p.y == r.y);
    }
    CHECK(p.u_applied[0] == 7.5);
  }
}
