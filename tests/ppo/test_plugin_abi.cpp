// The plugin through its C table only: the built aidrl_ppo.so loaded by the
// one plugin host (aidrl::PluginHost, as the core loads it), its descriptor
// and schema checked, and one learner driven with the schema's defaults
// (plus overrides, validated by the host as a manifest's).
#include <aidrl/core/errors.hpp>
#include <aidrl/core/plugin_host.hpp>
#include <aidrl/plugin.h>

#include "support/learner_table_checks.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <set>
#include <string>
#include <vector>

namespace {

using aidrl::PluginHost;
using aidrl_test::check_refused;
using aidrl_test::learner_config;

}  // namespace

TEST_CASE("plugin: descriptor and parameter schema", "[plugin]") {
  PluginHost host(AIDRL_PPO_PLUGIN_PATH);
  const std::set<std::string> expected = {
      "learning_rate", "adam_eps",         "hidden_sizes",    "activation",          "gamma",
      "gae_lambda",    "clip_range",       "value_coef",      "entropy_coef",        "max_grad_norm",
      "epochs",        "minibatch_size",   "log_std_init",    "normalize_advantage", "ortho_init",
      "hidden_gain",   "policy_head_gain", "value_head_gain", "zero_init_mean_head", "critic_warmup_updates"};
  aidrl_test::check_learner_descriptor(host.descriptor(), "ppo", expected);
  // The paper's values, as the host hands them to create().
  const aidrl::ParamSet &defaults = host.params();
  CHECK(defaults.real("learning_rate") == 3e-4);
  CHECK(defaults.real("gae_lambda") == 0.97);
  CHECK(defaults.real("entropy_coef") == 0.02);
  CHECK(defaults.real("epochs") == 16);
  CHECK(defaults.real("minibatch_size") == 256);
  CHECK(defaults.real("hidden_gain") == Approx(std::sqrt(2.0)).epsilon(1e-15));
  CHECK(defaults.list("hidden_sizes") == std::vector<double>{128, 128, 128});
  CHECK(defaults.text("zero_init_mean_head") == "auto");
}

TEST_CASE("plugin: create, act, observe, update, save and load through the table", "[plugin]") {
  PluginHost host(AIDRL_PPO_PLUGIN_PATH);
  const aidrl_learner_api &a = host.learner_api();
  REQUIRE(a.struct_size == sizeof(aidrl_learner_api));
  host.set("hidden_sizes", "32, 32");  // keep the test fast
  host.set("epochs", 2.0);
  const aidrl_learner_config cfg = learner_config();
  const aidrl::LearnerInstance first = host.create_learner(cfg);
  REQUIRE(first.status() == AIDRL_OK);
  aidrl_learner *const l = first.get();
  REQUIRE(l != nullptr);
  CHECK(std::string(a.last_error(l)).empty());

  double obs[3] = {0.2, -0.1, 0.5}, action = 1.0;
  CHECK(a.act(l, obs, 3, 0, &action, 1) == AIDRL_OK);
  CHECK(action == 0.0);  // residual: zero mean head
  for (int t = 0; t < 200; ++t) {
    REQUIRE(a.act(l, obs, 3, 1, &action, 1) == AIDRL_OK);
    obs[0] = 0.9 * obs[0] + 0.1 * action;
    REQUIRE(a.observe(l, -std::fabs(obs[0] - obs[2]), obs, 3, 0, (t + 1) % 50 == 0) == AIDRL_OK);
  }
  aidrl_learner_stats stats{};
  stats.struct_size = sizeof stats;  // the host's size, which the plugin never writes
  REQUIRE(a.update(l, &stats) == AIDRL_OK);
  CHECK(stats.struct_size == sizeof(aidrl_learner_stats));
  REQUIRE(stats.count == 10);
  CHECK(std::string(stats.names[0]) == "policy_loss");
  CHECK(std::string(stats.names[8]) == "n_samples");
  CHECK(stats.values[8] == 200.0);
  CHECK(std::string(stats.names[9]) == "update_ms");

  const aidrl_test::SavedState saved = aidrl_test::check_state_blob(a, l, obs);
  std::vector<uint8_t> bad = saved.blob;
  bad[8] = 7;  // the blob's format version
  CHECK(a.load_state(l, bad.data(), bad.size()) == AIDRL_E_VERSION);
  // A second instance (another seed) loads the state and acts the same:
  // one update moved the mean head off zero.
  aidrl_test::check_state_transfers(host, saved, obs);
}

