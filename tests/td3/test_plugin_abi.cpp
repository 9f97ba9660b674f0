// The plugin through its C table only: the built aidrl_td3.so loaded by the
// one plugin host (aidrl::PluginHost, as the core loads it), its descriptor
// and schema checked, one learner driven with the schema's defaults (plus
// overrides, validated by the host as a manifest's), and the messages of
// refused calls.
#include <aidrl/core/errors.hpp>
#include <aidrl/core/plugin_host.hpp>
#include <aidrl/plugin.h>

#include "support/learner_table_checks.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace {

using aidrl::PluginHost;
using aidrl_test::check_refused;
using aidrl_test::learner_config;

}  // namespace

TEST_CASE("plugin: descriptor and parameter schema with SB3's TD3 defaults", "[td3][plugin]") {
  PluginHost host(AIDRL_TD3_PLUGIN_PATH);
  const std::set<std::string> expected = {"learning_rate",
                                          "adam_eps",
                                          "buffer_size",
                                          "learning_starts",
                                          "batch_size",
                                          "tau",
                                          "gamma",
                                          "train_freq",
                                          "gradient_steps",
                                          "policy_delay",
                                          "target_policy_noise",
                                          "target_noise_clip",
                                          "hidden_sizes",
                                          "activation",
                                          "exploration_noise",
                                          "exploration_std",
                                          "residual_init",
                                          "critic_warmup_steps"};
  aidrl_test::check_learner_descriptor(host.descriptor(), "td3", expected);
  const aidrl::ParamSet &p = host.params();
  CHECK(p.real("learning_rate") == 1e-3);
  CHECK(p.real("adam_eps") == 1e-8);
  CHECK(p.real("buffer_size") == 1e6);
  CHECK(p.real("learning_starts") == 100);
  CHECK(p.real("batch_size") == 100);
  CHECK(p.real("tau") == 0.005);
  CHECK(p.real("gamma") == 0.99);
  CHECK(p.text("train_freq") == "update");
  CHECK(p.real("gradient_steps") == -1);
  CHECK(p.real("policy_delay") == 2);
  CHECK(p.real("target_policy_noise") == 0.2);
  CHECK(p.real("target_noise_clip") == 0.5);
  CHECK(p.list("hidden_sizes") == std::vector<double>{400, 300});
  CHECK(p.text("activation") == "relu");
  CHECK(p.text("exploration_noise") == "gaussian");
  CHECK(p.real("exploration_std") == 0.1);
  CHECK(p.text("residual_init") == "auto");
  CHECK(p.real("critic_warmup_steps") == 0);
}

