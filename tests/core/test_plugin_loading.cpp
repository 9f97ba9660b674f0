// Finding and loading plugins: each broken shared object in tests/fixtures
// is refused with a PluginError that says what is wrong and how to fix it,
// and the search path behaves as documented (order, first match, dedup).
#include "test_support.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/plugin_library.hpp>
#include <aidrl/core/session.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace aidrl;
using namespace aidrl_test;
using Catch::Contains;

namespace {

std::string plant_manifest(const std::string &plugin) { return "[plant]\nplugin = \"" + plugin + "\"\n"; }

void open_session(const std::string &text) {
  CapturingLogger log;
  Session s(parse_manifest(text, "."), fixture_options(&log));
}

}  // namespace

TEST_CASE("a missing plugin lists every folder searched and suggests the closest name", "[plugins]") {
  TempDir dir;
  CapturingLogger log;
  try {
    Session s(parse_manifest(plant_manifest("double_tnk"), dir.path()), fixture_options(&log));
    FAIL("no exception");
  } catch (const PluginError &e) {
    const std::string m = e.what();
    CHECK_THAT(m, Contains("test.toml: [plant]: plugin 'double_tnk' not found"));
    CHECK_THAT(m, Contains("no aidrl_double_tnk.so in the search path"));
    CHECK_THAT(m, Contains("\n  " + fixture_dir() + "  (--plugin-path)\n"));
    // The manifest's folder is not searched unless [plugins] path names it.
    CHECK_THAT(m, !Contains("\n  " + dir.path()));
    CHECK_THAT(m, Contains("\n  " + build_plugin_dir() + "  (build tree)"));
    CHECK_THAT(m, Contains("Did you mean 'double_tank'?"));
    CHECK_THAT(m, Contains("AIDRL_PLUGIN_PATH"));
    CHECK_THAT(m, Contains("--plugin-path"));
    CHECK_THAT(m, Contains("[plugins] path"));
  }
}

TEST_CASE("a shared object that is not an aidrl plugin is refused", "[plugins]") {
  REQUIRE_THROWS_AS(open_session(plant_manifest("not_a_plugin")), PluginError);
  REQUIRE_THROWS_WITH(open_session(plant_manifest("not_a_plugin")),
                      Contains("test.toml: [plant]") && Contains("aidrl_not_a_plugin.so") &&
                          Contains("is not an aidrl plugin") && Contains("aidrl_plugin_entry_v1") &&
                          Contains("aidrl_add_plugin()"));
}

TEST_CASE("a plugin built for ABI major 2 is refused with the major and the fix", "[plugins]") {
  REQUIRE_THROWS_AS(open_session(plant_manifest("abi2_plant")), PluginError);
  REQUIRE_THROWS_WITH(open_session(plant_manifest("abi2_plant")),
                      Contains("aidrl_abi2_plant.so") && Contains("built for aidrl plugin ABI 2") &&
                          Contains("exports aidrl_plugin_entry_v2") && Contains("this host speaks ABI 1") &&
                          Contains("rebuild the plugin"));
}

TEST_CASE("a descriptor that contradicts its entry symbol is refused", "[plugins]") {
  SECTION("abi_major 2 behind the v1 entry") {
    REQUIRE_THROWS_AS(open_session(plant_manifest("bad_descriptor")), PluginError);
    REQUIRE_THROWS_WITH(open_session(plant_manifest("bad_descriptor")),
                        Contains("aidrl_bad_descriptor.so") && Contains("declares ABI major 2") &&
                            Contains("this host speaks 1") && Contains("rebuild"));
  }
  SECTION("struct_size smaller than ABI 1.0's descriptor") {
    REQUIRE_THROWS_AS(open_session(plant_manifest("short_descriptor")), PluginError);
    REQUIRE_THROWS_WITH(open_session(plant_manifest("short_descriptor")),
                        Contains("aidrl_short_descriptor.so") && Contains("struct_size 16") &&
                            Contains("smaller than ABI 1.0's 64"));
  }
}

TEST_CASE("a plugin whose descriptor name differs from its file name is refused", "[plugins]") {
  const std::string text = "[plant]\nplugin = \"double_tank\"\n\n[prior]\nplugin = \"misnamed\"\n";
  REQUIRE_THROWS_AS(open_session(text), PluginError);
  REQUIRE_THROWS_WITH(open_session(text), Contains("test.toml: [prior]") && Contains("aidrl_misnamed.so") &&
                                              Contains("calls itself 'renamed_prior', not 'misnamed'"));
  // The file itself is a sound plugin: only the name is wrong.
  auto lib = PluginLibrary::open(fixture_dir() + "/aidrl_misnamed.so");
  CHECK(lib->name() == "renamed_prior");
  CHECK(lib->kind() == AIDRL_KIND_PRIOR);
}

