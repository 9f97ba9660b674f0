// The heater plugin through its C table, loaded by the one plugin host
// (aidrl::PluginHost, as the core loads it): schema and info (sizes, names,
// units, ranges and start state for each number of delay states), the exact
// step response against the closed form, the transport delay, saturation,
// reset from a given state, the refused parameters and states, and
// determinism with noise.
#include "support/descriptor_checks.hpp"

#include <aidrl/core/plugin_host.hpp>
#include <aidrl/plugin.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using aidrl::PluginHost;
using Catch::Matchers::Contains;

namespace {

// The schema's defaults (docs/heater.md).
constexpr double kAmbient = 20.0;    // °C
constexpr double kGain = 0.6;        // °C/%
constexpr double kTau = 120.0;       // s
constexpr double kSampleTime = 5.0;  // s
constexpr int kDelay = 4;            // dead_time 20 s / 5 s

/** A heater instance the host created, with the buffers its calls fill
 *  (sized from its info). */
class Heater {
 public:
  explicit Heater(PluginHost &host) : instance_(host.create_plant()) {
    if (!instance_.ok()) return;
    x.assign(info().n_state, -1.0);
  }

  bool ok() const { return instance_.ok(); }
  aidrl_status create_status() const { return instance_.status(); }
  const std::string &create_error() const { return instance_.error(); }
  const aidrl_plant_info &info() const { return *instance_.api().info(instance_.get()); }
  std::string last_error() const { return instance_.last_error(); }

  aidrl_status reset(uint64_t seed, const std::vector<double> *x0 = nullptr) {
    return instance_.api().reset(instance_.get(), seed, x0 != nullptr ? x0->data() : nullptr,
                                 x0 != nullptr ? static_cast<uint32_t>(x0->size()) : 0, x.data(), &y);
  }
  aidrl_status step(double u) {
    return instance_.api().step(instance_.get(), &u, 1, x.data(), &y, &u_applied);
  }
  /** The nominal start state the plant declares. */
  std::vector<double> start() const { return {info().state_start, info().state_start + info().n_state}; }

  std::vector<double> x;
  double y = -1.0, u_applied = -1.0;

 private:
  aidrl::PlantInstance instance_;
};

std::string text(const char *s) { return s != nullptr ? s : "(null)"; }

/** T(t) of the continuous model after a step of u_step % at t = 0 from
 *  ambient temperature with an empty input history. */
double step_response(double t, double u_step, double dead_time) {
  if (t <= dead_time) return kAmbient;
  return kAmbient + kGain * u_step * (1.0 - std::exp(-(t - dead_time) / kTau));
}

}  // namespace

TEST_CASE("descriptor and parameter schema", "[heater][abi]") {
  PluginHost host(AIDRL_HEATER_PLUGIN);
  aidrl_test::check_descriptor(&host.descriptor(), AIDRL_KIND_PLANT, "heater");
  const auto &api = host.plant_api();
  CHECK(api.safe_stop == nullptr);  // a simulator has no device to stop
  CHECK(api.set_param == nullptr);  // no parameter varies between episodes
  const struct {
    const char *name;
    double default_value;
    const char *unit;
  } expected[] = {
      {"ambient_temperature", 20.0, "°C"},
      {"gain", 0.6, "°C/%"},
      {"time_constant", 120.0, "s"},
      {"dead_time", 20.0, "s"},
      {"sample_time", 5.0, "s"},
      {"process_noise_std", 0.0, "°C"},
      {"measurement_noise_std", 0.0, "°C"},
  };
  CHECK(host.descriptor().n_params == sizeof expected / sizeof expected[0]);
  for (const auto &e : expected) {
    INFO("parameter " << e.name);
    const aidrl_param_info *p = aidrl_test::find_param(host.descriptor(), e.name);
    REQUIRE(p != nullptr);
    CHECK(p->type == AIDRL_PARAM_REAL);
    CHECK(p->default_value == e.default_value);
    CHECK(text(p->unit) == e.unit);
    CHECK((p->flags & AIDRL_PARAM_FLAG_VARIES) == 0);
  }
}

