// prior_api<>() and learner_api<>(): create checks, the argument checks
// against the plant's and the learner's sizes, optional members, and the
// learner's transition tag (observe needs an exploring act before it).
#include "fake_host.hpp"
#include "probes.hpp"

#include <aidrl/sdk/plugin_table.hpp>

#include <catch2/catch.hpp>

#include <cstring>
#include <string>

using Catch::Contains;
using sdk_test::FakeHost;
using sdk_test::Fault;

namespace {

// ---------------------------------------------------------------- priors

struct PriorCalls {
  int created = 0, resets = 0, computes = 0, tunes = 0, get_params = 0;
  Fault fault = Fault::none;
  uint32_t seen_episodes = 0;
};
PriorCalls prior_calls;

/** u_i = r_i - y_i; get_param("gain") is 3. */
class ProbePrior {
 public:
  ProbePrior(const aidrl_host *, const aidrl_plant_info &plant) : channels(plant.n_input) {
    ++prior_calls.created;
  }
  void reset() { ++prior_calls.resets; }
  void compute(const double *, const double *y, const double *r, double *u) {
    ++prior_calls.computes;
    sdk_test::raise(prior_calls.fault);
    for (uint32_t i = 0; i < channels; ++i) u[i] = r[i] - y[i];
  }
  void tune(const aidrl_tuning_plant &plant) {
    ++prior_calls.tunes;
    prior_calls.seen_episodes = plant.n_episodes;
  }
  double get_param(const char *name) {
    ++prior_calls.get_params;
    if (std::strcmp(name, "gain") != 0) throw aidrl::sdk::Error(AIDRL_E_INVALID_ARG, "no parameter 'x'");
    return 3.0;
  }

 private:
  uint32_t channels;
};

class MinimalPrior {
 public:
  MinimalPrior(const aidrl_host *, const aidrl_plant_info &) {}
  void reset() {}
  void compute(const double *, const double *, const double *, double *) {}
};

constexpr aidrl_prior_api kPrior = aidrl::sdk::prior_api<ProbePrior>();
constexpr aidrl_prior_api kMinimalPrior = aidrl::sdk::prior_api<MinimalPrior>();

/** A plant info with 3 states, 2 outputs and 2 inputs. */
aidrl_plant_info plant_info_3_2_2() {
  aidrl_plant_info info{};
  info.struct_size = sizeof info;
  info.n_state = 3;
  info.n_output = 2;
  info.n_input = 2;
  return info;
}

// ---------------------------------------------------------------- learners

struct LearnerCalls {
  int created = 0, acts = 0, observes = 0, updates = 0, loads = 0;
  Fault act_fault = Fault::none;
  uint64_t report_written = 4;  // what save_state claims to have written
};
LearnerCalls learner_calls;

/** n_obs and n_action from the config; state is 4 bytes "LRN1". */
class ProbeLearner {
 public:
  ProbeLearner(const aidrl_host *, const aidrl_learner_config &config)
      : obs(config.n_obs), actions(config.n_action) {
    ++learner_calls.created;
  }
  uint32_t n_obs() const { return obs; }
  uint32_t n_action() const { return actions; }
  void act(const double *, bool, double *action) {
    ++learner_calls.acts;
    sdk_test::raise(learner_calls.act_fault);
    for (uint32_t i = 0; i < actions; ++i) action[i] = 0.5;
  }
  void observe(double, const double *, bool, bool) { ++learner_calls.observes; }
  void update(aidrl_learner_stats *) { ++learner_calls.updates; }
  uint64_t state_size() { return 4; }
  uint64_t save_state(void *buf, uint64_t cap) {
    if (cap < 4)
      throw aidrl::sdk::Error(AIDRL_E_INVALID_ARG, "capacity " + std::to_string(cap) + ", needs 4");
    std::memcpy(buf, "LRN1", 4);
    return learner_calls.report_written;
  }
  void load_state(const void *, uint64_t) { ++learner_calls.loads; }