TEST_CASE("plugin: wrong lengths and non-finite inputs are rejected with a message", "[plugin]") {
  PluginHost host(AIDRL_PPO_PLUGIN_PATH);
  const aidrl_learner_api &a = host.learner_api();
  host.set("hidden_sizes", "16");
  const aidrl_learner_config cfg = learner_config();
  const aidrl::LearnerInstance learner = host.create_learner(cfg);
  REQUIRE(learner.status() == AIDRL_OK);
  aidrl_learner *const l = learner.get();
  double obs[3] = {0, 0, 0}, action[2];
  CHECK(a.act(l, obs, 2, 0, action, 1) == AIDRL_E_INVALID_ARG);
  CHECK(std::string(a.last_error(l)).find("obs: length 2, expected 3") != std::string::npos);
  CHECK(a.act(l, obs, 3, 0, action, 2) == AIDRL_E_INVALID_ARG);
  obs[2] = NAN;
  CHECK(a.act(l, obs, 3, 1, action, 1) == AIDRL_E_INVALID_ARG);
  CHECK(std::string(a.last_error(l)).find("not finite") != std::string::npos);
  obs[2] = 0;
  CHECK(a.act(l, obs, 3, 1, action, 1) == AIDRL_OK);
  CHECK(a.observe(l, 0.0, obs, 4, 0, 0) == AIDRL_E_INVALID_ARG);
  CHECK(a.observe(l, NAN, obs, 3, 0, 0) == AIDRL_E_INVALID_ARG);
  CHECK(a.observe(l, 0.0, obs, 3, 0, 0) == AIDRL_OK);
  CHECK(std::string(a.last_error(l)).empty());
  uint64_t size = 0;
  CHECK(a.state_size(l, nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(a.state_size(l, &size) == AIDRL_OK);
}

TEST_CASE("plugin: a bad parameter is refused by the host or fails create with its code and a message",
          "[plugin]") {
  PluginHost host(AIDRL_PPO_PLUGIN_PATH);
  const aidrl_learner_api &a = host.learner_api();
  const aidrl_learner_config cfg = learner_config();
  // Values the schema rules out: the host refuses them as a manifest's,
  // naming the key, before any create().
  const auto refused = [&](const char *name, const char *text) { check_refused(host, name, text); };
  refused("activation", "sigmoid");
  CHECK_THROWS_WITH(host.set("activation", "sigmoid"), Catch::Contains("sigmoid"));
  refused("hidden_sizes", "128, 0");
  refused("gamma", "1.5");
  refused("epochs", "2.5");
  {
    PluginHost unresolved(AIDRL_PPO_PLUGIN_PATH);
    unresolved.erase("clip_range");  // the host cannot resolve it: AIDRL_E_DISCARD
    const aidrl::LearnerInstance failed = unresolved.create_learner(cfg);
    CHECK(failed.status() == AIDRL_E_DISCARD);  // passed on
    CHECK(failed.get() == nullptr);
    CHECK(failed.error().find("clip_range") != std::string::npos);
    aidrl_learner *p = reinterpret_cast<aidrl_learner *>(&unresolved);  // must be reset to NULL
    char err[256] = "";
    CHECK(a.create(failed.host(), &cfg, &p, err, sizeof err) == AIDRL_E_DISCARD);
    CHECK(p == nullptr);
  }
  {
    aidrl_learner_config zero = cfg;
    zero.n_action = 0;
    const aidrl::LearnerInstance failed = host.create_learner(zero);
    CHECK(failed.status() == AIDRL_E_INVALID_ARG);
    CHECK(failed.error().find("action size") != std::string::npos);
    aidrl_learner *p = nullptr;
    char tiny[8];
    CHECK(a.create(failed.host(), nullptr, &p, tiny, sizeof tiny) == AIDRL_E_INVALID_ARG);
    CHECK(std::strlen(tiny) == 7);  // truncated into the caller's buffer
  }
}