TEST_CASE("info holds T and one state per delayed sample, with units, ranges and start", "[heater][abi]") {
  PluginHost host(AIDRL_HEATER_PLUGIN);
  SECTION("defaults: 20 s of dead time at 5 s is 4 delay states") {
    Heater heater(host);
    REQUIRE(heater.ok());
    const aidrl_plant_info &i = heater.info();
    CHECK(i.struct_size == sizeof(aidrl_plant_info));
    CHECK(i.flags == AIDRL_PLANT_FLAG_SIMULATOR);
    CHECK(i.sample_time_s == kSampleTime);
    REQUIRE(i.n_state == 1 + kDelay);
    REQUIRE(i.n_output == 1);
    REQUIRE(i.n_input == 1);
    CHECK(text(i.state_names[0]) == "T");
    CHECK(text(i.state_units[0]) == "°C");
    for (int j = 1; j <= kDelay; ++j) {
      INFO("state " << j);
      CHECK(text(i.state_names[j]) == "u_delayed_" + std::to_string(j));
      CHECK(text(i.state_units[j]) == "%");
      CHECK(i.state_min[j] == 0.0);
      CHECK(i.state_max[j] == 100.0);
    }
    CHECK(text(i.output_names[0]) == "T");
    CHECK(text(i.output_units[0]) == "°C");
    CHECK(text(i.input_names[0]) == "u");
    CHECK(text(i.input_units[0]) == "%");
    CHECK(i.state_min[0] == 20.0);
    CHECK(i.state_max[0] == 80.0);  // 20 °C + 0.6 °C/% * 100 %
    CHECK(i.output_min[0] == 20.0);
    CHECK(i.output_max[0] == 80.0);
    CHECK(i.input_min[0] == 0.0);
    CHECK(i.input_max[0] == 100.0);
    CHECK(i.input_safe[0] == 0.0);
    REQUIRE(i.state_start != nullptr);
    CHECK(heater.start() == std::vector<double>{20.0, 0.0, 0.0, 0.0, 0.0});  // ambient, heater off
  }
  SECTION("no dead time: the temperature alone") {
    host.set("dead_time", 0.0);
    Heater heater(host);
    REQUIRE(heater.ok());
    CHECK(heater.info().n_state == 1);
    CHECK(heater.start() == std::vector<double>{20.0});
  }
  SECTION("the ranges and start follow ambient_temperature and gain; 64 delay states is the most") {
    host.set("ambient_temperature", -5.0);
    host.set("gain", 1.5);
    host.set("sample_time", 0.5);
    host.set("dead_time", 32.0);
    Heater heater(host);
    REQUIRE(heater.ok());
    const aidrl_plant_info &i = heater.info();
    REQUIRE(i.n_state == 65);
    CHECK(text(i.state_names[64]) == "u_delayed_64");
    CHECK(i.state_min[0] == -5.0);
    CHECK(i.state_max[0] == 145.0);
    CHECK(i.state_start[0] == -5.0);
    CHECK(i.state_start[64] == 0.0);
  }
  SECTION("a dead time that is a whole multiple up to rounding is accepted (0.3 s / 0.1 s)") {
    host.set("sample_time", 0.1);
    host.set("dead_time", 0.3);
    Heater heater(host);
    REQUIRE(heater.ok());
    CHECK(heater.info().n_state == 4);
  }
}

TEST_CASE("a dead time that is not whole samples, or too many of them, is refused at create",
          "[heater][abi]") {
  PluginHost host(AIDRL_HEATER_PLUGIN);
  SECTION("22 s at 5 s") {
    host.set("dead_time", 22.0);
    Heater heater(host);
    CHECK(heater.create_status() == AIDRL_E_INVALID_ARG);
    CHECK(heater.create_error() ==
          "dead_time = 22 s is not a whole multiple of sample_time = 5 s (4.4 samples); the delay is kept "
          "as whole samples: use dead_time = 20 or 25 s, or a sample_time that divides it");
  }
  SECTION("65 delay states") {
    host.set("dead_time", 325.0);
    Heater heater(host);
    CHECK(heater.create_status() == AIDRL_E_INVALID_ARG);
    CHECK(heater.create_error() ==
          "dead_time / sample_time = 65 delay states is more than the 64 this plant keeps; lengthen "
          "sample_time or shorten dead_time");
  }
}

