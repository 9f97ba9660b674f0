// Plugin loading runs only code nobody else could have put there (issue 10,
// findings 2 and 3): the manifest's folder, the current folder and run
// folders are searched only when named; plugin names are identifiers,
// checked before any file is looked at; a plugin file, its folder or a folder
// above it that others can write, or that another user owns, is refused with
// the reason and the fix. The planted fixture (tests/fixtures/planted_plugin.c)
// is an aidrl_double_tank.so whose constructor writes $AIDRL_TEST_MARKER: a
// marker file means foreign code ran.
#include "test_support.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/plugin_library.hpp>
#include <aidrl/core/report.hpp>
#include <aidrl/core/session.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <map>

namespace fs = std::filesystem;
using namespace aidrl;
using namespace aidrl_test;
using Catch::Contains;

namespace {

std::string planted_plugin() { return fixture_dir() + "/planted/aidrl_double_tank.so"; }

void chmod_or_fail(const std::string &path, mode_t mode) { REQUIRE(::chmod(path.c_str(), mode) == 0); }

// A copy of the planted plugin at dir/aidrl_double_tank.so.
std::string plant_copy(const std::string &dir) {
  const std::string to = (fs::path(dir) / "aidrl_double_tank.so").string();
  fs::copy_file(planted_plugin(), to, fs::copy_options::overwrite_existing);
  chmod_or_fail(to, 0755);
  return to;
}

// A folder others can write (as a shared Slurm scratch folder may be) with
// the planted plugin in it and in its plugins/ subfolder, the two places the
// old search path looked first.
struct WritableByOthers {
  TempDir dir;
  TempDir elsewhere;  // the marker lives outside the attacked folder
  std::string marker = elsewhere.file("marker");
  WritableByOthers() {
    fs::create_directories(dir.file("plugins"));
    plant_copy(dir.path());
    plant_copy(dir.file("plugins"));
    chmod_or_fail(dir.path(), 0777);
    chmod_or_fail(dir.file("plugins"), 0777);
    write_small_eval_set(dir.path());
  }
  bool planted_code_ran() const { return fs::exists(marker); }
};

std::string p_prior_manifest_text(const std::string &extra = "") {
  return extra +
         "[plant]\nplugin = \"double_tank\"\n\n[prior]\nplugin = \"p_controller\"\n\n"
         "[task]\nepisode_steps = 20\n\n[evaluation]\nepisodes = \"eval5.csv\"\n";
}

// `aidrl ARGS` run in folder cwd with AIDRL_TEST_MARKER set and no
// AIDRL_PLUGIN_PATH, stderr merged.
CommandResult aidrl_in(const std::string &cwd, const std::string &marker, const std::string &args) {
  return run_command("cd " + shell_quote(cwd) + " && env -u AIDRL_PLUGIN_PATH AIDRL_TEST_MARKER=" +
                         shell_quote(marker) + " " + shell_quote(cli_path()) + " " + args,
                     true);
}

std::string refusal(const std::function<void()> &load) {
  try {
    load();
  } catch (const PluginError &e) {
    return e.what();
  }
  FAIL("the plugin was not refused");
  return "";
}

}  // namespace

TEST_CASE("the planted fixture's constructor does write the marker when it is loaded", "[plugins][trust]") {
  // The control for the tests below: named by --plugin-path from a folder
  // only its owner can write, the planted file is loaded, so its marker
  // appears (and the load then fails: it is no aidrl plugin).
  TempDir trusted, work;
  plant_copy(trusted.path());
  write_small_eval_set(work.path());
  write_text(work.file("p.toml"), p_prior_manifest_text());
  const std::string marker = work.file("marker");
  const CommandResult r =
      aidrl_in(work.path(), marker, "evaluate p.toml --csv '' --plugin-path " + shell_quote(trusted.path()));
  CHECK(r.exit_status == 1);
  CHECK_THAT(r.output, Contains("is not an aidrl plugin"));
  CHECK(fs::exists(marker));
}

