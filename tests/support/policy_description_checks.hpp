// The checks every learner plugin's describe_policy() (plugin.h, ABI 1.2)
// goes through in its own test folder, on an instance the one plugin host
// created: the description's shape, its output against act(explore = 0) on
// random observations (description_reference.hpp runs it), and the refused
// calls. Header-only, for Catch2 test files; include as
// "support/policy_description_checks.hpp".
#ifndef AIDRL_TESTS_SUPPORT_POLICY_DESCRIPTION_CHECKS_HPP
#define AIDRL_TESTS_SUPPORT_POLICY_DESCRIPTION_CHECKS_HPP

#include "support/description_reference.hpp"

#include <aidrl/core/plugin_host.hpp>
#include <aidrl/plugin.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace aidrl_test {

/** The policy of learner through the table; REQUIREs success. */
inline aidrl_policy_network describe_policy(const aidrl::LearnerInstance &learner) {
  aidrl_policy_network policy{};
  policy.struct_size = sizeof policy;
  REQUIRE(learner.api().describe_policy != nullptr);
  const aidrl_status s = learner.api().describe_policy(learner.get(), &policy);
  INFO(learner.last_error());
  REQUIRE(s == AIDRL_OK);
  return policy;
}

/** The layers' widths from the input (n_in of the first, then each n_out)
 *  and their activations, with every layer's struct checked. */
struct PolicyShape {
  std::vector<uint32_t> widths;
  std::vector<int32_t> activations;
};
inline PolicyShape shape_of(const aidrl_policy_network &policy) {
  REQUIRE(policy.n_layers >= 1);
  REQUIRE(policy.layers != nullptr);
  PolicyShape s;
  for (uint32_t l = 0; l < policy.n_layers; ++l) {
    const aidrl_dense_layer *layer = policy.layers[l];
    REQUIRE(layer != nullptr);
    CHECK(layer->struct_size == sizeof(aidrl_dense_layer));
    REQUIRE(layer->weights != nullptr);
    REQUIRE(layer->bias != nullptr);
    if (l == 0) s.widths.push_back(layer->n_in);
    CHECK(layer->n_in == s.widths.back());
    s.widths.push_back(layer->n_out);
    s.activations.push_back(layer->activation);
  }
  return s;
}

/** max |act(obs, explore = 0) - description(obs)| over count observations
 *  drawn uniformly from [-2, 2]^n_obs. */
inline double max_difference(const aidrl::LearnerInstance &learner, uint32_t n_obs, uint32_t n_action,
                             int count = 200, uint64_t seed = 11) {
  const aidrl_policy_network policy = describe_policy(learner);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-2.0, 2.0);
  std::vector<double> obs(n_obs), action(n_action);
  double max_diff = 0.0;
  for (int t = 0; t < count; ++t) {
    for (double &o : obs) o = uniform(rng);
    REQUIRE(learner.api().act(learner.get(), obs.data(), n_obs, 0, action.data(), n_action) == AIDRL_OK);
    const std::vector<double> expected = policy_reference(policy, obs.data());
    REQUIRE(expected.size() == n_action);
    for (uint32_t d = 0; d < n_action; ++d) max_diff = std::max(max_diff, std::fabs(action[d] - expected[d]));
  }
  return max_diff;
}

/** The largest |action| of act(explore = 0) over a few observations: a
 *  policy that is not all zeros makes the comparison mean something. */
inline double largest_action(const aidrl::LearnerInstance &learner, uint32_t n_obs, uint32_t n_action) {
  std::vector<double> obs(n_obs), action(n_action);
  double largest = 0.0;
  for (int t = 0; t < 20; ++t) {
    for (uint32_t i = 0; i < n_obs; ++i) obs[i] = std::sin(1.7 * t + i);
    REQUIRE(learner.api().act(learner.get(), obs.data(), n_obs, 0, action.data(), n_action) == AIDRL_OK);
    for (const double a : action) largest = std::max(largest, std::fabs(a));
  }
  return largest;
}

/** steps exploring transitions on a small tracking task, episodes of 50
 *  steps, then one update(). */
inline void train_a_little(const aidrl::LearnerInstance &learner, uint32_t n_obs, uint32_t n_action,
                           int steps = 200) {
  const aidrl_learner_api &a = learner.api();
  std::vector<double> obs(n_obs, 0.3), action(n_action);
  for (int t = 0; t < steps; ++t) {
    REQUIRE(a.act(learner.get(), obs.data(), n_obs, 1, action.data(), n_action) == AIDRL_OK);
    obs[0] = 0.9 * obs[0] + 0.1 * action[0];
    for (uint32_t i = 1; i < n_obs; ++i) obs[i] = std::sin(0.1 * t + i);
    const double reward = -std::fabs(obs[0] - obs[n_obs - 1]);
    REQUIRE(a.observe(learner.get(), reward, obs.data(), n_obs, 0, (t + 1) % 50 == 0) == AIDRL_OK);
  }
  aidrl_learner_stats stats{};
  stats.struct_size = sizeof stats;
  REQUIRE(a.update(learner.get(), &stats) == AIDRL_OK);
}

/** NULL and too small structs are refused with nothing written; an ABI 1.2
 *  struct without reserved0 and a later host's larger one get exactly the
 *  members they cover. */
inline void check_refused_policy_structs(const aidrl::LearnerInstance &learner) {
  const aidrl_learner_api &a = learner.api();
  CHECK(a.describe_policy(learner.get(), nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(learner.last_error() == "policy is NULL");
  CHECK(a.describe_policy(nullptr, nullptr) == AIDRL_E_INVALID_ARG);

  SentinelStruct<aidrl_policy_network> small(AIDRL_POLICY_NETWORK_SIZE_V1_2 - 4);
  CHECK(a.describe_policy(learner.get(), small.get()) == AIDRL_E_INVALID_ARG);
  CHECK(learner.last_error() == "aidrl_policy_network has struct_size " +
                                    std::to_string(AIDRL_POLICY_NETWORK_SIZE_V1_2 - 4) + ", below the " +
                                    std::to_string(AIDRL_POLICY_NETWORK_SIZE_V1_2) +
                                    " bytes of ABI 1.2 (a host sets it to its own sizeof)");
  CHECK(small.get()->struct_size == AIDRL_POLICY_NETWORK_SIZE_V1_2 - 4);
  CHECK(small.untouched(sizeof(uint32_t)));

  SentinelStruct<aidrl_policy_network> exact(AIDRL_POLICY_NETWORK_SIZE_V1_2);
  REQUIRE(a.describe_policy(learner.get(), exact.get()) == AIDRL_OK);
  CHECK(exact.get()->struct_size == AIDRL_POLICY_NETWORK_SIZE_V1_2);
  CHECK(exact.get()->precision == AIDRL_PRECISION_FLOAT32);
  CHECK(exact.untouched(AIDRL_POLICY_NETWORK_SIZE_V1_2));

  SentinelStruct<aidrl_policy_network> larger(
      static_cast<uint32_t>(SentinelStruct<aidrl_policy_network>::kBytes));
  REQUIRE(a.describe_policy(learner.get(), larger.get()) == AIDRL_OK);
  CHECK(larger.get()->reserved0 == 0);
  CHECK(larger.get()->n_layers >= 1);
  CHECK(larger.untouched(sizeof(aidrl_policy_network)));
}

}  // namespace aidrl_test

#endif  // AIDRL_TESTS_SUPPORT_POLICY_DESCRIPTION_CHECKS_HPP