TEST_CASE("the step response is the closed form at every sample, delayed by dead_time", "[heater][abi]") {
  PluginHost host(AIDRL_HEATER_PLUGIN);
  const double dead_time = GENERATE(0.0, 20.0, 45.0);
  host.set("dead_time", dead_time);
  const int delay = static_cast<int>(dead_time / kSampleTime);
  Heater heater(host);
  REQUIRE(heater.ok());
  const std::vector<double> start = heater.start();
  REQUIRE(heater.reset(1, &start) == AIDRL_OK);
  CHECK(heater.y == kAmbient);
  for (int k = 1; k <= 200; ++k) {
    REQUIRE(heater.step(70.0) == AIDRL_OK);
    INFO("dead time " << dead_time << " s, sample " << k);
    if (k <= delay) {
      // Nothing of the step has arrived: the output has not moved at all.
      CHECK(heater.y == kAmbient);
    } else {
      CHECK(heater.y > kAmbient);
    }
    CHECK(heater.y == Approx(step_response(k * kSampleTime, 70.0, dead_time)).epsilon(0).margin(1e-10));
    CHECK(heater.x[0] == heater.y);  // no noise: y = T
    CHECK(heater.u_applied == 70.0);
  }
  // After 200 samples (1000 s, 8 time constants) it has settled at 20 + 0.6 * 70 = 62 °C.
  CHECK(heater.y == Approx(62.0).margin(0.02));
}

TEST_CASE("the delay states hold the last inputs, newest first", "[heater][abi]") {
  PluginHost host(AIDRL_HEATER_PLUGIN);
  Heater heater(host);
  const std::vector<double> start = heater.start();
  REQUIRE(heater.reset(1, &start) == AIDRL_OK);
  REQUIRE(heater.step(10.0) == AIDRL_OK);
  REQUIRE(heater.step(20.0) == AIDRL_OK);
  REQUIRE(heater.step(30.0) == AIDRL_OK);
  CHECK(heater.x == std::vector<double>{20.0, 30.0, 20.0, 10.0, 0.0});
}

TEST_CASE("reset from a given state sets T and the input history", "[heater][abi]") {
  PluginHost host(AIDRL_HEATER_PLUGIN);
  Heater heater(host);
  const std::vector<double> x0 = {50.0, 10.0, 20.0, 30.0, 40.0};
  REQUIRE(heater.reset(7, &x0) == AIDRL_OK);
  CHECK(heater.x == x0);
  CHECK(heater.y == 50.0);
  // The oldest input in transit (u_delayed_4 = 40 %) acts now; the new input enters the history.
  REQUIRE(heater.step(0.0) == AIDRL_OK);
  const double decay = std::exp(-kSampleTime / kTau);
  const double expected = kAmbient + (50.0 - kAmbient) * decay + kGain * (1.0 - decay) * 40.0;
  CHECK(heater.x[0] == Approx(expected).epsilon(0).margin(1e-12));
  CHECK(heater.x == std::vector<double>{heater.x[0], 0.0, 10.0, 20.0, 30.0});
  // Then 30 %, 20 %, 10 % and the 0 % given above, in that order.
  const double acting[] = {30.0, 20.0, 10.0, 0.0};
  double t = heater.x[0];
  for (double u : acting) {
    REQUIRE(heater.step(0.0) == AIDRL_OK);
    t = kAmbient + (t - kAmbient) * decay + kGain * (1.0 - decay) * u;
    CHECK(heater.y == Approx(t).epsilon(0).margin(1e-12));
  }
}

TEST_CASE("a start state that is not a temperature and applied powers is refused", "[heater][abi]") {
  PluginHost host(AIDRL_HEATER_PLUGIN);
  Heater heater(host);
  const std::vector<double> good = {30.0, 60.0, 70.0, 50.0, 100.0};
  REQUIRE(heater.reset(1, &good) == AIDRL_OK);
  REQUIRE(heater.step(0.0) == AIDRL_OK);
  const std::vector<double> before = heater.x;  // {T, 0, 60, 70, 50}
  SECTION("an input in transit above 100 %") {
    const std::vector<double> bad = {30.0, 0.0, 120.0, 0.0, 0.0};
    CHECK(heater.reset(1, &bad) == AIDRL_E_INVALID_ARG);
    CHECK(heater.last_error() ==
          "x0[2] = 120 % (u_delayed_2) is not a heater power the plant could have applied: it must lie in "
          "[0, 100] %");
  }
  SECTION("a negative input in transit") {
    const std::vector<double> bad = {30.0, 0.0, 0.0, 0.0, -1.0};
    CHECK(heater.reset(1, &bad) == AIDRL_E_INVALID_ARG);
    CHECK_THAT(heater.last_error(), Contains("x0[4] = -1 % (u_delayed_4)"));
  }
  SECTION("a temperature that is not finite") {
    const std::vector<double> bad = {std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0, 0.0, 0.0};
    CHECK(heater.reset(1, &bad) == AIDRL_E_INVALID_ARG);
    CHECK(heater.last_error() == "x0[0] = nan °C is not a finite temperature");
  }
  // The refused reset changed nothing: the episode goes on where it was,
  // with u_delayed_4 = 50 % acting now.
  REQUIRE(heater.step(0.0) == AIDRL_OK);
  const double decay = std::exp(-kSampleTime / kTau);
  const double expected = kAmbient + (before[0] - kAmbient) * decay + kGain * (1.0 - decay) * 50.0;
  CHECK(heater.x[0] == Approx(expected).epsilon(0).margin(1e-12));
  CHECK(heater.x == std::vector<double>{heater.x[0], 0.0, 0.0, 60.0, 70.0});
}

