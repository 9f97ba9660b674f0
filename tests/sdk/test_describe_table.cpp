// describe_law and describe_policy (ABI 1.2) in prior_api<>() and
// learner_api<>(): detected only where the class has them, the host's
// struct checked and filled member by member, exceptions mapped with the
// host's struct left alone; and the two SDK holders, LawDescription and
// PolicyDescription (column-major float in, row-major double out).
#include "fake_host.hpp"
#include "probes.hpp"

#include <aidrl/sdk/law_description.hpp>
#include <aidrl/sdk/plugin_table.hpp>
#include <aidrl/sdk/policy_description.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using sdk_test::FakeHost;
using sdk_test::Fault;

namespace {

Fault describe_fault = Fault::none;

/** A P law u = 2*(r - y) + 1 on each of the plant's loops. */
class DescribedPrior {
 public:
  DescribedPrior(const aidrl_host *, const aidrl_plant_info &plant) : n_(plant.n_input) {}
  void reset() {}
  void compute(const double *, const double *, const double *, double *) {}
  void describe_law(aidrl_prior_law &law) {
    sdk_test::raise(describe_fault);
    d_.pairing.assign(n_, 0.0);
    for (uint32_t k = 0; k < n_; ++k) d_.pairing[k] = k;
    d_.kp.assign(n_, 2.0);
    d_.ki.assign(n_, 0.0);
    d_.u0.assign(n_, 1.0);
    d_.u_min.assign(n_, -HUGE_VAL);
    d_.u_max.assign(n_, HUGE_VAL);
    d_.sample_time_s = 0.5;
    d_.fill(law);
  }

 private:
  uint32_t n_;
  aidrl::sdk::LawDescription d_;
};

class PlainPrior {
 public:
  PlainPrior(const aidrl_host *, const aidrl_plant_info &) {}
  void reset() {}
  void compute(const double *, const double *, const double *, double *) {}
};

/** The learner calls every table needs. */
class PlainLearner {
 public:
  PlainLearner(const aidrl_host *, const aidrl_learner_config &) {}
  uint32_t n_obs() const { return 3; }
  uint32_t n_action() const { return 2; }
  void act(const double *, bool, double *) {}
  void observe(double, const double *, bool, bool) {}
  void update(aidrl_learner_stats *) {}
  uint64_t state_size() { return 0; }
  uint64_t save_state(void *, uint64_t) { return 0; }
  void load_state(const void *, uint64_t) {}
};

/** 3 -> 2 (tanh) -> 2 (identity), the second layer the top two rows of a
 *  4 x 2 column-major float matrix (a mean head over a log-std head). */
class DescribedLearner : public PlainLearner {
 public:
  using PlainLearner::PlainLearner;
  void describe_policy(aidrl_policy_network &policy) {
    sdk_test::raise(describe_fault);
    const float w1[6] = {1, 2, 3, 4, 5, 6};  // W1 = [1 3 5; 2 4 6]
    const float b1[2] = {0.5f, -0.5f};
    const float w2[8] = {1, 2, 90, 91, 3, 4, 92, 93};  // top rows [1 3; 2 4]
    const float b2[4] = {0.25f, 0.75f, 99, 99};
    d_.clear();
    d_.add_layer(3, 2, w1, 2, b1, AIDRL_ACTIVATION_TANH);
    d_.add_layer(2, 2, w2, 4, b2, AIDRL_ACTIVATION_IDENTITY);
    d_.fill(policy, AIDRL_PRECISION_FLOAT32);
  }

 private:
  aidrl::sdk::PolicyDescription d_;
};

constexpr aidrl_prior_api kDescribed = aidrl::sdk::prior_api<DescribedPrior>();
constexpr aidrl_prior_api kPlain = aidrl::sdk::prior_api<PlainPrior>();
constexpr aidrl_learner_api kDescribedLearner = aidrl::sdk::learner_api<DescribedLearner>();
constexpr aidrl_learner_api kPlainLearner = aidrl::sdk::learner_api<PlainLearner>();

aidrl_plant_info plant_2_2() {
  aidrl_plant_info info{};
  info.struct_size = sizeof info;
  info.n_state = 2;
  info.n_output = 2;
  info.n_input = 2;
  info.sample_time_s = 0.5;
  return info;
}

}  // namespace

TEST_CASE("describe_law and describe_policy are detected", "[sdk][table][describe]") {
  CHECK(kDescribed.describe_law != nullptr);
  CHECK(kPlain.describe_law == nullptr);
  CHECK(kDescribedLearner.describe_policy != nullptr);
  CHECK(kPlainLearner.describe_policy == nullptr);
}

