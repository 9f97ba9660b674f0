// Tracking runs: the plan of a manifest's [tracking] section with its
// defaults from the plant (the double tank keeps the paper's 2, 6, 9, 4,
// 1 cm from empty tanks; a plant that declares no start state starts in the
// middle of its state ranges), plans for several outputs, every refused
// value with file, line and key, and run_tracking itself.
#include "test_support.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/session.hpp>
#include <aidrl/core/stop_request.hpp>
#include <aidrl/core/tracking.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace aidrl_test;
using Catch::Matchers::Contains;

namespace {

using Segments = std::vector<std::vector<double>>;

const char *const kDoubleTankP =
    "[plant]\nplugin = \"double_tank\"\n\n"
    "[prior]\nplugin = \"p_controller\"\nkp = 2.0\nu0 = 5.0\n";

const char *const kTwinLag = "[plant]\nplugin = \"twin_lag\"\n";

// A session of text (the file test.toml), the fixtures found first.
aidrl::Session open(const std::string &text) {
  static CapturingLogger logger;
  const TempDir dir;
  return aidrl::Session(parse_manifest(text, dir.path()), fixture_options(&logger));
}

// The ManifestError message of opening text ("" if it opens).
std::string refusal(const std::string &text) {
  try {
    open(text);
  } catch (const aidrl::ManifestError &e) {
    return e.what();
  }
  return "";
}

// Every sample run_tracking reports: step, segment, reward, set point, output.
struct Seen {
  std::vector<int> steps;
  std::vector<std::size_t> segments;
  std::vector<std::vector<double>> r, y;
  std::vector<double> rewards;
};

Seen run(aidrl::Session &s, const aidrl::TrackingPlan &plan, const aidrl::StopFlag *stop = nullptr) {
  Seen seen;
  aidrl::run_tracking(s.loop(), s.plant().info(), plan, 0, stop,
                      [&](const aidrl::ClosedLoop &loop, const aidrl::TrackingSample &sample) {
                        seen.steps.push_back(sample.step);
                        seen.segments.push_back(sample.segment);
                        seen.rewards.push_back(sample.reward);
                        seen.r.push_back(loop.r());
                        seen.y.push_back(loop.y());
                      });
  return seen;
}

}  // namespace

TEST_CASE("the double tank's default tracking plan is the paper's: 2, 6, 9, 4, 1 cm from empty tanks",
          "[tracking]") {
  aidrl::Session s = open(kDoubleTankP);
  CHECK(s.plant().info().state_start == std::vector<double>{0.0, 0.0});
  CHECK(s.plant().info().state_start_declared);
  const aidrl::TrackingPlan &plan = s.tracking();
  CHECK(plan.setpoints == Segments{{2.0}, {6.0}, {9.0}, {4.0}, {1.0}});  // exact, not approximate
  CHECK(plan.steps_each == 200);
  CHECK(plan.total_steps() == 1000);
  CHECK(plan.start_state == std::vector<double>{0.0, 0.0});
  CHECK(plan.start_description == "the plant's nominal start state (x1 = 0 cm, x2 = 0 cm)");
  // steps_each follows [task] episode_steps.
  CHECK(open(std::string(kDoubleTankP) + "\n[task]\nepisode_steps = 50\n").tracking().steps_each == 50);
}

TEST_CASE("run_tracking on the double tank is the old hand-written tracking loop, sample for sample",
          "[tracking]") {
  aidrl::Session s = open(kDoubleTankP);
  const Seen seen = run(s, s.tracking());
  REQUIRE(seen.steps.size() == 1001);  // the start and 1000 steps
  // The loop every caller wrote before: start from zeros at 2 cm, then each
  // set point for 200 samples.
  aidrl::Session by_hand = open(kDoubleTankP);
  aidrl::ClosedLoop &loop = by_hand.loop();
  const double zeros[2] = {0.0, 0.0}, first = 2.0;
  loop.start(0, zeros, &first);
  CHECK(seen.y[0] == loop.y());
  CHECK(seen.steps[0] == 0);
  CHECK(seen.rewards[0] == 0.0);
  int k = 1;
  for (double r : {2.0, 6.0, 9.0, 4.0, 1.0}) {
    loop.set_setpoint(&r);
    for (int t = 0; t < 200; ++t, ++k) {
      const double reward = loop.step(false, false, false);
      INFO("step " << k);
      REQUIRE(seen.steps[k] == k);
      REQUIRE(seen.segments[k] == static_cast<std::size_t>((k - 1) / 200));
      REQUIRE(seen.r[k] == std::vector<double>{r});
      REQUIRE(seen.y[k] == loop.y());
      REQUIRE(seen.rewards[k] == reward);
    }
  }
}

