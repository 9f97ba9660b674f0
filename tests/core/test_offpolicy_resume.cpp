// The off-policy learners (SAC, TD3) across processes: an experiment
// killed with SIGKILL mid-run and started again ends with the figures and
// the statistics of an uninterrupted one, because each checkpoint holds
// the learner's whole state (networks, targets, optimisers, entropy
// coefficient, replay buffer, generator).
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

extern char **environ;

namespace {

// Small networks and a short warm-up, so that 2,000 samples make a few
// hundred gradient steps in a second or two.
std::string write_offpolicy_experiment(const TempDir &dir) {
  const std::string eval = aidrl_test::write_small_eval_set(dir.path());
  for (const char *learner : {"sac", "td3"})
    aidrl_test::write_text(dir.file(std::string(learner) + ".toml"),
                           "[plant]\nplugin = \"double_tank\"\n[prior]\nplugin = \"p_controller\"\n"
                           "[learner]\nplugin = \"" +
                               std::string(learner) +
                               "\"\nhidden_sizes = [32, 32]\nbatch_size = 64\nlearning_starts = 300\n"
                               "[task]\nepisode_steps = 200\n[training]\nepisodes_per_update = 1\n"
                               "[evaluation]\nepisodes = \"" +
                               eval + "\"\n");
  aidrl_test::write_text(dir.file("experiment.toml"),
                         "[experiment]\nname = \"offpolicy\"\nseeds = [1, 2]\ntotal_steps = 2000\n"
                         "eval_every = 1000\n"
                         "[[method]]\nname = \"SAC\"\nmanifest = \"sac.toml\"\n"
                         "[[method]]\nname = \"TD3\"\nmanifest = \"td3.toml\"\n");
  return dir.file("experiment.toml");
}

// A run folder's CSV text without its last column (update_ms: wall time).
std::string without_last_column(const std::string &csv) {
  std::string out;
  for (const std::string &line : aidrl_test::lines_of(csv)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

pid_t spawn_cli(const std::vector<std::string> &args) {
  std::vector<std::string> argv_s{aidrl_test::cli_path()};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char *> argv;
  for (std::string &a : argv_s) argv.push_back(&a[0]);
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv_s[0].c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  REQUIRE(rc == 0);
  return pid;
}

}  // namespace

TEST_CASE("SAC and TD3: killed with SIGKILL and run again, an experiment ends as if never interrupted",
          "[experiment][process][offpolicy]") {
  TempDir dir;
  const std::string file = write_offpolicy_experiment(dir);
  const std::string cli = aidrl_test::cli_path();
  REQUIRE(aidrl_test::run_command(cli + " experiment " + file + " --jobs 2 --out " + dir.file("whole"), false)
              .exit_status == 0);

  const std::string cut = dir.file("cut");
  const pid_t pid = spawn_cli({"experiment", file, "--jobs", "1", "--out", cut});
  // Killed once the first run has checkpointed past its first gradient
  // steps (episode 2 ends at 400 samples; learning starts at 300).
  const fs::path training = fs::path(cut) / "SAC" / "seed_1" / "training.csv";
  for (int i = 0; i < 100000; ++i) {
    std::error_code ec;
    if (fs::exists(training, ec) &&
        aidrl_test::lines_of(aidrl_test::read_text(training.string())).size() >= 3)
      break;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  REQUIRE(WIFSIGNALED(status));
  REQUIRE_FALSE(fs::exists(fs::path(cut) / "TD3" / "seed_2" / "final.ckpt"));  // really interrupted

  REQUIRE(
      aidrl_test::run_command(cli + " experiment " + file + " --jobs 2 --out " + cut, false).exit_status ==
      0);
  for (const char *method : {"SAC", "TD3"})
    for (const char *seed : {"seed_1", "seed_2"}) {
      const fs::path a = fs::path(dir.file("whole")) / method / seed, b = fs::path(cut) / method / seed;
      INFO(b.string());
      const std::string want = aidrl_test::read_text((a / "training.csv").string());
      REQUIRE(aidrl_test::lines_of(want).front().substr(aidrl_test::lines_of(want).front().rfind(',')) ==
              ",update_ms");
      CHECK(without_last_column(aidrl_test::read_text((b / "training.csv").string())) ==
            without_last_column(want));
      CHECK(aidrl_test::read_text((b / "evaluations.csv").string()) ==
            aidrl_test::read_text((a / "evaluations.csv").string()));
    }
}
