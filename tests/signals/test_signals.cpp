// Signals against every command that drives a plant: each of simulate,
// evaluate, train, experiment, tune and report runs on aidrl-rig-emulator
// (real time, 50 ms samples, the rig's watchdog off so that nothing but the
// host's STOP stops the pump), gets SIGINT or SIGTERM at a random moment
// (seeded), and must exit with 128 + the signal's number within one sample
// time plus 1 s, having sent STOP: the emulator's pump is at 0 V and its log
// shows a STOP received after the signal. A second and a third signal
// during the shutdown must not cut it short.
#include <catch2/catch.hpp>

#include "emulator_process.hpp"
#include "support/child_process.hpp"
#include "support/files.hpp"

#include <signal.h>
#include <sys/stat.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using aidrl_test::ChildProcess;
using aidrl_test::ExitStatus;
using aidrl_test::now_s;
using aidrl_test::read_text;
using aidrl_test::TempDir;
using rig_test::EmulatorProcess;

namespace {

constexpr double kSampleTime = 0.05;  // s, the rig's sample period in these tests

void write_file(const std::string &path, const std::string &text) {
  std::ofstream(path, std::ios::binary) << text;
}

void sleep_s(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

// A real-time emulated rig with its watchdog off and its request log in a file.
class Rig {
 public:
  explicit Rig(const std::string &log_path) : log_path_(log_path), emulator_(start(log_path)) {}
  EmulatorProcess &emulator() { return *emulator_; }
  const std::string &device() const { return emulator_->device(); }
  /// STOP requests the emulator has received so far.
  long stops_received() const {
    std::istringstream log(read_text(log_path_));
    long n = 0;
    for (std::string line; std::getline(log, line);)
      if (line.find("<- ") != std::string::npos && line.find(" STOP") != std::string::npos) ++n;
    return n;
  }

 private:
  // Its stderr, the -v log of every request, goes to log_path.
  static std::unique_ptr<EmulatorProcess> start(const std::string &log_path) {
    return std::make_unique<EmulatorProcess>(
        std::vector<std::string>{"-v", "--watchdog-ms", "0", "--x1", "3", "--x2", "2"}, log_path);
  }
  std::string log_path_;
  std::unique_ptr<EmulatorProcess> emulator_;
};

std::string rig_plant(const std::string &device) {
  return "[plant]\nplugin = \"serial_rig\"\ndevice = \"" + device +
         "\"\nsample_time = 0.05\nwatchdog_timeout = 0   # off: only the host's STOP stops the pump\n";
}

std::string eval_set(const TempDir &dir, int episodes) {
  std::string csv = "episode,setpoint_x2,x1_0,x2_0\n";
  for (int i = 0; i < episodes; ++i) csv += std::to_string(i) + "," + std::to_string(3 + i % 5) + ",0,0\n";
  const std::string path = dir.file("eval_" + std::to_string(episodes) + ".csv");
  write_file(path, csv);
  return path;
}

// P prior on the rig, 20-sample (1 s) episodes.
std::string p_manifest(const TempDir &dir, const Rig &rig, int eval_episodes) {
  const std::string path = dir.file("p.toml");
  write_file(path, rig_plant(rig.device()) +
                       "[prior]\nplugin = \"p_controller\"\nkp = 2.0\nu0 = 5.0\n"
                       "[task]\nepisode_steps = 20\n[evaluation]\nepisodes = \"" +
                       eval_set(dir, eval_episodes) + "\"\n");
  return path;
}

// ResidualPPO on the rig: one 1 s evaluation episode at step 0, then
// rollouts of 5 episodes (5 s) per update.
std::string train_manifest(const TempDir &dir, const Rig &rig) {
  const std::string path = dir.file("train.toml");
  write_file(path, rig_plant(rig.device()) +
                       "[prior]\nplugin = \"p_controller\"\nkp = 2.0\nu0 = 5.0\n"
                       "[learner]\nplugin = \"ppo\"\nminibatch_size = 50\n"
                       "[task]\nepisode_steps = 20\naction_scale = 2.0\n"
                       "[training]\ntotal_steps = 100000\nepisodes_per_update = 5\neval_every = 0\n"
                       "[evaluation]\nepisodes = \"" +
                       eval_set(dir, 1) + "\"\n");
  return path;
}

/// What a command needs: its arguments, and whether it drives the pump (else
/// it only opens the rig: a tuner on a model, a report that refuses a rig).
struct Command {
  std::vector<std::string> args;
  bool drives_pump = true;
};

/// When the signal comes, in seconds after the run began.
struct Window {
  double earliest_s, latest_s;
};

using CommandFactory = std::function<Command(const TempDir &, Rig &)>;

Command simulate_command(const TempDir &dir, Rig &rig) {
  return {{"simulate", p_manifest(dir, rig, 1), "--setpoints", "2,6,9,4,1", "--steps-each", "200", "--out",
           dir.file("sim.csv")}};
}

Command evaluate_command(const TempDir &dir, Rig &rig) {
  return {{"evaluate", p_manifest(dir, rig, 20), "--csv", dir.file("eval_out.csv")}};
}

Command train_command(const TempDir &dir, Rig &rig) {
  return {{"train", train_manifest(dir, rig), "--out", dir.file("run"), "--no-progress"}};
}

Command experiment_command(const TempDir &dir, Rig &rig) {
  const std::string method = train_manifest(dir, rig);
  write_file(dir.file("exp.toml"),
             "[experiment]\nname = \"signals\"\nseeds = [1]\ntotal_steps = 100000\n"
             "eval_every = 0\n[[method]]\nname = \"R\"\nmanifest = \"" +
                 method + "\"\n");
  return {{"experiment", dir.file("exp.toml"), "--out", dir.file("exp"), "--jobs", "1"}};
}

Command tune_command(const TempDir &dir, Rig &rig) {
  // The rig is the plant; the tuning runs on the model in [prior.tuning_plant].
  write_file(dir.file("tune.toml"), rig_plant(rig.device()) +
                                        "[prior]\nplugin = \"pi_controller\"\n"
                                        "[prior.tuning_plant]\nplugin = \"double_tank\"\n"
                                        "[task]\nepisode_steps = 20\n"
                                        "[tuning]\nepisodes = 400\nepisode_steps = 400\n");
  return {{"tune", dir.file("tune.toml"), "--out", dir.file("tuned.toml")}, false};
}

Command report_command(const TempDir &dir, Rig &rig) {
  // Baselines whose manifests name the rig: the report opens it for each
  // (and refuses to drive it). Every reply 30 ms late keeps it busy.
  const std::string manifest = read_text(p_manifest(dir, rig, 1));
  const std::string src = dir.file("src");
  ::mkdir(src.c_str(), 0755);
  ::mkdir((src + "/run").c_str(), 0755);
  write_file(src + "/run/manifest.toml", manifest);
  write_file(src + "/run/evaluations.csv",
             "steps,updates,mean_return,std_return,mean_abs_error,std_abs_error\n0,0,-10,0,1,0\n");
  ::mkdir((src + "/baselines").c_str(), 0755);
  for (int i = 0; i < 40; ++i) {
    const std::string b = src + "/baselines/b" + std::to_string(100 + i);
    ::mkdir(b.c_str(), 0755);
    write_file(b + "/manifest.toml", manifest);
    write_file(b + "/baseline.json", "{\"name\": \"b" + std::to_string(100 + i) +
                                         "\", \"mean_return\": -10, \"mean_abs_error\": 1}\n");
  }
  rig.emulator().fault("delay 30 100000");
  return {{"report", src, "--out", dir.file("report"), "--no-plots"}, false};
}

// Waits until the command has begun: the pump driven, or the rig opened
// (ID, WDT and STOP received). Fails with the command's stderr if it ended.
void wait_until_running(ChildProcess &cli, Rig &rig, bool drives_pump, const std::string &stderr_path) {
  const double end = now_s() + 30.0;
  for (;;) {
    const auto st = rig.emulator().state();
    if (drives_pump ? st.at("pump") > 0.0 : st.at("commands") >= 3) return;
    if (const auto done = cli.wait_for(0))
      FAIL("the command ended (" << done->text() << ") before it drove the rig:\n" << read_text(stderr_path));
    if (now_s() > end)
      FAIL("the command did not start driving the rig within 30 s:\n" << read_text(stderr_path));
    sleep_s(0.01);
  }
}

// Runs a command, signals it `delay_s` after it began, checks how it ended.
void check_signal_stops(const CommandFactory &make, int sig, double delay_s) {
  TempDir dir("signals");
  Rig rig(dir.file("emulator.log"));
  const Command c = make(dir, rig);
  const std::string err = dir.file("stderr.txt");
  ChildProcess cli(AIDRL_TEST_CLI, c.args, dir.file("stdout.txt"), err);
  wait_until_running(cli, rig, c.drives_pump, err);
  sleep_s(delay_s);
  REQUIRE(cli.running());
  const long stops_before = rig.stops_received();
  const double sent = now_s();
  cli.send(sig);
  const auto status = cli.wait_for(kSampleTime + 1.0);
  const double took = now_s() - sent;
  INFO("aidrl " << c.args[0] << ", signal " << sig << " after " << delay_s << " s; stderr:\n"
                << read_text(err));
  REQUIRE(status.has_value());  // ended within one sample time plus 1 s
  CHECK(status->exited);
  CHECK(status->code == 128 + sig);
  CHECK(took <= kSampleTime + 1.0);
  const auto st = rig.emulator().state();
  CHECK(st.at("pump") == 0.0);
  CHECK(st.at("cmd") == 0.0);
  if (c.drives_pump) {
    CHECK(rig.stops_received() > stops_before);
  } else {
    // A command that only opens the rig (report, tune) may be signalled
    // between two openings, when the last close has already sent STOP and
    // the pump is off: then no new STOP is owed, but one must be logged.
    CHECK(rig.stops_received() >= 1);
  }
  CHECK_THAT(read_text(err), Catch::Contains("stopping at the next sample"));
}

// Seeded random moments in the window: SIGINT at one, SIGTERM at another.
void check_command(const CommandFactory &make, Window w, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> moment(w.earliest_s, w.latest_s);
  for (int sig : {SIGINT, SIGTERM}) check_signal_stops(make, sig, moment(rng));
}

// After the 1 s evaluation at step 0 of a training run: in a rollout.
constexpr Window kInRollout{1.4, 3.5};
constexpr Window kEarly{0.2, 1.5};

}  // namespace

TEST_CASE("simulate on the rig stops and sends STOP", "[signals][process]") {
  check_command(simulate_command, kEarly, 101);
}

TEST_CASE("evaluate on the rig stops and sends STOP", "[signals][process]") {
  check_command(evaluate_command, kEarly, 102);
}

TEST_CASE("train on the rig stops within a sample and sends STOP", "[signals][process]") {
  check_command(train_command, kInRollout, 103);
}

TEST_CASE("experiment on the rig stops within a sample and sends STOP", "[signals][process]") {
  check_command(experiment_command, kInRollout, 104);
}

TEST_CASE("tune with the rig as plant stops and leaves it stopped", "[signals][process]") {
  check_command(tune_command, {0.2, 1.0}, 105);
}

TEST_CASE("report over rig runs stops and leaves the rig stopped", "[signals][process]") {
  check_command(report_command, {0.3, 1.5}, 106);
}

TEST_CASE("SIGHUP (the terminal closed) stops simulate like Ctrl-C", "[signals][process]") {
  check_signal_stops(simulate_command, SIGHUP, 0.4);
}

TEST_CASE("a second and a third signal during the shutdown do not cut it short", "[signals][process]") {
  TempDir dir("signals");
  Rig rig(dir.file("emulator.log"));
  const Command c = evaluate_command(dir, rig);
  const std::string err = dir.file("stderr.txt");
  ChildProcess cli(AIDRL_TEST_CLI, c.args, dir.file("stdout.txt"), err);
  wait_until_running(cli, rig, true, err);
  sleep_s(0.5);
  // Every reply from now on 150 ms late: the shutdown (the sample in
  // flight, then STOP) takes about half a second, and the later signals
  // arrive in the middle of it.
  rig.emulator().fault("delay 150 100000");
  const long stops_before = rig.stops_received();
  cli.send(SIGINT);
  sleep_s(0.1);
  cli.send(SIGTERM);
  sleep_s(0.05);
  cli.send(SIGINT);
  const auto status = cli.wait_for(kSampleTime + 1.0 + 0.15);
  INFO("stderr:\n" << read_text(err));
  REQUIRE(status.has_value());
  CHECK(status->exited);
  CHECK(status->code == 130);  // the first signal's
  const auto st = rig.emulator().state();
  CHECK(st.at("pump") == 0.0);
  CHECK(rig.stops_received() > stops_before);
  const std::string text = read_text(err);
  CHECK_THAT(text, Catch::Contains("SIGINT: stopping at the next sample"));
  CHECK_THAT(text, Catch::Contains("already stopping"));
}