 private:
  uint32_t obs, actions;
};

constexpr aidrl_learner_api kLearner = aidrl::sdk::learner_api<ProbeLearner>();

aidrl_learner_config config_3_2() {
  aidrl_learner_config config{};
  config.struct_size = sizeof config;
  config.n_obs = 3;
  config.n_action = 2;
  return config;
}

/** A probe learner with 3 observations and 2 actions; destroyed with it. */
class CreatedLearner {
 public:
  CreatedLearner() {
    const aidrl_learner_config config = config_3_2();
    char err[128] = "";
    REQUIRE(kLearner.create(host.services(), &config, &l, err, sizeof err) == AIDRL_OK);
  }
  ~CreatedLearner() { kLearner.destroy(l); }
  CreatedLearner(const CreatedLearner &) = delete;
  CreatedLearner &operator=(const CreatedLearner &) = delete;

  aidrl_status act(bool explore) { return kLearner.act(l, obs, 3, explore ? 1 : 0, action, 2); }
  aidrl_status observe() { return kLearner.observe(l, 1.0, obs, 3, 0, 0); }
  std::string last_error() const { return kLearner.last_error(l); }

  FakeHost host;
  aidrl_learner *l = nullptr;
  double obs[3] = {0.1, 0.2, 0.3}, action[2] = {0, 0};
};

}  // namespace

TEST_CASE("prior create checks the host and the plant info before constructing", "[sdk][table][prior]") {
  prior_calls = PriorCalls{};
  FakeHost host;
  aidrl_plant_info plant = plant_info_3_2_2();
  aidrl_prior *out = reinterpret_cast<aidrl_prior *>(&host);
  char err[128] = "";
  CHECK(kPrior.create(host.services(), nullptr, &out, err, sizeof err) == AIDRL_E_INVALID_ARG);
  CHECK(out == nullptr);
  CHECK(std::string(err) == "plant info is NULL");
  plant.struct_size = 12;
  CHECK(kPrior.create(host.services(), &plant, &out, err, sizeof err) == AIDRL_E_INVALID_ARG);
  CHECK_THAT(std::string(err), Contains("aidrl_plant_info has struct_size 12, below the"));
  CHECK(kPrior.create(nullptr, &plant, &out, err, sizeof err) == AIDRL_E_INVALID_ARG);
  CHECK(std::string(err) == "host is NULL");
  CHECK(prior_calls.created == 0);
}

TEST_CASE("prior compute checks every array against the plant's sizes", "[sdk][table][prior]") {
  prior_calls = PriorCalls{};
  FakeHost host;
  const aidrl_plant_info plant = plant_info_3_2_2();
  aidrl_prior *p = nullptr;
  char err[128] = "";
  REQUIRE(kPrior.create(host.services(), &plant, &p, err, sizeof err) == AIDRL_OK);
  const double x[3] = {0, 0, 0}, y[2] = {1, 2}, r[2] = {4, 4};
  double u[2] = {0, 0};
  const auto error = [&] { return std::string(kPrior.last_error(p)); };

  CHECK(kPrior.compute(p, x, 2, y, 2, r, 2, u, 2) == AIDRL_E_INVALID_ARG);
  CHECK(error() == "x: length 2, expected 3");
  CHECK(kPrior.compute(p, x, 3, y, 1, r, 2, u, 2) == AIDRL_E_INVALID_ARG);
  CHECK(error() == "y: length 1, expected 2");
  CHECK(kPrior.compute(p, x, 3, y, 2, r, 3, u, 2) == AIDRL_E_INVALID_ARG);
  CHECK(error() == "r: length 3, expected 2");
  CHECK(kPrior.compute(p, x, 3, y, 2, r, 2, u, 1) == AIDRL_E_INVALID_ARG);
  CHECK(error() == "u: length 1, expected 2");
  CHECK(kPrior.compute(p, nullptr, 3, y, 2, r, 2, u, 2) == AIDRL_E_INVALID_ARG);
  CHECK(error() == "x is NULL");
  CHECK(kPrior.compute(p, x, 3, y, 2, nullptr, 2, u, 2) == AIDRL_E_INVALID_ARG);
  CHECK(error() == "r is NULL");
  CHECK(kPrior.compute(p, x, 3, y, 2, r, 2, nullptr, 2) == AIDRL_E_INVALID_ARG);
  CHECK(error() == "u is NULL");
  CHECK(prior_calls.computes == 0);

  CHECK(kPrior.compute(p, x, 3, y, 2, r, 2, u, 2) == AIDRL_OK);
  CHECK(error().empty());
  CHECK(u[0] == 3.0);
  CHECK(u[1] == 2.0);
  prior_calls.fault = Fault::std_exception;
  CHECK(kPrior.compute(p, x, 3, y, 2, r, 2, u, 2) == AIDRL_E_INTERNAL);
  CHECK(error() == "model diverged");
  CHECK(kPrior.reset(p) == AIDRL_OK);
  CHECK(prior_calls.resets == 1);
  kPrior.destroy(p);
}

