// The quadruple-tank plugin through its C table, loaded by the one plugin
// host (aidrl::PluginHost, as the core loads it): schema, info (names,
// units, ranges, the start state), the setting and its overrides, the
// rejected calls and their messages, set_param, and determinism by seed.
#include "quadruple_tank_model.hpp"
#include "support/descriptor_checks.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/plugin_host.hpp>
#include <aidrl/plugin.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using aidrl::PluginHost;
using aidrl::quadruple_tank::kMinimumPhase;
using aidrl::quadruple_tank::kNonMinimumPhase;
using aidrl::quadruple_tank::OperatingPoint;
using aidrl::quadruple_tank::Parameters;
using aidrl::quadruple_tank::QuadrupleTankModel;

namespace {

/** A plant instance the host created, with the buffers its calls fill. */
class Plant {
 public:
  explicit Plant(PluginHost &host) : instance_(host.create_plant()) {}

  aidrl_status create_status() const { return instance_.status(); }
  const std::string &create_error() const { return instance_.error(); }
  aidrl_plant *get() const { return instance_.get(); }
  const aidrl_plant_api &api() const { return instance_.api(); }
  const aidrl_plant_info &info() const { return *api().info(get()); }
  std::string last_error() const { return instance_.last_error(); }

  aidrl_status reset(uint64_t seed, const double *x0) {
    return api().reset(get(), seed, x0, x0 ? 4 : 0, x, y);
  }
  aidrl_status step(double v1, double v2) {
    const double u[2] = {v1, v2};
    return api().step(get(), u, 2, x, y, u_applied);
  }
  aidrl_status set_param(const char *name, double value) { return api().set_param(get(), name, value); }

  double x[4] = {-1, -1, -1, -1}, y[2] = {-1, -1}, u_applied[2] = {-1, -1};

 private:
  aidrl::PlantInstance instance_;
};

Parameters parameters_of(const OperatingPoint &s) {
  Parameters p;
  p.k1 = s.k1;
  p.k2 = s.k2;
  p.gamma1 = s.gamma1;
  p.gamma2 = s.gamma2;
  return p;
}

/** h1..h4 after n steps at v from x0 (fresh reset, seed 1). */
std::vector<double> levels_after(Plant &plant, const double *x0, double v1, double v2, int n) {
  REQUIRE(plant.reset(1, x0) == AIDRL_OK);
  for (int i = 0; i < n; ++i) REQUIRE(plant.step(v1, v2) == AIDRL_OK);
  return {plant.x[0], plant.x[1], plant.x[2], plant.x[3]};
}

const double kStart[4] = {10.0, 11.0, 3.0, 2.0};

}  // namespace

TEST_CASE("quadruple_tank: descriptor and parameter schema", "[quadruple_tank][abi]") {
  PluginHost host(AIDRL_QUADRUPLE_TANK_PLUGIN);
  const aidrl_plugin_descriptor *d = &host.descriptor();
  aidrl_test::check_descriptor(d, AIDRL_KIND_PLANT, "quadruple_tank");
  CHECK(host.plant_api().set_param != nullptr);
  CHECK(host.plant_api().safe_stop == nullptr);  // a simulator has no device to stop

  // The paper's Table I as defaults; -1 for what the setting decides.
  const struct {
    const char *name;
    double default_value;
    const char *unit;
    bool varies;
  } expected[] = {
      {"k1", -1, "cm^3/(V*s)", true},
      {"k2", -1, "cm^3/(V*s)", true},
      {"gamma1", -1, "", true},
      {"gamma2", -1, "", true},
      {"cross_section1", 28, "cm^2", false},
      {"cross_section2", 32, "cm^2", false},
      {"cross_section3", 28, "cm^2", false},
      {"cross_section4", 32, "cm^2", false},
      {"a1", 0.071, "cm^2", true},
      {"a2", 0.057, "cm^2", true},
      {"a3", 0.071, "cm^2", true},
      {"a4", 0.057, "cm^2", true},
      {"g", 981, "cm/s^2", true},
      {"u_min", 0, "V", false},
      {"u_max", 10, "V", false},
      {"sample_time", 5, "s", false},
      {"substeps", 10, "", false},
      {"overflow_level", 20, "cm", false},
  };
  for (const auto &e : expected) {
    INFO("parameter " << e.name);
    const aidrl_param_info *p = aidrl_test::find_param(*d, e.name);
    REQUIRE(p != nullptr);
    CHECK(p->default_value == e.default_value);
    CHECK(std::string(p->unit) == e.unit);
    CHECK(((p->flags & AIDRL_PARAM_FLAG_VARIES) != 0) == e.varies);
  }
  const aidrl_param_info *setting = aidrl_test::find_param(*d, "setting");
  REQUIRE(setting != nullptr);
  CHECK(std::string(setting->default_text) == "minimum_phase");
  CHECK(std::string(setting->choices) == "minimum_phase|non_minimum_phase");
}

