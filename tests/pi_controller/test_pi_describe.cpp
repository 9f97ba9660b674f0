// describe_law() of the PI prior through its C table (plugin.h, ABI 1.2):
// the description, run by the test's own reading of the header text
// (support/description_reference.hpp), reproduces compute() to 1e-12 over
// a closed loop whose inputs reach both bounds, for every anti-windup
// scheme, with and without clamping and start_input, across a reset, and
// after tune(); a NULL or too small struct is refused and left unwritten.
#include "episodes.hpp"
#include "prior_instance.hpp"
#include "support/description_reference.hpp"
#include "tank_tuning_plant.hpp"

#include <aidrl/plugin.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using aidrl::PluginHost;
using aidrl_test::LawReference;
using aidrl_test::SentinelStruct;
using pi_test::FakePlantInfo;
using pi_test::PriorInstance;

namespace {

/** The law of prior through the table; REQUIREs success. */
aidrl_prior_law describe(const PriorInstance &prior) {
  aidrl_prior_law law{};
  law.struct_size = sizeof law;
  REQUIRE(prior.api().describe_law != nullptr);
  const aidrl_status s = prior.api().describe_law(prior.get(), &law);
  INFO(prior.last_error());
  REQUIRE(s == AIDRL_OK);
  return law;
}

/** What a side-by-side run found. */
struct Comparison {
  double max_diff = 0.0;                          ///< max |u_compute - u_reference|
  bool reached_min = false, reached_max = false;  ///< an input at or past a bound
  int steps = 0;
};

/** Loop k's input drives its own output, pairing[k], through a first-order
 *  lag on the saturated input; the set points step beyond both bounds
 *  ([0, 10]), so the integrators wind up both ways. */
void run_episode(PriorInstance &prior, LawReference &reference, const aidrl_prior_law &law, int steps,
                 Comparison &c) {
  const uint32_t n = law.n_loops;
  std::vector<double> x(2 * n, 0.0), y(n, 2.0), r(n), u(n), u_ref(n);
  const double levels[4] = {3.0, 25.0, -15.0, 6.0};
  for (int t = 0; t < steps; ++t) {
    for (uint32_t j = 0; j < n; ++j) r[j] = levels[(t / 25 + j) % 4];
    REQUIRE(prior.api().compute(prior.get(), x.data(), 2 * n, y.data(), n, r.data(), n, u.data(), n) ==
            AIDRL_OK);
    reference.step(y.data(), r.data(), u_ref.data());
    for (uint32_t k = 0; k < n; ++k) {
      c.max_diff = std::max(c.max_diff, std::fabs(u[k] - u_ref[k]));
      c.reached_min = c.reached_min || u[k] <= law.u_min[k];
      c.reached_max = c.reached_max || u[k] >= law.u_max[k];
      const std::size_t j = static_cast<std::size_t>(law.pairing[k]);
      y[j] += 0.3 * (std::clamp(u[k], 0.0, 10.0) - y[j]);
    }
    ++c.steps;
  }
}

/** compute() against the description from reset on, twice (a reset between). */
Comparison compare(PriorInstance &prior) {
  const aidrl_prior_law law = describe(prior);
  LawReference reference(law);
  Comparison c;
  REQUIRE(prior.reset() == AIDRL_OK);
  run_episode(prior, reference, law, 200, c);
  REQUIRE(prior.reset() == AIDRL_OK);
  reference.reset();
  run_episode(prior, reference, law, 120, c);
  return c;
}

/** Two loops with their own gains, output 1 driving input 0 and output 0 input 1. */
void two_crossed_loops(PluginHost &host, const char *scheme) {
  host.set("kp", "[1.0, 0.5]");
  host.set("ki", "[0.1, 0.05]");
  host.set("u0", "[2.0, 3.0]");
  host.set("pairing", "[1, 0]");
  host.set("anti_windup", scheme);
  host.set("tracking_gain", 0.25);
}

}  // namespace

