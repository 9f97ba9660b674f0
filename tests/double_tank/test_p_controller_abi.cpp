// The P prior plugin through its C table: descriptor, the law
// u_k = kp_k*(r_j - y_j) + u0_k per loop (j = pairing[k]), clamping,
// get_param and rejected calls.
#include "support/descriptor_checks.hpp"

#include <aidrl/core/plugin_host.hpp>
#include <aidrl/plugin.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using aidrl::PluginHost;

namespace {

const aidrl_prior_api &prior_api(const aidrl_plugin_descriptor &d) {
  return *static_cast<const aidrl_prior_api *>(d.api);
}

/** A plant info for m channels and n states with input bounds [0, 10] V,
 *  standing in for the one a plant plugin would give. */
struct FakePlantInfo {
  FakePlantInfo(uint32_t n_state, uint32_t n_output, uint32_t n_input) {
    info.struct_size = sizeof(aidrl_plant_info);
    info.flags = AIDRL_PLANT_FLAG_SIMULATOR;
    info.n_state = n_state;
    info.n_output = n_output;
    info.n_input = n_input;
    info.sample_time_s = 2.0;
    info.input_min = u_min;
    info.input_max = u_max;
  }
  double u_min[3] = {0.0, 0.0, 0.0};
  double u_max[3] = {10.0, 10.0, 10.0};
  aidrl_plant_info info{};
};

/** A prior instance the host created for a plant. */
class Prior {
 public:
  Prior(PluginHost &host, const aidrl_plant_info &plant) : instance_(host.create_prior(plant)) {}

  aidrl_status create_status() const { return instance_.status(); }
  const std::string &create_error() const { return instance_.error(); }
  aidrl_prior *get() const { return instance_.get(); }
  const aidrl_prior_api &api() const { return instance_.api(); }
  std::string last_error() const { return instance_.last_error(); }

  /** u for one channel of a 2-state plant. */
  double compute(double y, double r) {
    const double x[2] = {0.0, y};
    double u = std::nan("");
    last_status_ = api().compute(get(), x, 2, &y, 1, &r, 1, &u, 1);
    return u;
  }
  aidrl_status last_status() const { return last_status_; }

 private:
  aidrl::PriorInstance instance_;
  aidrl_status last_status_ = AIDRL_E_INTERNAL;
};

}  // namespace

TEST_CASE("p_controller: descriptor and parameter schema", "[p_controller][abi]") {
  PluginHost host(AIDRL_P_CONTROLLER_PLUGIN);
  const aidrl_plugin_descriptor *d = &host.descriptor();
  aidrl_test::check_descriptor(d, AIDRL_KIND_PRIOR, "p_controller");
  const aidrl_prior_api &api = prior_api(*d);
  CHECK(api.struct_size == sizeof(aidrl_prior_api));
  CHECK(api.create != nullptr);
  CHECK(api.destroy != nullptr);
  CHECK(api.last_error != nullptr);
  CHECK(api.reset != nullptr);
  CHECK(api.compute != nullptr);
  CHECK(api.tune == nullptr);
  CHECK(api.get_param != nullptr);

  CHECK(d->n_params == 4);
  const aidrl_param_info *kp = aidrl_test::find_param(*d, "kp");
  const aidrl_param_info *u0 = aidrl_test::find_param(*d, "u0");
  const aidrl_param_info *pairing = aidrl_test::find_param(*d, "pairing");
  const aidrl_param_info *clamp = aidrl_test::find_param(*d, "clamp");
  REQUIRE(kp != nullptr);
  REQUIRE(u0 != nullptr);
  REQUIRE(pairing != nullptr);
  REQUIRE(clamp != nullptr);
  // One value per loop; the defaults of docs/canonical-task.md for every loop.
  CHECK(kp->type == AIDRL_PARAM_REAL_LIST);
  CHECK(std::string(kp->default_text) == "2");
  CHECK(std::string(kp->unit) == "input unit per output unit");  // the plant's units, not the double tank's
  CHECK(u0->type == AIDRL_PARAM_REAL_LIST);
  CHECK(std::string(u0->default_text) == "5");
  CHECK(std::string(u0->unit) == "input unit");
  CHECK(pairing->type == AIDRL_PARAM_INT_LIST);
  CHECK(std::string(pairing->default_text).empty());  // the identity
  CHECK(clamp->type == AIDRL_PARAM_BOOL);
  CHECK(clamp->default_value == 0.0);
}