TEST_CASE("quadruple_tank: info names the four levels, two outputs and two pumps with their ranges",
          "[quadruple_tank][abi]") {
  PluginHost host(AIDRL_QUADRUPLE_TANK_PLUGIN);
  Plant plant(host);
  REQUIRE(plant.create_status() == AIDRL_OK);
  const aidrl_plant_info &info = plant.info();
  CHECK(info.struct_size == sizeof(aidrl_plant_info));
  CHECK(info.flags == AIDRL_PLANT_FLAG_SIMULATOR);
  CHECK(info.n_state == 4);
  CHECK(info.n_output == 2);
  CHECK(info.n_input == 2);
  CHECK(info.sample_time_s == 5.0);
  for (int i = 0; i < 4; ++i) {
    CHECK(std::string(info.state_names[i]) == "h" + std::to_string(i + 1));
    CHECK(std::string(info.state_units[i]) == "cm");
    CHECK(info.state_min[i] == 0.0);
    CHECK(info.state_max[i] == 20.0);
  }
  for (int i = 0; i < 2; ++i) {
    CHECK(std::string(info.output_names[i]) == "h" + std::to_string(i + 1));
    CHECK(std::string(info.output_units[i]) == "cm");
    CHECK(info.output_min[i] == 8.0);
    CHECK(info.output_max[i] == 16.0);
    CHECK(std::string(info.input_names[i]) == "v" + std::to_string(i + 1));
    CHECK(std::string(info.input_units[i]) == "V");
    CHECK(info.input_min[i] == 0.0);
    CHECK(info.input_max[i] == 10.0);
    CHECK(info.input_safe[i] == 0.0);
  }
}

TEST_CASE("quadruple_tank: the start state is the selected setting's rest at its voltages",
          "[quadruple_tank][abi]") {
  for (const OperatingPoint *s : {&kMinimumPhase, &kNonMinimumPhase}) {
    INFO("setting " << s->name);
    PluginHost host(AIDRL_QUADRUPLE_TANK_PLUGIN);
    host.set("setting", s->name);
    Plant plant(host);
    REQUIRE(plant.create_status() == AIDRL_OK);
    const double *start = plant.info().state_start;
    REQUIRE(start != nullptr);
    const auto rest = QuadrupleTankModel(parameters_of(*s)).steady_state(s->v0);
    for (int i = 0; i < 4; ++i) {
      CHECK(start[i] == rest[i]);
      CHECK(start[i] == Approx(s->h0[i]).epsilon(0).margin(0.2));
    }
    // At rest indeed: 100 steps at v0 leave it within a micrometre.
    const auto after = levels_after(plant, start, s->v0[0], s->v0[1], 100);
    for (int i = 0; i < 4; ++i) CHECK(after[i] == Approx(start[i]).epsilon(0).margin(1e-4));
  }
}