TEST_CASE("aidrl evaluate does not run a plugin planted beside the manifest, and uses the built-in one",
          "[plugins][trust]") {
  WritableByOthers w;
  write_text(w.dir.file("p.toml"), p_prior_manifest_text());
  const CommandResult r = aidrl_in(w.dir.path(), w.marker, "evaluate p.toml --csv '' --json");
  INFO(r.output);
  REQUIRE(r.exit_status == 0);
  CHECK_FALSE(w.planted_code_ran());
  const nlohmann::json j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  CHECK(j.at("episodes").get<int>() == 5);
}

TEST_CASE("aidrl plugins and describe in a folder others can write do not load what is there",
          "[plugins][trust]") {
  WritableByOthers w;
  SECTION("plugins") {
    const CommandResult r = aidrl_in(w.dir.path(), w.marker, "plugins --json");
    REQUIRE(r.exit_status == 0);
    CHECK_FALSE(w.planted_code_ran());
    const nlohmann::json j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
    for (const auto &p : j.at("plugins")) CHECK(p.at("folder").get<std::string>() != w.dir.path());
    for (const auto &d : j.at("search_path")) CHECK(d.get<std::string>() != w.dir.path());
  }
  SECTION("describe") {
    const CommandResult r = aidrl_in(w.dir.path(), w.marker, "describe double_tank");
    REQUIRE(r.exit_status == 0);
    CHECK_FALSE(w.planted_code_ran());
    CHECK_THAT(r.output, Contains(build_plugin_dir() + "/aidrl_double_tank.so"));
  }
}

TEST_CASE("a report does not load plugins from a run folder, even one its manifest names",
          "[plugins][trust]") {
  // A run folder's manifest.toml (here with [plugins] path = ["."]) is data
  // the report reads, not a say in which code it runs.
  WritableByOthers w;
  const std::string manifest = w.dir.file("manifest.toml");
  write_text(manifest, p_prior_manifest_text("[plugins]\npath = [\".\", \"plugins\"]\n\n"));
  EnvGuard marker("AIDRL_TEST_MARKER", w.marker.c_str());
  EnvGuard no_path("AIDRL_PLUGIN_PATH", nullptr);
  CapturingLogger log;
  ControllerRunOptions o;
  o.logger = &log;
  o.tracking = TrackingOverride{{{3.0}}, 5};
  const ControllerRuns runs = run_controller("p", {PolicySource{1, manifest, ""}}, 0, o);
  CHECK_FALSE(w.planted_code_ran());
  CHECK(runs.evaluation.size() == 1);
  CHECK(runs.tracking.size() == 5);
}

TEST_CASE("aidrl report on run folders holding a planted plugin does not load it", "[plugins][trust][cli]") {
  // A shared folder of a job array: a finished run and a baseline, each with
  // the planted plugin beside its manifest.toml; the baseline's manifest even
  // names its own folder in [plugins] path, which the report ignores.
  WritableByOthers w;
  write_text(w.dir.file("train.toml"), training_manifest(3, 1000, 1000));
  const std::string run = w.dir.file("run");
  const CommandResult trained =
      aidrl_in(w.dir.path(), w.marker,
               "train train.toml --no-progress --out run --plugin-path " + shell_quote(fixture_dir()));
  INFO(trained.output);
  REQUIRE(trained.exit_status == 0);
  plant_copy(run);
  fs::create_directories(w.dir.file("baseline"));
  plant_copy(w.dir.file("baseline"));
  write_small_eval_set(w.dir.file("baseline"));
  write_text(w.dir.file("baseline/manifest.toml"), p_prior_manifest_text("[plugins]\npath = [\".\"]\n\n"));
  write_text(w.dir.file("baseline/baseline.json"),
             "{\"name\": \"p\", \"label\": \"P\", \"episodes\": 5, \"mean_return\": -1.0, "
             "\"mean_abs_error_cm\": 1.0}\n");
  REQUIRE_FALSE(w.planted_code_ran());
  TempDir out;
  const CommandResult r =
      aidrl_in(out.path(), w.marker,
               "report " + shell_quote(w.dir.path()) + " --no-plots --out " + shell_quote(out.file("r")) +
                   " --plugin-path " + shell_quote(fixture_dir()));
  INFO(r.output);
  CHECK(r.exit_status == 0);
  CHECK_THAT(r.output, !Contains("closed-loop runs failed"));
  CHECK_FALSE(w.planted_code_ran());
}

