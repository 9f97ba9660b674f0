// What `aidrl` says when the command line or a file is wrong, as a user
// meets it: the closest command or option for a misspelt one, numbers and
// ranges as people write them, the plugin folders searched and how to add
// one, and what an input path is (missing, a directory, unreadable). A
// wrong command line exits 2, a run that fails exits 1.
#include "test_support.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/experiment.hpp>

#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iterator>

using namespace aidrl_test;
using Catch::Matchers::Contains;

namespace {

namespace fs = std::filesystem;

// Runs `aidrl args` in folder dir, stderr merged into the output.
CommandResult aidrl_in(const std::string &dir, const std::string &args) {
  return run_command("cd " + shell_quote(dir) + " && " + shell_quote(cli_path()) + " " + args, true);
}

std::string example(const std::string &name) { return shell_quote(source_dir() + "/examples/" + name); }

// The number of entries of a folder (a refused command line writes nothing).
std::ptrdiff_t entries(const std::string &dir) {
  return std::distance(fs::directory_iterator(dir), fs::directory_iterator());
}

// A file this process's user cannot read. Root reads everything, so as root
// the command runs as nobody (setpriv), in a folder nobody may enter.
/** Runs the rest of a command line as nobody (the tests run as root in CI). */
constexpr const char *kDropRoot = "setpriv --reuid=65534 --regid=65534 --clear-groups ";

struct UnreadableFile {
  std::string path;
  std::string runner;  ///< prefix of the command line
};

UnreadableFile unreadable_file(const TempDir &dir, const std::string &name, const std::string &text) {
  UnreadableFile f{dir.file(name), ""};
  write_text(f.path, text);
  REQUIRE(::chmod(f.path.c_str(), 0) == 0);
  REQUIRE(::chmod(dir.path().c_str(), 0755) == 0);
  if (::geteuid() == 0) f.runner = kDropRoot;
  return f;
}

/** True when an unreadable file can be tested: not root, or root with
 *  setpriv and a build the unprivileged user (nobody) can run and whose
 *  examples it can read (not so in a clone under a private home or /root). */
bool can_drop_root() {
  if (::geteuid() != 0) return true;
  const std::string as_nobody = std::string(kDropRoot);
  return std::system("setpriv --help > /dev/null 2>&1") == 0 &&
         std::system((as_nobody + shell_quote(cli_path()) + " plugins > /dev/null 2>&1").c_str()) == 0 &&
         std::system((as_nobody + "test -r " + example("residual_ppo.toml")).c_str()) == 0;
}

}  // namespace

// ------------------------------------------------------------ commands and options

TEST_CASE("aidrl suggests the closest command for a misspelt one and exits 2", "[cli][messages]") {
  TempDir dir;
  const CommandResult r = aidrl_in(dir.path(), "evalute x.toml");
  CHECK(r.exit_status == 2);
  CHECK_THAT(r.output, Contains("aidrl: error: unknown command 'evalute'; did you mean 'evaluate'?\n"
                                "Commands: plugins, describe, evaluate, simulate, train, tune, experiment, "
                                "report, check, eval-set, export\n"
                                "Run 'aidrl --help' for what each command does."));
  CHECK_THAT(r.output, !Contains("A subcommand is required"));
}

TEST_CASE("aidrl lists the commands for a word close to none, and for no command", "[cli][messages]") {
  TempDir dir;
  const CommandResult far = aidrl_in(dir.path(), "frobnicate");
  CHECK(far.exit_status == 2);
  CHECK_THAT(far.output,
             Contains("aidrl: error: unknown command 'frobnicate'\nCommands: plugins, describe,"));
  CHECK_THAT(far.output, !Contains("did you mean"));
  const CommandResult none = aidrl_in(dir.path(), "");
  CHECK(none.exit_status == 2);
  CHECK_THAT(none.output,
             Contains("aidrl: error: a command is required: plugins, describe, evaluate, simulate, "
                      "train, tune, experiment, report, check, eval-set"));
}

