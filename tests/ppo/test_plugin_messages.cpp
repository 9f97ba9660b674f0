// What the plugin says through its table when a call is refused, loaded by
// the one plugin host (aidrl::PluginHost): each message says what is wrong
// and how to fix it, without a "ppo:" or call-name prefix (the host adds
// where it came from once), and the SDK's table refuses what the learner
// no longer checks itself (lengths, NULLs, observe without an open
// transition).
#include <aidrl/core/plugin_host.hpp>
#include <aidrl/plugin.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

namespace {

using aidrl::PluginHost;

aidrl_learner_config small_config(uint32_t n_obs = 3, uint32_t n_action = 1) {
  aidrl_learner_config c{};
  c.struct_size = sizeof c;
  c.n_obs = n_obs;
  c.n_action = n_action;
  c.residual = 1;
  c.seed = 5;
  c.steps_per_update = 20;
  return c;
}

/** A host with a small network (hidden 16: 163 trainable parameters). */
struct SmallHost {
  PluginHost host{AIDRL_PPO_PLUGIN_PATH};
  SmallHost() { host.set("hidden_sizes", "16"); }
};

}  // namespace

TEST_CASE("plugin messages: argument and value errors name the argument only", "[plugin]") {
  SmallHost h;
  const aidrl::LearnerInstance learner = h.host.create_learner(small_config());
  REQUIRE(learner.status() == AIDRL_OK);
  const aidrl_learner_api &a = learner.api();
  aidrl_learner *const l = learner.get();
  double obs[3] = {0.1, 0.2, 0.3}, action = 0;

  CHECK(a.act(l, obs, 2, 1, &action, 1) == AIDRL_E_INVALID_ARG);
  CHECK(learner.last_error() == "obs: length 2, expected 3");
  CHECK(a.act(l, nullptr, 3, 1, &action, 1) == AIDRL_E_INVALID_ARG);
  CHECK(learner.last_error() == "obs is NULL");
  obs[1] = NAN;
  CHECK(a.act(l, obs, 3, 1, &action, 1) == AIDRL_E_INVALID_ARG);
  CHECK(learner.last_error() == "obs[1] = nan is not finite; observations must be finite numbers");
  obs[1] = 0.2;

  // No exploring act has succeeded: the table refuses observe.
  CHECK(a.observe(l, 0.0, obs, 3, 0, 0) == AIDRL_E_BAD_STATE);
  CHECK(learner.last_error().find("act with explore = 1") != std::string::npos);
  REQUIRE(a.act(l, obs, 3, 1, &action, 1) == AIDRL_OK);
  CHECK(a.observe(l, INFINITY, obs, 3, 0, 0) == AIDRL_E_INVALID_ARG);
  CHECK(learner.last_error() == "reward = inf is not finite; rewards must be finite numbers");
  CHECK(a.observe(l, -1.0, obs, 3, 0, 0) == AIDRL_OK);
  CHECK(learner.last_error().empty());
}

TEST_CASE("plugin messages: update, save_state and create refusals say how to fix them", "[plugin]") {
  SmallHost h;
  const aidrl::LearnerInstance learner = h.host.create_learner(small_config());
  REQUIRE(learner.status() == AIDRL_OK);
  const aidrl_learner_api &a = learner.api();
  aidrl_learner *const l = learner.get();

  CHECK(a.update(l, nullptr) == AIDRL_E_BAD_STATE);
  CHECK(learner.last_error() ==
        "no transitions collected since the last update: call act with explore and observe before "
        "update");

  uint64_t size = 0, written = 7;
  REQUIRE(a.state_size(l, &size) == AIDRL_OK);
  std::vector<unsigned char> blob(size);
  CHECK(a.save_state(l, blob.data(), size - 1, &written) == AIDRL_E_INVALID_ARG);
  CHECK(written == 0);
  CHECK(learner.last_error() == "capacity " + std::to_string(size - 1) + " bytes, the state needs " +
                                    std::to_string(size) + "; size the buffer with state_size");
  CHECK(a.load_state(l, blob.data(), 3) == AIDRL_E_FORMAT);
  CHECK(learner.last_error() == "the state is truncated: 3 bytes is shorter than any PPO state");

  const aidrl::LearnerInstance no_obs = h.host.create_learner(small_config(0, 1));
  CHECK(no_obs.status() == AIDRL_E_INVALID_ARG);
  CHECK(no_obs.error() == "observation size 0: a learner needs at least one observation");
}

TEST_CASE("plugin messages: the debug log line has no plugin prefix", "[plugin]") {
  SmallHost h;
  const aidrl::LearnerInstance learner = h.host.create_learner(small_config());
  REQUIRE(learner.status() == AIDRL_OK);
  const std::vector<aidrl::LogLine> lines = h.host.log().lines();
  REQUIRE(lines.size() == 2);  // the kernel path, then the parameters
  CHECK(lines[0].level == AIDRL_LOG_DEBUG);
  CHECK(lines[0].text.rfind("GEMM kernel path ", 0) == 0);
  CHECK(lines[1].level == AIDRL_LOG_DEBUG);
  CHECK(lines[1].text == "163 trainable parameters, mean head initialised to zero");
}
