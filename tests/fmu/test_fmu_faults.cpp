// Every broken test FMU and every manifest fault gives a clear error (the
// message pieces asserted) and the test process goes on; a crash inside the
// FMU's own code becomes an error of the call (the crash guard), through
// the bare table and through a Session.
#include "test_fmu_support.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/manifest.hpp>
#include <aidrl/core/session.hpp>

#include <catch2/catch.hpp>

#include <fstream>
#include <string>
#include <vector>

using Catch::Matchers::Contains;
using fmu_test::FmuHost;
using fmu_test::Plant;

namespace {

/** create() with fixture name fails with a message holding every piece. */
void check_create_fails(const std::string &name, const std::vector<std::string> &pieces) {
  INFO("fixture " << name);
  FmuHost f(name);
  Plant p(f.host);
  REQUIRE_FALSE(p.ok());
  CHECK(p.create_status() < 0);
  INFO("message: " << p.create_error());
  for (const std::string &piece : pieces) CHECK_THAT(p.create_error(), Contains(piece));
}

/** create() with the double tank CS2 and one parameter changed fails with
 *  a message holding every piece. */
void check_manifest_fault(const std::string &key, const std::string &value,
                          const std::vector<std::string> &pieces) {
  INFO(key << " = " << value);
  FmuHost f("double_tank_cs2");
  f.host.set(key, value);
  Plant p(f.host);
  REQUIRE_FALSE(p.ok());
  INFO("message: " << p.create_error());
  for (const std::string &piece : pieces) CHECK_THAT(p.create_error(), Contains(piece));
}

}  // namespace

TEST_CASE("broken archives and binaries are refused at create with what is wrong", "[fmu][faults]") {
  check_create_fails("no_model_description", {"no_model_description.fmu",
                                              "has no modelDescription.xml at its top level", "binaries/"});
  check_create_fails("bad_xml", {"modelDescription.xml:", "malformed XML", "re-export the FMU"});
  check_create_fails("no_linux_binary",
                     {"no Linux x86-64 binary", "binaries/linux64/", "binaries for: win64"});
  check_create_fails("no_binaries", {"no Linux x86-64 binary", "binaries for: none"});
  check_create_fails("instantiate_fails",
                     {"fmi2Instantiate of 'instantiate_fails' returned NULL",
                      "the FMU logged: [logStatusError]", "always fails to instantiate"});
  check_create_fails("guid_mismatch", {"fmi2Instantiate", "returned NULL", "[logStatusError]", "guid"});
  check_create_fails("missing_symbol", {"does not export fmi2DoStep", "FMI 2.0 co-simulation needs"});
  check_create_fails("version_mismatch", {"does not export fmi3", "exports fmi2Instantiate",
                                          "modelDescription.xml says fmiVersion 3.0"});
}

TEST_CASE("the FMU's log reaches the host log with its category", "[fmu][faults]") {
  FmuHost f("instantiate_fails");
  Plant p(f.host);
  REQUIRE_FALSE(p.ok());
  CHECK(f.host.log().contains(
      "FMU: [logStatusError] instantiate_fails: fmi2Instantiate: this fixture always fails"));
}

TEST_CASE("an fmi2Error from fmi2DoStep is an error of step, a reset instantiates again", "[fmu][faults]") {
  FmuHost f("dostep_error");
  Plant p(f.host);
  REQUIRE(p.ok());
  for (int episode = 0; episode < 2; ++episode) {
    INFO("episode " << episode);
    REQUIRE(p.reset() == AIDRL_OK);
    for (int k = 0; k < 3; ++k) REQUIRE(p.step({5.0}) == AIDRL_OK);
    CHECK(p.step({5.0}) == AIDRL_E_INTERNAL);
    CHECK_THAT(p.last_error(), Contains("fmi2DoStep returned fmi2Error at t = 6 s"));
    CHECK_THAT(p.last_error(), Contains("(the FMU logged: [logStatusError]"));
    CHECK_THAT(p.last_error(), Contains("fails after 3 steps"));
  }
  CHECK(f.host.log().contains("FMU: [logStatusError] dostep_error: fmi2DoStep: the solver failed"));
}

