// describe_law() of the P prior through its C table (plugin.h, ABI 1.2):
// the PI_LOOPS form with ki = 0, run by the test's own reading of the
// header text (support/description_reference.hpp), reproduces compute() to
// 1e-12 with and without clamping over inputs past both bounds; a NULL or
// too small struct is refused and left unwritten, and a plant without a
// usable sample time has no description.
#include "support/description_reference.hpp"

#include <aidrl/core/plugin_host.hpp>
#include <aidrl/plugin.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using aidrl::PluginHost;
using aidrl_test::LawReference;
using aidrl_test::SentinelStruct;

namespace {

/** Two inputs and outputs, four states, bounds [0, 10], Ts = 2 s. */
struct TwoLoopPlant {
  TwoLoopPlant() {
    info.struct_size = sizeof info;
    info.flags = AIDRL_PLANT_FLAG_SIMULATOR;
    info.n_state = 4;
    info.n_output = 2;
    info.n_input = 2;
    info.sample_time_s = 2.0;
    info.input_min = u_min;
    info.input_max = u_max;
  }
  double u_min[2] = {0.0, 0.0};
  double u_max[2] = {10.0, 10.0};
  aidrl_plant_info info{};
};

aidrl_prior_law describe(const aidrl::PriorInstance &prior) {
  aidrl_prior_law law{};
  law.struct_size = sizeof law;
  REQUIRE(prior.api().describe_law != nullptr);
  const aidrl_status s = prior.api().describe_law(prior.get(), &law);
  INFO(prior.last_error());
  REQUIRE(s == AIDRL_OK);
  return law;
}

void two_crossed_loops(PluginHost &host, bool clamp) {
  host.set("kp", "[2.0, 1.0]");
  host.set("u0", "[5.0, 4.0]");
  host.set("pairing", "[1, 0]");
  host.set("clamp", clamp ? 1.0 : 0.0);
}

}  // namespace

TEST_CASE("p_controller describe_law: a PI law with ki = 0, bounds only when clamping",
          "[p_controller][describe]") {
  const bool clamp = GENERATE(false, true);
  PluginHost host(AIDRL_P_CONTROLLER_PLUGIN);
  two_crossed_loops(host, clamp);
  TwoLoopPlant plant;
  const aidrl::PriorInstance prior = host.create_prior(plant.info);
  REQUIRE(prior.status() == AIDRL_OK);
  const aidrl_prior_law law = describe(prior);
  CHECK(law.struct_size == sizeof law);
  CHECK(law.form == AIDRL_LAW_PI_LOOPS);
  REQUIRE(law.n_loops == 2);
  CHECK(law.anti_windup == AIDRL_ANTI_WINDUP_NONE);
  CHECK(std::vector<double>(law.pairing, law.pairing + 2) == std::vector<double>{1.0, 0.0});
  CHECK(std::vector<double>(law.kp, law.kp + 2) == std::vector<double>{2.0, 1.0});
  CHECK(std::vector<double>(law.ki, law.ki + 2) == std::vector<double>{0.0, 0.0});
  CHECK(std::vector<double>(law.u0, law.u0 + 2) == std::vector<double>{5.0, 4.0});
  const double lo = clamp ? 0.0 : -HUGE_VAL, hi = clamp ? 10.0 : HUGE_VAL;
  CHECK(std::vector<double>(law.u_min, law.u_min + 2) == std::vector<double>{lo, lo});
  CHECK(std::vector<double>(law.u_max, law.u_max + 2) == std::vector<double>{hi, hi});
  CHECK(law.start_input == nullptr);
  CHECK(law.sample_time_s == 2.0);
  CHECK(law.clamp == (clamp ? 1 : 0));
  CHECK(law.reserved0 == 0);
}