TEST_CASE("aidrl suggests the closest option for a misspelt one", "[cli][messages]") {
  TempDir dir;
  const CommandResult r = aidrl_in(dir.path(), "train " + example("residual_ppo.toml") + " --stpes 5");
  CHECK(r.exit_status == 2);
  CHECK_THAT(r.output,
             Contains("aidrl train: error: unknown option '--stpes' for 'aidrl train'; did you mean "
                      "'--steps'?\nRun 'aidrl train --help' for its arguments and options."));
  CHECK(entries(dir.path()) == 0);  // nothing trained, no run folder
}

TEST_CASE("an option of another command says which commands have it", "[cli][messages]") {
  TempDir dir;
  const CommandResult r = aidrl_in(dir.path(), "evaluate " + example("p_prior.toml") + " --steps=5");
  CHECK(r.exit_status == 2);
  CHECK_THAT(r.output,
             Contains("aidrl evaluate: error: unknown option '--steps' for 'aidrl evaluate' (--steps is an "
                      "option of: train)"));
  const CommandResult far = aidrl_in(dir.path(), "evaluate " + example("p_prior.toml") + " --bogus");
  CHECK_THAT(far.output, Contains("unknown option '--bogus' for 'aidrl evaluate'\n"));
  // A one-letter option one edit from -h or -v is no misspelling of them.
  const CommandResult letter = aidrl_in(dir.path(), "evaluate " + example("p_prior.toml") + " -x");
  CHECK_THAT(letter.output, Contains("unknown option '-x' for 'aidrl evaluate'\n"));
  const CommandResult json = aidrl_in(dir.path(), "evaluate " + example("p_prior.toml") + " --jsn");
  CHECK_THAT(json.output, Contains("unknown option '--jsn' for 'aidrl evaluate'; did you mean '--json'?"));
}

TEST_CASE("a missing or extra positional names itself and the usage", "[cli][messages]") {
  TempDir dir;
  const CommandResult missing = aidrl_in(dir.path(), "evaluate");
  CHECK(missing.exit_status == 2);
  CHECK_THAT(
      missing.output,
      Contains("aidrl evaluate: error: manifest is required; usage: aidrl evaluate [OPTIONS] manifest"));
  const CommandResult extra =
      aidrl_in(dir.path(), "evaluate " + example("p_prior.toml") + " " + example("p_prior.toml"));
  CHECK(extra.exit_status == 2);
  CHECK_THAT(extra.output, Contains("aidrl evaluate: error: unexpected argument '" + source_dir() +
                                    "/examples/p_prior.toml' for 'aidrl evaluate'"));
}

// ------------------------------------------------------------ numbers

TEST_CASE("a negative --steps prints the rule, not a 300-digit range", "[cli][messages]") {
  TempDir dir;
  const CommandResult r = aidrl_in(dir.path(), "train " + example("residual_ppo.toml") + " --steps -5");
  CHECK(r.exit_status == 2);
  CHECK_THAT(r.output, Contains("aidrl train: error: --steps: expected a whole number >= 0, got -5\n"));
  CHECK_THAT(r.output, !Contains("179769"));
  CHECK(r.output.size() < 200);
  CHECK(entries(dir.path()) == 0);
}

TEST_CASE("whole-number options refuse text, fractions, overflow and values below their minimum",
          "[cli][messages]") {
  TempDir dir;
  const std::string m = example("p_prior.toml");
  auto says = [&](const std::string &args, const std::string &expected) {
    const CommandResult r = aidrl_in(dir.path(), args);
    INFO(args << "\n" << r.output);
    CHECK(r.exit_status == 2);
    CHECK_THAT(r.output, Contains(expected));
  };
  says("train " + m + " --steps abc", "--steps: expected a whole number >= 0, got 'abc'");
  says("train " + m + " --seed 1.5", "--seed: expected a whole number >= 0, got '1.5'");
  says("train " + m + " --steps 99999999999999999999",
       "--steps: expected a whole number >= 0 (at most 9223372036854775807), got 99999999999999999999");
  // simulate --seed used to wrap -1 around to 2^64 - 1 and run.
  says("simulate " + m + " --seed -1", "aidrl simulate: error: --seed: expected a whole number >= 0, got -1");
  says("simulate " + m + " --steps-each 0", "--steps-each: expected a whole number >= 1, got 0");
  says("check double_tank --timeout -1",
       "aidrl check: error: --timeout: expected a finite number > 0, got -1");
  says("check double_tank --timeout inf", "--timeout: expected a finite number > 0, got inf");
  says("experiment " + m + " -j 0", "--jobs: expected a whole number >= 1, got 0");
  CHECK(entries(dir.path()) == 0);  // no simulation.csv
}

