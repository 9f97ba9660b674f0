/**
 * @file test_fmu_events.cpp
 * overflow_tank_me2 driven by hand as an FMI 2.0 model-exchange
 * environment: RK4 on its derivative, a sign change of its event indicator
 * located by bisection, the event iteration; the located time is checked
 * against the exact crossing time of test_fmus.hpp.
 */
#include "fmi_driver.hpp"
#include "test_fmus.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace aidrl::test_fmus;

namespace {

constexpr fmi2ValueReference kQ = 0, kH = 1, kDerH = 2, kY = 3, kC = 5, kOverflowing = 6;

/** An overflow tank instance in continuous-time mode, outflow coefficient c. */
struct Tank {
  Binary binary{staged_binary(kOverflowTankMe2, "linux64")};
  Fmi2Api f{binary};
  Environment env;
  fmi2CallbackFunctions cb = env.fmi2_callbacks();
  fmi2Component c = nullptr;
  explicit Tank(double outflow) {
    c = f.instantiate("tank", fmi2ModelExchange, guid_of(kOverflowTankMe2).c_str(), "", &cb, fmi2False,
                      fmi2False);
    if (c == nullptr) throw std::runtime_error("fmi2Instantiate failed: " + env.text());
    REQUIRE(f.set(c, kC, outflow) == fmi2OK);
    REQUIRE(f.enter_initialization_mode(c) == fmi2OK);
    REQUIRE(f.exit_initialization_mode(c) == fmi2OK);
    event_iteration();
    REQUIRE(f.enter_continuous_time_mode(c) == fmi2OK);
  }
  ~Tank() { f.free_instance(c); }

  fmi2EventInfo event_iteration() const {
    fmi2EventInfo info{};
    REQUIRE(f.new_discrete_states(c, &info) == fmi2OK);
    return info;
  }
  double at(double t, double h, fmi2Real *z = nullptr) const {  // dh/dt at (t, h), and the indicator
    double d = 0.0;
    REQUIRE(f.set_time(c, t) == fmi2OK);
    REQUIRE(f.set_continuous_states(c, &h, 1) == fmi2OK);
    REQUIRE(f.get_derivatives(c, &d, 1) == fmi2OK);
    if (z != nullptr) REQUIRE(f.get_event_indicators(c, z, 1) == fmi2OK);
    return d;
  }
  /** One RK4 step of width dt from (t, h). */
  double rk4(double t, double h, double dt) const {
    const double k1 = at(t, h), k2 = at(t + 0.5 * dt, h + 0.5 * dt * k1);
    const double k3 = at(t + 0.5 * dt, h + 0.5 * dt * k2), k4 = at(t + dt, h + dt * k3);
    return h + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  double indicator(double t, double h) const {
    double z = 0.0;
    at(t, h, &z);
    return z;
  }
};

/** Integrates the tank from h0 at t = 0 with substeps of width dt until the
 *  indicator changes sign, then bisects the crossing substep to `tolerance`;
 *  returns the right end (just past the crossing) and leaves the tank there. */
double locate_crossing(const Tank &tank, double h0, double dt, double tolerance, double *h_at_event) {
  double t = 0.0, h = h0;
  REQUIRE(tank.indicator(t, h) < 0.0);
  for (int i = 0; i < 100000; ++i) {
    const double next = tank.rk4(t, h, dt);
    if (tank.indicator(t + dt, next) >= 0.0) {
      double lo = 0.0, hi = dt;  // the crossing lies in (t + lo, t + hi]
      while (hi - lo > tolerance) {
        const double mid = 0.5 * (lo + hi);
        (tank.indicator(t + mid, tank.rk4(t, h, mid)) >= 0.0 ? hi : lo) = mid;
      }
      *h_at_event = tank.rk4(t, h, hi);
      tank.at(t + hi, *h_at_event);
      return t + hi;
    }
    t += dt, h = next;
  }
  FAIL("the level never reached the rim");
  return 0.0;
}

}  // namespace

TEST_CASE("overflow_tank_me2 crosses its rim at the exact time and then holds the level", "[fmu][event]") {
  Tank tank(overflow::kOutflow);
  constexpr double kTolerance = 1e-10;
  double h = 0.0;
  const double t_event =
      locate_crossing(tank, overflow::kStartLevel, overflow::kStepSize / 10.0, kTolerance, &h);
  CHECK(std::abs(t_event - overflow::kCrossingTime) <= 2.0 * kTolerance);
  CHECK(std::abs(overflow::kCrossingTime - 8.571428571428571) < 1e-14);
  CHECK(h >= overflow::kRim);
  REQUIRE(tank.f.enter_event_mode(tank.c) == fmi2OK);
  const fmi2EventInfo info = tank.event_iteration();
  CHECK((!info.newDiscreteStatesNeeded && !info.terminateSimulation));
  CHECK(bool(info.valuesOfContinuousStatesChanged) == (h != overflow::kRim));
  CHECK(tank.f.get(tank.c, kOverflowing) == 1.0);
  CHECK(tank.f.get(tank.c, kH) == overflow::kRim);  // what rose past the rim spilled
  CHECK(tank.f.get(tank.c, kY) == overflow::kRim);
  REQUIRE(tank.f.enter_continuous_time_mode(tank.c) == fmi2OK);
  CHECK(tank.at(t_event, overflow::kRim) == 0.0);
  CHECK(tank.indicator(t_event, overflow::kRim) == overflow::kInflow);  // now the net inflow
  CHECK(tank.rk4(t_event, overflow::kRim, 1.0) == overflow::kRim);
}

TEST_CASE("overflow_tank_me2 with outflow crosses at the closed-form time", "[fmu][event]") {
  constexpr double kC = 0.1;
  Tank tank(kC);
  double h = 0.0;
  const double exact = overflow::crossing_time(overflow::kStartLevel, overflow::kRim, overflow::kInflow, kC);
  const double t_event = locate_crossing(tank, overflow::kStartLevel, 0.01, 1e-12, &h);
  CHECK(exact > overflow::kCrossingTime);  // the outflow slows the rise
  CHECK(std::abs(t_event - exact) <= 1e-9);
  CHECK(std::isinf(overflow::crossing_time(2.0, 8.0, 0.2, kC)));  // 0.2 < 0.1*sqrt(8): never reaches the rim
}

TEST_CASE("overflow_tank_me2 leaves overflow mode when the net inflow turns negative", "[fmu][event]") {
  Tank tank(0.1);
  double h = 0.0;
  const double t_event = locate_crossing(tank, overflow::kStartLevel, 0.01, 1e-12, &h);
  REQUIRE(tank.f.enter_event_mode(tank.c) == fmi2OK);
  tank.event_iteration();
  REQUIRE(tank.f.get(tank.c, kOverflowing) == 1.0);
  REQUIRE(tank.f.enter_continuous_time_mode(tank.c) == fmi2OK);
  REQUIRE(tank.f.set(tank.c, kQ, 0.2) == fmi2OK);  // below c*sqrt(rim) = 0.283 cm/s
  CHECK(tank.indicator(t_event, overflow::kRim) < 0.0);
  CHECK(tank.f.get(tank.c, kDerH) == 0.2 - 0.1 * std::sqrt(overflow::kRim));
  REQUIRE(tank.f.enter_event_mode(tank.c) == fmi2OK);
  tank.event_iteration();
  CHECK(tank.f.get(tank.c, kOverflowing) == 0.0);
  REQUIRE(tank.f.enter_continuous_time_mode(tank.c) == fmi2OK);
  CHECK(tank.indicator(t_event, overflow::kRim) == 0.0);  // h - rim again
}