TEST_CASE("a plugin of the wrong kind in a section is refused", "[plugins]") {
  SECTION("a prior as the plant") {
    REQUIRE_THROWS_AS(open_session(plant_manifest("p_controller")), PluginError);
    REQUIRE_THROWS_WITH(open_session(plant_manifest("p_controller")),
                        Contains("test.toml: [plant]") && Contains("'p_controller' is a prior") &&
                            Contains("this section needs a plant"));
  }
  SECTION("a plant as the learner") {
    const std::string text = plant_manifest("double_tank") + "\n[learner]\nplugin = \"lag_plant\"\n";
    REQUIRE_THROWS_AS(open_session(text), PluginError);
    REQUIRE_THROWS_WITH(open_session(text), Contains("[learner]") && Contains("'lag_plant' is a plant") &&
                                                Contains("needs a learner"));
  }
}

TEST_CASE("PluginLibrary::open of a file that does not exist says so", "[plugins]") {
  REQUIRE_THROWS_AS(PluginLibrary::open("/nonexistent/aidrl_x.so"), PluginError);
  REQUIRE_THROWS_WITH(
      PluginLibrary::open("/nonexistent/aidrl_x.so"),
      Contains("cannot load plugin '/nonexistent/aidrl_x.so': its folder /nonexistent does not exist"));
  TempDir dir;
  REQUIRE_THROWS_WITH(
      PluginLibrary::open(dir.file("aidrl_x.so")),
      Contains("cannot load plugin '" + dir.file("aidrl_x.so") + "': the file does not exist"));
}

TEST_CASE("a plugin's failing calls surface as PluginCallError with the plugin's message", "[plugins]") {
  TempDir dir;
  write_small_eval_set(dir.path());
  CapturingLogger log;
  SECTION("create") {
    const std::string text = "[plant]\nplugin = \"lag_plant\"\nfail_on_create = true\n";
    try {
      Session s(parse_manifest(text, dir.path()), fixture_options(&log));
      FAIL("no exception");
    } catch (const PluginCallError &e) {
      CHECK(e.status() == AIDRL_E_INVALID_ARG);
      CHECK_THAT(e.what(), Contains("plant 'lag_plant': create failed with AIDRL_E_INVALID_ARG") &&
                               Contains("): create refused on purpose"));
    }
  }
  SECTION("step, in the middle of an evaluation") {
    const std::string text =
        "[plant]\nplugin = \"lag_plant\"\nfail_after_steps = 5\n\n[evaluation]\nepisodes = \"eval5.csv\"\n";
    Session s(parse_manifest(text, dir.path()), fixture_options(&log));
    try {
      s.evaluate();
      FAIL("no exception");
    } catch (const PluginCallError &e) {
      CHECK(e.status() == AIDRL_E_IO);
      CHECK_THAT(e.what(), Contains("plant 'lag_plant': step failed with AIDRL_E_IO") &&
                               Contains("): sensor read failed on purpose after 5 steps"));
    }
    // A failed step is recoverable after a reset (AIDRL_E_IO's guarantee): the
    // session is still usable.
    const double r0 = 5.0;
    s.loop().start(0, nullptr, &r0);
    CHECK_NOTHROW(s.loop().step(false, false, false));
  }
}