TEST_CASE("describe prints defaults and ranges as people write them", "[cli][messages]") {
  TempDir dir;
  const CommandResult tank = aidrl_in(dir.path(), "describe double_tank");
  REQUIRE(tank.exit_status == 0);
  CHECK_THAT(tank.output, Contains("u_max                  real             default 10.0 "));
  CHECK_THAT(tank.output, Contains("[1e-6, inf] s"));
  CHECK_THAT(tank.output, !Contains("e+0") && !Contains("e-0"));
  const CommandResult ppo = aidrl_in(dir.path(), "describe ppo --json");
  REQUIRE(ppo.exit_status == 0);
  CHECK_THAT(ppo.output, Contains("\"range\": \"[1e-6, 10.0]\"") && Contains("\"range\": \"[-20.0, 20.0]\""));
  CHECK_THAT(ppo.output, Contains("\"default\": \"3e-4\""));
  const CommandResult task = aidrl_in(dir.path(), "describe task");
  CHECK_THAT(task.output, Contains("integral_scale         real             default 100.0 "));
}

TEST_CASE("a manifest value is shown as written in its error", "[cli][messages]") {
  TempDir dir;
  write_text(dir.file("range.toml"), "[plant]\nplugin = \"double_tank\"\nsample_time = -150.0\n");
  const CommandResult range = aidrl_in(dir.path(), "evaluate range.toml");
  CHECK(range.exit_status == 1);
  CHECK_THAT(range.output, Contains("range.toml:3: [plant] sample_time: value -150.0 is out of range"));
  write_text(dir.file("type.toml"), "[plant]\nplugin = \"double_tank\"\nsubsteps = 2.5\n");
  const CommandResult type = aidrl_in(dir.path(), "evaluate type.toml");
  CHECK_THAT(type.output,
             Contains("type.toml:3: [plant] substeps: wrong type: expected an integer, got a real "
                      "(2.5)"));
}

// ------------------------------------------------------------ plugins

TEST_CASE("a plugin not found lists the folders searched, which are missing, and how to add one",
          "[cli][messages][plugins]") {
  TempDir dir;
  const std::string absent = dir.file("absent");
  EnvGuard env("AIDRL_PLUGIN_PATH", dir.path().c_str());
  const CommandResult r = aidrl_in(dir.path(), "describe double_tnk --plugin-path " + shell_quote(absent));
  CHECK(r.exit_status == 1);
  CHECK_THAT(r.output,
             Contains("plugin 'double_tnk' not found: no aidrl_double_tnk.so in the search path:\n  " +
                      absent + "  (--plugin-path; does not exist)\n  " + dir.path() +
                      "  (AIDRL_PLUGIN_PATH)\n  " + build_plugin_dir() + "  (build tree)\n"));
  CHECK_THAT(r.output, Contains("Did you mean 'double_tank'?\n"));
  CHECK_THAT(r.output,
             Contains("The manifest's folder is not searched: add a folder with --plugin-path DIR on "
                      "the aidrl command line (repeatable), AIDRL_PLUGIN_PATH=DIR1:DIR2 in the "
                      "environment or the manifest's [plugins] path = [\"DIR\"] (relative to the "
                      "manifest)"));
  CHECK_THAT(r.output, Contains("or install aidrl_double_tnk.so into one of the folders above."));
}

// ------------------------------------------------------------ input files

TEST_CASE("a missing manifest says so and suggests the closest file name", "[cli][messages][files]") {
  TempDir dir;
  write_text(dir.file("plant.toml"), "");
  const CommandResult r = aidrl_in(dir.path(), "evaluate plant.tml");
  CHECK(r.exit_status == 2);
  CHECK_THAT(r.output,
             Contains("aidrl evaluate: error: manifest: cannot read 'plant.tml': no such file; did you "
                      "mean 'plant.toml'?"));
}

