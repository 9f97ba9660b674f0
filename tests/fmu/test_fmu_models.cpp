/**
 * @file test_fmu_models.cpp
 * The double-tank test FMUs against aidrl::double_tank::DoubleTankModel,
 * driven through their FMI functions by hand (no plugin): CS2 and CS3 step
 * as integrate_sample does, ME2's derivatives integrated with the same RK4
 * give the same levels; and the FMI 2.0/3.0 state machines refuse what the
 * standard forbids, with a message saying what.
 */
#include "fmi_driver.hpp"
#include "test_fmus.hpp"

#include <double_tank_model.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using aidrl::double_tank::DoubleTankModel;
using aidrl::double_tank::Levels;
using namespace aidrl::test_fmus;

namespace {

// Value references of double_tank_{cs2,me2}.xml; the CS3 ones are one higher (0 is time).
constexpr fmi2ValueReference kU = 0, kX1 = 1, kX2 = 2, kY = 3, kC1 = 4, kDerX1 = 8;
constexpr double kStep = 2.0;
constexpr Levels kStart{3.5, 6.25};

/** 30 samples at 0 V (the upper tank drains: the clamp at 0 acts), then a sine over [0, 10] V. */
double draining_input(int i) { return i < 30 ? 0.0 : std::clamp(5.0 + 6.0 * std::sin(0.37 * i), 0.0, 10.0); }
/** A sine in [2, 8] V: neither tank empties, so ME (no clamp) and the clamped CS agree. */
double inner_input(int i) { return 5.0 + 3.0 * std::sin(0.21 * i); }

/** A co-simulation instance of FMU `name`, initialised at levels x, freed at the end. */
struct Cs2 {
  Binary binary;
  Fmi2Api f{binary};
  Environment env;
  fmi2CallbackFunctions cb = env.fmi2_callbacks();
  fmi2Component c = nullptr;
  explicit Cs2(const std::string &name) : binary(staged_binary(name, "linux64")) {
    c = f.instantiate("tank", fmi2CoSimulation, guid_of(name).c_str(), "", &cb, fmi2False, fmi2False);
    if (c == nullptr) throw std::runtime_error("fmi2Instantiate failed: " + env.text());
  }
  void initialise(const Levels &x) const {
    REQUIRE(f.setup_experiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK);
    REQUIRE(f.set(c, kX1, x.x1) == fmi2OK);
    REQUIRE(f.set(c, kX2, x.x2) == fmi2OK);
    REQUIRE(f.enter_initialization_mode(c) == fmi2OK);
    REQUIRE(f.exit_initialization_mode(c) == fmi2OK);
  }
  ~Cs2() { f.free_instance(c); }
};

}  // namespace

TEST_CASE("double_tank_cs2 steps exactly as DoubleTankModel over 100 samples", "[fmu]") {
  Cs2 fmu(kDoubleTankCs2);
  fmu.initialise(kStart);
  const DoubleTankModel model;
  Levels x = kStart;
  double min_x1 = x.x1;
  for (int i = 0; i < 100; ++i) {
    const double u = draining_input(i);
    REQUIRE(fmu.f.set(fmu.c, kU, u) == fmi2OK);
    REQUIRE(fmu.f.do_step(fmu.c, kStep * i, kStep, fmi2True) == fmi2OK);
    x = model.integrate_sample(x, u);
    min_x1 = std::min(min_x1, x.x1);
    INFO("sample " << i);
    REQUIRE(std::abs(fmu.f.get(fmu.c, kX1) - x.x1) <= 1e-12);
    REQUIRE(std::abs(fmu.f.get(fmu.c, kX2) - x.x2) <= 1e-12);
    REQUIRE(fmu.f.get(fmu.c, kY) == fmu.f.get(fmu.c, kX2));
  }
  CHECK(min_x1 == 0.0);                     // the drain reached the clamp
  CHECK(std::abs(x.x2 - kStart.x2) > 0.1);  // and the levels moved
  CHECK(fmu.env.log.empty());
}

TEST_CASE("double_tank_cs2 reset returns to the start values and steps the same again", "[fmu]") {
  Cs2 fmu(kDoubleTankCs2);
  fmu.initialise(kStart);
  REQUIRE(fmu.f.set(fmu.c, kU, 7.0) == fmi2OK);
  REQUIRE(fmu.f.do_step(fmu.c, 0.0, kStep, fmi2True) == fmi2OK);
  const double first = fmu.f.get(fmu.c, kX1);
  REQUIRE(fmu.f.reset(fmu.c) == fmi2OK);
  CHECK(fmu.f.get(fmu.c, kX1) == 0.0);  // the XML's start value
  CHECK(fmu.f.get(fmu.c, kC1) == 0.0019);
  fmu.initialise(kStart);
  REQUIRE(fmu.f.set(fmu.c, kU, 7.0) == fmi2OK);
  REQUIRE(fmu.f.do_step(fmu.c, 0.0, kStep, fmi2True) == fmi2OK);
  CHECK(fmu.f.get(fmu.c, kX1) == first);
}

