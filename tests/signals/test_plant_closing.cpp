// The host's side of leaving a plant safe, with a fixture plant that logs
// every step, safe_stop and destroy: the instance is owned from the moment
// create() returns (a plant the host refuses afterwards is still stopped
// and destroyed), every close calls safe_stop exactly once and then
// destroy, and a real-time plant's evaluation ends at the next sample after
// a stop request while a simulator's runs to its end.
#include <catch2/catch.hpp>

#include <aidrl/core/errors.hpp>
#include <aidrl/core/session.hpp>
#include <aidrl/core/stop_request.hpp>

#include <cstdlib>
#include <fstream>
#include <memory>
#include <mutex>
#include <string>
#include <unistd.h>
#include <vector>

using namespace aidrl;

namespace {

// Keeps the fixture's notes in order; sets a stop flag when it sees a step.
class NoteLogger : public Logger {
 public:
  void log(int, const std::string &source, const std::string &message) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (source.rfind("closing_", 0) != 0) return;
    notes_.push_back(message);
    if (stop_ != nullptr && message == "step " + std::to_string(stop_at_step_)) stop_->store(true);
  }
  /// Sets *stop once the plant reports step n.
  void stop_at(StopFlag *stop, int n) {
    stop_ = stop;
    stop_at_step_ = n;
  }
  std::vector<std::string> notes() {
    std::lock_guard<std::mutex> lock(mutex_);
    return notes_;
  }
  long count(const std::string &what) {
    long n = 0;
    for (const std::string &s : notes())
      if (s == what) ++n;
    return n;
  }
  long steps() {
    long n = 0;
    for (const std::string &s : notes())
      if (s.rfind("step ", 0) == 0) ++n;
    return n;
  }

 private:
  std::mutex mutex_;
  std::vector<std::string> notes_;
  StopFlag *stop_ = nullptr;
  int stop_at_step_ = 0;
};

// A folder with an evaluation set of two 20-sample episodes and a manifest.
class Setup {
 public:
  explicit Setup(const std::string &plant) {
    char templ[] = "/tmp/aidrl-closing-XXXXXX";
    if (mkdtemp(templ) == nullptr) throw std::runtime_error("mkdtemp failed");
    dir_ = templ;
    std::ofstream(dir_ + "/eval.csv") << "episode,setpoint_x2,x1_0,x2_0\n0,5,0,0\n1,3,0,0\n";
    std::ofstream(dir_ + "/m.toml") << "[plant]\nplugin = \"" << plant << "\"\n"
                                    << "[prior]\nplugin = \"p_controller\"\n"
                                    << "[task]\nepisode_steps = 20\n"
                                    << "[evaluation]\nepisodes = \"eval.csv\"\n";
  }
  ~Setup() {
    std::remove((dir_ + "/eval.csv").c_str());
    std::remove((dir_ + "/m.toml").c_str());
    ::rmdir(dir_.c_str());
  }
  std::unique_ptr<Session> open(Logger &log, const StopFlag *stop = nullptr) const {
    SessionOptions so;
    so.logger = &log;
    so.stop = stop;
    so.plugin_dirs = {AIDRL_TEST_CLOSING_PLANT_DIR};
    return std::make_unique<Session>(Manifest::load(dir_ + "/m.toml"), so);
  }

 private:
  std::string dir_;
};

}  // namespace

TEST_CASE("a plant refused after create() is stopped and destroyed, not leaked", "[signals][closing]") {
  Setup setup("closing_bad_info");
  NoteLogger log;
  try {
    setup.open(log);
    FAIL("a plant with a sample time of 0 was accepted");
  } catch (const PluginError &e) {
    CHECK_THAT(e.what(), Catch::Contains("plant 'closing_bad_info'") && Catch::Contains("sample time <= 0"));
  }
  CHECK(log.notes() == std::vector<std::string>{"safe_stop", "destroy"});
}

TEST_CASE("closing a session calls the plant's safe_stop exactly once, then destroy", "[signals][closing]") {
  Setup setup("closing_realtime");
  NoteLogger log;
  {
    auto session = setup.open(log);
    const double r = 5.0;
    session->loop().start(0, nullptr, &r);
    session->loop().step(false, false, false);
  }
  CHECK(log.notes() == std::vector<std::string>{"step 1", "safe_stop", "destroy"});
}

TEST_CASE("a real-time plant's evaluation ends at the next sample after a stop request",
          "[signals][closing]") {
  Setup setup("closing_realtime");
  NoteLogger log;
  StopFlag stop{false};
  log.stop_at(&stop, 25);  // episode 1 (of 2), its 5th sample
  {
    auto session = setup.open(log, &stop);
    try {
      session->evaluate();
      FAIL("the evaluation ran to its end after the stop request");
    } catch (const StopRequested &e) {
      CHECK(std::string(e.what()) == "stopped on request during evaluation episode 1 at sample 5 of 20");
    }
    CHECK(log.steps() == 25);
  }
  CHECK(log.count("safe_stop") == 1);
  CHECK(log.notes().back() == "destroy");
}

TEST_CASE("a simulator's evaluation runs to its end after a stop request", "[signals][closing]") {
  Setup setup("closing_simulator");
  NoteLogger log;
  StopFlag stop{false};
  log.stop_at(&stop, 5);
  auto session = setup.open(log, &stop);
  const EvalResult r = session->evaluate();
  CHECK(r.returns.size() == 2);
  CHECK(log.steps() == 40);
}