TEST_CASE("pi_controller describe_law: the description says what the settings say",
          "[pi_controller][describe]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  two_crossed_loops(host, "back_calculation");
  host.set("clamp", 1.0);
  host.set("start_input", "[4.0, 6.0]");
  FakePlantInfo plant(4, 2);
  PriorInstance prior(host, plant.info);
  REQUIRE(prior.create_status() == AIDRL_OK);
  const aidrl_prior_law law = describe(prior);
  CHECK(law.struct_size == sizeof law);
  CHECK(law.form == AIDRL_LAW_PI_LOOPS);
  REQUIRE(law.n_loops == 2);
  CHECK(law.anti_windup == AIDRL_ANTI_WINDUP_BACK_CALCULATION);
  CHECK(std::vector<double>(law.pairing, law.pairing + 2) == std::vector<double>{1.0, 0.0});
  CHECK(std::vector<double>(law.kp, law.kp + 2) == std::vector<double>{1.0, 0.5});
  CHECK(std::vector<double>(law.ki, law.ki + 2) == std::vector<double>{0.1, 0.05});
  CHECK(std::vector<double>(law.u0, law.u0 + 2) == std::vector<double>{2.0, 3.0});
  CHECK(std::vector<double>(law.u_min, law.u_min + 2) == std::vector<double>{0.0, 0.0});
  CHECK(std::vector<double>(law.u_max, law.u_max + 2) == std::vector<double>{10.0, 10.0});
  REQUIRE(law.start_input != nullptr);
  CHECK(std::vector<double>(law.start_input, law.start_input + 2) == std::vector<double>{4.0, 6.0});
  CHECK(law.tracking_gain == 0.25);
  CHECK(law.sample_time_s == 2.0);
  CHECK(law.clamp == 1);
  CHECK(law.reserved0 == 0);
}

TEST_CASE("pi_controller describe_law: the law reproduces compute() for every scheme",
          "[pi_controller][describe]") {
  const char *scheme = GENERATE("none", "conditional", "back_calculation");
  const bool clamp = GENERATE(false, true);
  const bool start = GENERATE(false, true);
  INFO("anti_windup = " << scheme << ", clamp = " << clamp << ", start_input = " << start);
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  two_crossed_loops(host, scheme);
  host.set("clamp", clamp ? 1.0 : 0.0);
  if (start) host.set("start_input", "[4.0, 6.0]");
  FakePlantInfo plant(4, 2);
  PriorInstance prior(host, plant.info);
  REQUIRE(prior.create_status() == AIDRL_OK);
  const Comparison c = compare(prior);
  CHECK(c.steps == 320);
  CHECK(c.reached_min);
  CHECK(c.reached_max);
  CHECK(c.max_diff <= 1e-12);
}

TEST_CASE("pi_controller describe_law: a loop without integral action, with a start input",
          "[pi_controller][describe]") {
  // ki = 0 keeps the integral term the bumpless start set, whatever the
  // scheme (back-calculation must not act without an integrator).
  const char *scheme = GENERATE("none", "conditional", "back_calculation");
  INFO("anti_windup = " << scheme);
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  two_crossed_loops(host, scheme);
  host.set("ki", "[0.0, 0.05]");
  host.set("start_input", "[4.0, 6.0]");
  FakePlantInfo plant(4, 2);
  PriorInstance prior(host, plant.info);
  REQUIRE(prior.create_status() == AIDRL_OK);
  const Comparison c = compare(prior);
  CHECK(c.reached_min);
  CHECK(c.reached_max);
  CHECK(c.max_diff <= 1e-12);
}

TEST_CASE("pi_controller describe_law: without plant bounds the bounds are infinite",
          "[pi_controller][describe]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  host.set("anti_windup", "none");
  FakePlantInfo plant;
  plant.info.input_min = nullptr;
  plant.info.input_max = nullptr;
  PriorInstance prior(host, plant.info);
  REQUIRE(prior.create_status() == AIDRL_OK);
  const aidrl_prior_law law = describe(prior);
  REQUIRE(law.n_loops == 1);
  CHECK(law.u_min[0] == -HUGE_VAL);
  CHECK(law.u_max[0] == HUGE_VAL);
  CHECK(law.anti_windup == AIDRL_ANTI_WINDUP_NONE);
  CHECK(law.clamp == 0);
  CHECK(law.start_input == nullptr);
}