TEST_CASE("describe_law fills the host's struct as far as it reaches", "[sdk][table][describe]") {
  describe_fault = Fault::none;
  FakeHost host;
  const aidrl_plant_info plant = plant_2_2();
  aidrl_prior *p = nullptr;
  REQUIRE(kDescribed.create(host.services(), &plant, &p, nullptr, 0) == AIDRL_OK);

  aidrl_prior_law law{};
  law.struct_size = sizeof law;
  REQUIRE(kDescribed.describe_law(p, &law) == AIDRL_OK);
  CHECK(law.struct_size == sizeof law);
  CHECK(law.form == AIDRL_LAW_PI_LOOPS);
  REQUIRE(law.n_loops == 2);
  CHECK(law.pairing[1] == 1.0);
  CHECK(law.kp[0] == 2.0);
  CHECK(law.u_max[1] == HUGE_VAL);
  CHECK(law.start_input == nullptr);  // an empty start_input is none
  CHECK(law.sample_time_s == 0.5);

  // A struct that stops inside clamp, below the 1.2 size: refused, nothing written.
  unsigned char bytes[sizeof(aidrl_prior_law)];
  std::memset(bytes, 0xA5, sizeof bytes);
  auto *cut = reinterpret_cast<aidrl_prior_law *>(bytes);
  cut->struct_size = static_cast<uint32_t>(offsetof(aidrl_prior_law, clamp) + 2);
  CHECK(kDescribed.describe_law(p, cut) == AIDRL_E_INVALID_ARG);
  CHECK(bytes[offsetof(aidrl_prior_law, form)] == 0xA5);

  for (const sdk_test::FaultCase &c : sdk_test::kFaultCases) {
    describe_fault = c.fault;
    aidrl_prior_law untouched{};
    untouched.struct_size = sizeof untouched;
    untouched.n_loops = 77;
    CHECK(kDescribed.describe_law(p, &untouched) == c.status);
    CHECK(std::string(kDescribed.last_error(p)) == c.text);
    CHECK(untouched.n_loops == 77);
    CHECK(untouched.kp == nullptr);
  }
  describe_fault = Fault::none;
  CHECK(kDescribed.describe_law(nullptr, &law) == AIDRL_E_INVALID_ARG);
  kDescribed.destroy(p);
}

TEST_CASE("describe_policy lays column-major float layers out row-major in doubles",
          "[sdk][table][describe]") {
  describe_fault = Fault::none;
  FakeHost host;
  aidrl_learner_config config{};
  config.struct_size = sizeof config;
  config.n_obs = 3;
  config.n_action = 2;
  aidrl_learner *l = nullptr;
  REQUIRE(kDescribedLearner.create(host.services(), &config, &l, nullptr, 0) == AIDRL_OK);

  aidrl_policy_network policy{};
  policy.struct_size = sizeof policy;
  REQUIRE(kDescribedLearner.describe_policy(l, &policy) == AIDRL_OK);
  CHECK(policy.precision == AIDRL_PRECISION_FLOAT32);
  REQUIRE(policy.n_layers == 2);
  const aidrl_dense_layer &first = *policy.layers[0];
  const aidrl_dense_layer &second = *policy.layers[1];
  CHECK(first.struct_size == sizeof(aidrl_dense_layer));
  CHECK((first.n_in == 3 && first.n_out == 2 && first.activation == AIDRL_ACTIVATION_TANH));
  CHECK(std::vector<double>(first.weights, first.weights + 6) == std::vector<double>{1, 3, 5, 2, 4, 6});
  CHECK(std::vector<double>(first.bias, first.bias + 2) == std::vector<double>{0.5, -0.5});
  CHECK((second.n_in == 2 && second.n_out == 2 && second.activation == AIDRL_ACTIVATION_IDENTITY));
  CHECK(std::vector<double>(second.weights, second.weights + 4) == std::vector<double>{1, 3, 2, 4});
  CHECK(std::vector<double>(second.bias, second.bias + 2) == std::vector<double>{0.25, 0.75});

  describe_fault = Fault::bad_alloc;
  aidrl_policy_network untouched{};
  untouched.struct_size = sizeof untouched;
  CHECK(kDescribedLearner.describe_policy(l, &untouched) == AIDRL_E_NOMEM);
  CHECK(std::string(kDescribedLearner.last_error(l)) == "out of memory");
  CHECK(untouched.n_layers == 0);
  CHECK(untouched.layers == nullptr);
  describe_fault = Fault::none;
  kDescribedLearner.destroy(l);
}