TEST_CASE("a plugin name that is not an identifier is refused before any file is looked at",
          "[plugins][trust]") {
  // The old loader joined the name into a path: with a folder aidrl_x beside
  // the manifest, "x/../../elsewhere/evil" reached any file.
  TempDir dir, elsewhere;
  fs::create_directories(dir.file("aidrl_x"));
  fs::create_directories(elsewhere.file("evil"));
  plant_copy(elsewhere.file("evil"));
  fs::rename(elsewhere.file("evil/aidrl_double_tank.so"), elsewhere.file("evil.so"));
  const std::string marker = elsewhere.file("marker");
  EnvGuard guard("AIDRL_TEST_MARKER", marker.c_str());
  const std::string evil = "x/../../" + fs::path(elsewhere.path()).filename().string() + "/evil";
  CapturingLogger log;
  SessionOptions o;
  o.logger = &log;
  o.plugin_dirs = {dir.path()};
  const std::string m =
      refusal([&] { Session s(parse_manifest("[plant]\nplugin = \"" + evil + "\"\n", dir.path()), o); });
  CHECK_THAT(m, Contains("test.toml:2: [plant] plugin: plugin name '" + evil + "' is not an identifier"));
  CHECK_THAT(m, Contains("lower case letters, digits and '_'"));
  CHECK_FALSE(fs::exists(marker));
  SECTION("a control byte in the name is shown escaped") {
    const std::string e =
        refusal([&] { load_plugin(PluginSearchPath::standard(), "a\x1b[31m", 0, "describe"); });
    CHECK_THAT(e,
               Contains("describe: plugin name 'a\\x1b[31m' is not an identifier", Catch::CaseSensitive::No));
    CHECK(e.find('\x1b') == std::string::npos);
  }
  SECTION("on the command line") {
    const CommandResult r =
        aidrl_in(dir.path(), marker, "describe " + shell_quote(evil) + " --plugin-path .");
    CHECK(r.exit_status == 1);
    CHECK_THAT(r.output, Contains("plugin name '" + evil + "' is not an identifier"));
    CHECK_FALSE(fs::exists(marker));
  }
  SECTION("the identifier rule") {
    for (const char *good : {"double_tank", "_x", "ppo2", "a"}) CHECK(is_plugin_name(good));
    for (const char *bad : {"", "2x", "Double", "a-b", "a.b", "a/b", "..", "a b"})
      CHECK_FALSE(is_plugin_name(bad));
    CHECK(is_plugin_name(std::string(kMaxPluginName, 'a')));
    CHECK_FALSE(is_plugin_name(std::string(kMaxPluginName + 1, 'a')));
  }
}

