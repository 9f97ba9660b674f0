// Every way a manifest can be wrong is an exception of the right class whose
// message says where (file:line), what (the key) and how to fix it (the
// closest known key or value). None of them may crash.
#include "test_support.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/session.hpp>

#include <catch2/catch.hpp>

using namespace aidrl;
using namespace aidrl_test;
using Catch::Contains;

namespace {

const char *const kPlantAndPrior =
    "[plant]\n"                     // 1
    "plugin = \"double_tank\"\n"    // 2
    "\n"                            // 3
    "[prior]\n"                     // 4
    "plugin = \"p_controller\"\n";  // 5

// Opens a session over text (as test.toml in dir) with the fixtures on the path.
void open_session(const std::string &text, const std::string &dir = ".") {
  CapturingLogger log;
  Session s(parse_manifest(text, dir), fixture_options(&log));
}

}  // namespace

TEST_CASE("an unknown key names file, line and key and suggests the closest known key", "[manifest]") {
  const std::string text = std::string(kPlantAndPrior) + "kpp = 2.0\n";  // line 6
  REQUIRE_THROWS_MATCHES(open_session(text), ManifestError,
                         Catch::Matchers::Predicate<ManifestError>(
                             [](const ManifestError &e) {
                               const std::string m = e.what();
                               return m.find("test.toml:6:") != std::string::npos &&
                                      m.find("[prior]") != std::string::npos &&
                                      m.find("unknown key 'kpp'") != std::string::npos &&
                                      m.find("did you mean 'kp'?") != std::string::npos &&
                                      m.find("Known keys: kp, u0, pairing, clamp") != std::string::npos;
                             },
                             "names test.toml:6, [prior], 'kpp' and suggests 'kp'"));
}

TEST_CASE("an unknown key in a core section is caught the same way", "[manifest]") {
  const std::string text = std::string(kPlantAndPrior) + "\n[task]\nepisode_step = 100\n";  // line 8
  REQUIRE_THROWS_AS(open_session(text), ManifestError);
  REQUIRE_THROWS_WITH(open_session(text), Contains("test.toml:8:") && Contains("episode_step") &&
                                              Contains("did you mean 'episode_steps'?"));
}

TEST_CASE("a string where a real belongs is a type error on its line", "[manifest]") {
  const std::string text = std::string(kPlantAndPrior) + "kp = \"two\"\n";
  REQUIRE_THROWS_AS(open_session(text), ManifestError);
  // kp is a list (one gain per loop) that takes a single number too.
  REQUIRE_THROWS_WITH(open_session(text),
                      Contains("test.toml:6:") && Contains("kp") &&
                          Contains("wrong type: expected a number or a list, e.g. [1, 2], got a string"));
}

TEST_CASE("a real where an integer belongs is a type error, an integer where a real belongs is fine",
          "[manifest]") {
  const std::string text = std::string(kPlantAndPrior) + "\n[task]\nepisode_steps = 200.5\n";
  REQUIRE_THROWS_AS(open_session(text), ManifestError);
  REQUIRE_THROWS_WITH(open_session(text), Contains("test.toml:8:") && Contains("episode_steps") &&
                                              Contains("expected an integer, got a real"));
  REQUIRE_NOTHROW(open_session(std::string(kPlantAndPrior) + "kp = 3\n"));
}

TEST_CASE("a boolean parameter takes true or false only", "[manifest]") {
  const std::string text = std::string(kPlantAndPrior) + "clamp = 1\n";
  REQUIRE_THROWS_AS(open_session(text), ManifestError);
  REQUIRE_THROWS_WITH(open_session(text), Contains("test.toml:6:") && Contains("clamp") &&
                                              Contains("expected true or false, got an integer"));
}

TEST_CASE("a value out of range names the range and the unit", "[manifest]") {
  SECTION("a plugin parameter") {
    const std::string text = "[plant]\nplugin = \"double_tank\"\nc1 = 2.0\n";
    REQUIRE_THROWS_AS(open_session(text), ManifestError);
    REQUIRE_THROWS_WITH(open_session(text),
                        Contains("test.toml:3:") && Contains("c1") && Contains("out of range [0, 1]"));
  }
  SECTION("a core parameter") {
    const std::string text = std::string(kPlantAndPrior) + "\n[training]\nepisodes_per_update = 0\n";
    REQUIRE_THROWS_AS(open_session(text), ManifestError);
    REQUIRE_THROWS_WITH(open_session(text), Contains("test.toml:8:") && Contains("episodes_per_update") &&
                                                Contains("out of range [1,") && Contains("episodes"));
  }
  SECTION("NaN is refused even where there is no range") {
    const std::string text = std::string(kPlantAndPrior) + "kp = nan\n";
    REQUIRE_THROWS_AS(open_session(text), ManifestError);
    REQUIRE_THROWS_WITH(open_session(text), Contains("test.toml:6:") && Contains("NaN"));
  }
}

