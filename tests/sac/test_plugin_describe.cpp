// describe_policy() of the SAC plugin through its C table (plugin.h, ABI
// 1.2): the actor's hidden layers with the configured activation, then the mean head (the first n_action rows
// of the output layer, which stacks the log-std head below it) with tanh, in float32, whose output matches
// act(explore = 0) on random observations, fresh and after training a little; and the refused calls.
// The checks themselves are shared with the other off-policy learner
// (tests/support/offpolicy_describe_checks.hpp).
#include "support/offpolicy_describe_checks.hpp"

#include <catch2/catch.hpp>
#include <string>

TEST_CASE("plugin: describe_policy matches act(explore = 0), fresh and trained", "[sac][plugin][describe]") {
  const std::string activation = GENERATE("tanh", "relu");
  INFO("activation = " << activation);
  aidrl_test::check_offpolicy_description(AIDRL_SAC_PLUGIN_PATH, activation);
}

TEST_CASE("plugin: describe_policy refuses a NULL or too small struct and writes nothing",
          "[sac][plugin][describe]") {
  aidrl_test::check_offpolicy_refusals(AIDRL_SAC_PLUGIN_PATH);
}