TEST_CASE("double_tank_cs3 steps exactly as DoubleTankModel over 100 samples", "[fmu]") {
  Binary binary(staged_binary(kDoubleTankCs3, "x86_64-linux"));
  auto instantiate = binary.get<fmi3InstantiateCoSimulationTYPE>("fmi3InstantiateCoSimulation");
  auto set = binary.get<fmi3SetFloat64TYPE>("fmi3SetFloat64");
  auto get = binary.get<fmi3GetFloat64TYPE>("fmi3GetFloat64");
  auto do_step = binary.get<fmi3DoStepTYPE>("fmi3DoStep");
  auto free_instance = binary.get<fmi3FreeInstanceTYPE>("fmi3FreeInstance");
  CHECK(std::string(binary.get<fmi3GetVersionTYPE>("fmi3GetVersion")()) == "3.0");
  Environment env;
  fmi3Instance c = instantiate("tank", guid_of(kDoubleTankCs3).c_str(), "", false, false, false, false,
                               nullptr, 0, &env, fmi3_log, nullptr);
  REQUIRE(c != nullptr);
  const fmi3ValueReference levels_vr[] = {2, 3}, u_vr = 1, y_vr = 4;
  const double start[] = {kStart.x1, kStart.x2};
  REQUIRE(set(c, levels_vr, 2, start, 2) == fmi3OK);
  REQUIRE(binary.get<fmi3EnterInitializationModeTYPE>("fmi3EnterInitializationMode")(c, false, 0, 0, false,
                                                                                     0) == fmi3OK);
  REQUIRE(binary.get<fmi3ExitInitializationModeTYPE>("fmi3ExitInitializationMode")(c) == fmi3OK);
  const DoubleTankModel model;
  Levels x = kStart;
  for (int i = 0; i < 100; ++i) {
    const double u = draining_input(i);
    bool event = true, stop = true, early = true;
    double last = 0.0, got[2], y = 0.0;
    REQUIRE(set(c, &u_vr, 1, &u, 1) == fmi3OK);
    REQUIRE(do_step(c, kStep * i, kStep, true, &event, &stop, &early, &last) == fmi3OK);
    CHECK((!event && !stop && !early && last == kStep * (i + 1)));
    x = model.integrate_sample(x, u);
    REQUIRE(get(c, levels_vr, 2, got, 2) == fmi3OK);
    REQUIRE(get(c, &y_vr, 1, &y, 1) == fmi3OK);
    INFO("sample " << i);
    REQUIRE(std::abs(got[0] - x.x1) <= 1e-12);
    REQUIRE(std::abs(got[1] - x.x2) <= 1e-12);
    REQUIRE(y == got[1]);
  }
  REQUIRE(binary.get<fmi3ResetTYPE>("fmi3Reset")(c) == fmi3OK);
  free_instance(c);
  CHECK(env.log.empty());
}

namespace {

/** A model-exchange instance of double_tank_me2 in continuous-time mode at levels x. */
struct Me2 {
  Binary binary{staged_binary(kDoubleTankMe2, "linux64")};
  Fmi2Api f{binary};
  Environment env;
  fmi2CallbackFunctions cb = env.fmi2_callbacks();
  fmi2Component c = nullptr;
  explicit Me2(const Levels &x) {
    c = f.instantiate("tank", fmi2ModelExchange, guid_of(kDoubleTankMe2).c_str(), "", &cb, fmi2False,
                      fmi2False);
    if (c == nullptr) throw std::runtime_error("fmi2Instantiate failed: " + env.text());
    REQUIRE(f.set(c, kX1, x.x1) == fmi2OK);
    REQUIRE(f.set(c, kX2, x.x2) == fmi2OK);
    REQUIRE(f.enter_initialization_mode(c) == fmi2OK);
    REQUIRE(f.exit_initialization_mode(c) == fmi2OK);
    fmi2EventInfo info{};
    REQUIRE(f.new_discrete_states(c, &info) == fmi2OK);
    CHECK((!info.newDiscreteStatesNeeded && !info.nextEventTimeDefined &&
           !info.valuesOfContinuousStatesChanged));
    REQUIRE(f.enter_continuous_time_mode(c) == fmi2OK);
  }
  ~Me2() { f.free_instance(c); }