TEST_CASE("a --plugin-path folder others can write is refused the way ssh refuses a key",
          "[plugins][trust]") {
  TempDir dir, elsewhere;
  const std::string so = plant_copy(dir.path());
  const std::string marker = elsewhere.file("marker");
  EnvGuard guard("AIDRL_TEST_MARKER", marker.c_str());
  chmod_or_fail(dir.path(), 0777);
  SECTION("in a session") {
    CapturingLogger log;
    SessionOptions o;
    o.logger = &log;
    o.plugin_dirs = {dir.path()};
    const std::string m = refusal([&] { Session s(parse_manifest(p_prior_manifest_text(), dir.path()), o); });
    CHECK_THAT(m, Contains("test.toml: [plant]: refusing to load " + so + ": the folder " + dir.path() +
                           " is writable by others (mode 0777); chmod o-w " + dir.path()));
  }
  SECTION("from the command line, no other folder is tried instead") {
    write_small_eval_set(elsewhere.path());
    write_text(elsewhere.file("p.toml"), p_prior_manifest_text());
    const CommandResult r = aidrl_in(elsewhere.path(), marker,
                                     "evaluate p.toml --csv '' --plugin-path " + shell_quote(dir.path()));
    CHECK(r.exit_status == 1);
    CHECK_THAT(r.output, Contains("is writable by others (mode 0777); chmod o-w " + dir.path()));
  }
  SECTION("a group-writable folder of a group that is not the owner's own") {
    chmod_or_fail(dir.path(), 0775);
    if (::chown(dir.path().c_str(), static_cast<uid_t>(-1), 54321) != 0) {
      WARN("cannot chgrp (not root): the group case is not exercised");
      return;
    }
    const std::string m = refusal([&] { PluginLibrary::open(so); });
    CHECK_THAT(m, Contains("refusing to load " + so + ": the folder " + dir.path() +
                           " is writable by its group gid 54321 (mode 0775); chmod g-w " + dir.path()));
  }
  SECTION("a folder above it that others can write, without the sticky bit") {
    chmod_or_fail(dir.path(), 0755);
    fs::create_directories(dir.file("sub"));
    const std::string inner = plant_copy(dir.file("sub"));
    chmod_or_fail(dir.path(), 0777);
    const std::string m = refusal([&] { PluginLibrary::open(inner); });
    CHECK_THAT(m, Contains("refusing to load " + inner + ": the folder " + dir.path() +
                           " above it is writable by others (mode 0777); chmod o-w " + dir.path()));
    // With the sticky bit (as /tmp has) nobody else can swap sub: that is safe.
    chmod_or_fail(dir.path(), 01777);
    CHECK_NOTHROW(check_trusted_plugin(inner));
  }
  CHECK_FALSE(fs::exists(marker));
}

TEST_CASE("a plugin file others can write, or another user owns, or a link, is refused", "[plugins][trust]") {
  TempDir dir, elsewhere;
  const std::string so = plant_copy(dir.path());
  const std::string marker = elsewhere.file("marker");
  EnvGuard guard("AIDRL_TEST_MARKER", marker.c_str());
  SECTION("writable by others") {
    chmod_or_fail(so, 0757);
    CHECK_THAT(
        refusal([&] { PluginLibrary::open(so); }),
        Contains("refusing to load " + so + ": the file is writable by others (mode 0757); chmod o-w " + so));
  }
  SECTION("writable by a group that is not the owner's own") {
    chmod_or_fail(so, 0775);
    if (::chown(so.c_str(), static_cast<uid_t>(-1), 54321) != 0) {
      WARN("cannot chgrp (not root): the group case is not exercised");
      return;
    }
    CHECK_THAT(refusal([&] { PluginLibrary::open(so); }),
               Contains("the file is writable by its group gid 54321 (mode 0775); chmod g-w " + so));
  }
  SECTION("owned by another user") {
    if (::geteuid() != 0 || ::chown(so.c_str(), 54321, static_cast<gid_t>(-1)) != 0) {
      WARN("cannot chown (not root): the owner case is not exercised");
      return;
    }
    const std::string m = refusal([&] { PluginLibrary::open(so); });
    CHECK_THAT(m, Contains("refusing to load " + so +
                           ": the file is owned by uid 54321, not by you (root) or root"));
    CHECK_THAT(m, Contains("move the plugin to a folder you own"));
  }
  SECTION("a symbolic link") {
    const std::string link = elsewhere.file("aidrl_double_tank.so");
    fs::create_symlink(so, link);
    CHECK_THAT(refusal([&] { PluginLibrary::open(link); }),
               Contains("cannot load plugin '" + link + "': the file is a symbolic link"));
  }
  CHECK_FALSE(fs::exists(marker));
}