TEST_CASE("p_controller: u = kp*(r - y) + u0", "[p_controller][abi]") {
  const FakePlantInfo plant(2, 1, 1);

  SECTION("defaults kp = 2 V/cm, u0 = 5 V, no clamping") {
    PluginHost host(AIDRL_P_CONTROLLER_PLUGIN);
    Prior prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    REQUIRE(prior.api().reset(prior.get()) == AIDRL_OK);
    const struct {
      double y, r;
    } cases[] = {{0.767284, 3.797369}, {5.0, 5.0}, {9.0, 1.0}, {0.0, 10.0}, {4.25, 3.5}};
    for (const auto &c : cases) {
      INFO("y = " << c.y << ", r = " << c.r);
      CHECK(prior.compute(c.y, c.r) == 2.0 * (c.r - c.y) + 5.0);
      CHECK(prior.last_status() == AIDRL_OK);
    }
    // More level error gives more pump voltage: the sign docs/canonical-task.md settles.
    CHECK(prior.compute(1.0, 3.0) > prior.compute(1.0, 2.0));
    // Unclamped: the plant saturates, so a residual can still act.
    CHECK(prior.compute(0.0, 10.0) == 25.0);
    CHECK(prior.compute(10.0, 0.0) == -15.0);
    double value = 0.0;
    REQUIRE(prior.api().get_param(prior.get(), "kp", &value) == AIDRL_OK);
    CHECK(value == 2.0);
    REQUIRE(prior.api().get_param(prior.get(), "u0", &value) == AIDRL_OK);
    CHECK(value == 5.0);
    CHECK(prior.api().get_param(prior.get(), "clamp", &value) == AIDRL_E_INVALID_ARG);
    CHECK_THAT(prior.last_error(), Catch::Contains("clamp"));
  }
  SECTION("other gains from the manifest") {
    PluginHost host(AIDRL_P_CONTROLLER_PLUGIN);
    host.set("kp", 0.5);
    host.set("u0", 2.22);
    Prior prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    CHECK(prior.compute(4.0, 6.0) == 0.5 * (6.0 - 4.0) + 2.22);
    double value = 0.0;
    REQUIRE(prior.api().get_param(prior.get(), "kp", &value) == AIDRL_OK);
    CHECK(value == 0.5);
  }
  SECTION("clamp = true limits u to the plant's input bounds") {
    PluginHost host(AIDRL_P_CONTROLLER_PLUGIN);
    host.set("clamp", 1.0);
    Prior prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    CHECK(prior.compute(0.0, 10.0) == 10.0);
    CHECK(prior.compute(10.0, 0.0) == 0.0);
    CHECK(prior.compute(2.0, 3.0) == 7.0);
  }
  SECTION("several channels act independently") {
    PluginHost host(AIDRL_P_CONTROLLER_PLUGIN);
    const FakePlantInfo three(4, 3, 3);
    Prior prior(host, three.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    const double x[4] = {0, 0, 0, 0}, y[3] = {1.0, 2.0, 3.0}, r[3] = {3.0, 2.0, 1.0};
    double u[3];
    REQUIRE(prior.api().compute(prior.get(), x, 4, y, 3, r, 3, u, 3) == AIDRL_OK);
    CHECK(u[0] == 9.0);
    CHECK(u[1] == 5.0);
    CHECK(u[2] == 1.0);
  }
}

TEST_CASE("p_controller: rejected calls return a code and a message", "[p_controller][abi]") {
  PluginHost host(AIDRL_P_CONTROLLER_PLUGIN);

  SECTION("a plant with n_output != n_input") {
    const FakePlantInfo mismatched(2, 1, 2);
    Prior prior(host, mismatched.info);
    CHECK(prior.create_status() == AIDRL_E_INVALID_ARG);
    CHECK(prior.get() == nullptr);
    CHECK(prior.create_error() ==
          "needs a plant with as many outputs as inputs (one P loop per input), "
          "got n_output = 1 and n_input = 2");
  }
  SECTION("a non-finite gain") {
    host.set("kp", std::numeric_limits<double>::infinity());
    const FakePlantInfo plant(2, 1, 1);
    Prior prior(host, plant.info);
    CHECK(prior.create_status() == AIDRL_E_INVALID_ARG);
    CHECK(prior.create_error() == "parameter 'kp' must be finite, got inf");
  }
  SECTION("a non-finite gain of one loop") {
    host.set("u0", "[5.0, -inf]");
    const FakePlantInfo plant(4, 2, 2);
    Prior prior(host, plant.info);
    CHECK(prior.create_status() == AIDRL_E_INVALID_ARG);
    CHECK(prior.create_error() == "parameter 'u0[1]' must be finite, got -inf");
  }
  SECTION("compute with bad values or lengths") {
    const FakePlantInfo plant(2, 1, 1);
    Prior prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    prior.compute(std::nan(""), 3.0);
    CHECK(prior.last_status() == AIDRL_E_INVALID_ARG);
    CHECK(prior.last_error() == "channel 0: y = nan, r = 3 must be finite");
    prior.compute(1.0, std::numeric_limits<double>::infinity());
    CHECK(prior.last_status() == AIDRL_E_INVALID_ARG);
    const double x[2] = {0, 0}, y[2] = {1, 1}, r[2] = {2, 2};
    double u[2];
    CHECK(prior.api().compute(prior.get(), x, 2, y, 2, r, 2, u, 2) == AIDRL_E_INVALID_ARG);
    CHECK(prior.last_error() == "y: length 2, expected 1");
    CHECK(prior.api().compute(prior.get(), x, 1, y, 1, r, 1, u, 1) == AIDRL_E_INVALID_ARG);
    CHECK(prior.last_error() == "x: length 1, expected 2");
    // A good call afterwards clears the message.
    CHECK(prior.compute(1.0, 2.0) == 7.0);
    CHECK(prior.last_error().empty());
  }
}

namespace {

/** u of a 2-output, 2-input plant from y and r. */
std::vector<double> compute2(Prior &prior, const std::vector<double> &y, const std::vector<double> &r) {
  const double x[4] = {0, 0, 0, 0};
  std::vector<double> u(2, std::nan(""));
  const aidrl_status s = prior.api().compute(prior.get(), x, 4, y.data(), 2, r.data(), 2, u.data(), 2);
  CHECK(s == AIDRL_OK);
  return u;
}

double param(const Prior &prior, const char *name) {
  double v = std::nan("");
  CHECK(prior.api().get_param(prior.get(), name, &v) == AIDRL_OK);
  return v;
}

}  // namespace

TEST_CASE("p_controller: each loop has its own kp and u0", "[p_controller][abi][loops]") {
  const FakePlantInfo plant(4, 2, 2);
  PluginHost host(AIDRL_P_CONTROLLER_PLUGIN);
  const std::vector<double> y = {1.0, 4.0}, r = {3.0, 1.0};  // e = [2, -3]

  SECTION("one value per loop") {
    host.set("kp", "[0.5, 3.0]");
    host.set("u0", "[1.0, 7.0]");
    Prior prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    const std::vector<double> u = compute2(prior, y, r);
    CHECK(u[0] == 0.5 * 2.0 + 1.0);    // 2
    CHECK(u[1] == 3.0 * -3.0 + 7.0);   // -2
    CHECK(param(prior, "kp") == 0.5);  // loop 0, as a single-loop caller reads it
    CHECK(param(prior, "kp[0]") == 0.5);
    CHECK(param(prior, "kp[1]") == 3.0);
    CHECK(param(prior, "u0[1]") == 7.0);
  }
  SECTION("a single value is every loop's (kp = 1.5 as a manifest writes it)") {
    host.set("kp", 1.5);
    Prior prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    const std::vector<double> u = compute2(prior, y, r);
    CHECK(u[0] == 1.5 * 2.0 + 5.0);
    CHECK(u[1] == 1.5 * -3.0 + 5.0);
    CHECK(param(prior, "kp[1]") == 1.5);
    CHECK(param(prior, "u0[1]") == 5.0);
  }
  SECTION("pairing = [1, 0]: output 1's error drives input 0 and output 0's input 1") {
    host.set("kp", "[0.5, 3.0]");
    host.set("u0", "[1.0, 7.0]");
    host.set("pairing", "[1, 0]");
    Prior prior(host, plant.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    const std::vector<double> u = compute2(prior, y, r);
    CHECK(u[0] == 0.5 * -3.0 + 1.0);  // loop 0's gains on e[1]
    CHECK(u[1] == 3.0 * 2.0 + 7.0);   // loop 1's gains on e[0]
  }
  SECTION("clamping uses each input's own bounds") {
    FakePlantInfo bounded(4, 2, 2);
    bounded.u_max[1] = 4.0;
    host.set("clamp", 1.0);
    Prior prior(host, bounded.info);
    REQUIRE(prior.create_status() == AIDRL_OK);
    const std::vector<double> u = compute2(prior, {0.0, 0.0}, {1.0, 1.0});  // 2*1 + 5 = 7 each
    CHECK(u[0] == 7.0);
    CHECK(u[1] == 4.0);
  }
}

TEST_CASE("p_controller: per-loop values of the wrong length and bad pairings are refused",
          "[p_controller][abi][loops]") {
  const FakePlantInfo plant(4, 2, 2);
  PluginHost host(AIDRL_P_CONTROLLER_PLUGIN);
  const auto refused = [&]() {
    Prior prior(host, plant.info);
    CHECK(prior.create_status() == AIDRL_E_INVALID_ARG);
    CHECK(prior.get() == nullptr);
    return prior.create_error();
  };
  SECTION("three gains for two inputs") {
    host.set("kp", "[1.0, 2.0, 3.0]");
    CHECK(refused() ==
          "kp has 3 values, but the plant has n_input = 2: give one value per loop (input), or a "
          "single value for all loops");
  }
  SECTION("an empty list") {
    host.set("u0", "[]");
    CHECK(refused() == "u0 is empty: give one value per loop (input), or a single value for all loops");
  }
  SECTION("a pairing of the wrong length") {
    host.set("pairing", "[0]");
    CHECK(refused() ==
          "pairing has 1 entries, but the plant has n_input = 2: give one output index per input, or [] "
          "for output k driving input k");
  }
  SECTION("an output that does not exist") {
    host.set("pairing", "[0, 2]");
    CHECK(refused() == "pairing[1] = 2 is not an output index: the plant has n_output = 2 (indices 0 to 1)");
  }
  SECTION("one output driving two inputs") {
    host.set("pairing", "[1, 1]");
    CHECK(refused() ==
          "pairing = [1, 1] drives 2 inputs from output 1 and none from output 0: each output must drive "
          "exactly one input (a permutation of 0 to 1)");
  }
  SECTION("a negative index is refused by the host's range check") {
    CHECK_THROWS_WITH(host.set("pairing", "[0, -1]"),
                      Catch::Contains("[prior] pairing: value -1 is out of range"));
  }
}

TEST_CASE("p_controller: get_param names loop k as kp[k] and refuses other loops and forms",
          "[p_controller][abi][loops]") {
  const FakePlantInfo plant(4, 2, 2);
  PluginHost host(AIDRL_P_CONTROLLER_PLUGIN);
  Prior prior(host, plant.info);
  REQUIRE(prior.create_status() == AIDRL_OK);
  double v = 0.0;
  CHECK(prior.api().get_param(prior.get(), "kp[2]", &v) == AIDRL_E_INVALID_ARG);
  CHECK(prior.last_error() == "no loop 2 in 'kp[2]': the prior has 2 loops (kp[0] to kp[1])");
  for (const char *bad : {"kp[", "kp[]", "kp[-1]", "kp[1]x", "[1]", "pairing"}) {
    INFO(bad);
    CHECK(prior.api().get_param(prior.get(), bad, &v) == AIDRL_E_INVALID_ARG);
    CHECK(prior.last_error() ==
          std::string("no real parameter '") + bad + "' (kp, u0; kp[k], u0[k] for loop k)");
  }
}
