// The one plugin host (aidrl::PluginHost): loading, parameters validated as
// a manifest's, the services an instance gets, create's outcome returned
// (not thrown), the log and the stop flag.
#include "check_cli.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/plugin_host.hpp>

#include <catch2/catch.hpp>

#include <string>

using Catch::Matchers::Contains;
using check_test::fixture;

namespace {

std::string error_of(const std::function<void()> &body) {
  try {
    body();
  } catch (const aidrl::Error &e) {
    return e.what();
  }
  FAIL("expected an aidrl::Error");
  return "";
}

double real_of(const aidrl_host *host, const char *name) {
  double value = -1.0;
  REQUIRE(host->param_real(host->ctx, name, &value) == AIDRL_OK);
  return value;
}

}  // namespace

TEST_CASE("the host loads a plugin by path or by name from given folders only", "[host]") {
  aidrl::PluginHost by_path(fixture("lag"));
  CHECK(std::string(by_path.descriptor().name) == "check_lag");
  CHECK(by_path.plant_api().struct_size == sizeof(aidrl_plant_api));
  CHECK_THAT(error_of([&] { by_path.learner_api(); }), Contains("is a plant, not a learner"));

  aidrl::PluginHost by_name("check_linear", {"/nonexistent-folder", AIDRL_CHECK_FIXTURE_DIR});
  CHECK(by_name.library().path() == fixture("linear"));
  CHECK_THAT(error_of([] { aidrl::PluginHost("check_linear", {"/nonexistent-folder"}); }),
             Contains("plugin 'check_linear' not found") && Contains("/nonexistent-folder"));
  CHECK_THAT(
      error_of([] { aidrl::PluginHost(std::string(AIDRL_TEST_FIXTURE_DIR) + "/aidrl_not_a_plugin.so"); }),
      Contains("exports no aidrl_plugin_entry_v1"));
}

TEST_CASE("parameters are the schema's defaults overridden by validated manifest text", "[host]") {
  aidrl::PluginHost host(fixture("lag"));
  CHECK(host.params().real("tau") == 0.5);
  host.set("tau", "0.2");
  CHECK(host.params().real("tau") == 0.2);
  host.set("tau", 0.25);
  CHECK(host.params().real("tau") == 0.25);
  CHECK_THAT(error_of([&] { host.set("tau", "3"); }),
             Contains("[plant] tau: value 3.0 is out of range [0.01, 1] s"));
  CHECK_THAT(error_of([&] { host.set("taux", "1"); }),
             Contains("unknown key 'taux'") && Contains("did you mean 'tau'"));
  CHECK_THAT(error_of([&] { host.set("refuse_create", "1"); }), Contains("expected true or false"));
  CHECK(host.params().real("tau") == 0.25);  // a refused value changes nothing

  aidrl::PlantInstance plant = host.create_plant();
  REQUIRE(plant.ok());
  CHECK(real_of(plant.host(), "tau") == 0.25);
  host.set("tau", 0.75);  // a later value is for later instances
  CHECK(real_of(plant.host(), "tau") == 0.25);
}

TEST_CASE("strings without quotes and lists without brackets are manifest text too", "[host]") {
  aidrl::PluginHost host(std::string(AIDRL_TEST_BUILD_PLUGIN_DIR) + "/aidrl_ppo.so");
  host.set("activation", "relu");
  host.set("hidden_sizes", "16,8");
  CHECK(host.params().text("activation") == "relu");
  CHECK(host.params().list("hidden_sizes") == std::vector<double>{16, 8});
  CHECK_THAT(error_of([&] { host.set("activation", "sigmoid\"x"); }), Contains("is not one of"));
  aidrl_learner_config config{sizeof(aidrl_learner_config), 3, 1, 1, 5, 64, 0};
  aidrl::LearnerInstance learner = host.create_learner(config);
  REQUIRE(learner.ok());
  char text[16] = "";
  uint32_t needed = 0;
  CHECK(learner.host()->param_text(learner.host()->ctx, "activation", text, sizeof text, &needed) ==
        AIDRL_OK);
  CHECK(std::string(text) == "relu");
}

TEST_CASE("a failed create is a status and the plugin's message, not an exception", "[host]") {
  aidrl::PluginHost host(fixture("lag"));
  host.set("refuse_create", "true");
  aidrl::PlantInstance refused = host.create_plant();
  CHECK_FALSE(refused.ok());
  CHECK(refused.get() == nullptr);
  CHECK(refused.status() == AIDRL_E_INVALID_ARG);
  CHECK(refused.error() == "refuse_create is true; set it to false");

  host.set("refuse_create", "false");
  host.erase("gain");  // reading it now answers AIDRL_E_DISCARD
  aidrl::PlantInstance missing = host.create_plant();
  CHECK(missing.status() == AIDRL_E_INVALID_ARG);
  CHECK(missing.error() == "the host gives no value for gain");
  host.set("gain", "1.0");
  CHECK(host.create_plant().ok());
}

TEST_CASE("instances log into the host's recorder and see its stop flag", "[host]") {
  aidrl::PluginHost host(fixture("lag"));
  aidrl::PlantInstance plant = host.create_plant();
  REQUIRE(plant.ok());
  REQUIRE(host.log().lines().size() == 1);
  CHECK(host.log().lines()[0].level == AIDRL_LOG_INFO);
  CHECK(host.log().contains("lag fixture created"));
  double x = 0, y = 0;
  const double x0 = 1.0;
  const aidrl_plant_api &api = plant.api();
  host.stop_after_polls(2);
  CHECK(api.reset(plant.get(), 1, &x0, 1, &x, &y) == AIDRL_OK);
  CHECK(api.reset(plant.get(), 1, &x0, 1, &x, &y) == AIDRL_E_DISCARD);
  CHECK(plant.last_error() == "a stop was requested");
  CHECK(host.stop_polls() == 2);
  host.stop_after_polls(0);
  CHECK(api.reset(plant.get(), 1, &x0, 1, &x, &y) == AIDRL_OK);
  host.request_stop();
  CHECK(api.reset(plant.get(), 1, &x0, 1, &x, &y) == AIDRL_E_DISCARD);
}

TEST_CASE("an instance is destroyed once: at destroy(), at scope exit or never after a move", "[host]") {
  aidrl::PluginHost host(fixture("lag"));
  aidrl::PlantInstance first = host.create_plant();
  aidrl::PlantInstance moved = std::move(first);
  CHECK_FALSE(first.ok());  // NOLINT(bugprone-use-after-move): the moved-from state is what is tested
  REQUIRE(moved.ok());
  CHECK(moved.last_error().empty());
  moved.destroy();
  CHECK_FALSE(moved.ok());
  CHECK(moved.last_error().empty());
  moved.destroy();  // a second destroy does nothing
}
