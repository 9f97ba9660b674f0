// describe_policy() of the TD3 plugin through its C table (plugin.h, ABI
// 1.2): the actor MLP with the configured hidden activation and tanh on its output, in float32, whose output
// matches act(explore = 0) on random observations, fresh and after training a little; and the refused calls.
// The checks themselves are shared with the other off-policy learner
// (tests/support/offpolicy_describe_checks.hpp).
#include "support/offpolicy_describe_checks.hpp"

#include <catch2/catch.hpp>
#include <string>

TEST_CASE("plugin: describe_policy matches act(explore = 0), fresh and trained", "[td3][plugin][describe]") {
  const std::string activation = GENERATE("tanh", "relu");
  INFO("activation = " << activation);
  aidrl_test::check_offpolicy_description(AIDRL_TD3_PLUGIN_PATH, activation);
}

TEST_CASE("plugin: describe_policy refuses a NULL or too small struct and writes nothing",
          "[td3][plugin][describe]") {
  aidrl_test::check_offpolicy_refusals(AIDRL_TD3_PLUGIN_PATH);
}