TEST_CASE("a manifest that is a directory says so, and names a run folder's manifest",
          "[cli][messages][files]") {
  TempDir dir;
  fs::create_directories(dir.file("run"));
  write_text(dir.file("run/manifest.toml"), "");
  const CommandResult run = aidrl_in(dir.path(), "evaluate run");
  CHECK(run.exit_status == 2);
  CHECK_THAT(run.output,
             Contains("manifest: cannot read 'run': is a directory, not a manifest file; did you mean "
                      "'run/manifest.toml'?"));
  fs::create_directories(dir.file("empty"));
  CHECK_THAT(aidrl_in(dir.path(), "evaluate empty").output,
             Contains("cannot read 'empty': is a directory, not a manifest file\n"));
}

TEST_CASE("an unreadable manifest says permission denied", "[cli][messages][files]") {
  if (!can_drop_root()) {
    WARN("running as root, and nobody cannot run this build (no setpriv, or a private folder): not tested");
    return;
  }
  TempDir dir;
  const UnreadableFile f = unreadable_file(dir, "secret.toml", "[plant]\n");
  const CommandResult r =
      run_command(f.runner + shell_quote(cli_path()) + " evaluate " + shell_quote(f.path), true);
  CHECK(r.exit_status == 2);
  CHECK_THAT(r.output, Contains("manifest: cannot read '" + f.path +
                                "': permission denied (the file is not readable by this user)"));
}

TEST_CASE("a checkpoint that is a directory says 'is a directory', not bad magic", "[cli][messages][files]") {
  TempDir dir;
  fs::create_directories(dir.file("run"));
  write_text(dir.file("run/final.ckpt"), "");
  const CommandResult run =
      aidrl_in(dir.path(), "evaluate " + example("residual_ppo.toml") + " --checkpoint run");
  CHECK(run.exit_status == 2);
  CHECK_THAT(run.output,
             Contains("aidrl evaluate: error: --checkpoint: cannot read 'run': is a directory, not a "
                      "checkpoint file; did you mean 'run/final.ckpt'?"));
  CHECK_THAT(run.output, !Contains("magic"));
  fs::create_directories(dir.file("plain"));
  const CommandResult plain =
      aidrl_in(dir.path(), "simulate " + example("residual_ppo.toml") + " --checkpoint plain");
  CHECK_THAT(plain.output,
             Contains("aidrl simulate: error: --checkpoint: cannot read 'plain': is a directory, not "
                      "a checkpoint file; name a .ckpt file (a run folder holds final.ckpt and "
                      "checkpoints/latest.ckpt)"));
}

TEST_CASE("a missing, empty or foreign checkpoint says which", "[cli][messages][files]") {
  TempDir dir;
  const std::string evaluate = "evaluate " + example("residual_ppo.toml") + " --checkpoint ";
  const CommandResult missing = aidrl_in(dir.path(), evaluate + "absent.ckpt");
  CHECK(missing.exit_status == 2);
  CHECK_THAT(missing.output, Contains("--checkpoint: cannot read 'absent.ckpt': no such file"));
  write_text(dir.file("empty.ckpt"), "");
  const CommandResult empty = aidrl_in(dir.path(), evaluate + "empty.ckpt");
  CHECK(empty.exit_status == 1);
  CHECK_THAT(empty.output,
             Contains("aidrl: error: 'empty.ckpt' is not an aidrl checkpoint (the file is empty); "
                      "name a .ckpt file of a run folder (final.ckpt, checkpoints/latest.ckpt)"));
  const CommandResult foreign = aidrl_in(dir.path(), evaluate + example("p_prior.toml"));
  CHECK(foreign.exit_status == 1);
  CHECK_THAT(
      foreign.output,
      Contains("is not an aidrl checkpoint (it does not begin with the checkpoint signature AIDRLCK)"));
}

TEST_CASE("an unreadable checkpoint says permission denied", "[cli][messages][files]") {
  if (!can_drop_root()) {
    WARN("running as root, and nobody cannot run this build (no setpriv, or a private folder): not tested");
    return;
  }
  TempDir dir;
  const UnreadableFile f = unreadable_file(dir, "run.ckpt", "AIDRLCK");
  const CommandResult r =
      run_command(f.runner + shell_quote(cli_path()) + " evaluate " + example("residual_ppo.toml") +
                      " --checkpoint " + shell_quote(f.path),
                  true);
  CHECK(r.exit_status == 2);
  CHECK_THAT(r.output, Contains("--checkpoint: cannot read '" + f.path + "': permission denied"));
}