TEST_CASE("a string outside its choices suggests the closest choice", "[manifest]") {
  const std::string text = std::string(kPlantAndPrior) + "\n[task]\nreward = \"abs_eror\"\n";
  REQUIRE_THROWS_AS(open_session(text), ManifestError);
  REQUIRE_THROWS_WITH(open_session(text), Contains("test.toml:8:") && Contains("reward") &&
                                              Contains("abs_error|squared_error") &&
                                              Contains("did you mean 'abs_error'?"));
}

TEST_CASE("a plugin's string choices are checked against its schema", "[manifest]") {
  const std::string text =
      std::string(kPlantAndPrior) + "\n[learner]\nplugin = \"test_learner\"\nupdate_rule = \"reinforc\"\n";
  REQUIRE_THROWS_AS(open_session(text), ManifestError);
  REQUIRE_THROWS_WITH(open_session(text), Contains("test.toml:9:") && Contains("[learner] update_rule") &&
                                              Contains("reinforce|none") &&
                                              Contains("did you mean 'reinforce'?"));
  REQUIRE_NOTHROW(open_session(std::string(kPlantAndPrior) +
                               "\n[learner]\nplugin = \"test_learner\"\nupdate_rule = \"none\"\n"));
}

TEST_CASE("an unknown section is refused when the manifest is parsed, with a suggestion", "[manifest]") {
  const std::string text = std::string(kPlantAndPrior) + "\n[trainig]\nseed = 3\n";  // line 7
  REQUIRE_THROWS_AS(parse_manifest(text, "."), ManifestError);
  REQUIRE_THROWS_WITH(parse_manifest(text, "."), Contains("test.toml:7") &&
                                                     Contains("unknown section [trainig]") &&
                                                     Contains("did you mean [training]?"));
}

TEST_CASE("a section without a plugin key, or no [plant] at all, says what to add", "[manifest]") {
  SECTION("no plugin key") {
    const std::string text = "[plant]\nc1 = 0.002\n";
    REQUIRE_THROWS_AS(open_session(text), ManifestError);
    REQUIRE_THROWS_WITH(open_session(text), Contains("test.toml") && Contains("[plant]") &&
                                                Contains("no 'plugin' key") && Contains("plugin = \"name\""));
  }
  SECTION("plugin is not a string") {
    const std::string text = "[plant]\nplugin = 3\n";
    REQUIRE_THROWS_AS(open_session(text), ManifestError);
    REQUIRE_THROWS_WITH(open_session(text), Contains("test.toml:2") && Contains("must be a string"));
  }
  SECTION("no [plant] section") {
    const std::string text = "[task]\nepisode_steps = 10\n";
    REQUIRE_THROWS_AS(open_session(text), ManifestError);
    REQUIRE_THROWS_WITH(open_session(text), Contains("missing section [plant]"));
  }
  SECTION("a section that is a value, not a table") {
    REQUIRE_THROWS_AS(parse_manifest("plant = \"double_tank\"\n", "."), ManifestError);
    REQUIRE_THROWS_WITH(parse_manifest("plant = \"double_tank\"\n", "."),
                        Contains("test.toml:1") && Contains("must be a table"));
  }
}

TEST_CASE("a TOML syntax error gives line and column", "[manifest]") {
  const std::string text = "[plant]\nplugin = \"double_tank\"\nc1 = = 0.002\n";
  REQUIRE_THROWS_AS(parse_manifest(text, "."), ManifestError);
  REQUIRE_THROWS_WITH(parse_manifest(text, "."), Contains("test.toml:3:6:") && Contains("TOML syntax error"));
}

TEST_CASE("Manifest::load of a missing file is an IoError naming it", "[manifest]") {
  REQUIRE_THROWS_AS(Manifest::load("/nonexistent/aidrl/none.toml"), IoError);
  REQUIRE_THROWS_WITH(Manifest::load("/nonexistent/aidrl/none.toml"),
                      Contains("/nonexistent/aidrl/none.toml") && Contains("no such file"));
}