TEST_CASE("a crash inside fmi2DoStep becomes an error and the host goes on", "[fmu][faults][crash]") {
  SECTION("through the plugin table") {
    FmuHost f("dostep_crash");
    Plant p(f.host);
    REQUIRE(p.ok());
    REQUIRE(p.reset() == AIDRL_OK);
    CHECK(p.step({5.0}) == AIDRL_E_FATAL);
    CHECK_THAT(p.last_error(), Contains("fmi2DoStep crashed inside the FMU with SIGSEGV"));
    CHECK_THAT(p.last_error(), Contains("fix or replace the FMU"));
    // The instance is dead from then on, and says why.
    CHECK(p.reset() == AIDRL_E_FATAL);
    CHECK_THAT(p.last_error(), Contains("fmi2DoStep crashed"));
    CHECK(p.step({5.0}) == AIDRL_E_FATAL);
  }
  SECTION("through a Session's evaluation") {
    aidrl_test::TempDir cache("fmu-cache");
    aidrl::LogRecorder log;
    aidrl::SessionOptions options;
    options.logger = &log;
    options.plugin_dirs = {fmu_test::plugin_dir()};
    aidrl::Session s(
        aidrl::Manifest::parse(fmu_test::p_prior_manifest(fmu_test::fmu("dostep_crash"), cache.path()),
                               "crash.toml", cache.path()),
        options);
    try {
      s.evaluate();
      FAIL("evaluate did not throw");
    } catch (const aidrl::PluginCallError &e) {
      CHECK(e.status() == AIDRL_E_FATAL);
      CHECK_THAT(e.what(), Contains("crashed inside the FMU with SIGSEGV"));
    }
  }
  // Still here: a healthy FMU runs in the same process afterwards.
  FmuHost f("double_tank_cs2");
  Plant p(f.host);
  REQUIRE(p.ok());
  REQUIRE(p.reset() == AIDRL_OK);
  CHECK(p.step({5.0}) == AIDRL_OK);
}

TEST_CASE("manifest faults name the key, the variable and what would fit", "[fmu][faults]") {
  check_manifest_fault("path", "", {"parameter 'path' is empty"});
  check_manifest_fault("path", "/nonexistent/model.fmu", {"cannot read the FMU '/nonexistent/model.fmu'"});
  check_manifest_fault(
      "states", "x1, x3",
      {"states: the FMU 'double_tank_cs2' has no variable 'x3'", "did you mean 'x1' or 'x2'?"});
  check_manifest_fault("inputs", "pump", {"has no variable 'pump'", "variables that fit inputs: 'u'"});
  check_manifest_fault("inputs", "y",
                       {"inputs: 'y' has causality=\"output\"", "inputs need causality=\"input\"",
                        "variables that fit: 'u'", "modelDescription.xml:"});
  check_manifest_fault("inputs", "", {"parameter 'inputs' is empty", "inputs = \"u\""});
  check_manifest_fault("outputs", "u", {"outputs: 'u' has causality=\"input\""});
  check_manifest_fault("states", "y",
                       {"states: 'y'", "initial=\"calculated\"", "initial=\"exact\" or \"approx\""});
  check_manifest_fault("states", "x1, x1", {"states: 'x1' is named twice"});
  check_manifest_fault("parameters", "k 0.1", {"parameters: 'k 0.1' is not of the form name = number"});
  check_manifest_fault("parameters", "x1 = 2", {"parameters: 'x1' has causality=\"local\"", "'c1'"});
  check_manifest_fault("parameters", "c1 = 2", {"c1 = 2 is outside [0, 1]"});
  check_manifest_fault("state_min", "0", {"state_min has 1 values, but states names 2 variables"});
  check_manifest_fault("input_min", "10", {"input range of 'u' is [10, 10]"});
  check_manifest_fault("interface", "model_exchange", {"offers co-simulation only"});
}
