// The fmu plant through its C table (aidrl::PluginHost, as the core loads
// it) on the three double-tank FMUs: the info taken from the model
// description (names, units, ranges, sample time, start state), steps
// against DoubleTankModel, saturation, x0 checks, FMU parameters, episodes
// repeated after reset, and the state event of overflow_tank_me2 located
// within the event tolerance of its exact time.
#include "test_fmu_support.hpp"

#include "double_tank_model.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using Catch::Matchers::Contains;
using fmu_test::FmuHost;
using fmu_test::Plant;

namespace {

std::string text(const char *s) { return s != nullptr ? s : "(null)"; }

/** The levels of DoubleTankModel after each of inputs, from x0. */
std::vector<aidrl::double_tank::Levels> native_run(aidrl::double_tank::Levels x,
                                                   const std::vector<double> &inputs) {
  const aidrl::double_tank::DoubleTankModel model;
  aidrl::sdk::SeededRandom noise(1);
  std::vector<aidrl::double_tank::Levels> out;
  for (double u : inputs) {
    x = model.step(x, u, noise).levels;
    out.push_back(x);
  }
  return out;
}

std::vector<double> some_inputs() {
  std::vector<double> u;
  for (int i = 0; i < 60; ++i) u.push_back(i < 20 ? 9.0 : (i < 40 ? 2.5 : 6.0));
  return u;
}

}  // namespace

TEST_CASE("the plant info comes from the model description", "[fmu]") {
  for (const char *name : {"double_tank_cs2", "double_tank_me2", "double_tank_cs3"}) {
    INFO(name);
    FmuHost f(name);
    Plant p(f.host);
    REQUIRE(p.ok());
    const aidrl_plant_info &i = p.info();
    CHECK(i.flags == AIDRL_PLANT_FLAG_SIMULATOR);
    CHECK(i.sample_time_s == 2.0);  // DefaultExperiment stepSize
    REQUIRE(i.n_state == 2);
    REQUIRE(i.n_output == 1);
    REQUIRE(i.n_input == 1);
    CHECK(text(i.state_names[0]) == "x1");
    CHECK(text(i.state_names[1]) == "x2");
    CHECK(text(i.output_names[0]) == "x2");
    CHECK(text(i.input_names[0]) == "u");
    CHECK(text(i.state_units[1]) == "cm");  // through declaredType="Level"
    CHECK(text(i.input_units[0]) == "V");
    CHECK(i.input_min[0] == 0.0);
    CHECK(i.input_max[0] == 10.0);
    CHECK(i.input_safe[0] == 0.0);  // the input's start value
    // Level: min 0, nominal 5, no max: [0, 2*nominal].
    CHECK(i.state_min[0] == 0.0);
    CHECK(i.state_max[0] == 10.0);
    CHECK(i.output_max[0] == 10.0);
    REQUIRE(i.state_start != nullptr);
    CHECK(i.state_start[0] == 0.0);
  }
}

TEST_CASE("the manifest overrides ranges, the sample time and the start state", "[fmu]") {
  FmuHost f("double_tank_cs2");
  f.host.set("input_min", "1");
  f.host.set("input_max", "8");
  f.host.set("input_safe", "2");
  f.host.set("state_max", "20, 30");
  f.host.set("state_start", "1, 2");
  f.host.set("sample_time", "0.5");
  Plant p(f.host);
  REQUIRE(p.ok());
  CHECK(p.info().input_min[0] == 1.0);
  CHECK(p.info().input_max[0] == 8.0);
  CHECK(p.info().input_safe[0] == 2.0);
  CHECK(p.info().state_max[1] == 30.0);
  CHECK(p.info().state_start[1] == 2.0);
  CHECK(p.info().sample_time_s == 0.5);
  REQUIRE(p.reset() == AIDRL_OK);  // NULL x0: the state_start
  CHECK(p.x == std::vector<double>{1.0, 2.0});
  REQUIRE(p.step({100.0}) == AIDRL_OK);
  CHECK(p.u_applied[0] == 8.0);
}

TEST_CASE("co-simulation FMUs reproduce DoubleTankModel, model exchange within RK4's error", "[fmu]") {
  const std::vector<double> u = some_inputs();
  const auto native = native_run({3.0, 1.0}, u);
  const struct {
    const char *name;
    double tolerance;
  } cases[] = {{"double_tank_cs2", 1e-12}, {"double_tank_cs3", 1e-12}, {"double_tank_me2", 1e-5}};
  for (const auto &c : cases) {
    INFO(c.name);
    FmuHost f(c.name);
    Plant p(f.host);
    REQUIRE(p.ok());
    const std::vector<double> x0{3.0, 1.0};
    REQUIRE(p.reset(&x0) == AIDRL_OK);
    CHECK(p.x == x0);
    double worst = 0.0;
    for (std::size_t k = 0; k < u.size(); ++k) {
      REQUIRE(p.step({u[k]}) == AIDRL_OK);
      worst = std::max({worst, std::fabs(p.x[0] - native[k].x1), std::fabs(p.x[1] - native[k].x2)});
      CHECK(p.y[0] == p.x[1]);
    }
    std::printf("fmu: %s vs DoubleTankModel over %zu steps: largest level difference %.3g cm\n", c.name,
                u.size(), worst);
    CHECK(worst < c.tolerance);
  }
}