TEST_CASE("a --set override is validated like the manifest and named as an override", "[manifest]") {
  CapturingLogger log;
  SECTION("wrong type") {
    Manifest m = parse_manifest(kPlantAndPrior, ".");
    m.set_override("prior", "kp", "\"two\"");
    REQUIRE_THROWS_AS(Session(m, fixture_options(&log)), ManifestError);
    REQUIRE_THROWS_WITH(Session(m, fixture_options(&log)),
                        Contains("test.toml (command-line override)") && Contains("kp") &&
                            Contains("wrong type: expected a number or a list, e.g. [1, 2], got a string"));
  }
  SECTION("unknown key, with a suggestion") {
    Manifest m = parse_manifest(kPlantAndPrior, ".");
    m.set_override("prior", "kpp", "2.5");
    REQUIRE_THROWS_WITH(Session(m, fixture_options(&log)),
                        Contains("command-line override") && Contains("did you mean 'kp'?"));
  }
  SECTION("a value that is not TOML") {
    Manifest m = parse_manifest(kPlantAndPrior, ".");
    REQUIRE_THROWS_AS(m.set_override("prior", "kp", "two"), ManifestError);
    REQUIRE_THROWS_WITH(m.set_override("prior", "kp", "two"),
                        Contains("prior.kp") && Contains("not a TOML value"));
  }
  SECTION("an unknown section") {
    Manifest m = parse_manifest(kPlantAndPrior, ".");
    REQUIRE_THROWS_AS(m.set_override("prior_", "kp", "2"), ManifestError);
    REQUIRE_THROWS_WITH(m.set_override("prior_", "kp", "2"), Contains("unknown section [prior_]"));
  }
  SECTION("a good override replaces the file's value") {
    Manifest m = parse_manifest(std::string(kPlantAndPrior) + "kp = 1.0\n", ".");
    m.set_override("prior", "kp", "3.5");
    m.set_override("training", "seed", "12");  // a section the file does not have
    Session s(m, fixture_options(&log));
    CHECK(s.seed() == 12);
    CHECK_THAT(s.resolved_manifest(), Contains("kp = [3.5]"));  // a list of one gain for every loop
  }
}

TEST_CASE("a [task] key of one value per entry is checked for length and range, in the file and in overrides",
          "[manifest][task]") {
  const std::string task = std::string(kPlantAndPrior) + "\n[task]\n";  // [task] is line 7
  REQUIRE_THROWS_AS(open_session(task + "setpoint_max = [6, 7]\n"), ManifestError);
  REQUIRE_THROWS_WITH(
      open_session(task + "setpoint_max = [6, 7]\n"),
      Contains("test.toml:8: [task] setpoint_max: 2 values for 1 output; give one number (x2)"));
  REQUIRE_THROWS_WITH(
      open_session(task + "episode_steps = 20\naction_offset = [1, 2, 3]\n"),
      Contains("test.toml:9: [task] action_offset: 3 values for 1 input; give one number (u)"));
  CapturingLogger log;
  SECTION("an override out of the nominal range") {
    Manifest m = parse_manifest(task, ".");
    m.set_override("task", "setpoint_max", "[12]");
    REQUIRE_THROWS_WITH(
        Session(m, fixture_options(&log)),
        Contains("test.toml (command-line override): [task] setpoint_max: 12 cm for output x2 is "
                 "outside the plant's nominal range [0, 10] cm"));
  }
  SECTION("an override of the wrong length") {
    Manifest m = parse_manifest(task, ".");
    m.set_override("task", "error_weights", "[1, 2]");
    REQUIRE_THROWS_WITH(
        Session(m, fixture_options(&log)),
        Contains("test.toml (command-line override): [task] error_weights: 2 values for 1 output"));
  }
  SECTION("a good override broadcasts") {
    Manifest m = parse_manifest(task + "action_scale = [1.0]\n", ".");
    m.set_override("task", "action_scale", "2.5");
    Session s(m, fixture_options(&log));
    CHECK(s.task().action_scale == std::vector<double>{2.5});
  }
}

TEST_CASE("a plugin's own validation failure reaches the caller as PluginCallError with its message",
          "[manifest]") {
  // u_min > u_max passes the schema (each is in range) but not the plugin.
  const std::string text = "[plant]\nplugin = \"double_tank\"\nu_min = 5.0\nu_max = 1.0\n";
  try {
    open_session(text);
    FAIL("no exception");
  } catch (const PluginCallError &e) {
    CHECK(e.status() == AIDRL_E_INVALID_ARG);
    CHECK_THAT(e.what(), Contains("plant 'double_tank': create failed with AIDRL_E_INVALID_ARG"));
  }
}
