// The double-tank plugin through its C table, loaded by the one plugin host
// (aidrl::PluginHost, as the core loads it): descriptor and schema,
// create/reset/step, error codes and messages, set_param, and a closed loop
// with the P prior plugin against the reference trajectory.
#include "reference_data.hpp"
#include "support/descriptor_checks.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/plugin_host.hpp>
#include <aidrl/plugin.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

using aidrl::PluginHost;

namespace {

const aidrl_plant_api &plant_api(const aidrl_plugin_descriptor &d) {
  return *static_cast<const aidrl_plant_api *>(d.api);
}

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
  const aidrl_host *host() const { return instance_.host(); }

  aidrl_status reset(uint64_t seed, const double *x0, uint32_t nx) {
    return api().reset(get(), seed, x0, nx, x, y);
  }
  aidrl_status step(double u_in) {
    const double u[1] = {u_in};
    return api().step(get(), u, 1, x, y, u_applied);
  }

  double x[2] = {-1, -1}, y[1] = {-1}, u_applied[1] = {-1};

 private:
  aidrl::PlantInstance instance_;
};

}  // namespace

TEST_CASE("double_tank: descriptor and parameter schema", "[double_tank][abi]") {
  PluginHost host(AIDRL_DOUBLE_TANK_PLUGIN);
  const aidrl_plugin_descriptor *d = &host.descriptor();
  aidrl_test::check_descriptor(d, AIDRL_KIND_PLANT, "double_tank");

  const aidrl_plant_api &api = plant_api(*d);
  CHECK(api.struct_size == sizeof(aidrl_plant_api));
  CHECK(api.create != nullptr);
  CHECK(api.destroy != nullptr);
  CHECK(api.last_error != nullptr);
  CHECK(api.info != nullptr);
  CHECK(api.reset != nullptr);
  CHECK(api.step != nullptr);
  CHECK(api.safe_stop == nullptr);  // a simulator has no device to stop
  CHECK(api.set_param != nullptr);

  // Defaults reproduce docs/canonical-task.md; units are those of the brief.
  const struct {
    const char *name;
    double default_value;
    const char *unit;
    bool varies;
  } expected[] = {
      {"c1", 0.0019, "", true},
      {"c2", 0.0019, "", true},
      {"g", 981.0, "cm/s^2", true},
      {"k", 0.12, "cm/(V*s)", true},
      {"u_min", 0.0, "V", false},
      {"u_max", 10.0, "V", false},
      {"sample_time", 2.0, "s", false},
      {"substeps", 10.0, "", false},
      {"process_noise_std", 0.0, "cm", false},
      {"overflow_level", 0.0, "cm", false},
      {"overflow_to_lower", 0.5, "", false},
      {"level_max_nominal", 10.0, "cm", false},
      {"safe_input", 0.0, "V", false},
  };
  CHECK(d->n_params == sizeof expected / sizeof expected[0]);
  for (const auto &e : expected) {
    INFO("parameter " << e.name);
    const aidrl_param_info *p = aidrl_test::find_param(*d, e.name);
    REQUIRE(p != nullptr);
    CHECK(p->default_value == e.default_value);
    CHECK(std::string(p->unit) == e.unit);
    CHECK(((p->flags & AIDRL_PARAM_FLAG_VARIES) != 0) == e.varies);
    CHECK(p->type == (std::string(e.name) == "substeps" ? AIDRL_PARAM_INT : AIDRL_PARAM_REAL));
  }
}