  /** dx/dt at time t and levels x, through SetTime, SetContinuousStates and GetDerivatives. */
  Levels derivative(double t, const Levels &x) const {
    const double states[2] = {x.x1, x.x2};
    double d[2];
    REQUIRE(f.set_time(c, t) == fmi2OK);
    REQUIRE(f.set_continuous_states(c, states, 2) == fmi2OK);
    REQUIRE(f.get_derivatives(c, d, 2) == fmi2OK);
    return {d[0], d[1]};
  }
};

}  // namespace

TEST_CASE("double_tank_me2's derivatives, integrated as DoubleTankModel does, give its levels", "[fmu]") {
  Me2 fmu(kStart);
  const DoubleTankModel model;
  Levels x = kStart;
  Levels y = kStart;  // the ME trajectory, integrated here
  const double h = kStep / 10.0;
  for (int i = 0; i < 100; ++i) {
    const double u = inner_input(i);
    REQUIRE(fmu.f.set(fmu.c, kU, u) == fmi2OK);
    for (int s = 0; s < 10; ++s) {
      const double t = kStep * i + h * s;
      const Levels k1 = fmu.derivative(t, y);
      const Levels k2 = fmu.derivative(t + 0.5 * h, {y.x1 + 0.5 * h * k1.x1, y.x2 + 0.5 * h * k1.x2});
      const Levels k3 = fmu.derivative(t + 0.5 * h, {y.x1 + 0.5 * h * k2.x1, y.x2 + 0.5 * h * k2.x2});
      const Levels k4 = fmu.derivative(t + h, {y.x1 + h * k3.x1, y.x2 + h * k3.x2});
      y.x1 += h / 6.0 * (k1.x1 + 2.0 * k2.x1 + 2.0 * k3.x1 + k4.x1);
      y.x2 += h / 6.0 * (k1.x2 + 2.0 * k2.x2 + 2.0 * k3.x2 + k4.x2);
      fmi2Boolean enter_event = fmi2True, stop = fmi2True;
      fmu.derivative(t + h, y);
      REQUIRE(fmu.f.completed_integrator_step(fmu.c, fmi2True, &enter_event, &stop) == fmi2OK);
      REQUIRE((!enter_event && !stop));
    }
    x = model.integrate_sample(x, u);
    INFO("sample " << i);
    REQUIRE(std::abs(y.x1 - x.x1) <= 1e-12);
    REQUIRE(std::abs(y.x2 - x.x2) <= 1e-12);
  }
  double states[2], nominals[2], z = 0.0;
  REQUIRE(fmu.f.get_continuous_states(fmu.c, states, 2) == fmi2OK);
  CHECK((states[0] == y.x1 && states[1] == y.x2 && fmu.f.get(fmu.c, kY) == y.x2));
  REQUIRE(fmu.f.get_nominals(fmu.c, nominals, 2) == fmi2OK);
  CHECK((nominals[0] == 5.0 && nominals[1] == 5.0));
  CHECK(fmu.f.get_event_indicators(fmu.c, &z, 0) == fmi2OK);
  const Levels d = model.derivative(y, inner_input(99));
  CHECK((fmu.f.get(fmu.c, kDerX1) == d.x1 && fmu.f.get(fmu.c, kDerX1 + 1) == d.x2));
}

