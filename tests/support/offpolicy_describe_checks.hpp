// The describe_policy() checks SAC and TD3 share (their policies have the
// same shape: hidden layers of the configured activation, a tanh output),
// run through the plugin's C table by tests/sac and tests/td3.
#ifndef AIDRL_TESTS_SUPPORT_OFFPOLICY_DESCRIBE_CHECKS_HPP
#define AIDRL_TESTS_SUPPORT_OFFPOLICY_DESCRIBE_CHECKS_HPP

#include "support/policy_description_checks.hpp"

#include <aidrl/core/plugin_host.hpp>
#include <aidrl/plugin.h>

#include <catch2/catch.hpp>
#include <string>
#include <vector>

namespace aidrl_test {

inline constexpr uint32_t kDescribeObs = 3, kDescribeAction = 2;

inline aidrl_learner_config describe_config() {
  aidrl_learner_config c{};
  c.struct_size = sizeof c;
  c.n_obs = kDescribeObs;
  c.n_action = kDescribeAction;
  c.residual = 0;  // a nonzero mean action from the start
  c.seed = 5;
  c.steps_per_update = 200;
  return c;
}

/** The description of the plugin at path, with hidden activation
 *  `activation`, matches act(explore = 0) fresh and after a little training. */
inline void check_offpolicy_description(const char *path, const std::string &activation) {
  aidrl::PluginHost host(path);
  host.set("activation", activation);
  host.set("hidden_sizes", "32, 32");  // keep the test fast
  host.set("batch_size", 64.0);
  host.set("learning_starts", 50.0);
  const aidrl::LearnerInstance learner = host.create_learner(describe_config());
  REQUIRE(learner.status() == AIDRL_OK);

  const aidrl_policy_network policy = describe_policy(learner);
  CHECK(policy.struct_size == sizeof policy);
  CHECK(policy.precision == AIDRL_PRECISION_FLOAT32);
  const PolicyShape shape = shape_of(policy);
  const int32_t act = activation == "tanh" ? AIDRL_ACTIVATION_TANH : AIDRL_ACTIVATION_RELU;
  CHECK(shape.widths == std::vector<uint32_t>{kDescribeObs, 32, 32, kDescribeAction});
  CHECK(shape.activations == std::vector<int32_t>{act, act, AIDRL_ACTIVATION_TANH});

  const double largest_fresh = largest_action(learner, kDescribeObs, kDescribeAction);
  CHECK(largest_fresh > 0.01);
  CHECK(max_difference(learner, kDescribeObs, kDescribeAction) < 1e-6);
  train_a_little(learner, kDescribeObs, kDescribeAction);
  CHECK(largest_action(learner, kDescribeObs, kDescribeAction) != largest_fresh);  // the weights moved
  CHECK(max_difference(learner, kDescribeObs, kDescribeAction) < 1e-6);
}

/** describe_policy of the plugin at path refuses a NULL or too small struct. */
inline void check_offpolicy_refusals(const char *path) {
  aidrl::PluginHost host(path);
  host.set("hidden_sizes", "16");
  const aidrl::LearnerInstance learner = host.create_learner(describe_config());
  REQUIRE(learner.status() == AIDRL_OK);
  check_refused_policy_structs(learner);
}

}  // namespace aidrl_test

#endif  // AIDRL_TESTS_SUPPORT_OFFPOLICY_DESCRIBE_CHECKS_HPP