TEST_CASE("AIDRL_PLUGIN_PATH: several folders in order, first match wins, list() dedups", "[plugins]") {
  TempDir a, b;
  for (const std::string &d : {a.path(), b.path()}) {
    write_text(d + "/aidrl_shared.so", "");
    write_text(d + "/not_a_plugin_name.so", "");  // lacks the aidrl_ prefix: never listed
  }
  write_text(b.path() + "/aidrl_only_in_b.so", "");
  const std::string env = a.path() + "::" + b.path() + ":";  // empty items are skipped
  EnvGuard guard("AIDRL_PLUGIN_PATH", env.c_str());

  const PluginSearchPath path = PluginSearchPath::standard({"/cli/dir"}, {"/manifest/dir"});
  const auto dirs = path.dirs();
  REQUIRE(dirs.size() >= 4);
  CHECK(dirs[0] == "/cli/dir");
  CHECK(dirs[1] == "/manifest/dir");
  CHECK(dirs[2] == a.path());
  CHECK(dirs[3] == b.path());
  CHECK(path.folders()[2].origin == PluginOrigin::environment);
  CHECK(std::find(dirs.begin(), dirs.end(), build_plugin_dir()) > dirs.begin() + 3);
  // Neither the current folder nor a manifest's folder is there unasked.
  CHECK(std::count(dirs.begin(), dirs.end(), fs::current_path().string()) == 0);

  CHECK(path.find("shared").path == a.path() + "/aidrl_shared.so");
  CHECK(path.find("shared").folder.origin == PluginOrigin::environment);
  CHECK(path.find("only_in_b").path == b.path() + "/aidrl_only_in_b.so");
  {
    EnvGuard reversed("AIDRL_PLUGIN_PATH", (b.path() + ":" + a.path()).c_str());
    CHECK(PluginSearchPath::standard().find("shared").path == b.path() + "/aidrl_shared.so");
  }

  std::vector<std::string> listed;
  for (const FoundPlugin &f : path.list()) listed.push_back(f.path);
  CHECK(std::count(listed.begin(), listed.end(), a.path() + "/aidrl_shared.so") == 1);
  CHECK(std::count(listed.begin(), listed.end(), b.path() + "/aidrl_shared.so") == 0);
  CHECK(std::count(listed.begin(), listed.end(), b.path() + "/aidrl_only_in_b.so") == 1);
  for (const std::string &f : listed) CHECK(fs::path(f).filename().string().rfind("aidrl_", 0) == 0);
  // The real plugins of the build tree are on the path too.
  CHECK(std::count(listed.begin(), listed.end(), build_plugin_dir() + "/aidrl_double_tank.so") == 1);
}

TEST_CASE("the standard path holds only the folders named and this core's own, nothing compiled in",
          "[plugins]") {
  // This core runs from the build tree: its own folder is the build tree's,
  // and no install folder (a compiled-in /usr/local/lib/aidrl/plugins was
  // searched once, even by an install elsewhere) follows it.
  auto folders_of = [](const PluginSearchPath &p) {
    std::vector<std::string> out;
    for (const PluginFolder &f : p.folders()) out.push_back(f.dir + " (" + origin_key(f.origin) + ")");
    return out;
  };
  const std::string own = build_plugin_dir() + " (build_tree)";
  {
    EnvGuard none("AIDRL_PLUGIN_PATH", nullptr);
    CHECK(folders_of(PluginSearchPath::standard()) == std::vector<std::string>{own});
    CHECK(folders_of(PluginSearchPath::standard({"/cli/a", "/cli/b"}, {"/manifest/dir"})) ==
          std::vector<std::string>{"/cli/a (command_line)", "/cli/b (command_line)",
                                   "/manifest/dir (manifest)", own});
  }
  EnvGuard env("AIDRL_PLUGIN_PATH", "/env/a:/env/b");
  CHECK(
      folders_of(PluginSearchPath::standard({"/cli/a"})) ==
      std::vector<std::string>{"/cli/a (command_line)", "/env/a (environment)", "/env/b (environment)", own});
}

TEST_CASE("AIDRL_PLUGIN_PATH is what a Session searches when no folder is given", "[plugins]") {
  CapturingLogger log;
  SessionOptions plain;
  plain.logger = &log;
  const std::string text = plant_manifest("lag_plant");
  {
    EnvGuard none("AIDRL_PLUGIN_PATH", nullptr);
    REQUIRE_THROWS_AS(Session(parse_manifest(text, "."), plain), PluginError);
  }
  EnvGuard guard("AIDRL_PLUGIN_PATH", fixture_dir().c_str());
  Session s(parse_manifest(text, "."), plain);
  CHECK(s.plant().library().path() == fixture_dir() + "/aidrl_lag_plant.so");
}

TEST_CASE("the fixtures are not in the build tree's plugin folder", "[plugins]") {
  CHECK_FALSE(fs::exists(build_plugin_dir() + "/aidrl_test_learner.so"));
  CHECK_FALSE(fs::exists(build_plugin_dir() + "/aidrl_not_a_plugin.so"));
  CHECK(fs::exists(fixture_dir() + "/aidrl_test_learner.so"));
}
