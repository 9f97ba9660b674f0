// plant_api<>(): the table the SDK makes around a plant class. The wrapper
// owns create/destroy/last_error, maps exceptions, refuses NULLs and wrong
// lengths before the class is called, and refuses a step before the first
// reset.
#include "fake_host.hpp"
#include "probes.hpp"

#include <aidrl/sdk/plant_info.hpp>
#include <aidrl/sdk/plugin_table.hpp>

#include <catch2/catch.hpp>

#include <string>

using aidrl::sdk::PlantInfoStore;
using Catch::Contains;
using sdk_test::FakeHost;
using sdk_test::Fault;

namespace {

/** Calls the probe plants saw, and the fault the next call throws. */
struct PlantCalls {
  int created = 0, destroyed = 0, resets = 0, steps = 0, safe_stops = 0, set_params = 0;
  Fault create_fault = Fault::none, fault = Fault::none;
  uint32_t flags = AIDRL_PLANT_FLAG_SIMULATOR;  ///< what the next probe declares
  std::string set_name;
  double set_value = 0.0;
};
PlantCalls calls;

const char *const kStates[] = {"x1", "x2"};
const char *const kStateUnits[] = {"cm", "cm"};
const char *const kOutputs[] = {"x2"};
const char *const kOutputUnits[] = {"cm"};
const char *const kInputs[] = {"u"};
const char *const kInputUnits[] = {"V"};
const aidrl::sdk::PlantNames<2, 1, 1> kNames{kStates,      kStateUnits, kOutputs,
                                             kOutputUnits, kInputs,     kInputUnits};

/** Two states, one output, one input: x1 <- u, x2 <- old x1. */
class ProbePlant {
 public:
  explicit ProbePlant(const aidrl_host *) {
    sdk_test::raise(calls.create_fault);
    ++calls.created;
    shape.link(calls.flags, 1.0, kNames);
  }
  ~ProbePlant() { ++calls.destroyed; }
  ProbePlant(const ProbePlant &) = delete;
  ProbePlant &operator=(const ProbePlant &) = delete;

  const aidrl_plant_info &info() const { return shape.info; }
  void reset(uint64_t seed, const double *x0, double *x, double *y) {
    ++calls.resets;
    sdk_test::raise(calls.fault);
    state[0] = x0 != nullptr ? x0[0] : static_cast<double>(seed);
    state[1] = x0 != nullptr ? x0[1] : 0.0;
    write(x, y);
  }
  void step(const double *u, double *x, double *y, double *u_applied) {
    ++calls.steps;
    sdk_test::raise(calls.fault);
    state[1] = state[0];
    state[0] = u[0];
    u_applied[0] = u[0];
    write(x, y);
  }
  void safe_stop() { ++calls.safe_stops; }
  void set_param(const char *name, double value) {
    ++calls.set_params;
    sdk_test::raise(calls.fault);
    calls.set_name = name;
    calls.set_value = value;
  }

 private:
  void write(double *x, double *y) const {
    x[0] = state[0];
    x[1] = state[1];
    y[0] = state[1];
  }
  double state[2] = {0.0, 0.0};
  PlantInfoStore<2, 1, 1> shape;
};

/** Only the required members: the optional entries stay NULL. */
class MinimalPlant {
 public:
  explicit MinimalPlant(const aidrl_host *) { shape.link(AIDRL_PLANT_FLAG_SIMULATOR, 1.0, kNames); }
  const aidrl_plant_info &info() const { return shape.info; }
  void reset(uint64_t, const double *, double *, double *) {}
  void step(const double *, double *, double *, double *) {}

 private:
  PlantInfoStore<2, 1, 1> shape;
};

constexpr aidrl_plant_api kApi = aidrl::sdk::plant_api<ProbePlant>();
constexpr aidrl_plant_api kMinimalApi = aidrl::sdk::plant_api<MinimalPlant>();

/** A probe plant created through the table (REQUIREs success); destroyed with it. */
class Created {
 public:
  Created() {
    char err[128] = "";
    REQUIRE(kApi.create(host.services(), &plant, err, sizeof err) == AIDRL_OK);
    REQUIRE(plant != nullptr);
  }
  ~Created() { kApi.destroy(plant); }
  Created(const Created &) = delete;
  Created &operator=(const Created &) = delete;

  aidrl_status reset() { return kApi.reset(plant, 7, nullptr, 0, x, y); }
  aidrl_status step(double u_in) {
    const double u[1] = {u_in};
    return kApi.step(plant, u, 1, x, y, u_applied);
  }
  std::string last_error() const { return kApi.last_error(plant); }