TEST_CASE("plugin: create, act, observe, update, save and load through the table", "[td3][plugin]") {
  PluginHost host(AIDRL_TD3_PLUGIN_PATH);
  const aidrl_learner_api &a = host.learner_api();
  host.set("hidden_sizes", "32, 32");  // keep the test fast
  host.set("learning_starts", 50.0);
  const aidrl::LearnerInstance first = host.create_learner(learner_config());
  REQUIRE(first.status() == AIDRL_OK);
  aidrl_learner *const l = first.get();
  aidrl_learner_stats stats{};
  stats.struct_size = sizeof stats;
  REQUIRE(a.update(l, &stats) == AIDRL_OK);  // nothing collected: statistics of no step
  REQUIRE(stats.count == 7);
  CHECK(std::string(stats.names[3]) == "n_gradient_steps");
  CHECK(stats.values[3] == 0.0);

  double obs[3] = {0.2, -0.1, 0.5}, action = 1.0;
  CHECK(a.act(l, obs, 3, 0, &action, 1) == AIDRL_OK);
  CHECK(action == 0.0);  // residual: zero actor output
  for (int t = 0; t < 200; ++t) {
    REQUIRE(a.act(l, obs, 3, 1, &action, 1) == AIDRL_OK);
    obs[0] = 0.9 * obs[0] + 0.1 * action;
    REQUIRE(a.observe(l, -std::fabs(obs[0] - obs[2]), obs, 3, 0, (t + 1) % 50 == 0) == AIDRL_OK);
  }
  REQUIRE(a.update(l, &stats) == AIDRL_OK);
  CHECK(std::string(stats.names[0]) == "critic_loss");
  CHECK(stats.values[3] == 200.0);  // gradient_steps -1: one per transition
  CHECK(stats.values[4] == 100.0);  // policy_delay 2
  CHECK(stats.values[5] == 200.0);  // buffer_size
  CHECK(std::string(stats.names[6]) == "update_ms");

  uint64_t size = 0, written = 0;
  REQUIRE(a.state_size(l, &size) == AIDRL_OK);
  std::vector<uint8_t> small(size - 1);
  CHECK(a.save_state(l, small.data(), size - 1, &written) == AIDRL_E_INVALID_ARG);
  CHECK(std::string(a.last_error(l)) == "capacity " + std::to_string(size - 1) + " bytes, the state needs " +
                                            std::to_string(size) + "; size the buffer with state_size");
  const aidrl_test::SavedState saved = aidrl_test::check_state_blob(a, l, obs);
  CHECK(a.load_state(l, saved.blob.data(), 3) == AIDRL_E_FORMAT);
  CHECK(std::string(a.last_error(l)) == "the state is truncated: 3 bytes is shorter than any TD3 state");
  // Then a second instance: training moved the actor off zero.
  aidrl_test::check_state_transfers(host, saved, obs);
}

TEST_CASE("plugin: refused calls and parameters say what is wrong", "[td3][plugin]") {
  PluginHost host(AIDRL_TD3_PLUGIN_PATH);
  host.set("hidden_sizes", "16");
  const aidrl::LearnerInstance learner = host.create_learner(learner_config());
  REQUIRE(learner.status() == AIDRL_OK);
  const aidrl_learner_api &a = learner.api();
  aidrl_learner *const l = learner.get();
  double obs[3] = {0.1, 0.2, 0.3}, action = 0;
  CHECK(a.act(l, obs, 2, 1, &action, 1) == AIDRL_E_INVALID_ARG);
  CHECK(learner.last_error() == "obs: length 2, expected 3");
  obs[1] = NAN;
  CHECK(a.act(l, obs, 3, 1, &action, 1) == AIDRL_E_INVALID_ARG);
  CHECK(learner.last_error() == "obs[1] = nan is not finite; observations must be finite numbers");
  obs[1] = 0.2;
  CHECK(a.observe(l, 0.0, obs, 3, 0, 0) == AIDRL_E_BAD_STATE);
  REQUIRE(a.act(l, obs, 3, 1, &action, 1) == AIDRL_OK);
  CHECK(a.observe(l, INFINITY, obs, 3, 0, 0) == AIDRL_E_INVALID_ARG);
  CHECK(learner.last_error() == "reward = inf is not finite; rewards must be finite numbers");
  CHECK(a.observe(l, -1.0, obs, 3, 0, 0) == AIDRL_OK);

  const std::vector<aidrl::LogLine> lines = host.log().lines();
  REQUIRE(lines.size() == 2);  // the kernel path, then the parameters
  CHECK(lines[0].text.rfind("GEMM kernel path ", 0) == 0);
  CHECK(lines[1].text == "275 trainable parameters, actor output initialised to zero");

  const auto refused = [&](const char *name, const char *text) { check_refused(host, name, text); };
  refused("train_freq", "episode");
  refused("exploration_noise", "ou");
  refused("gradient_steps", "-2");
  refused("policy_delay", "0");
  refused("hidden_sizes", "64, 0");
  aidrl_learner_config none = learner_config();
  none.n_obs = 0;
  const aidrl::LearnerInstance failed = host.create_learner(none);
  CHECK(failed.status() == AIDRL_E_INVALID_ARG);
  CHECK(failed.error() == "observation size 0: a learner needs at least one observation");
}
