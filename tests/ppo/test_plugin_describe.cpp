// describe_policy() of the PPO plugin through its C table (plugin.h, ABI
// 1.2): the actor MLP with the configured hidden activation and a linear
// head in float32, whose output matches act(explore = 0) on random
// observations, fresh and after an update; and the refused calls.
// The GEMM's hidden tanh is a fast approximation, the reference's is
// std::tanh: the measured gap is a few float roundings, far below 1e-6.
#include "support/policy_description_checks.hpp"

#include <aidrl/core/plugin_host.hpp>
#include <aidrl/plugin.h>

#include <catch2/catch.hpp>
#include <string>
#include <vector>

namespace {

using aidrl::PluginHost;

constexpr uint32_t kObs = 3, kAction = 2;

aidrl_learner_config config() {
  aidrl_learner_config c{};
  c.struct_size = sizeof c;
  c.n_obs = kObs;
  c.n_action = kAction;
  c.residual = 0;  // a nonzero mean head from the start
  c.seed = 5;
  c.steps_per_update = 200;
  return c;
}

}  // namespace

TEST_CASE("plugin: describe_policy matches act(explore = 0), fresh and trained", "[plugin][describe]") {
  const std::string activation = GENERATE("tanh", "relu");
  const std::string hidden = GENERATE("64, 64", "128, 128, 128");
  INFO("activation = " << activation << ", hidden_sizes = " << hidden);
  PluginHost host(AIDRL_PPO_PLUGIN_PATH);
  host.set("activation", activation);
  host.set("hidden_sizes", hidden);
  host.set("epochs", 2.0);
  host.set("policy_head_gain", 1.0);  // an action of order 1, not 0.01
  const aidrl::LearnerInstance learner = host.create_learner(config());
  REQUIRE(learner.status() == AIDRL_OK);

  const aidrl_policy_network policy = aidrl_test::describe_policy(learner);
  CHECK(policy.struct_size == sizeof policy);
  CHECK(policy.precision == AIDRL_PRECISION_FLOAT32);
  CHECK(policy.reserved0 == 0);
  const aidrl_test::PolicyShape shape = aidrl_test::shape_of(policy);
  const int32_t act = activation == "tanh" ? AIDRL_ACTIVATION_TANH : AIDRL_ACTIVATION_RELU;
  if (hidden == "64, 64") {
    CHECK(shape.widths == std::vector<uint32_t>{kObs, 64, 64, kAction});
    CHECK(shape.activations == std::vector<int32_t>{act, act, AIDRL_ACTIVATION_IDENTITY});
  } else {
    CHECK(shape.widths == std::vector<uint32_t>{kObs, 128, 128, 128, kAction});
    CHECK(shape.activations == std::vector<int32_t>{act, act, act, AIDRL_ACTIVATION_IDENTITY});
  }

  const double largest_fresh = aidrl_test::largest_action(learner, kObs, kAction);
  CHECK(largest_fresh > 0.05);
  const double fresh = aidrl_test::max_difference(learner, kObs, kAction);
  CHECK(fresh < 1e-6);
  aidrl_test::train_a_little(learner, kObs, kAction);
  CHECK(aidrl_test::largest_action(learner, kObs, kAction) != largest_fresh);  // the weights moved
  const double trained = aidrl_test::max_difference(learner, kObs, kAction);
  CHECK(trained < 1e-6);
}

TEST_CASE("plugin: describe_policy refuses a NULL or too small struct and writes nothing",
          "[plugin][describe]") {
  PluginHost host(AIDRL_PPO_PLUGIN_PATH);
  host.set("hidden_sizes", "16");
  const aidrl::LearnerInstance learner = host.create_learner(config());
  REQUIRE(learner.status() == AIDRL_OK);
  aidrl_test::check_refused_policy_structs(learner);
}