  FakeHost host;
  aidrl_plant *plant = nullptr;
  double x[2] = {-1, -1}, y[1] = {-1}, u_applied[1] = {-1};
};

/** A pointer the wrapper must overwrite with NULL on failure. */
aidrl_plant *sentinel() { return reinterpret_cast<aidrl_plant *>(&calls); }

}  // namespace

TEST_CASE("plant_api fills the table, an absent optional member is a NULL entry", "[sdk][table][plant]") {
  CHECK(kApi.struct_size == sizeof(aidrl_plant_api));
  for (const aidrl_plant_api *api : {&kApi, &kMinimalApi}) {
    CHECK(api->create != nullptr);
    CHECK(api->destroy != nullptr);
    CHECK(api->last_error != nullptr);
    CHECK(api->info != nullptr);
    CHECK(api->reset != nullptr);
    CHECK(api->step != nullptr);
  }
  CHECK(kApi.safe_stop != nullptr);
  CHECK(kApi.set_param != nullptr);
  CHECK(kMinimalApi.safe_stop == nullptr);
  CHECK(kMinimalApi.set_param == nullptr);
}

TEST_CASE("plant create refuses a NULL out, a NULL host and an old host before constructing",
          "[sdk][table][plant]") {
  calls = PlantCalls{};
  FakeHost host;
  char err[128] = "untouched";
  SECTION("out is NULL") {
    CHECK(kApi.create(host.services(), nullptr, err, sizeof err) == AIDRL_E_INVALID_ARG);
    CHECK(std::string(err) == "out is NULL");
  }
  SECTION("host is NULL") {
    aidrl_plant *out = sentinel();
    CHECK(kApi.create(nullptr, &out, err, sizeof err) == AIDRL_E_INVALID_ARG);
    CHECK(out == nullptr);
    CHECK(std::string(err) == "host is NULL");
  }
  SECTION("the host's struct_size is below ABI 1.0") {
    host.raw().struct_size = 8;
    aidrl_plant *out = sentinel();
    CHECK(kApi.create(host.services(), &out, err, sizeof err) == AIDRL_E_INVALID_ARG);
    CHECK(out == nullptr);
    CHECK_THAT(std::string(err), Contains("aidrl_host has struct_size 8, below the"));
  }
  CHECK(calls.created == 0);
}

TEST_CASE("a plant create that throws writes err, maps the status and leaves *out NULL",
          "[sdk][table][plant]") {
  for (const sdk_test::FaultCase &c : sdk_test::kFaultCases) {
    calls = PlantCalls{};
    calls.create_fault = c.fault;
    FakeHost host;
    aidrl_plant *out = sentinel();
    char err[128] = "untouched";
    INFO(c.text);
    CHECK(kApi.create(host.services(), &out, err, sizeof err) == c.status);
    CHECK(out == nullptr);
    CHECK(std::string(err) == c.text);
  }
  SECTION("a short buffer gets a truncated, terminated message; no buffer is tolerated") {
    calls = PlantCalls{};
    calls.create_fault = Fault::error;
    FakeHost host;
    aidrl_plant *out = sentinel();
    char err[7] = "xxxxxx";
    CHECK(kApi.create(host.services(), &out, err, sizeof err) == AIDRL_E_IO);
    CHECK(std::string(err) == "sensor");
    CHECK(kApi.create(host.services(), &out, nullptr, 0) == AIDRL_E_IO);
    CHECK(out == nullptr);
  }
}

TEST_CASE("an exception in a plant call becomes its status and last_error, success clears it",
          "[sdk][table][plant]") {
  calls = PlantCalls{};
  Created plant;
  REQUIRE(plant.reset() == AIDRL_OK);
  CHECK(plant.last_error().empty());
  for (const sdk_test::FaultCase &c : sdk_test::kFaultCases) {
    calls.fault = c.fault;
    INFO(c.text);
    CHECK(plant.step(1.0) == c.status);
    CHECK(plant.last_error() == c.text);
  }
  calls.fault = Fault::none;
  CHECK(plant.step(2.0) == AIDRL_OK);
  CHECK(plant.last_error().empty());
  CHECK(plant.x[0] == 2.0);
  CHECK(plant.u_applied[0] == 2.0);
}