TEST_CASE("an FMI 2.0 test model refuses calls out of order, unknown and unsettable variables", "[fmu]") {
  Cs2 fmu(kDoubleTankCs2);
  const auto last = [&fmu] { return fmu.env.log.empty() ? std::string() : fmu.env.log.back().message; };
  CHECK(std::string(fmu.f.get_version()) == "2.0");
  CHECK(std::string(fmu.f.get_types_platform()) == "default");
  CHECK(fmu.f.do_step(fmu.c, 0.0, kStep, fmi2True) == fmi2Error);
  CHECK(last() == "fmi2DoStep is not allowed in instantiated (FMI 2.0 state machine)");
  CHECK(fmu.env.log.back().category == "logStatusError");
  CHECK(fmu.f.set(fmu.c, kU, 1.0) == fmi2Error);  // an instance in error takes only Reset and FreeInstance
  REQUIRE(fmu.f.reset(fmu.c) == fmi2OK);
  CHECK(fmu.f.set(fmu.c, 99, 1.0) == fmi2Error);
  CHECK(last() == "fmi2SetReal: unknown value reference 99 (this FMU's Reals are 0 to 9)");
  REQUIRE(fmu.f.reset(fmu.c) == fmi2OK);
  CHECK(fmu.f.set(fmu.c, kY, 1.0) == fmi2Error);
  CHECK(last() == "fmi2SetReal: 'y' (vr 3) cannot be set in instantiated");
  REQUIRE(fmu.f.reset(fmu.c) == fmi2OK);
  fmu.initialise(kStart);
  CHECK(fmu.f.set(fmu.c, kX1, 1.0) == fmi2Error);
  CHECK(last() == "fmi2SetReal: 'x1' (vr 1) cannot be set in step mode");
  REQUIRE(fmu.f.reset(fmu.c) == fmi2OK);
  fmu.initialise(kStart);
  CHECK(fmu.f.do_step(fmu.c, 4.0, kStep, fmi2True) == fmi2Error);
  CHECK(last().rfind("fmi2DoStep: communication point 4 is not the FMU's time 0", 0) == 0);
  REQUIRE(fmu.f.reset(fmu.c) == fmi2OK);
  REQUIRE(fmu.f.set(fmu.c, kC1, 2.0) == fmi2OK);
  REQUIRE(fmu.f.enter_initialization_mode(fmu.c) == fmi2OK);
  CHECK(fmu.f.exit_initialization_mode(fmu.c) == fmi2Error);
  CHECK(last() == "fmi2ExitInitializationMode: parameter c1 must lie in [0, 1]");
}

TEST_CASE("an FMI 2.0 test model checks the GUID and the interface at instantiation", "[fmu]") {
  Binary binary(staged_binary(kDoubleTankCs2, "linux64"));
  Fmi2Api f(binary);
  Environment env;
  fmi2CallbackFunctions cb = env.fmi2_callbacks();
  CHECK(f.instantiate("tank", fmi2CoSimulation, "{wrong}", "", &cb, fmi2False, fmi2False) == nullptr);
  REQUIRE(env.log.size() == 1);
  CHECK(env.log[0].status == fmi2Error);
  CHECK(env.log[0].message.find("the GUID does not match this binary's {aidrl-test-fmu-double_tank_cs2}") !=
        std::string::npos);
  CHECK(f.instantiate("tank", fmi2ModelExchange, guid_of(kDoubleTankCs2).c_str(), "", &cb, fmi2False,
                      fmi2False) == nullptr);
  CHECK(env.log.back().message == "fmi2Instantiate: this FMU offers no model exchange");
}

TEST_CASE("the FMI 3.0 test model checks its token, event mode and value counts", "[fmu]") {
  Binary binary(staged_binary(kDoubleTankCs3, "x86_64-linux"));
  auto instantiate = binary.get<fmi3InstantiateCoSimulationTYPE>("fmi3InstantiateCoSimulation");
  auto set = binary.get<fmi3SetFloat64TYPE>("fmi3SetFloat64");
  Environment env;
  CHECK(instantiate("t", "{wrong}", "", false, false, false, false, nullptr, 0, &env, fmi3_log, nullptr) ==
        nullptr);
  CHECK(env.log.back().message.find("instantiation token does not match") != std::string::npos);
  const std::string token = guid_of(kDoubleTankCs3);
  CHECK(instantiate("t", token.c_str(), "", false, false, true, false, nullptr, 0, &env, fmi3_log, nullptr) ==
        nullptr);
  CHECK(env.log.back().message ==
        "fmi3InstantiateCoSimulation: this FMU has no event mode (hasEventMode is false)");
  fmi3Instance c =
      instantiate("t", token.c_str(), "", false, false, false, false, nullptr, 0, &env, fmi3_log, nullptr);
  REQUIRE(c != nullptr);
  const fmi3ValueReference y = 4, unknown = 42;
  const double one[2] = {1.0, 1.0};
  CHECK(set(c, &y, 1, one, 1) == fmi3Error);
  CHECK(env.log.back().message == "fmi3SetFloat64: 'y' (vr 4) cannot be set to 1 in instantiated");
  REQUIRE(binary.get<fmi3ResetTYPE>("fmi3Reset")(c) == fmi3OK);
  CHECK(set(c, &unknown, 1, one, 1) == fmi3Error);
  CHECK(env.log.back().message == "fmi3SetFloat64: unknown value reference 42 (this FMU's are 0 to 8)");
  REQUIRE(binary.get<fmi3ResetTYPE>("fmi3Reset")(c) == fmi3OK);
  CHECK(set(c, &y, 1, one, 2) == fmi3Error);
  CHECK(env.log.back().message ==
        "fmi3SetFloat64: 2 values for 1 value references (all variables are scalars)");
  binary.get<fmi3FreeInstanceTYPE>("fmi3FreeInstance")(c);
}