TEST_CASE("pi_controller describe_law: after tune() the tuned gains", "[pi_controller][describe]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  host.set("kp", 2.0);
  host.set("ki", 0.0);
  host.set("u0", 5.0);
  host.set("tune_max_evaluations", 30.0);
  const std::vector<pi_test::Episode> all = pi_test::read_eval_episodes(AIDRL_EVAL_EPISODES_CSV);
  pi_test::TankTuningPlant plant(std::vector<pi_test::Episode>(all.begin(), all.begin() + 3), 200, 1);
  PriorInstance prior(host, plant.info());
  REQUIRE(prior.create_status() == AIDRL_OK);
  REQUIRE(prior.tune(plant.get()) == AIDRL_OK);
  const aidrl_prior_law law = describe(prior);
  REQUIRE(law.n_loops == 1);
  CHECK((law.kp[0] != 2.0 || law.ki[0] != 0.0));  // tuning moved the gains
  CHECK(law.kp[0] == prior.param("kp"));
  CHECK(law.ki[0] == prior.param("ki"));
  CHECK(law.u0[0] == prior.param("u0"));
  const Comparison c = compare(prior);
  CHECK(c.reached_min);
  CHECK(c.reached_max);
  CHECK(c.max_diff <= 1e-12);
}

TEST_CASE("pi_controller describe_law: a NULL or too small struct is refused, nothing written",
          "[pi_controller][describe]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  FakePlantInfo plant;
  PriorInstance prior(host, plant.info);
  REQUIRE(prior.create_status() == AIDRL_OK);
  const aidrl_prior_api &api = prior.api();
  const std::size_t body = sizeof(uint32_t);  // everything after struct_size

  CHECK(api.describe_law(prior.get(), nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(prior.last_error() == "law is NULL");
  CHECK(api.describe_law(nullptr, nullptr) == AIDRL_E_INVALID_ARG);

  SentinelStruct<aidrl_prior_law> small(AIDRL_PRIOR_LAW_SIZE_V1_2 - 1);
  CHECK(api.describe_law(prior.get(), small.get()) == AIDRL_E_INVALID_ARG);
  CHECK(prior.last_error() == "aidrl_prior_law has struct_size " +
                                  std::to_string(AIDRL_PRIOR_LAW_SIZE_V1_2 - 1) + ", below the " +
                                  std::to_string(AIDRL_PRIOR_LAW_SIZE_V1_2) +
                                  " bytes of ABI 1.2 (a host sets it to its own sizeof)");
  CHECK(small.get()->struct_size == AIDRL_PRIOR_LAW_SIZE_V1_2 - 1);
  CHECK(small.untouched(body));

  // An ABI 1.2 host without reserved0: everything up to clamp, nothing after.
  SentinelStruct<aidrl_prior_law> exact(AIDRL_PRIOR_LAW_SIZE_V1_2);
  REQUIRE(api.describe_law(prior.get(), exact.get()) == AIDRL_OK);
  CHECK(exact.get()->struct_size == AIDRL_PRIOR_LAW_SIZE_V1_2);
  CHECK(exact.get()->n_loops == 1);
  CHECK(exact.get()->clamp == 0);
  CHECK(exact.untouched(AIDRL_PRIOR_LAW_SIZE_V1_2));

  // A later host's larger struct: this plugin's members, and its tail untouched.
  SentinelStruct<aidrl_prior_law> larger(static_cast<uint32_t>(SentinelStruct<aidrl_prior_law>::kBytes));
  REQUIRE(api.describe_law(prior.get(), larger.get()) == AIDRL_OK);
  CHECK(larger.get()->reserved0 == 0);
  CHECK(larger.get()->kp[0] == prior.param("kp"));
  CHECK(larger.untouched(sizeof(aidrl_prior_law)));
}
