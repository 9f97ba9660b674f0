// One writer per folder: a run folder and an experiment's output folder are
// locked while written, so a second process (or session) fails at once and
// touches nothing; the lock dies with its holder (kill -9 included); the
// temporary files of an interrupted atomic write are removed at the next
// start; and a failed unit's run.json says "failed" with the reason.
#include <aidrl/core/experiment.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/run_lock.hpp>
#include <aidrl/core/trainer.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "test_support.hpp"
#include "trainer_support.hpp"

namespace fs = std::filesystem;
using namespace aidrl;
using aidrl_test::TempDir;
using aidrl_test::write_experiment;
using Catch::Matchers::Contains;

extern char **environ;

namespace {

std::vector<fs::path> unit_dirs(const std::string &out) {
  std::vector<fs::path> dirs;
  for (const char *m : {"A", "B"})
    for (int seed = 1; seed <= 3; ++seed)
      dirs.push_back(fs::path(out) / m / ("seed_" + std::to_string(seed)));
  return dirs;
}

nlohmann::json run_json(const fs::path &unit) {
  return nlohmann::json::parse(aidrl_test::read_text((unit / "run.json").string()));
}

// Every unit says finished, and holds every evaluation of its schedule
// (steps 0, 1/4, 1/2, 3/4 and all of total_steps), the last at total_steps.
void check_all_finished_with_all_evaluations(const std::string &out, uint64_t total_steps) {
  for (const fs::path &unit : unit_dirs(out)) {
    INFO(unit.string());
    REQUIRE(run_json(unit)["status"] == "finished");
    const std::vector<std::string> rows =
        aidrl_test::lines_of(aidrl_test::read_text((unit / "evaluations.csv").string()));
    REQUIRE(rows.size() == 1 + 5);
    CHECK(rows.back().rfind(std::to_string(total_steps) + ",", 0) == 0);
  }
}

// Every file under a folder: size, modification time and bytes.
struct FileState {
  uintmax_t size = 0;
  long long mtime_ns = 0;
  std::string bytes;
  bool operator==(const FileState &o) const {
    return size == o.size && mtime_ns == o.mtime_ns && bytes == o.bytes;
  }
};

std::map<std::string, FileState> snapshot(const std::string &root) {
  std::map<std::string, FileState> files;
  for (const auto &entry : fs::recursive_directory_iterator(root)) {
    struct stat st {};
    REQUIRE(::lstat(entry.path().c_str(), &st) == 0);
    FileState f;
    f.mtime_ns = static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
    if (entry.is_regular_file()) {
      f.size = entry.file_size();
      f.bytes = aidrl_test::read_text(entry.path().string());
    }
    files[entry.path().string()] = f;
  }
  return files;
}

// `aidrl args...`, started in the background, its output dropped.
pid_t spawn_aidrl(const std::vector<std::string> &args) {
  const std::string cli = aidrl_test::cli_path();
  std::vector<std::string> argv_s{cli};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char *> argv;
  for (std::string &a : argv_s) argv.push_back(&a[0]);
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, cli.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  REQUIRE(rc == 0);
  return pid;
}

pid_t spawn_experiment(const std::string &file, const std::string &out) {
  return spawn_aidrl({"experiment", file, "--jobs", "1", "--out", out});
}

// Waits until the first unit has checkpointed past its first update: the
// process is then mid-run, holding its locks.
void wait_until_mid_run(const std::string &out) {
  const fs::path latest = fs::path(out) / "A" / "seed_1" / "checkpoints" / "latest.ckpt";
  for (int i = 0; i < 100000; ++i) {
    std::error_code ec;
    if (fs::exists(latest, ec)) return;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  FAIL("the experiment never checkpointed " << latest.string());
}

std::size_t count_finished(const std::string &out) {
  std::size_t n = 0;
  for (const fs::path &unit : unit_dirs(out)) n += fs::exists(unit / "final.ckpt");
  return n;
}

// Stops a child and waits until it has stopped: kill() returns before the
// signal is delivered, and a child running on another core goes on
// writing until then.
void freeze(pid_t pid) {
  REQUIRE(::kill(pid, SIGSTOP) == 0);
  int status = 0;
  while (waitpid(pid, &status, WUNTRACED) < 0 && errno == EINTR) {
  }
  REQUIRE(WIFSTOPPED(status));
}

int wait_exit_status(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Holds a lock from another thread until destroyed, like a second session;
// the constructor rethrows what taking the lock threw there.
class LockInOtherThread {
 public:
  explicit LockInOtherThread(std::string folder, std::string lock_file = kRunLockFile) {
    thread_ = std::thread([this, folder, lock_file] {
      std::unique_ptr<RunLock> lock;
      std::exception_ptr failure;
      try {
        lock = std::make_unique<RunLock>(folder, lock_file);
      } catch (...) {
        failure = std::current_exception();
      }
      std::unique_lock<std::mutex> l(mutex_);
      failure_ = failure;
      held_ = true;
      changed_.notify_all();
      if (!failure) changed_.wait(l, [this] { return release_; });
    });
    std::exception_ptr failure;
    {
      std::unique_lock<std::mutex> l(mutex_);
      changed_.wait(l, [this] { return held_; });
      failure = failure_;
    }
    if (failure) {
      thread_.join();
      std::rethrow_exception(failure);
    }
  }
  ~LockInOtherThread() {
    {
      std::lock_guard<std::mutex> l(mutex_);
      release_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  bool held_ = false, release_ = false;
  std::exception_ptr failure_;
  std::thread thread_;
};

// The planted leftovers of interrupted writes, and look-alikes that are not ours.
const std::vector<std::string> kLeftovers = {".evaluations.csv.tmp.Ab3xZ9", ".run.json.tmp.000000",
                                             "checkpoints/.latest.ckpt.tmp.q1W2e3"};
const std::vector<std::string> kNotOurs = {"notes.tmp.Ab3xZ9",          // no leading dot
                                           ".evaluations.csv.tmp.Ab3",  // not six characters
                                           ".x.tmp.Ab3xZ!",             // not letters and digits
                                           ".x.tmp.Ab3xZ9.keep",        // something after them
                                           ".tmp.Ab3xZ9",               // no file name
                                           "other/.a.tmp.Ab3xZ9",       // a folder the lock does not cover
                                           "checkpoints/deeper/.a.tmp.Ab3xZ9"};  // below the folders covered

void plant(const fs::path &dir, const std::vector<std::string> &names) {
  for (const std::string &name : names) {
    fs::create_directories((dir / name).parent_path());
    aidrl_test::write_text((dir / name).string(), "half-written");
  }
}

// Options for an in-process experiment into dir/out, logging to `log`.
ExperimentOptions experiment_options(const TempDir &dir, aidrl_test::CapturingLogger &log,
                                     unsigned jobs = 1) {
  ExperimentOptions o;
  o.out_dir = dir.file("out");
  o.jobs = jobs;
  o.logger = &log;
  return o;
}

}  // namespace

TEST_CASE("run lock: a second Trainer on a run folder fails at once, naming this process", "[locks]") {
  TempDir dir;
  const std::string manifest = aidrl_test::training_manifest(1, 2000, 1000);
  aidrl_test::TrainingSetup first(dir, manifest), second(dir, manifest);
  const std::string out = dir.file("run");
  std::mutex mutex;
  std::condition_variable changed;
  bool holding = false, release = false;
  std::thread holder([&] {
    Trainer trainer(*first.session, out);
    std::unique_lock<std::mutex> l(mutex);
    holding = true;
    changed.notify_all();
    changed.wait(l, [&] { return release; });
  });
  {
    std::unique_lock<std::mutex> l(mutex);
    changed.wait(l, [&] { return holding; });
  }
  const std::string expected =
      "another session of this process (pid " + std::to_string(::getpid()) + ") is writing " + out;
  CHECK_THROWS_AS(Trainer(*second.session, out), RunLockedError);
  CHECK_THROWS_WITH(Trainer(*second.session, out), Contains(expected));
  {
    std::lock_guard<std::mutex> l(mutex);
    release = true;
  }
  changed.notify_all();
  holder.join();
  // Released with its holder: the folder can be trained into again.
  Trainer again(*second.session, out);
  CHECK(again.run().completed);
}

TEST_CASE("run lock: nests on one thread, names its holder in the lock file, and says nothing once released",
          "[locks]") {
  TempDir dir;
  const std::string folder = dir.file("a/b");
  const std::string lock_file = (fs::path(folder) / kRunLockFile).string();
  {
    const RunLock outer(folder);
    REQUIRE(fs::is_directory(folder));  // made if missing
    const std::string text = aidrl_test::read_text(lock_file);
    CHECK_THAT(text, Contains("pid=" + std::to_string(::getpid()) + "\n"));
    CHECK_THAT(text, Contains("command=test_core"));
    {
      const RunLock nested(folder);  // the same thread: shares the lock
    }
    // Still held after the nested one ended.
    CHECK_THROWS_AS(LockInOtherThread(folder), RunLockedError);
  }
  CHECK(aidrl_test::read_text(lock_file).empty());
  LockInOtherThread now_free(folder);
}

TEST_CASE("run lock: a lock file left by a dead holder does not block", "[locks]") {
  TempDir dir;
  const std::string folder = dir.file("run");
  fs::create_directories(folder);
  aidrl_test::write_text((fs::path(folder) / kRunLockFile).string(),
                         "pid=999999\nhost=elsewhere\ncommand=aidrl train x\n");
  const RunLock lock(folder);
  CHECK_THAT(aidrl_test::read_text((fs::path(folder) / kRunLockFile).string()),
             Contains("pid=" + std::to_string(::getpid())));
}

TEST_CASE("run lock: a lock file that is a symbolic link is refused, not followed", "[locks]") {
  TempDir dir;
  const std::string folder = dir.file("run");
  fs::create_directories(folder);
  aidrl_test::write_text(dir.file("victim"), "keep me");
  fs::create_symlink(dir.file("victim"), fs::path(folder) / kRunLockFile);
  CHECK_THROWS_WITH(RunLock(folder),
                    Contains("cannot lock folder '" + folder + "': cannot open its lock file"));
  CHECK(aidrl_test::read_text(dir.file("victim")) == "keep me");
}

TEST_CASE("run lock: a Trainer removes what interrupted atomic writes left in its run folder, nothing else",
          "[locks]") {
  TempDir dir;
  const fs::path run = dir.file("run");
  plant(run, kLeftovers);
  plant(run, kNotOurs);
  aidrl_test::TrainingSetup setup(dir, aidrl_test::training_manifest(1, 1000, 1000));
  Trainer trainer(*setup.session, run.string());
  for (const std::string &name : kLeftovers) CHECK_FALSE(fs::exists(run / name));
  for (const std::string &name : kNotOurs) CHECK(fs::exists(run / name));
  CHECK(fs::exists(run / "manifest.toml"));
  CHECK(is_atomic_write_temp_name(".x.csv.tmp.Zz09aB"));
  CHECK_FALSE(is_atomic_write_temp_name("x.csv"));
}

TEST_CASE("run lock: an experiment removes leftovers in its unit and baseline folders at its next start",
          "[locks][experiment]") {
  TempDir dir;
  aidrl_test::EnvGuard path("AIDRL_PLUGIN_PATH", aidrl_test::fixture_dir().c_str());
  aidrl_test::CapturingLogger log;
  const ExperimentSpec spec = ExperimentSpec::load(write_experiment(dir, 4000));
  ExperimentOptions o = experiment_options(dir, log);
  REQUIRE(run_experiment(spec, o).failures.empty());
  const fs::path unit = fs::path(o.out_dir) / "B" / "seed_2",
                 baseline = fs::path(o.out_dir) / "baselines" / "P_prior";
  plant(unit, kLeftovers);
  plant(baseline, {".baseline.json.tmp.Zz09aB"});
  const ExperimentOutcome again = run_experiment(spec, o);  // every unit is skipped
  REQUIRE(again.failures.empty());
  CHECK(again.progress.skipped == 6);
  for (const std::string &name : kLeftovers) CHECK_FALSE(fs::exists(unit / name));
  CHECK_FALSE(fs::exists(baseline / ".baseline.json.tmp.Zz09aB"));
}

TEST_CASE("run lock: an experiment whose out folder another session writes fails at once and writes nothing",
          "[locks][experiment]") {
  TempDir dir;
  aidrl_test::EnvGuard path("AIDRL_PLUGIN_PATH", aidrl_test::fixture_dir().c_str());
  aidrl_test::CapturingLogger log;
  const ExperimentSpec spec = ExperimentSpec::load(write_experiment(dir, 4000));
  ExperimentOptions o = experiment_options(dir, log);
  LockInOtherThread other(o.out_dir);
  CHECK_THROWS_AS(run_experiment(spec, o), RunLockedError);
  CHECK_THROWS_WITH(run_experiment(spec, o), Contains("is writing " + o.out_dir));
  std::vector<std::string> entries;
  for (const auto &e : fs::directory_iterator(o.out_dir)) entries.push_back(e.path().filename().string());
  CHECK(entries == std::vector<std::string>{kRunLockFile});
}

TEST_CASE("run lock: the shards of an array share the out folder, one shard twice does not",
          "[locks][experiment]") {
  TempDir dir;
  aidrl_test::EnvGuard path("AIDRL_PLUGIN_PATH", aidrl_test::fixture_dir().c_str());
  aidrl_test::CapturingLogger log;
  const ExperimentSpec spec = ExperimentSpec::load(write_experiment(dir, 2000));
  ExperimentOptions o = experiment_options(dir, log);
  o.shard_count = 2;
  LockInOtherThread shard_0(o.out_dir, ".aidrl.shard-0-of-2.lock");
  o.shard_index = 0;
  CHECK_THROWS_WITH(run_experiment(spec, o), Contains("is writing " + o.out_dir));
  CHECK_FALSE(fs::exists(fs::path(o.out_dir) / "baselines"));  // shard 0's part: not touched
  o.shard_index = 1;
  const ExperimentOutcome one = run_experiment(spec, o);
  CHECK(one.failures.empty());
  CHECK(one.progress.finished == 3);
}

TEST_CASE("run lock: a unit that fails says so in run.json, with the reason", "[locks][experiment]") {
  TempDir dir;
  aidrl_test::EnvGuard path("AIDRL_PLUGIN_PATH", aidrl_test::fixture_dir().c_str());
  aidrl_test::CapturingLogger log;
  // Method A's learner fails its third update; B trains normally.
  const ExperimentSpec spec =
      ExperimentSpec::load(write_experiment(dir, 8000, "set = { \"learner.fail_on_update\" = 3 }\n"));
  ExperimentOptions o = experiment_options(dir, log, 2);
  const ExperimentOutcome r = run_experiment(spec, o);
  CHECK(r.failures.size() == 3);
  CHECK(r.progress.failed == 3);
  CHECK(r.progress.finished == 3);
  for (const fs::path &unit : unit_dirs(o.out_dir)) {
    INFO(unit.string());
    const nlohmann::json info = run_json(unit);
    if (unit.parent_path().filename() == "A") {
      CHECK(info["status"] == "failed");
      CHECK_THAT(info.value("error", std::string()),
                 Contains("failed with AIDRL_E_INTERNAL (internal error): update 3 failed on purpose"));
      CHECK_FALSE(fs::exists(unit / "final.ckpt"));
    } else {
      CHECK(info["status"] == "finished");
      CHECK_FALSE(info.contains("error"));
    }
  }
}

TEST_CASE(
    "run lock: a second `aidrl experiment` on the same --out fails at once and touches no file, the first loses nothing",
    "[locks][process]") {
  TempDir dir;
  aidrl_test::EnvGuard path("AIDRL_PLUGIN_PATH", aidrl_test::fixture_dir().c_str());
  const uint64_t steps = 16000;
  const std::string file = write_experiment(dir, steps), out = dir.file("out");
  const pid_t first = spawn_experiment(file, out);
  wait_until_mid_run(out);
  freeze(first);  // mid-run, holding its locks: the tree cannot change under the comparison
  REQUIRE(count_finished(out) < 6);
  const auto before = snapshot(out);

  const aidrl_test::CommandResult second =
      aidrl_test::run_command(aidrl_test::cli_path() + " experiment " + aidrl_test::shell_quote(file) +
                                  " --jobs 1 --out " + aidrl_test::shell_quote(out),
                              true);
  const auto after = snapshot(out);
  ::kill(first, SIGCONT);
  CHECK(second.exit_status == 1);
  CHECK_THAT(second.output,
             Contains("aidrl: error: another aidrl (pid " + std::to_string(first) + ", 'aidrl experiment " +
                      file + " --jobs 1 --out " + out + "') is writing " + out + "; wait for it or stop it"));
  CHECK(before == after);

  REQUIRE(wait_exit_status(first) == 0);
  check_all_finished_with_all_evaluations(out, steps);
}

TEST_CASE("run lock: a second `aidrl train` into a run folder being trained fails at once, naming the first",
          "[locks][process]") {
  TempDir dir;
  aidrl_test::write_small_eval_set(dir.path());
  aidrl_test::write_text(dir.file("train.toml"), aidrl_test::training_manifest(1, 100000000, 1000000));
  const std::string manifest = dir.file("train.toml"), run = dir.file("run");
  const pid_t first = spawn_aidrl(
      {"train", manifest, "--out", run, "--no-progress", "--plugin-path", aidrl_test::fixture_dir()});
  const std::string holder = "pid=" + std::to_string(first) + "\n";
  for (int i = 0; i < 100000; ++i) {
    std::error_code ec;
    if (fs::exists(fs::path(run) / kRunLockFile, ec) &&
        aidrl_test::read_text((fs::path(run) / kRunLockFile).string()).find(holder) != std::string::npos)
      break;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  freeze(first);
  const auto before = snapshot(run);
  const aidrl_test::CommandResult second = aidrl_test::run_command(
      aidrl_test::cli_path() + " train " + aidrl_test::shell_quote(manifest) + " --out " +
          aidrl_test::shell_quote(run) + " --resume --no-progress --plugin-path " +
          aidrl_test::shell_quote(aidrl_test::fixture_dir()),
      true);
  const auto after = snapshot(run);
  ::kill(first, SIGKILL);
  ::kill(first, SIGCONT);
  wait_exit_status(first);
  CHECK(second.exit_status == 1);
  CHECK_THAT(second.output,
             Contains("aidrl: error: another aidrl (pid " + std::to_string(first) + ", 'aidrl train " +
                      manifest + " --out " + run + " --no-progress --plugin-path " +
                      aidrl_test::fixture_dir() + "') is writing " + run + "; wait for it or stop it"));
  CHECK(before == after);
}

TEST_CASE(
    "run lock: after kill -9 of an `aidrl experiment` the next one is not blocked and completes every unit",
    "[locks][process]") {
  TempDir dir;
  aidrl_test::EnvGuard path("AIDRL_PLUGIN_PATH", aidrl_test::fixture_dir().c_str());
  const uint64_t steps = 16000;
  const std::string file = write_experiment(dir, steps), out = dir.file("out");
  const pid_t killed = spawn_experiment(file, out);
  wait_until_mid_run(out);
  ::kill(killed, SIGKILL);
  REQUIRE(wait_exit_status(killed) == -1);
  REQUIRE(count_finished(out) < 6);
  // What it leaves: lock files naming a dead process, and half-written files.
  CHECK_THAT(aidrl_test::read_text((fs::path(out) / kRunLockFile).string()),
             Contains("pid=" + std::to_string(killed) + "\n"));
  const fs::path unit = fs::path(out) / "A" / "seed_1";
  plant(unit, kLeftovers);

  const aidrl_test::CommandResult next =
      aidrl_test::run_command(aidrl_test::cli_path() + " experiment " + aidrl_test::shell_quote(file) +
                                  " --jobs 1 --out " + aidrl_test::shell_quote(out),
                              true);
  INFO(next.output);
  REQUIRE(next.exit_status == 0);
  check_all_finished_with_all_evaluations(out, steps);
  for (const std::string &name : kLeftovers) CHECK_FALSE(fs::exists(unit / name));
}
