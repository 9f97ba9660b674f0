// The double-tank plugin through its C table, loaded with dlopen the way the
// core loads it: descriptor and schema, create/reset/step, error codes and
// messages, set_param, and a closed loop with the P prior plugin against the
// reference trajectory.
#include "descriptor_checks.hpp"
#include "plugin_test_host.hpp"
#include "reference_data.hpp"

#include <aidrl/plugin.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

using aidrl_test::PluginLibrary;
using aidrl_test::TestHost;

namespace {

const aidrl_plant_api &plant_api(const aidrl_plugin_descriptor &d) {
  return *static_cast<const aidrl_plant_api *>(d.api);
}

/** A plant instance created through the C table; destroyed with it. */
class Plant {
 public:
  Plant(const aidrl_plugin_descriptor &d, const TestHost &host) : api_(plant_api(d)) {
    char err[256] = "";
    status_ = api_.create(host.services(), &plant_, err, sizeof err);
    error_ = err;
  }
  ~Plant() { api_.destroy(plant_); }
  Plant(const Plant &) = delete;
  Plant &operator=(const Plant &) = delete;

  aidrl_status create_status() const { return status_; }
  const std::string &create_error() const { return error_; }
  aidrl_plant *get() const { return plant_; }
  const aidrl_plant_api &api() const { return api_; }
  const aidrl_plant_info &info() const { return *api_.info(plant_); }
  std::string last_error() const { return api_.last_error(plant_); }

  aidrl_status reset(uint64_t seed, const double *x0, uint32_t nx) {
    return api_.reset(plant_, seed, x0, nx, x, y);
  }
  aidrl_status step(double u_in) {
    const double u[1] = {u_in};
    return api_.step(plant_, u, 1, x, y, u_applied);
  }

  double x[2] = {-1, -1}, y[1] = {-1}, u_applied[1] = {-1};

 private:
  const aidrl_plant_api &api_;
  aidrl_plant *plant_ = nullptr;
  aidrl_status status_ = AIDRL_E_INTERNAL;
  std::string error_;
};

}  // namespace

TEST_CASE("double_tank: descriptor and parameter schema", "[double_tank][abi]") {
  PluginLibrary lib(AIDRL_DOUBLE_TANK_PLUGIN);
  const aidrl_plugin_descriptor *d = lib.descriptor();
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
  PluginLibrary lib(AIDRL_DOUBLE_TANK_PLUGIN);
  TestHost host(*lib.descriptor());
  Plant plant(*lib.descriptor(), host);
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
  PluginLibrary lib(AIDRL_DOUBLE_TANK_PLUGIN);
  const aidrl_plugin_descriptor &d = *lib.descriptor();

  SECTION("u_min >= u_max at create") {
    TestHost host(d);
    host.set("u_min", 5.0);
    host.set("u_max", 1.0);
    Plant plant(d, host);
    CHECK(plant.create_status() == AIDRL_E_INVALID_ARG);
    CHECK(plant.get() == nullptr);
    CHECK_THAT(plant.create_error(), Catch::Contains("u_min") && Catch::Contains("u_max"));
  }
  SECTION("a value outside the schema range at create") {
    TestHost host(d);
    host.set("substeps", 0.0);
    Plant plant(d, host);
    CHECK(plant.create_status() == AIDRL_E_INVALID_ARG);
    CHECK_THAT(plant.create_error(), Catch::Contains("'substeps'") && Catch::Contains("outside"));
  }
  SECTION("a non-integral INT at create") {
    TestHost host(d);
    host.set("substeps", 2.5);
    Plant plant(d, host);
    CHECK(plant.create_status() == AIDRL_E_INVALID_ARG);
    CHECK_THAT(plant.create_error(), Catch::Contains("integer"));
  }
  SECTION("a parameter the host cannot supply at create") {
    TestHost host(d);
    host.erase("k");
    Plant plant(d, host);
    CHECK(plant.create_status() == AIDRL_E_INVALID_ARG);
    CHECK_THAT(plant.create_error(), Catch::Contains("'k'"));
  }
  SECTION("a short error buffer is truncated and NUL-terminated") {
    TestHost host(d);
    host.set("u_min", 5.0);
    aidrl_plant *out = reinterpret_cast<aidrl_plant *>(&host);  // must be overwritten
    char err[8];
    CHECK(plant_api(d).create(host.services(), &out, err, sizeof err) == AIDRL_E_INVALID_ARG);
    CHECK(out == nullptr);
    CHECK(std::string(err).size() == 7);
  }
  SECTION("step and reset arguments") {
    TestHost host(d);
    Plant plant(d, host);
    REQUIRE(plant.create_status() == AIDRL_OK);
    const double x0[2] = {4.0, 3.0};
    REQUIRE(plant.reset(1, x0, 2) == AIDRL_OK);

    CHECK(plant.step(std::numeric_limits<double>::quiet_NaN()) == AIDRL_E_INVALID_ARG);
    CHECK_THAT(plant.last_error(), Catch::Contains("not finite"));
    CHECK(plant.step(std::numeric_limits<double>::infinity()) == AIDRL_E_INVALID_ARG);
    const double two[2] = {1.0, 1.0};
    CHECK(plant.api().step(plant.get(), two, 2, plant.x, plant.y, plant.u_applied) ==
          AIDRL_E_INVALID_ARG);
    CHECK_THAT(plant.last_error(), Catch::Contains("length 2, expected 1"));
    const double three[3] = {1.0, 1.0, 1.0};
    CHECK(plant.reset(1, three, 3) == AIDRL_E_INVALID_ARG);
    const double negative[2] = {-1.0, 1.0};
    CHECK(plant.reset(1, negative, 2) == AIDRL_E_INVALID_ARG);
    CHECK_THAT(plant.last_error(), Catch::Contains("x0[0]"));

    // The rejected calls left the state at x0: the next step equals the
    // first step of a fresh instance from x0.
    REQUIRE(plant.step(3.0) == AIDRL_OK);
    CHECK(plant.last_error().empty());
    Plant fresh(d, host);
    REQUIRE(fresh.reset(1, x0, 2) == AIDRL_OK);
    REQUIRE(fresh.step(3.0) == AIDRL_OK);
    CHECK(plant.x[0] == fresh.x[0]);
    CHECK(plant.x[1] == fresh.x[1]);
  }
}