TEST_CASE("an evaluation set that is missing, a directory or unreadable says which",
          "[cli][messages][files]") {
  TempDir dir;
  auto manifest_with = [&](const std::string &episodes) {
    write_text(dir.file("m.toml"),
               "[plant]\nplugin = \"double_tank\"\n[prior]\nplugin = \"p_controller\"\n"
               "[evaluation]\nepisodes = \"" +
                   episodes + "\"\n");
    return dir.file("m.toml");
  };
  const std::string tail = " cannot be read: ";
  CHECK_THAT(aidrl_in(dir.path(), "evaluate " + shell_quote(manifest_with("absent.csv"))).output,
             Contains("evaluation set '" + dir.file("absent.csv") + "'" + tail + "no such file"));
  fs::create_directories(dir.file("sets"));
  const CommandResult folder = aidrl_in(dir.path(), "evaluate " + shell_quote(manifest_with("sets")));
  CHECK(folder.exit_status == 1);
  CHECK_THAT(folder.output, Contains("evaluation set '" + dir.file("sets") + "'" + tail +
                                     "is a directory, not a regular file"));
  if (!can_drop_root()) return;
  const UnreadableFile f = unreadable_file(dir, "secret.csv", "");
  const std::string m = manifest_with("secret.csv");
  REQUIRE(::chmod(m.c_str(), 0644) == 0);
  const CommandResult r =
      run_command(f.runner + shell_quote(cli_path()) + " evaluate " + shell_quote(m), true);
  CHECK_THAT(r.output, Contains("evaluation set '" + f.path + "'" + tail + "permission denied"));
}

TEST_CASE("an experiment file or a method manifest that is a directory says so", "[cli][messages][files]") {
  TempDir dir;
  fs::create_directories(dir.file("exp"));
  const CommandResult folder = aidrl_in(dir.path(), "experiment exp");
  CHECK(folder.exit_status == 2);
  CHECK_THAT(
      folder.output,
      Contains("aidrl experiment: error: file: cannot read 'exp': is a directory, not an experiment file"));
  CHECK_THAT(aidrl_in(dir.path(), "experiment absent.toml").output,
             Contains("file: cannot read 'absent.toml': no such file"));
  // Read as every input is: a folder is refused by name (toml++ alone said "could not be opened").
  CHECK_THROWS_WITH(
      aidrl::ExperimentSpec::load(dir.file("exp")),
      Contains("cannot read experiment '" + dir.file("exp") + "': is a directory, not a regular file"));
  write_text(dir.file("e.toml"),
             "[experiment]\nname = \"x\"\nseeds = [1]\ntotal_steps = 10\neval_every = 10\n"
             "[[method]]\nname = \"A\"\nmanifest = \"exp\"\n");
  CHECK_THROWS_WITH(aidrl::ExperimentSpec::load(dir.file("e.toml")),
                    Contains("manifest 'exp' is a directory, not a manifest file"));
}

TEST_CASE("report names a missing folder and a file given as one", "[cli][messages][files]") {
  TempDir dir;
  CHECK_THAT(aidrl_in(dir.path(), "report runz").output,
             Contains("aidrl report: error: dirs: cannot read 'runz': no such directory"));
  write_text(dir.file("a.toml"), "");
  CHECK_THAT(
      aidrl_in(dir.path(), "report a.toml").output,
      Contains("dirs: cannot read 'a.toml': is a file, not a directory; name the folders that hold the "
               "run folders"));
}

TEST_CASE("train --resume on a folder with no checkpoint warns and starts at step 0",
          "[cli][messages][files]") {
  TempDir dir;
  const CommandResult r = aidrl_in(dir.path(), "train " + example("residual_ppo.toml") +
                                                   " --steps 200 --out fresh --resume --no-progress");
  CHECK(r.exit_status == 0);
  CHECK_THAT(r.output,
             Contains("aidrl: warning: train: --resume: run folder 'fresh' holds no checkpoint yet, so "
                      "training starts at step 0"));
  CHECK(fs::exists(dir.file("fresh/final.ckpt")));
}