TEST_CASE("p_controller describe_law: the law reproduces compute() past both bounds",
          "[p_controller][describe]") {
  const bool clamp = GENERATE(false, true);
  INFO("clamp = " << clamp);
  PluginHost host(AIDRL_P_CONTROLLER_PLUGIN);
  two_crossed_loops(host, clamp);
  TwoLoopPlant plant;
  const aidrl::PriorInstance prior = host.create_prior(plant.info);
  REQUIRE(prior.status() == AIDRL_OK);
  const aidrl_prior_law law = describe(prior);
  LawReference reference(law);
  const aidrl_prior_api &api = prior.api();
  double x[4] = {0, 0, 0, 0}, y[2] = {2.0, 2.0}, r[2], u[2], u_ref[2];
  const double levels[4] = {3.0, 25.0, -15.0, 6.0};
  double max_diff = 0.0, u_lowest = HUGE_VAL, u_highest = -HUGE_VAL;
  REQUIRE(api.reset(prior.get()) == AIDRL_OK);
  for (int t = 0; t < 200; ++t) {
    for (int j = 0; j < 2; ++j) r[j] = levels[(t / 25 + j) % 4];
    REQUIRE(api.compute(prior.get(), x, 4, y, 2, r, 2, u, 2) == AIDRL_OK);
    reference.step(y, r, u_ref);
    for (int k = 0; k < 2; ++k) {
      max_diff = std::max(max_diff, std::fabs(u[k] - u_ref[k]));
      u_lowest = std::min(u_lowest, u[k]);
      u_highest = std::max(u_highest, u[k]);
      const int j = static_cast<int>(law.pairing[k]);
      y[j] += 0.3 * (std::clamp(u[k], 0.0, 10.0) - y[j]);
    }
  }
  CHECK(u_lowest <= 0.0);
  CHECK(u_highest >= 10.0);
  CHECK((clamp ? (u_lowest == 0.0 && u_highest == 10.0) : (u_lowest < 0.0 && u_highest > 10.0)));
  CHECK(max_diff <= 1e-12);
}

TEST_CASE("p_controller describe_law: a NULL or too small struct is refused, nothing written",
          "[p_controller][describe]") {
  PluginHost host(AIDRL_P_CONTROLLER_PLUGIN);
  TwoLoopPlant plant;
  const aidrl::PriorInstance prior = host.create_prior(plant.info);
  REQUIRE(prior.status() == AIDRL_OK);
  const aidrl_prior_api &api = prior.api();

  CHECK(api.describe_law(prior.get(), nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(prior.last_error() == "law is NULL");

  SentinelStruct<aidrl_prior_law> small(AIDRL_PRIOR_LAW_SIZE_V1_2 - 8);
  CHECK(api.describe_law(prior.get(), small.get()) == AIDRL_E_INVALID_ARG);
  CHECK_THAT(prior.last_error(),
             Catch::Contains("aidrl_prior_law has struct_size") && Catch::Contains("bytes of ABI 1.2"));
  CHECK(small.get()->struct_size == AIDRL_PRIOR_LAW_SIZE_V1_2 - 8);
  CHECK(small.untouched(sizeof(uint32_t)));

  SentinelStruct<aidrl_prior_law> exact(AIDRL_PRIOR_LAW_SIZE_V1_2);
  REQUIRE(api.describe_law(prior.get(), exact.get()) == AIDRL_OK);
  CHECK(exact.get()->n_loops == 2);
  CHECK(exact.untouched(AIDRL_PRIOR_LAW_SIZE_V1_2));
}

TEST_CASE("p_controller describe_law: no description without a usable sample time",
          "[p_controller][describe]") {
  PluginHost host(AIDRL_P_CONTROLLER_PLUGIN);
  TwoLoopPlant plant;
  plant.info.sample_time_s = 0.0;
  const aidrl::PriorInstance prior = host.create_prior(plant.info);
  REQUIRE(prior.status() == AIDRL_OK);  // the P law itself runs without one
  SentinelStruct<aidrl_prior_law> law(sizeof(aidrl_prior_law));
  CHECK(prior.api().describe_law(prior.get(), law.get()) == AIDRL_E_UNSUPPORTED);
  CHECK(prior.last_error() ==
        "the plant's sample_time_s is 0; a law description needs a finite sample time > 0 (the P law runs "
        "without one, but an export cannot)");
  CHECK(law.untouched(sizeof(uint32_t)));
}