TEST_CASE("double_tank: create, info, reset and step through the C table", "[double_tank][abi]") {
  PluginHost host(AIDRL_DOUBLE_TANK_PLUGIN);
  Plant plant(host);
  REQUIRE(plant.create_status() == AIDRL_OK);
  REQUIRE(plant.get() != nullptr);
  CHECK(plant.create_error().empty());

  const aidrl_plant_info &info = plant.info();
  CHECK(info.struct_size == sizeof(aidrl_plant_info));
  CHECK(info.flags == AIDRL_PLANT_FLAG_SIMULATOR);
  CHECK(info.n_state == 2);
  CHECK(info.n_output == 1);
  CHECK(info.n_input == 1);
  CHECK(info.sample_time_s == 2.0);
  CHECK(info.input_min[0] == 0.0);
  CHECK(info.input_max[0] == 10.0);
  CHECK(info.input_safe[0] == 0.0);
  CHECK(info.state_min[0] == 0.0);
  CHECK(info.state_min[1] == 0.0);
  CHECK(info.state_max[0] == 10.0);
  CHECK(info.state_max[1] == 10.0);
  CHECK(info.output_min[0] == 0.0);
  CHECK(info.output_max[0] == 10.0);
  CHECK(std::string(info.state_names[0]) == "x1");
  CHECK(std::string(info.state_names[1]) == "x2");
  CHECK(std::string(info.state_units[1]) == "cm");
  CHECK(std::string(info.output_names[0]) == "x2");
  CHECK(std::string(info.output_units[0]) == "cm");
  CHECK(std::string(info.input_names[0]) == "u");
  CHECK(std::string(info.input_units[0]) == "V");

  SECTION("reset to a given state, then step with saturation") {
    const double x0[2] = {8.276772, 0.767284};
    REQUIRE(plant.reset(1, x0, 2) == AIDRL_OK);
    CHECK(plant.x[0] == x0[0]);
    CHECK(plant.x[1] == x0[1]);
    CHECK(plant.y[0] == x0[1]);
    // The first row of the reference P-prior case: u = 11.06 V saturates.
    REQUIRE(plant.step(2.0 * (3.797369 - 0.767284) + 5.0) == AIDRL_OK);
    CHECK(plant.u_applied[0] == 10.0);
    CHECK(plant.x[0] == Approx(10.165748468325).epsilon(0).margin(1e-9));
    CHECK(plant.x[1] == Approx(1.115394393441).epsilon(0).margin(1e-9));
    CHECK(plant.y[0] == plant.x[1]);
    REQUIRE(plant.step(-3.0) == AIDRL_OK);
    CHECK(plant.u_applied[0] == 0.0);
    CHECK(plant.last_error().empty());
  }
  SECTION("reset without a state draws it in the nominal range from the seed") {
    double first[2], again[2], other[2];
    REQUIRE(plant.reset(123, nullptr, 0) == AIDRL_OK);
    first[0] = plant.x[0], first[1] = plant.x[1];
    CHECK(plant.y[0] == plant.x[1]);
    REQUIRE(plant.reset(123, nullptr, 0) == AIDRL_OK);
    again[0] = plant.x[0], again[1] = plant.x[1];
    REQUIRE(plant.reset(124, nullptr, 0) == AIDRL_OK);
    other[0] = plant.x[0], other[1] = plant.x[1];
    CHECK(first[0] == again[0]);
    CHECK(first[1] == again[1]);
    CHECK(first[0] != other[0]);
    CHECK(first[1] != other[1]);
    for (const double v : {first[0], first[1], other[0], other[1]}) {
      CHECK(v >= 0.0);
      CHECK(v < 10.0);
    }
  }
}