TEST_CASE("a plant that declares no start state starts in the middle of each state range", "[tracking]") {
  // twin_lag links without set_state_start: ranges [0, 10] cm and [0, 40] degC.
  aidrl::Session s = open(kTwinLag);
  CHECK_FALSE(s.plant().info().state_start_declared);
  CHECK(s.plant().info().state_start == std::vector<double>{5.0, 20.0});
  const aidrl::TrackingPlan &plan = s.tracking();
  CHECK(plan.start_state == std::vector<double>{5.0, 20.0});
  CHECK(
      plan.start_description ==
      "the middle of each state's nominal range (the plant declares no start state) (left = 5 cm, right = 20 "
      "degC)");
  // Each output's set points at the same fractions of its own range.
  CHECK(plan.setpoints == Segments{{2, 8}, {6, 24}, {9, 36}, {4, 16}, {1, 4}});
  const Seen seen = run(s, plan);
  CHECK(seen.y[0] == std::vector<double>{5.0, 20.0});  // not zeros
}

TEST_CASE("[tracking] with several outputs: one list per output, a start state, steps_each", "[tracking]") {
  aidrl::Session s = open(std::string(kTwinLag) +
                          "\n[tracking]\nsetpoints = [[1, 2, 3], [10, 20, 30]]\nsteps_each = 7\n"
                          "start_state = [1, 30]\n");
  const aidrl::TrackingPlan &plan = s.tracking();
  CHECK(plan.setpoints == Segments{{1, 10}, {2, 20}, {3, 30}});
  CHECK(plan.steps_each == 7);
  CHECK(plan.total_steps() == 21);
  CHECK(plan.start_state == std::vector<double>{1.0, 30.0});
  CHECK(plan.start_description == "the start state of [tracking] (left = 1 cm, right = 30 degC)");
  const Seen seen = run(s, plan);
  REQUIRE(seen.steps.size() == 22);
  CHECK(seen.y[0] == std::vector<double>{1.0, 30.0});
  CHECK(seen.r[7] == std::vector<double>{1.0, 10.0});
  CHECK(seen.r[8] == std::vector<double>{2.0, 20.0});
  CHECK(seen.segments[8] == 1);
  CHECK(seen.r[21] == std::vector<double>{3.0, 30.0});
  CHECK(seen.segments[21] == 2);
}

TEST_CASE("[tracking] for one output: a flat list, a scalar start state for every state", "[tracking]") {
  aidrl::Session s =
      open(std::string(kDoubleTankP) + "\n[tracking]\nsetpoints = [3, 7.5]\nstart_state = 4\n");
  CHECK(s.tracking().setpoints == Segments{{3.0}, {7.5}});
  CHECK(s.tracking().steps_each == 200);
  CHECK(s.tracking().start_state == std::vector<double>{4.0, 4.0});
  // A list of one list is the same set points.
  CHECK(open(std::string(kDoubleTankP) + "\n[tracking]\nsetpoints = [[3, 7.5]]\n").tracking().setpoints ==
        Segments{{3.0}, {7.5}});
}