TEST_CASE("a manifest's [plugins] path is searched, relative to the manifest, ahead of the built-in plugins",
          "[plugins][trust]") {
  TempDir dir;
  fs::create_directories(dir.file("plugins"));
  fs::copy_file(fixture_dir() + "/aidrl_lag_plant.so", dir.file("plugins/aidrl_lag_plant.so"));
  EnvGuard no_path("AIDRL_PLUGIN_PATH", nullptr);
  CapturingLogger log;
  SessionOptions o;
  o.logger = &log;
  const std::string text = "[plugins]\npath = [\"plugins\"]\n\n[plant]\nplugin = \"lag_plant\"\n";
  Session s(parse_manifest(text, dir.path()), o);
  CHECK(s.plant().library().path() == dir.file("plugins/aidrl_lag_plant.so"));
  // The resolved manifest records the folder, absolute.
  CHECK_THAT(s.resolved_manifest(), Contains("[plugins]\npath = [\"" + dir.file("plugins") + "\"]\n"));
  SECTION("without it, the same manifest finds no lag_plant") {
    REQUIRE_THROWS_WITH(
        Session(parse_manifest("[plant]\nplugin = \"lag_plant\"\n", dir.path()), o),
        Contains("plugin 'lag_plant' not found") && Contains("The manifest's folder is not searched"));
  }
  SECTION("--plugin-path comes first, then [plugins] path, each shown with its origin") {
    const PluginSearchPath p = PluginSearchPath::standard({fixture_dir()}, {dir.file("plugins")});
    REQUIRE(p.folders().size() >= 3);
    CHECK(p.folders()[0].dir == fixture_dir());
    CHECK(p.folders()[0].origin == PluginOrigin::command_line);
    CHECK(p.folders()[1].origin == PluginOrigin::manifest);
    CHECK(p.find("lag_plant").path == fixture_dir() + "/aidrl_lag_plant.so");
    CHECK(p.find("lag_plant").folder.origin == PluginOrigin::command_line);
  }
}

TEST_CASE("a bad [plugins] section is a manifest error naming the line", "[plugins][trust][manifest]") {
  CapturingLogger log;
  SessionOptions o;
  o.logger = &log;
  auto open = [&](const std::string &plugins) {
    Session s(parse_manifest("[plugins]\n" + plugins + "\n[plant]\nplugin = \"double_tank\"\n", "."), o);
  };
  REQUIRE_THROWS_AS(open("pth = [\"x\"]\n"), ManifestError);
  REQUIRE_THROWS_WITH(open("pth = [\"x\"]\n"),
                      Contains("test.toml:2: [plugins] unknown key 'pth'; did you mean 'path'?"));
  REQUIRE_THROWS_WITH(open("path = \"x\"\n"),
                      Contains("test.toml:2: [plugins] path must be a list of strings"));
  REQUIRE_THROWS_WITH(open("path = [\"x\", 3]\n"),
                      Contains("test.toml:2: [plugins] path: every entry must be a string"));
  REQUIRE_THROWS_WITH(open("path = [\"\"]\n"), Contains("test.toml:2: [plugins] path: an entry is empty"));
}

TEST_CASE("aidrl plugins shows where each plugin came from", "[plugins][trust][cli]") {
  TempDir work;
  const CommandResult r = aidrl_in(work.path(), work.file("marker"),
                                   "plugins --json --plugin-path " + shell_quote(fixture_dir()));
  REQUIRE(r.exit_status == 0);
  const nlohmann::json j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  std::map<std::string, nlohmann::json> by_name;
  for (const auto &p : j.at("plugins"))
    if (p.contains("name")) by_name[p.at("name").get<std::string>()] = p;
  REQUIRE(by_name.count("lag_plant") == 1);
  CHECK(by_name["lag_plant"].at("folder") == fixture_dir());
  CHECK(by_name["lag_plant"].at("origin") == "command_line");
  REQUIRE(by_name.count("double_tank") == 1);
  CHECK(by_name["double_tank"].at("folder") == build_plugin_dir());
  CHECK(by_name["double_tank"].at("origin") == "build_tree");
  CHECK(j.at("search_folders").at(0).at("origin") == "command_line");

  const CommandResult text = aidrl_in(work.path(), work.file("marker"), "plugins");
  REQUIRE(text.exit_status == 0);
  CHECK_THAT(text.output, Contains("(from build tree " + build_plugin_dir() + ")"));
}