TEST_CASE("quadruple_tank: the setting selects k and gamma, each overridable", "[quadruple_tank][abi]") {
  const auto simulate = [](const std::vector<std::pair<std::string, std::string>> &set) {
    PluginHost host(AIDRL_QUADRUPLE_TANK_PLUGIN);
    for (const auto &kv : set) host.set(kv.first, kv.second);
    Plant plant(host);
    REQUIRE(plant.create_status() == AIDRL_OK);
    return levels_after(plant, kStart, 4.0, 2.0, 10);
  };
  const auto model_levels = [](const Parameters &p) {
    const QuadrupleTankModel model(p);
    aidrl::quadruple_tank::SeededRandom unused(0);
    aidrl::quadruple_tank::Levels h{kStart[0], kStart[1], kStart[2], kStart[3]};
    for (int i = 0; i < 10; ++i) h = model.step(h, {4.0, 2.0}, unused).levels;
    return std::vector<double>(h.begin(), h.end());
  };
  CHECK(simulate({}) == model_levels(parameters_of(kMinimumPhase)));
  CHECK(simulate({{"setting", "non_minimum_phase"}}) == model_levels(parameters_of(kNonMinimumPhase)));
  Parameters overridden = parameters_of(kNonMinimumPhase);
  overridden.gamma1 = 0.5;
  overridden.k2 = 3.0;
  CHECK(simulate({{"setting", "non_minimum_phase"}, {"gamma1", "0.5"}, {"k2", "3.0"}}) ==
        model_levels(overridden));
  CHECK(simulate({{"setting", "non_minimum_phase"}, {"gamma1", "-1"}}) ==
        model_levels(parameters_of(kNonMinimumPhase)));
}

TEST_CASE("quadruple_tank: rejected calls return a code and a message", "[quadruple_tank][abi]") {
  SECTION("a negative override other than -1") {
    PluginHost host(AIDRL_QUADRUPLE_TANK_PLUGIN);
    host.set("setting", "non_minimum_phase");
    host.set("gamma2", -0.5);
    Plant plant(host);
    CHECK(plant.create_status() == AIDRL_E_INVALID_ARG);
    CHECK(
        plant.create_error() ==
        "gamma2 = -0.5 is negative; give a fraction in [0, 1], or -1 for the non_minimum_phase setting's 0.34");
    PluginHost k_host(AIDRL_QUADRUPLE_TANK_PLUGIN);
    k_host.set("k1", -0.25);
    Plant k_plant(k_host);
    CHECK(k_plant.create_status() == AIDRL_E_INVALID_ARG);
    CHECK(k_plant.create_error() ==
          "k1 = -0.25 is negative; give a pump constant >= 0, or -1 for the minimum_phase setting's 3.33");
  }
  SECTION("an unknown setting is the host's schema check") {
    PluginHost host(AIDRL_QUADRUPLE_TANK_PLUGIN);
    CHECK_THROWS_AS(host.set("setting", "maximum_phase"), aidrl::ManifestError);
  }
  SECTION("relations between parameters") {
    PluginHost host(AIDRL_QUADRUPLE_TANK_PLUGIN);
    host.set("output_min_nominal", 12.0);
    host.set("output_max_nominal", 10.0);
    Plant plant(host);
    CHECK(plant.create_status() == AIDRL_E_INVALID_ARG);
    CHECK(plant.create_error() ==
          "the output range [output_min_nominal, output_max_nominal] = [12, 10] cm must "
          "be a non-empty part of the level range [0, 20] cm");
  }
  SECTION("step and reset arguments") {
    PluginHost host(AIDRL_QUADRUPLE_TANK_PLUGIN);
    Plant plant(host);
    REQUIRE(plant.create_status() == AIDRL_OK);
    CHECK(plant.step(1.0, 1.0) == AIDRL_E_BAD_STATE);
    REQUIRE(plant.reset(1, kStart) == AIDRL_OK);
    CHECK(plant.step(1.0, std::numeric_limits<double>::quiet_NaN()) == AIDRL_E_INVALID_ARG);
    CHECK(plant.last_error() == "u[1] = nan V is not finite; state unchanged");
    const double one[1] = {1.0};
    CHECK(plant.api().step(plant.get(), one, 1, plant.x, plant.y, plant.u_applied) == AIDRL_E_INVALID_ARG);
    CHECK(plant.last_error() == "u: length 1, expected 2");
    const double negative[4] = {1.0, 1.0, -2.0, 1.0};
    CHECK(plant.reset(1, negative) == AIDRL_E_INVALID_ARG);
    CHECK(plant.last_error() == "x0[2] = -2 cm is not a level (finite and >= 0)");
    // The rejected calls left the state at kStart.
    REQUIRE(plant.step(3.0, 3.0) == AIDRL_OK);
    Plant fresh(host);
    CHECK(levels_after(fresh, kStart, 3.0, 3.0, 1) ==
          std::vector<double>{plant.x[0], plant.x[1], plant.x[2], plant.x[3]});
  }
}