TEST_CASE("double_tank: rejected calls return a code and a message", "[double_tank][abi]") {
  SECTION("u_min >= u_max at create") {
    PluginHost host(AIDRL_DOUBLE_TANK_PLUGIN);
    host.set("u_min", 5.0);
    host.set("u_max", 1.0);
    Plant plant(host);
    CHECK(plant.create_status() == AIDRL_E_INVALID_ARG);
    CHECK(plant.get() == nullptr);
    // No "double_tank:" prefix: the host says where a message came from.
    CHECK(plant.create_error() == "u_min (5 V) must be below u_max (1 V)");
  }
  SECTION("a value outside the schema range is refused by the host's schema check") {
    // The schema range is the host's to check, as for a manifest: the value
    // never reaches create(). (The model's own refusal of substeps = 0 is
    // reachable only without a host; the model's tests cover it.)
    PluginHost host(AIDRL_DOUBLE_TANK_PLUGIN);
    CHECK_THROWS_AS(host.set("substeps", 0.0), aidrl::ManifestError);
    CHECK_THROWS_WITH(host.set("substeps", 0.0),
                      Catch::Contains("substeps") && Catch::Contains("value 0 is out of range [1, 1e+06]"));
  }
  SECTION("a non-integral INT is refused by the host's schema check") {
    PluginHost host(AIDRL_DOUBLE_TANK_PLUGIN);
    CHECK_THROWS_AS(host.set("substeps", "2.5"), aidrl::ManifestError);
    CHECK_THROWS_WITH(host.set("substeps", "2.5"), Catch::Contains("substeps") && Catch::Contains("integer"));
  }
  SECTION("a parameter the host cannot supply at create") {
    PluginHost host(AIDRL_DOUBLE_TANK_PLUGIN);
    host.erase("k");  // the host answers AIDRL_E_DISCARD for a name without a value
    Plant plant(host);
    CHECK(plant.create_status() == AIDRL_E_DISCARD);  // passed on
    CHECK_THAT(plant.create_error(), Catch::Contains("'k'"));
  }
  SECTION("a short error buffer is truncated and NUL-terminated") {
    PluginHost host(AIDRL_DOUBLE_TANK_PLUGIN);
    host.set("u_min", 5.0);
    const Plant refused(host);  // lends its host services to a create() with a short buffer
    REQUIRE(refused.create_status() == AIDRL_E_INVALID_ARG);
    aidrl_plant *out = reinterpret_cast<aidrl_plant *>(&host);  // must be overwritten
    char err[8];
    CHECK(host.plant_api().create(refused.host(), &out, err, sizeof err) == AIDRL_E_INVALID_ARG);
    CHECK(out == nullptr);
    CHECK(std::string(err).size() == 7);
  }
  SECTION("a step before the first reset") {
    PluginHost host(AIDRL_DOUBLE_TANK_PLUGIN);
    Plant plant(host);
    REQUIRE(plant.create_status() == AIDRL_OK);
    CHECK(plant.step(1.0) == AIDRL_E_BAD_STATE);
    CHECK_THAT(plant.last_error(), Catch::Contains("before the first reset"));
  }
  SECTION("step and reset arguments") {
    PluginHost host(AIDRL_DOUBLE_TANK_PLUGIN);
    Plant plant(host);
    REQUIRE(plant.create_status() == AIDRL_OK);
    const double x0[2] = {4.0, 3.0};
    REQUIRE(plant.reset(1, x0, 2) == AIDRL_OK);

    CHECK(plant.step(std::numeric_limits<double>::quiet_NaN()) == AIDRL_E_INVALID_ARG);
    CHECK(plant.last_error() == "u = nan V is not finite; state unchanged");
    CHECK(plant.step(std::numeric_limits<double>::infinity()) == AIDRL_E_INVALID_ARG);
    const double two[2] = {1.0, 1.0};
    CHECK(plant.api().step(plant.get(), two, 2, plant.x, plant.y, plant.u_applied) == AIDRL_E_INVALID_ARG);
    CHECK(plant.last_error() == "u: length 2, expected 1");
    const double three[3] = {1.0, 1.0, 1.0};
    CHECK(plant.reset(1, three, 3) == AIDRL_E_INVALID_ARG);
    CHECK(plant.last_error() == "x0: length 3, expected 2");
    const double negative[2] = {-1.0, 1.0};
    CHECK(plant.reset(1, negative, 2) == AIDRL_E_INVALID_ARG);
    CHECK(plant.last_error() == "x0[0] = -1 cm is not a level (finite and >= 0)");

    // The rejected calls left the state at x0: the next step equals the
    // first step of a fresh instance from x0.
    REQUIRE(plant.step(3.0) == AIDRL_OK);
    CHECK(plant.last_error().empty());
    Plant fresh(host);
    REQUIRE(fresh.reset(1, x0, 2) == AIDRL_OK);
    REQUIRE(fresh.step(3.0) == AIDRL_OK);
    CHECK(plant.x[0] == fresh.x[0]);
    CHECK(plant.x[1] == fresh.x[1]);
  }
}

