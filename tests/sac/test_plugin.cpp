// The plugin through its C table only: the built aidrl_sac.so loaded by the
// one plugin host (aidrl::PluginHost, as the core loads it), its descriptor
// and schema checked, and one learner driven with the schema's defaults
// (plus overrides, validated by the host as a manifest's).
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

TEST_CASE("plugin: descriptor and parameter schema with SB3's defaults", "[sac][plugin]") {
  PluginHost host(AIDRL_SAC_PLUGIN_PATH);
  const std::set<std::string> expected = {"learning_rate",
                                          "adam_eps",
                                          "hidden_sizes",
                                          "activation",
                                          "buffer_size",
                                          "learning_starts",
                                          "batch_size",
                                          "tau",
                                          "gamma",
                                          "train_freq",
                                          "gradient_steps",
                                          "target_update_interval",
                                          "ent_coef_mode",
                                          "ent_coef",
                                          "target_entropy_per_action",
                                          "residual_init",
                                          "initial_std",
                                          "critic_warmup_steps"};
  aidrl_test::check_learner_descriptor(host.descriptor(), "sac", expected);
  const aidrl::ParamSet &p = host.params();
  CHECK(p.real("learning_rate") == 3e-4);
  CHECK(p.real("adam_eps") == 1e-8);
  CHECK(p.list("hidden_sizes") == std::vector<double>{256, 256});
  CHECK(p.text("activation") == "relu");
  CHECK(p.real("buffer_size") == 1e6);
  CHECK(p.real("learning_starts") == 100);
  CHECK(p.real("batch_size") == 256);
  CHECK(p.real("tau") == 0.005);
  CHECK(p.real("gamma") == 0.99);
  CHECK(p.text("train_freq") == "step");
  CHECK(p.real("gradient_steps") == 1);
  CHECK(p.real("target_update_interval") == 1);
  CHECK(p.text("ent_coef_mode") == "auto");
  CHECK(p.real("ent_coef") == 1.0);
  CHECK(p.real("target_entropy_per_action") == -1.0);
  CHECK(p.text("residual_init") == "auto");
  CHECK(p.real("initial_std") == 0.1);
  CHECK(p.real("critic_warmup_steps") == 0);
}

TEST_CASE("plugin: create, act, observe, update, save and load through the table", "[sac][plugin]") {
  PluginHost host(AIDRL_SAC_PLUGIN_PATH);
  const aidrl_learner_api &a = host.learner_api();
  host.set("hidden_sizes", "32, 32");  // keep the test fast
  host.set("batch_size", 64.0);
  const aidrl_learner_config cfg = learner_config();
  const aidrl::LearnerInstance first = host.create_learner(cfg);
  REQUIRE(first.status() == AIDRL_OK);
  aidrl_learner *const l = first.get();
  aidrl_learner_stats stats{};
  stats.struct_size = sizeof stats;
  REQUIRE(a.update(l, &stats) == AIDRL_OK);  // nothing collected: not an error for SAC
  REQUIRE(stats.count == 10);
  CHECK(std::string(stats.names[7]) == "n_gradient_steps");
  CHECK(stats.values[7] == 0.0);

  double obs[3] = {0.2, -0.1, 0.5}, action = 1.0;
  CHECK(a.act(l, obs, 3, 0, &action, 1) == AIDRL_OK);
  CHECK(action == 0.0);                                         // residual: zero mean head
  CHECK(a.observe(l, 0.0, obs, 3, 0, 0) == AIDRL_E_BAD_STATE);  // no open transition
  for (int t = 0; t < 150; ++t) {
    REQUIRE(a.act(l, obs, 3, 1, &action, 1) == AIDRL_OK);
    obs[0] = 0.9 * obs[0] + 0.1 * action;
    REQUIRE(a.observe(l, -std::fabs(obs[0] - obs[2]), obs, 3, 0, (t + 1) % 50 == 0) == AIDRL_OK);
  }
  REQUIRE(a.update(l, &stats) == AIDRL_OK);
  CHECK(std::string(stats.names[0]) == "actor_loss");
  CHECK(std::string(stats.names[2]) == "ent_coef");
  CHECK(stats.values[7] == 50.0);  // 150 transitions, training from the 101st
  CHECK(stats.values[8] == 150.0);
  // 50 Adam steps of the entropy coefficient move log alpha by at most ~50 lr.
  CHECK(stats.values[2] != 1.0);
  CHECK(std::fabs(std::log(stats.values[2])) < 50 * 3e-4 * 1.01);

  // Then a second instance: 50 gradient steps moved the mean head off zero.
  aidrl_test::check_state_transfers(host, aidrl_test::check_state_blob(a, l, obs), obs);
}

TEST_CASE("plugin: bad parameters are refused by the host, bad sizes by create", "[sac][plugin]") {
  PluginHost host(AIDRL_SAC_PLUGIN_PATH);
  const auto refused = [&](const char *name, const char *text) { check_refused(host, name, text); };
  refused("train_freq", "episode");
  refused("gradient_steps", "-2");
  refused("tau", "1.5");
  refused("hidden_sizes", "256, 0");
  refused("residual_init", "yes");
  refused("initial_std", "0");
  aidrl_learner_config zero = learner_config();
  zero.n_obs = 0;
  const aidrl::LearnerInstance failed = host.create_learner(zero);
  CHECK(failed.status() == AIDRL_E_INVALID_ARG);
  CHECK(failed.error().find("observation size 0") != std::string::npos);
}

TEST_CASE("plugin: the debug log line counts the parameters", "[sac][plugin]") {
  PluginHost host(AIDRL_SAC_PLUGIN_PATH);
  host.set("hidden_sizes", "16");
  const aidrl::LearnerInstance learner = host.create_learner(learner_config());
  REQUIRE(learner.status() == AIDRL_OK);
  const std::vector<aidrl::LogLine> lines = host.log().lines();
  REQUIRE(lines.size() == 2);  // the kernel path, then the parameters
  CHECK(lines[0].level == AIDRL_LOG_DEBUG);
  CHECK(lines[0].text.rfind("GEMM kernel path ", 0) == 0);
  CHECK(lines[1].level == AIDRL_LOG_DEBUG);
  // Actor 3*16+16 + 16*2+2 = 98; each critic 4*16+16 + 16+1 = 97.
  CHECK(lines[1].text == "98 actor and 194 critic parameters (and target critics), residual: mean head zero");
}