TEST_CASE("the resolved manifest records the tracking plan, which reads back the same", "[tracking]") {
  for (const std::string &text :
       {std::string(kDoubleTankP),
        std::string(kTwinLag) + "\n[tracking]\nsetpoints = [[1, 2.5], [10, 0.1]]\n"}) {
    aidrl::Session s = open(text);
    const std::string resolved = s.resolved_manifest();
    INFO(resolved);
    CHECK_THAT(resolved, Contains("\n[tracking]\nsetpoints = "));
    aidrl::Session again = open(resolved);
    CHECK(again.tracking().setpoints == s.tracking().setpoints);
    CHECK(again.tracking().steps_each == s.tracking().steps_each);
    CHECK(again.tracking().start_state == s.tracking().start_state);
  }
  CHECK_THAT(
      open(kDoubleTankP).resolved_manifest(),
      Contains(
          "[tracking]\nsetpoints = [2.0, 6.0, 9.0, 4.0, 1.0]  # output unit\nsteps_each = 200  # samples\n"
          "start_state = [0.0, 0.0]  # state unit\n"));
}

TEST_CASE("a real-time plant's tracking run starts where the plant is, and takes no start state",
          "[tracking]") {
  const std::string rig = "[plant]\nplugin = \"lag_plant\"\nrealtime = true\nsample_time_s = 0.001\n";
  aidrl::Session s = open(rig);
  CHECK(s.tracking().start_state.empty());
  CHECK(s.tracking().start_description == "the state the plant is in (measured)");
  CHECK_THAT(
      refusal(rig + "\n[tracking]\nstart_state = [0, 0]\n"),
      Contains("test.toml:7: [tracking] start_state: the plant is a real-time device: it starts from the "
               "state it is in, which is measured; remove start_state"));
}

TEST_CASE("every refused [tracking] value names the file, the line and the key", "[tracking]") {
  const std::string tank = std::string(kDoubleTankP) + "\n[tracking]\n";  // its first key: line 10
  const std::string twin = std::string(kTwinLag) + "\n[tracking]\n";      // line 5
  CHECK_THAT(refusal(twin + "setpoints = [1, 2]\n"),
             Contains("test.toml:5: [tracking] setpoints: 1 list of set points, but the plant has 2 outputs "
                      "(left, right); give one list per output, e.g. setpoints = [[5, 10], [8, 12]]"));
  CHECK_THAT(
      refusal(twin + "setpoints = [[1, 2], [3, 4], [5, 6]]\n"),
      Contains("test.toml:5: [tracking] setpoints: 3 lists of set points, but the plant has 2 outputs"));
  CHECK_THAT(
      refusal(twin + "setpoints = [\n  [1, 2],\n  [3],\n]\n"),
      Contains("test.toml:7: [tracking] setpoints: the list of output right has 1 set points, the first "
               "list 2; give every output the same number of set points, at least one"));
  CHECK_THAT(refusal(tank + "setpoints = [2, \"six\"]\n"),
             Contains("test.toml:10: [tracking] setpoints: expected a number, got a string"));
  CHECK_THAT(refusal(tank + "setpoints = \"2, 6\"\n"),
             Contains("test.toml:10: [tracking] setpoints: expected a number, got a string"));
  CHECK_THAT(
      refusal(twin + "setpoints = [[1, 2], 3]\n"),
      Contains("test.toml:5: [tracking] setpoints: a list of lists must hold only lists, got an integer"));
  CHECK_THAT(
      refusal(tank + "setpoints = [2, 25]\n"),
      Contains("test.toml:10: [tracking] setpoints: set point 25 cm of output x2 is outside [-10, 20] cm"));
  CHECK_THAT(
      refusal(twin + "setpoints = [[1], [-45]]\n"),
      Contains("test.toml:5: [tracking] setpoints: set point -45 degC of output right is outside [-40, "
               "80] degC"));
  CHECK_THAT(
      refusal(tank + "setpoints = [2, nan]\n"),
      Contains("test.toml:10: [tracking] setpoints: set point nan of output x2 is not a finite number"));
  CHECK_THAT(
      refusal(tank + "start_state = [1, 2, 3]\n"),
      Contains("test.toml:10: [tracking] start_state: 3 values, but the plant has 2 states (x1, x2); give "
               "one number for every state or one per state"));
  CHECK_THAT(
      refusal(tank + "start_state = [0, 31]\n"),
      Contains("test.toml:10: [tracking] start_state: initial value 31 cm of state x2 is outside [-10, 20] "
               "cm"));
  CHECK_THAT(refusal(tank + "start_state = [0, \"full\"]\n"),
             Contains("test.toml:10: [tracking] start_state: wrong type: expected a number"));
  CHECK_THAT(refusal(tank + "steps_each = 0\n"),
             Contains("test.toml:10: [tracking] steps_each: value 0 is out of "
                      "range [1, 1e+09] samples"));
  CHECK_THAT(refusal(tank + "steps_each = 2.5\n"),
             Contains("test.toml:10: [tracking] steps_each: wrong type: expected an integer"));
  CHECK_THAT(
      refusal(tank + "setpoints = [1, 2, 3]\nsteps_each = 1000000000\n"),
      Contains("test.toml:11: [tracking] steps_each: 3 set points of 1000000000 samples are 3000000000 "
               "samples, more than a run can hold"));
  CHECK_THAT(
      refusal(tank + "setpoint = [2, 6]\n"),
      Contains("test.toml:10: [tracking] unknown key 'setpoint' for [tracking]; did you mean 'setpoints'?"));
}