TEST_CASE("plant reset and step refuse NULLs and wrong lengths before the plant is called",
          "[sdk][table][plant]") {
  calls = PlantCalls{};
  Created t;
  double x[2], y[1], ua[1];
  const double x0[2] = {1.0, 2.0}, x0_long[3] = {1.0, 2.0, 3.0}, u[2] = {1.0, 1.0};

  CHECK(kApi.reset(t.plant, 1, x0_long, 3, x, y) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "x0: length 3, expected 2");
  CHECK(kApi.reset(t.plant, 1, x0, 2, nullptr, y) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "x is NULL");
  CHECK(kApi.reset(t.plant, 1, x0, 2, x, nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "y is NULL");
  CHECK(calls.resets == 0);

  REQUIRE(kApi.reset(t.plant, 1, nullptr, 99, x, y) == AIDRL_OK);  // nx is ignored without x0
  REQUIRE(kApi.reset(t.plant, 1, x0, 2, x, y) == AIDRL_OK);
  CHECK(calls.resets == 2);
  CHECK(x[1] == 2.0);

  CHECK(kApi.step(t.plant, nullptr, 1, x, y, ua) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "u is NULL");
  CHECK(kApi.step(t.plant, u, 2, x, y, ua) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "u: length 2, expected 1");
  CHECK(kApi.step(t.plant, u, 0, x, y, ua) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "u: length 0, expected 1");
  CHECK(kApi.step(t.plant, u, 1, nullptr, y, ua) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "x is NULL");
  CHECK(kApi.step(t.plant, u, 1, x, nullptr, ua) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "y is NULL");
  CHECK(kApi.step(t.plant, u, 1, x, y, nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "u_applied is NULL");
  CHECK(calls.steps == 0);
  CHECK(kApi.step(t.plant, u, 1, x, y, ua) == AIDRL_OK);
  CHECK(calls.steps == 1);
}

TEST_CASE("a plant step before the first successful reset is AIDRL_E_BAD_STATE", "[sdk][table][plant]") {
  calls = PlantCalls{};
  Created t;
  CHECK(t.step(1.0) == AIDRL_E_BAD_STATE);
  CHECK_THAT(t.last_error(), Contains("before the first reset"));
  calls.fault = Fault::error;
  CHECK(t.reset() == AIDRL_E_IO);  // a failed reset starts no episode
  calls.fault = Fault::none;
  CHECK(t.step(1.0) == AIDRL_E_BAD_STATE);
  CHECK(calls.steps == 0);
  REQUIRE(t.reset() == AIDRL_OK);
  CHECK(t.step(1.0) == AIDRL_OK);
  CHECK(t.step(1.0) == AIDRL_OK);
  CHECK(calls.steps == 2);
  calls.fault = Fault::error;
  CHECK(t.step(1.0) == AIDRL_E_IO);  // a failed step does not end the episode
  calls.fault = Fault::none;
  CHECK(t.step(1.0) == AIDRL_OK);
}

TEST_CASE("plant info, safe_stop and set_param are forwarded, set_param refuses a NULL name",
          "[sdk][table][plant]") {
  calls = PlantCalls{};
  Created t;
  const aidrl_plant_info *info = kApi.info(t.plant);
  REQUIRE(info != nullptr);
  CHECK(info->n_state == 2);
  CHECK(std::string(info->input_names[0]) == "u");
  CHECK(kApi.safe_stop(t.plant) == AIDRL_OK);  // allowed before any reset, and repeatedly
  CHECK(kApi.safe_stop(t.plant) == AIDRL_OK);
  CHECK(calls.safe_stops == 2);
  CHECK(kApi.set_param(t.plant, "gain", 0.25) == AIDRL_OK);
  CHECK(calls.set_name == "gain");
  CHECK(calls.set_value == 0.25);
  CHECK(kApi.set_param(t.plant, nullptr, 1.0) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "name is NULL");
  CHECK(calls.set_params == 1);
}

TEST_CASE("plant functions tolerate a NULL instance, destroy destroys the plant", "[sdk][table][plant]") {
  calls = PlantCalls{};
  double x[2], y[1], ua[1];
  const double u[1] = {0.0};
  CHECK(kApi.step(nullptr, u, 1, x, y, ua) == AIDRL_E_INVALID_ARG);
  CHECK(kApi.reset(nullptr, 0, nullptr, 0, x, y) == AIDRL_E_INVALID_ARG);
  CHECK(kApi.safe_stop(nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(kApi.info(nullptr) == nullptr);
  CHECK(std::string(kApi.last_error(nullptr)) == "the instance is NULL");
  kApi.destroy(nullptr);
  CHECK(calls.destroyed == 0);
  {
    Created t;
    CHECK(calls.created == 1);
  }
  CHECK(calls.destroyed == 1);
}

TEST_CASE("a real-time plant's x0 reaches the plant, which alone knows how to refuse it",
          "[sdk][table][plant]") {
  calls = PlantCalls{};
  calls.flags = AIDRL_PLANT_FLAG_REALTIME;
  Created t;
  const double x0[2] = {1.0, 2.0};
  CHECK(kApi.reset(t.plant, 1, x0, 2, t.x, t.y) == AIDRL_OK);  // the probe accepts it
  CHECK(calls.resets == 1);
  CHECK(kApi.info(t.plant)->flags == AIDRL_PLANT_FLAG_REALTIME);
}
