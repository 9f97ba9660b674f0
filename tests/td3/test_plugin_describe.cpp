// describe_policy() of the TD3 plugin through its C table (plugin.h, ABI
// 1.2): the actor MLP with the configured hidden activation and tanh on its output, in float32, whose output
// matches act(explore = 0) on random observations, fresh and after training a little; and the refused calls.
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
  c.residual = 0;  // a nonzero mean action from the start
  c.seed = 5;
  c.steps_per_update = 200;
  return c;
}

}  // namespace

TEST_CASE("plugin: describe_policy matches act(explore = 0), fresh and trained", "[td3][plugin][describe]") {
  const std::string activation = GENERATE("tanh", "relu");
  INFO("activation = " << activation);
  PluginHost host(AIDRL_TD3_PLUGIN_PATH);
  host.set("activation", activation);
  host.set("hidden_sizes", "32, 32");  // keep the test fast
  host.set("batch_size", 64.0);
  host.set("learning_starts", 50.0);
  const aidrl::LearnerInstance learner = host.create_learner(config());
  REQUIRE(learner.status() == AIDRL_OK);

  const aidrl_policy_network policy = aidrl_test::describe_policy(learner);
  CHECK(policy.struct_size == sizeof policy);
  CHECK(policy.precision == AIDRL_PRECISION_FLOAT32);
  const aidrl_test::PolicyShape shape = aidrl_test::shape_of(policy);
  const int32_t act = activation == "tanh" ? AIDRL_ACTIVATION_TANH : AIDRL_ACTIVATION_RELU;
  CHECK(shape.widths == std::vector<uint32_t>{kObs, 32, 32, kAction});
  CHECK(shape.activations == std::vector<int32_t>{act, act, AIDRL_ACTIVATION_TANH});

  const double largest_fresh = aidrl_test::largest_action(learner, kObs, kAction);
  CHECK(largest_fresh > 0.01);
  const double fresh = aidrl_test::max_difference(learner, kObs, kAction);
  CHECK(fresh < 1e-6);
  aidrl_test::train_a_little(learner, kObs, kAction);
  CHECK(aidrl_test::largest_action(learner, kObs, kAction) != largest_fresh);  // the weights moved
  const double trained = aidrl_test::max_difference(learner, kObs, kAction);
  CHECK(trained < 1e-6);
}

TEST_CASE("plugin: describe_policy refuses a NULL or too small struct and writes nothing",
          "[td3][plugin][describe]") {
  PluginHost host(AIDRL_TD3_PLUGIN_PATH);
  host.set("hidden_sizes", "16");
  const aidrl::LearnerInstance learner = host.create_learner(config());
  REQUIRE(learner.status() == AIDRL_OK);
  aidrl_test::check_refused_policy_structs(learner);
}