TEST_CASE("quadruple_tank: step saturates the pumps and outputs h1, h2", "[quadruple_tank][abi]") {
  PluginHost host(AIDRL_QUADRUPLE_TANK_PLUGIN);
  Plant plant(host);
  REQUIRE(plant.create_status() == AIDRL_OK);
  REQUIRE(plant.reset(1, kStart) == AIDRL_OK);
  CHECK(plant.y[0] == kStart[0]);
  CHECK(plant.y[1] == kStart[1]);
  REQUIRE(plant.step(-1.0, 12.0) == AIDRL_OK);
  CHECK(plant.u_applied[0] == 0.0);
  CHECK(plant.u_applied[1] == 10.0);
  CHECK(plant.y[0] == plant.x[0]);
  CHECK(plant.y[1] == plant.x[1]);
  CHECK(plant.x[2] > kStart[2]);  // pump 2 fills tank 3
  CHECK(plant.x[3] < kStart[3]);  // pump 1 off: tank 4 drains
}

TEST_CASE("quadruple_tank: set_param changes k, gamma, a and g from the next reset",
          "[quadruple_tank][abi]") {
  PluginHost host(AIDRL_QUADRUPLE_TANK_PLUGIN);
  Plant plant(host);
  REQUIRE(plant.create_status() == AIDRL_OK);
  const auto nominal = levels_after(plant, kStart, 4.0, 2.0, 10);
  REQUIRE(plant.set_param("gamma1", 1.0) == AIDRL_OK);  // all of pump 1 to tank 1
  REQUIRE(plant.set_param("a4", 0.0) == AIDRL_OK);      // tank 4 cannot drain
  const auto changed = levels_after(plant, kStart, 4.0, 2.0, 10);
  CHECK(changed[3] == kStart[3]);  // no inflow, no outflow
  CHECK(changed[0] > nominal[0]);
  REQUIRE(plant.set_param("gamma1", -1.0) == AIDRL_OK);  // back to the setting's 0.70
  REQUIRE(plant.set_param("a4", 0.057) == AIDRL_OK);
  CHECK(levels_after(plant, kStart, 4.0, 2.0, 10) == nominal);

  CHECK(plant.set_param("gamma2", 1.5) == AIDRL_E_INVALID_ARG);
  CHECK(plant.last_error() == "gamma2 must be in [0, 1], got 1.5");
  CHECK(plant.set_param("k1", -3.0) == AIDRL_E_INVALID_ARG);
  CHECK(plant.last_error() ==
        "k1 = -3 is negative; give a pump constant >= 0, or -1 for the minimum_phase setting's 3.33");
  CHECK(plant.set_param("cross_section1", 30.0) == AIDRL_E_INVALID_ARG);
  CHECK(
      plant.last_error() ==
      "'cross_section1' is fixed at create; only k1, k2, gamma1, gamma2, a1..a4 and g vary between episodes");
  CHECK(plant.set_param("no_such", 1.0) == AIDRL_E_INVALID_ARG);
  CHECK(plant.last_error() ==
        "unknown parameter 'no_such'; only k1, k2, gamma1, gamma2, a1..a4 and g vary between episodes");
}

TEST_CASE("quadruple_tank: with noise, a reset seed fixes the whole episode", "[quadruple_tank][abi]") {
  PluginHost host(AIDRL_QUADRUPLE_TANK_PLUGIN);
  host.set("process_noise_std", 0.05);
  host.set("measurement_noise_std", 0.1);
  Plant plant(host);
  REQUIRE(plant.create_status() == AIDRL_OK);
  const auto episode = [&](uint64_t seed) {
    std::vector<double> out;
    REQUIRE(plant.reset(seed, nullptr) == AIDRL_OK);
    for (int k = 0; k < 30; ++k) {
      REQUIRE(plant.step(3.0, 3.0) == AIDRL_OK);
      out.insert(out.end(), plant.x, plant.x + 4);
      out.insert(out.end(), plant.y, plant.y + 2);
    }
    return out;
  };
  const auto first = episode(11);
  CHECK(episode(11) == first);
  CHECK(episode(12) != first);
  REQUIRE(plant.reset(11, nullptr) == AIDRL_OK);
  for (const double h : plant.x) {  // drawn in the nominal level range
    CHECK(h >= 0.0);
    CHECK(h < 20.0);
  }
  CHECK(plant.y[0] != plant.x[0]);  // measured with noise
}
