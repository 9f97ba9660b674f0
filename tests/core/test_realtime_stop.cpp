// Training on a real-time plant: a stop request is honoured at the next
// sample, not at the next update boundary (on the rig an update is a
// thousand 2 s samples), the plant is stopped safely, and the run folder
// holds a checkpoint of the last boundary to resume from.
#include "trainer_support.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/trainer.hpp>

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

namespace fs = std::filesystem;
using namespace aidrl;
using namespace aidrl_test;
using Catch::Contains;

namespace {

constexpr double kSampleTime = 0.005;  // s; an update is 1000 samples = 5 s

// The lag fixture as a wall-clock device; 20 episodes of 50 samples per update.
std::string realtime_manifest() {
  return "[plant]\nplugin = \"lag_plant\"\nrealtime = true\nsample_time_s = " + std::to_string(kSampleTime) +
         "\nrange_max = 10.0\n\n[learner]\nplugin = \"test_learner\"\nexpected_episode_steps = 50\n\n"
         "[task]\nepisode_steps = 50\n\n[training]\nseed = 3\ntotal_steps = 4000\nepisodes_per_update = 20\n"
         "eval_every = 0\n\n[evaluation]\nepisodes = \"eval5.csv\"\n";
}

// Requests a stop a little after the starting-point evaluation, so during
// the first rollout, and notes when.
class StopDuringRollout : public TrainObserver {
 public:
  StopDuringRollout(StopFlag &stop, Learner &learner) : stop_(stop), learner_(learner) {}
  ~StopDuringRollout() override {
    if (timer_.joinable()) timer_.join();
  }
  void on_evaluation(const TrainProgress &p, const EvalResult &) override {
    if (p.steps != 0) return;
    boundary_state = learner_.save();  // what the first rollout starts from
    timer_ = std::thread([this] {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      requested_at_ = std::chrono::steady_clock::now();
      stop_.store(true);
    });
  }
  void on_update(const TrainProgress &, const LearnerStats &) override { ++updates_; }
  std::chrono::steady_clock::time_point requested_at() {
    if (timer_.joinable()) timer_.join();
    return requested_at_;
  }
  int updates() const { return updates_; }
  std::vector<uint8_t> boundary_state;

 private:
  StopFlag &stop_;
  Learner &learner_;
  std::thread timer_;
  std::chrono::steady_clock::time_point requested_at_;
  std::atomic<int> updates_{0};
};

}  // namespace

TEST_CASE("a real-time plant's training stops within one sample of a request, mid-rollout, plant stopped",
          "[trainer][realtime]") {
  TempDir dir;
  StopFlag stop{false};
  TrainingSetup setup(dir, realtime_manifest(), &stop);
  REQUIRE(setup.session->plant().info().realtime);
  const std::string out = dir.file("run");
  Trainer trainer(*setup.session, out);
  StopDuringRollout observer(stop, *setup.session->learner());

  const TrainOutcome outcome = trainer.run(&observer);
  const auto returned_at = std::chrono::steady_clock::now();
  const double seconds_after_request =
      std::chrono::duration<double>(returned_at - observer.requested_at()).count();

  CHECK(outcome.stopped);
  CHECK_FALSE(outcome.completed);
  CHECK(observer.updates() == 0);  // stopped inside the first rollout, not after it
  // One sample plus a second of slack for a loaded machine; the rollout
  // alone would take 5 s, the old boundary-only stop about 4.8 s more.
  CHECK(seconds_after_request < kSampleTime + 1.0);
  bool stopped_safely = false;
  for (const std::string &m : setup.log.messages(AIDRL_LOG_INFO))
    stopped_safely = stopped_safely || m.find("lag_plant: safe_stop") != std::string::npos;
  CHECK(stopped_safely);
  // The partial rollout is dropped: the learner is that of the boundary
  // and the run can be resumed from there.
  CHECK(outcome.progress.steps == 0);
  CHECK(setup.session->learner()->save() == observer.boundary_state);
  CHECK(outcome.final_checkpoint == out + "/interrupted.ckpt");
  CHECK(find_latest_checkpoint(out) == out + "/interrupted.ckpt");
  TrainingSetup again(dir, realtime_manifest());
  Trainer resumed(*again.session, "");
  resumed.resume(out + "/interrupted.ckpt");
  CHECK(resumed.progress().steps == 0);
  CHECK(again.session->learner()->save() == observer.boundary_state);
}

TEST_CASE("a stop during a real-time plant's evaluation ends the run stopped, resumed, it evaluates first",
          "[trainer][realtime]") {
  TempDir dir;
  StopFlag stop{false};
  TrainingSetup setup(dir, realtime_manifest(), &stop);
  const std::string out = dir.file("run");
  Trainer trainer(*setup.session, out);
  std::chrono::steady_clock::time_point requested_at;
  // The starting-point evaluation is 5 episodes of 50 samples: 1.25 s.
  std::thread timer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    requested_at = std::chrono::steady_clock::now();
    stop.store(true);
  });
  TrainOutcome outcome;
  REQUIRE_NOTHROW(outcome = trainer.run());
  const auto returned_at = std::chrono::steady_clock::now();
  timer.join();
  CHECK(outcome.stopped);
  CHECK(std::chrono::duration<double>(returned_at - requested_at).count() < kSampleTime + 1.0);
  CHECK(outcome.final_checkpoint == out + "/interrupted.ckpt");
  CHECK(lines_of(read_text(out + "/evaluations.csv")).size() ==
        1);  // the header: no row for a cut-off evaluation
  bool stopped_safely = false;
  for (const std::string &m : setup.log.messages(AIDRL_LOG_INFO))
    stopped_safely = stopped_safely || m.find("lag_plant: safe_stop") != std::string::npos;
  CHECK(stopped_safely);

  TrainingSetup again(dir, realtime_manifest());
  Trainer resumed(*again.session, out);
  resumed.resume(find_latest_checkpoint(out));
  resumed.set_total_steps(0);  // only what is owed
  RecordingObserver obs;
  CHECK(resumed.run(&obs).completed);
  CHECK(obs.eval_steps == std::vector<uint64_t>{0});
  CHECK(lines_of(read_text(out + "/evaluations.csv")).size() == 2);
}
