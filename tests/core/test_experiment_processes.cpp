// Experiments across processes: an `aidrl experiment` killed with SIGKILL
// and started again ends bit-identical to an uninterrupted one, and shards
// run in separate processes merge into the same report as one run.
#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "test_support.hpp"

namespace fs = std::filesystem;
using aidrl_test::TempDir;
using aidrl_test::write_experiment;

extern char **environ;

namespace {

int run(const std::string &args) {
  return aidrl_test::run_command(aidrl_test::cli_path() + " " + args + " > /dev/null", false).exit_status;
}

std::vector<std::string> result_files(const std::string &out) {
  std::vector<std::string> files;
  for (const char *m : {"A", "B"})
    for (int seed = 1; seed <= 3; ++seed)
      for (const char *f : {"evaluations.csv", "training.csv"})
        files.push_back((fs::path(out) / m / ("seed_" + std::to_string(seed)) / f).string());
  return files;
}

}  // namespace

TEST_CASE("experiment: killed with SIGKILL and run again, it ends as if never interrupted",
          "[experiment][process]") {
  TempDir dir;
  aidrl_test::EnvGuard path("AIDRL_PLUGIN_PATH", aidrl_test::fixture_dir().c_str());
  const std::string file = write_experiment(dir, 200000);
  REQUIRE(run("experiment " + file + " --jobs 2 --out " + dir.file("whole")) == 0);

  const std::string cut = dir.file("cut");
  const std::string cli = aidrl_test::cli_path();
  std::vector<std::string> argv_s{cli, "experiment", file, "--jobs", "2", "--out", cut};
  std::vector<char *> argv;
  for (std::string &a : argv_s) argv.push_back(&a[0]);
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  REQUIRE(posix_spawn(&pid, cli.c_str(), &actions, nullptr, argv.data(), environ) == 0);
  posix_spawn_file_actions_destroy(&actions);
  // Kill it as soon as a run has checkpointed past its first update.
  const fs::path latest = fs::path(cut) / "A" / "seed_1" / "checkpoints" / "latest.ckpt";
  for (int i = 0; i < 50000; ++i) {
    std::error_code ec;
    if (fs::exists(latest, ec)) break;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  REQUIRE(WIFSIGNALED(status));
  std::size_t finished = 0;
  for (const char *m : {"A", "B"})
    for (int seed = 1; seed <= 3; ++seed)
      finished += fs::exists(fs::path(cut) / m / ("seed_" + std::to_string(seed)) / "final.ckpt");
  REQUIRE(finished < 6);  // it really was interrupted

  REQUIRE(run("experiment " + file + " --jobs 2 --out " + cut) == 0);
  const std::vector<std::string> a = result_files(dir.file("whole")), b = result_files(cut);
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO(b[i]);
    CHECK(aidrl_test::read_text(a[i]) == aidrl_test::read_text(b[i]));
  }
}

TEST_CASE("experiment: shards in separate processes report the same as one run", "[experiment][process]") {
  TempDir dir;
  aidrl_test::EnvGuard path("AIDRL_PLUGIN_PATH", aidrl_test::fixture_dir().c_str());
  const std::string file = write_experiment(dir, 4000);
  REQUIRE(run("experiment " + file + " --jobs 1 --out " + dir.file("whole")) == 0);
  for (int i = 0; i < 2; ++i)
    REQUIRE(run("experiment " + file + " --jobs 1 --shard " + std::to_string(i) + "/2 --out " +
                dir.file("shard" + std::to_string(i))) == 0);
  // Shard 1 holds no baseline (shard 0 runs those), so report both shards together.
  REQUIRE(run("report " + dir.file("whole") + " --out " + dir.file("r_whole") + " --no-plots") == 0);
  REQUIRE(run("report " + dir.file("shard0") + " " + dir.file("shard1") + " --out " + dir.file("r_sharded") +
              " --no-plots") == 0);
  for (const char *f : {"summary.csv", "summary_methods.csv", "tracking_segments.csv"}) {
    INFO(f);
    CHECK(aidrl_test::read_text(dir.file(std::string("r_whole/") + f)) ==
          aidrl_test::read_text(dir.file(std::string("r_sharded/") + f)));
  }
}