TEST_CASE("double_tank: set_param changes c1, c2, g, k from the next reset",
          "[double_tank][abi]") {
  PluginLibrary lib(AIDRL_DOUBLE_TANK_PLUGIN);
  TestHost host(*lib.descriptor());
  Plant plant(*lib.descriptor(), host);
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
  CHECK_THAT(plant.last_error(), Catch::Contains("c2"));
  CHECK(plant.api().set_param(plant.get(), "g", std::nan("")) == AIDRL_E_INVALID_ARG);
  CHECK(plant.api().set_param(plant.get(), "u_max", 5.0) == AIDRL_E_INVALID_ARG);
  CHECK_THAT(plant.last_error(), Catch::Contains("fixed at create"));
  CHECK(plant.api().set_param(plant.get(), "no_such", 1.0) == AIDRL_E_INVALID_ARG);
  CHECK_THAT(plant.last_error(), Catch::Contains("unknown parameter 'no_such'"));
}

TEST_CASE("double_tank + p_controller plugins reproduce the reference P-prior episode",
          "[double_tank][p_controller][abi]") {
  PluginLibrary plant_lib(AIDRL_DOUBLE_TANK_PLUGIN);
  PluginLibrary prior_lib(AIDRL_P_CONTROLLER_PLUGIN);
  TestHost plant_host(*plant_lib.descriptor());
  TestHost prior_host(*prior_lib.descriptor());
  Plant plant(*plant_lib.descriptor(), plant_host);
  REQUIRE(plant.create_status() == AIDRL_OK);
  const auto &prior_api = *static_cast<const aidrl_prior_api *>(prior_lib.descriptor()->api);
  aidrl_prior *prior = nullptr;
  char err[256];
  REQUIRE(prior_api.create(prior_host.services(), &plant.info(), &prior, err, sizeof err) ==
          AIDRL_OK);
  const std::unique_ptr<aidrl_prior, void (*)(aidrl_prior *)> prior_owner(prior,
                                                                          prior_api.destroy);

  const auto cases = aidrl_test::read_reference_trajectories(AIDRL_REFERENCE_TRAJECTORIES_CSV);
  const auto &rows = cases.at("p_prior");
  const double x0[2] = {rows[0].x1, rows[0].x2};
  const double r[1] = {rows[0].setpoint};
  REQUIRE(plant.reset(0, x0, 2) == AIDRL_OK);
  REQUIRE(prior_api.reset(prior) == AIDRL_OK);
  for (std::size_t t = 1; t < rows.size(); ++t) {
    double u[1];
    REQUIRE(prior_api.compute(prior, plant.x, 2, plant.y, 1, r, 1, u, 1) == AIDRL_OK);
    REQUIRE(plant.step(u[0]) == AIDRL_OK);
    INFO("t = " << t);
    REQUIRE(plant.x[0] == Approx(rows[t].x1).epsilon(0).margin(1e-9));
    REQUIRE(plant.x[1] == Approx(rows[t].x2).epsilon(0).margin(1e-9));
    REQUIRE(plant.u_applied[0] == Approx(rows[t].u_applied).epsilon(0).margin(1e-9));
  }
}