TEST_CASE("double_tank: set_param changes c1, c2, g, k from the next reset", "[double_tank][abi]") {
  PluginHost host(AIDRL_DOUBLE_TANK_PLUGIN);
  Plant plant(host);
  REQUIRE(plant.create_status() == AIDRL_OK);
  const double x0[2] = {5.0, 5.0};
  REQUIRE(plant.reset(1, x0, 2) == AIDRL_OK);

  REQUIRE(plant.api().set_param(plant.get(), "c1", 0.0) == AIDRL_OK);
  REQUIRE(plant.step(0.0) == AIDRL_OK);
  CHECK(plant.x[0] < 5.0);  // not yet: the episode keeps its model
  REQUIRE(plant.reset(1, x0, 2) == AIDRL_OK);
  REQUIRE(plant.step(0.0) == AIDRL_OK);
  CHECK(plant.x[0] == 5.0);  // closed upper outlet, pump off: x1 holds

  REQUIRE(plant.api().set_param(plant.get(), "k", 0.5) == AIDRL_OK);
  REQUIRE(plant.reset(1, x0, 2) == AIDRL_OK);
  REQUIRE(plant.step(2.0) == AIDRL_OK);
  CHECK(plant.x[0] == Approx(5.0 + 0.5 * 2.0 * 2.0).epsilon(0).margin(1e-12));

  CHECK(plant.api().set_param(plant.get(), "c2", -1.0) == AIDRL_E_INVALID_ARG);
  CHECK(plant.last_error() == "c2 must be in [0, 1], got -1");
  CHECK(plant.api().set_param(plant.get(), "g", std::nan("")) == AIDRL_E_INVALID_ARG);
  CHECK(plant.api().set_param(plant.get(), "u_max", 5.0) == AIDRL_E_INVALID_ARG);
  CHECK(plant.last_error() == "'u_max' is fixed at create; only c1, c2, g and k vary between episodes");
  CHECK(plant.api().set_param(plant.get(), "no_such", 1.0) == AIDRL_E_INVALID_ARG);
  CHECK(plant.last_error() == "unknown parameter 'no_such'; only c1, c2, g and k vary between episodes");
}

TEST_CASE("double_tank + p_controller plugins reproduce the reference P-prior episode",
          "[double_tank][p_controller][abi]") {
  PluginHost plant_host(AIDRL_DOUBLE_TANK_PLUGIN);
  PluginHost prior_host(AIDRL_P_CONTROLLER_PLUGIN);
  Plant plant(plant_host);
  REQUIRE(plant.create_status() == AIDRL_OK);
  const aidrl::PriorInstance prior = prior_host.create_prior(plant.info());
  REQUIRE(prior.ok());

  const auto cases = aidrl_test::read_reference_trajectories(AIDRL_REFERENCE_TRAJECTORIES_CSV);
  const auto &rows = cases.at("p_prior");
  const double x0[2] = {rows[0].x1, rows[0].x2};
  const double r[1] = {rows[0].setpoint};
  REQUIRE(plant.reset(0, x0, 2) == AIDRL_OK);
  REQUIRE(prior.api().reset(prior.get()) == AIDRL_OK);
  for (std::size_t t = 1; t < rows.size(); ++t) {
    double u[1];
    REQUIRE(prior.api().compute(prior.get(), plant.x, 2, plant.y, 1, r, 1, u, 1) == AIDRL_OK);
    REQUIRE(plant.step(u[0]) == AIDRL_OK);
    INFO("t = " << t);
    REQUIRE(plant.x[0] == Approx(rows[t].x1).epsilon(0).margin(1e-9));
    REQUIRE(plant.x[1] == Approx(rows[t].x2).epsilon(0).margin(1e-9));
    REQUIRE(plant.u_applied[0] == Approx(rows[t].u_applied).epsilon(0).margin(1e-9));
  }
}