TEST_CASE("inputs are saturated and non-finite inputs and states refused", "[fmu]") {
  FmuHost f("double_tank_cs2");
  Plant p(f.host);
  REQUIRE(p.ok());
  const std::vector<double> x0{5.0, 5.0};
  REQUIRE(p.reset(&x0) == AIDRL_OK);
  REQUIRE(p.step({-3.0}) == AIDRL_OK);
  CHECK(p.u_applied[0] == 0.0);
  REQUIRE(p.step({42.0}) == AIDRL_OK);
  CHECK(p.u_applied[0] == 10.0);
  CHECK(p.step({std::nan("")}) == AIDRL_E_INVALID_ARG);
  CHECK_THAT(p.last_error(), Contains("u[0] (u) = nan is not finite"));
  const std::vector<double> negative{-1.0, 2.0};
  CHECK(p.reset(&negative) == AIDRL_E_INVALID_ARG);
  CHECK_THAT(p.last_error(), Contains("x0[0] (x1) = -1 cm is outside [0, inf] of modelDescription.xml"));
  REQUIRE(p.step({1.0}) == AIDRL_OK);  // the refused reset left the episode running
}

TEST_CASE("episodes repeat exactly after reset (fmi2Reset / fmi3Reset)", "[fmu]") {
  for (const char *name : {"double_tank_cs2", "double_tank_me2", "double_tank_cs3"}) {
    INFO(name);
    FmuHost f(name);
    Plant p(f.host);
    REQUIRE(p.ok());
    std::vector<std::vector<double>> runs[2];
    for (auto &run : runs) {
      const std::vector<double> x0{7.0, 0.5};
      REQUIRE(p.reset(&x0) == AIDRL_OK);
      for (double u : some_inputs()) {
        REQUIRE(p.step({u}) == AIDRL_OK);
        run.push_back(p.x);
      }
    }
    CHECK(runs[0] == runs[1]);
  }
}

TEST_CASE("FMU parameters are set before initialisation", "[fmu]") {
  // k = 0: the pump does nothing, so the upper tank only drains.
  FmuHost f("double_tank_cs2");
  f.host.set("parameters", "k = 0, c1 = 0.0019");
  Plant p(f.host);
  REQUIRE(p.ok());
  const std::vector<double> x0{4.0, 4.0};
  REQUIRE(p.reset(&x0) == AIDRL_OK);
  REQUIRE(p.step({10.0}) == AIDRL_OK);
  CHECK(p.x[0] < 4.0);
  const aidrl::double_tank::DoubleTankModel model;
  aidrl::sdk::SeededRandom noise(1);
  CHECK(p.x[0] == Approx(model.step({4.0, 4.0}, 0.0, noise).levels.x1).epsilon(1e-12));
}

namespace {

/** The time of the one state event the plugin logged (-1 if none). */
double located_event_time(const aidrl::PluginHost &host) {
  double located = -1.0;
  int events = 0;
  for (const auto &line : host.log().lines()) {
    const auto at = line.text.find("state event located at t = ");
    if (at == std::string::npos) continue;
    located = std::strtod(line.text.c_str() + at + 27, nullptr);
    ++events;
  }
  CHECK(events == 1);
  return located;
}

/** Runs overflow_tank_me2 for `seconds` at inflow q with outflow c;
 *  returns the located event time, and the level at the end in *level. */
double overflow_event(double q, double c, int seconds, int substeps, double tolerance, double *level) {
  FmuHost f(aidrl::test_fmus::kOverflowTankMe2, false);
  f.host.set("inputs", "q_in");
  f.host.set("outputs", "y");
  f.host.set("states", "h");
  f.host.set("state_max", "10");
  f.host.set("parameters", "c = " + std::to_string(c));
  f.host.set("substeps", static_cast<double>(substeps));
  f.host.set("event_tolerance", tolerance);
  Plant p(f.host);
  REQUIRE(p.ok());
  REQUIRE(p.reset() == AIDRL_OK);  // h from its start value
  CHECK(p.x[0] == aidrl::test_fmus::overflow::kStartLevel);
  for (int k = 0; k < seconds; ++k) REQUIRE(p.step({q}) == AIDRL_OK);  // 1 s per step
  *level = p.x[0];
  return located_event_time(f.host);
}

}  // namespace

TEST_CASE("the state event of overflow_tank_me2 is located within event_tolerance of its exact time",
          "[fmu][events]") {
  namespace ov = aidrl::test_fmus::overflow;
  SECTION("no outflow: h = h0 + q*t, which RK4 integrates exactly") {
    const double tolerance = 1e-9;
    double level = 0.0;
    const double located = overflow_event(ov::kInflow, 0.0, 12, 10, tolerance, &level);
    const double error = std::fabs(located - ov::kCrossingTime);
    std::printf("fmu: state event at t = %.12f s, exact %.12f s: error %.3g s (event_tolerance %.0e s)\n",
                located, ov::kCrossingTime, error, tolerance);
    CHECK(located >= ov::kCrossingTime - 1e-12);  // the first point known past the crossing
    CHECK(error <= tolerance);
    CHECK(level == Approx(ov::kRim).margin(1e-9));  // the level stays at the rim after the event
  }
  SECTION("with outflow: the bisection's width plus RK4's error") {
    const double c = 0.1, tolerance = 1e-9;
    const double exact = ov::crossing_time(ov::kStartLevel, ov::kRim, ov::kInflow, c);
    double level = 0.0;
    const double located = overflow_event(ov::kInflow, c, 16, 50, tolerance, &level);
    const double error = std::fabs(located - exact);
    std::printf("fmu: state event with outflow at t = %.12f s, exact %.12f s: error %.3g s\n", located, exact,
                error);
    CHECK(error <= 1e-8);  // measured 4.4e-10 s with 50 substeps
    CHECK(level == Approx(ov::kRim).margin(1e-9));
  }
}