TEST_CASE("prior tune and get_param are detected, forwarded and checked", "[sdk][table][prior]") {
  prior_calls = PriorCalls{};
  CHECK(kMinimalPrior.tune == nullptr);
  CHECK(kMinimalPrior.get_param == nullptr);
  REQUIRE(kPrior.tune != nullptr);
  REQUIRE(kPrior.get_param != nullptr);

  FakeHost host;
  const aidrl_plant_info plant = plant_info_3_2_2();
  aidrl_prior *p = nullptr;
  REQUIRE(kPrior.create(host.services(), &plant, &p, nullptr, 0) == AIDRL_OK);
  const auto error = [&] { return std::string(kPrior.last_error(p)); };
  double value = 0.0;
  CHECK(kPrior.get_param(p, "gain", &value) == AIDRL_OK);
  CHECK(value == 3.0);
  CHECK(kPrior.get_param(p, nullptr, &value) == AIDRL_E_INVALID_ARG);
  CHECK(error() == "name is NULL");
  CHECK(kPrior.get_param(p, "gain", nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(error() == "value is NULL");
  value = -1.0;
  CHECK(kPrior.get_param(p, "other", &value) == AIDRL_E_INVALID_ARG);
  CHECK(value == -1.0);  // a failed read leaves the caller's value alone
  CHECK(prior_calls.get_params == 2);

  aidrl_tuning_plant tuning{};
  tuning.struct_size = sizeof tuning;
  tuning.n_episodes = 5;
  CHECK(kPrior.tune(p, nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(error() == "tuning plant is NULL");
  tuning.struct_size = 8;
  CHECK(kPrior.tune(p, &tuning) == AIDRL_E_INVALID_ARG);
  CHECK_THAT(error(), Contains("aidrl_tuning_plant has struct_size 8, below the"));
  CHECK(prior_calls.tunes == 0);
  tuning.struct_size = sizeof tuning;
  CHECK(kPrior.tune(p, &tuning) == AIDRL_OK);
  CHECK(prior_calls.seen_episodes == 5);
  kPrior.destroy(p);
}

TEST_CASE("learner create checks the config before constructing", "[sdk][table][learner]") {
  learner_calls = LearnerCalls{};
  FakeHost host;
  aidrl_learner_config config = config_3_2();
  aidrl_learner *out = reinterpret_cast<aidrl_learner *>(&host);
  char err[128] = "";
  CHECK(kLearner.create(host.services(), nullptr, &out, err, sizeof err) == AIDRL_E_INVALID_ARG);
  CHECK(out == nullptr);
  CHECK(std::string(err) == "config is NULL");
  config.struct_size = 4;
  CHECK(kLearner.create(host.services(), &config, &out, err, sizeof err) == AIDRL_E_INVALID_ARG);
  CHECK_THAT(std::string(err), Contains("aidrl_learner_config has struct_size 4, below the"));
  CHECK(learner_calls.created == 0);
}

TEST_CASE("learner act and observe check lengths against n_obs and n_action", "[sdk][table][learner]") {
  learner_calls = LearnerCalls{};
  CreatedLearner t;
  CHECK(kLearner.act(t.l, t.obs, 2, 1, t.action, 2) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "obs: length 2, expected 3");
  CHECK(kLearner.act(t.l, t.obs, 3, 1, t.action, 3) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "action: length 3, expected 2");
  CHECK(kLearner.act(t.l, nullptr, 3, 1, t.action, 2) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "obs is NULL");
  CHECK(kLearner.act(t.l, t.obs, 3, 1, nullptr, 2) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "action is NULL");
  CHECK(learner_calls.acts == 0);
  REQUIRE(t.act(true) == AIDRL_OK);
  CHECK(t.action[1] == 0.5);
  CHECK(kLearner.observe(t.l, 0.0, t.obs, 4, 0, 0) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "next_obs: length 4, expected 3");
  CHECK(kLearner.observe(t.l, 0.0, nullptr, 3, 0, 0) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "next_obs is NULL");
  CHECK(learner_calls.observes == 0);
  CHECK(t.observe() == AIDRL_OK);  // the rejected calls left the transition open
  CHECK(learner_calls.observes == 1);
}

TEST_CASE("learner observe without an open transition is AIDRL_E_BAD_STATE", "[sdk][table][learner]") {
  learner_calls = LearnerCalls{};
  CreatedLearner t;
  const auto refused = [&] {
    const bool bad_state = t.observe() == AIDRL_E_BAD_STATE;
    return bad_state && t.last_error().find("act with explore = 1") != std::string::npos;
  };
  CHECK(refused());  // nothing acted yet
  REQUIRE(t.act(false) == AIDRL_OK);
  CHECK(refused());  // a deterministic act opens nothing
  REQUIRE(t.act(true) == AIDRL_OK);
  CHECK(t.observe() == AIDRL_OK);
  CHECK(refused());  // one observe per exploring act
  REQUIRE(t.act(true) == AIDRL_OK);
  REQUIRE(t.act(false) == AIDRL_OK);
  CHECK(t.observe() == AIDRL_OK);  // a deterministic act in between keeps it open
  REQUIRE(t.act(true) == AIDRL_OK);
  REQUIRE(kLearner.update(t.l, nullptr) == AIDRL_OK);
  CHECK(refused());  // update drops an open transition
  REQUIRE(t.act(true) == AIDRL_OK);
  const char blob[4] = {'L', 'R', 'N', '1'};
  REQUIRE(kLearner.load_state(t.l, blob, sizeof blob) == AIDRL_OK);
  CHECK(refused());  // so does load_state
  learner_calls.act_fault = Fault::error;
  CHECK(t.act(true) == AIDRL_E_IO);
  CHECK(refused());  // a failed exploring act opens nothing
  CHECK(learner_calls.observes == 2);
}

TEST_CASE("learner state functions refuse NULLs and a save_state that overruns", "[sdk][table][learner]") {
  learner_calls = LearnerCalls{};
  CreatedLearner t;
  uint64_t bytes = 0, written = 99;
  char buf[8] = {};
  CHECK(kLearner.state_size(t.l, nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "bytes is NULL");
  CHECK(kLearner.state_size(t.l, &bytes) == AIDRL_OK);
  CHECK(bytes == 4);
  CHECK(kLearner.save_state(t.l, nullptr, 8, &written) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "buf is NULL");
  CHECK(kLearner.save_state(t.l, buf, 8, nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "written is NULL");
  CHECK(kLearner.save_state(t.l, buf, 2, &written) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "capacity 2, needs 4");
  CHECK(written == 0);
  CHECK(kLearner.save_state(t.l, buf, 8, &written) == AIDRL_OK);
  CHECK(written == 4);
  CHECK(std::string(buf, 4) == "LRN1");
  learner_calls.report_written = 9;  // a learner that claims more than the buffer holds
  CHECK(kLearner.save_state(t.l, buf, 8, &written) == AIDRL_E_INTERNAL);
  CHECK_THAT(t.last_error(), Contains("9 bytes written into a buffer of 8"));
  CHECK(kLearner.load_state(t.l, nullptr, 4) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "buf is NULL");
  CHECK(learner_calls.loads == 0);
  CHECK(kLearner.load_state(t.l, nullptr, 0) == AIDRL_OK);  // an empty blob is the learner's to judge
  CHECK(learner_calls.loads == 1);
  CHECK(kLearner.save_state(t.l, nullptr, 0, &written) == AIDRL_E_INVALID_ARG);
  CHECK(t.last_error() == "capacity 0, needs 4");  // the learner's own refusal
  CHECK(kLearner.update(nullptr, nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(std::string(kLearner.last_error(nullptr)) == "the instance is NULL");
}