TEST_CASE("the power saturates to [0, 100] %, and a power that is not finite is refused", "[heater][abi]") {
  PluginHost host(AIDRL_HEATER_PLUGIN);
  host.set("dead_time", 0.0);
  Heater high(host), full(host);
  const std::vector<double> start = high.start();
  REQUIRE(high.reset(1, &start) == AIDRL_OK);
  REQUIRE(full.reset(1, &start) == AIDRL_OK);
  for (int k = 0; k < 10; ++k) {
    REQUIRE(high.step(250.0) == AIDRL_OK);
    REQUIRE(full.step(100.0) == AIDRL_OK);
    CHECK(high.u_applied == 100.0);
    CHECK(high.y == full.y);
  }
  REQUIRE(high.step(-40.0) == AIDRL_OK);
  CHECK(high.u_applied == 0.0);
  const double decay = std::exp(-kSampleTime / kTau);
  CHECK(high.y == Approx(kAmbient + (full.y - kAmbient) * decay).epsilon(0).margin(1e-12));

  CHECK(high.step(std::numeric_limits<double>::infinity()) == AIDRL_E_INVALID_ARG);
  CHECK(high.last_error() == "u = inf % is not finite; give a heater power (saturated to [0, 100] %)");
}

TEST_CASE("a random start lies in the nominal ranges, and the same seed gives the same episode",
          "[heater][abi]") {
  PluginHost host(AIDRL_HEATER_PLUGIN);
  host.set("process_noise_std", 0.2);
  host.set("measurement_noise_std", 0.5);
  Heater a(host), b(host);
  const auto episode = [](Heater &h, uint64_t seed) {
    REQUIRE(h.reset(seed) == AIDRL_OK);
    std::vector<double> out = h.x;
    out.push_back(h.y);
    for (int k = 0; k < 50; ++k) {
      REQUIRE(h.step(2.0 * k) == AIDRL_OK);
      out.insert(out.end(), h.x.begin(), h.x.end());
      out.push_back(h.y);
    }
    return out;
  };
  const std::vector<double> first = episode(a, 42);
  CHECK(episode(a, 42) == first);  // again in the same instance
  CHECK(episode(b, 42) == first);  // and in another
  CHECK(episode(b, 43) != first);
  REQUIRE(a.reset(42) == AIDRL_OK);
  CHECK(a.x[0] >= 20.0);
  CHECK(a.x[0] <= 80.0);
  for (int j = 1; j <= kDelay; ++j) {
    CHECK(a.x[j] >= 0.0);
    CHECK(a.x[j] <= 100.0);
  }
}

TEST_CASE("measurement noise is on y alone, process noise moves T", "[heater][abi]") {
  PluginHost host(AIDRL_HEATER_PLUGIN);
  host.set("dead_time", 0.0);
  const std::vector<double> start = {20.0};
  SECTION("measurement noise") {
    host.set("measurement_noise_std", 1.0);
    Heater h(host);
    REQUIRE(h.reset(3, &start) == AIDRL_OK);
    double sum_sq = 0.0;
    for (int k = 1; k <= 2000; ++k) {
      REQUIRE(h.step(0.0) == AIDRL_OK);
      CHECK(h.x[0] == kAmbient);  // at rest: the state is exactly ambient
      sum_sq += (h.y - h.x[0]) * (h.y - h.x[0]);
    }
    CHECK(std::sqrt(sum_sq / 2000) == Approx(1.0).margin(0.1));
  }
  SECTION("process noise") {
    host.set("process_noise_std", 1.0);
    Heater h(host);
    REQUIRE(h.reset(3, &start) == AIDRL_OK);
    REQUIRE(h.step(0.0) == AIDRL_OK);
    CHECK(h.x[0] != kAmbient);
    CHECK(h.y == h.x[0]);  // no measurement noise: y = T
  }
}