TEST_CASE("a [tracking] value set from the command line is checked and says so", "[tracking]") {
  const TempDir dir;
  aidrl::Manifest m = parse_manifest(kDoubleTankP, dir.path());
  m.set_override("tracking", "setpoints", "[3, 40]");
  CapturingLogger logger;
  CHECK_THROWS_WITH(
      aidrl::Session(m, fixture_options(&logger)),
      Contains("test.toml (command-line override): [tracking] setpoints: set point 40 cm of output x2 "
               "is outside [-10, 20] cm"));
  m.set_override("tracking", "setpoints", "[3, 4]");
  CHECK(aidrl::Session(m, fixture_options(&logger)).tracking().setpoints == Segments{{3.0}, {4.0}});
}

TEST_CASE("run_tracking stops before the next sample on a stop request", "[tracking]") {
  aidrl::Session s = open(kDoubleTankP);
  aidrl::TrackingPlan plan = s.tracking();
  plan.steps_each = 5;
  aidrl::StopFlag stop{false};
  int calls = 0;
  CHECK_THROWS_WITH(aidrl::run_tracking(s.loop(), s.plant().info(), plan, 0, &stop,
                                        [&](const aidrl::ClosedLoop &, const aidrl::TrackingSample &sample) {
                                          ++calls;
                                          if (sample.step == 3) stop = true;
                                        }),
                    "stopped on request during the tracking run at sample 3 of 25");
  CHECK(calls == 4);  // the start and steps 1 to 3
  stop = true;
  CHECK_THROWS_AS(aidrl::run_tracking(s.loop(), s.plant().info(), plan, 0, &stop, nullptr),
                  aidrl::StopRequested);
}

TEST_CASE("run_tracking refuses a plan that does not fit the plant", "[tracking]") {
  aidrl::Session s = open(kDoubleTankP);
  aidrl::TrackingPlan plan = s.tracking();
  plan.setpoints = {{2.0, 3.0}};
  CHECK_THROWS_WITH(aidrl::run_tracking(s.loop(), s.plant().info(), plan, 0, nullptr, nullptr),
                    "the tracking run's set point 1 has 2 values; the plant has 1 outputs");
  plan.setpoints.clear();
  CHECK_THROWS_WITH(aidrl::run_tracking(s.loop(), s.plant().info(), plan, 0, nullptr, nullptr),
                    Contains("the tracking run needs at least one set point"));
  plan = s.tracking();
  plan.start_state = {1.0};
  CHECK_THROWS_WITH(aidrl::run_tracking(s.loop(), s.plant().info(), plan, 0, nullptr, nullptr),
                    "the tracking run's start state has 1 values; the plant has 2 states");
}
