// The environment of C API 1.2 (aidrl_env_*): episodes drawn as training
// draws them, the toolkit's law with the caller's action, the task's reward
// and length, the fault paths, and that it never disturbs training.
#include "support.hpp"

#include <aidrl/aidrl.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using capi_test::errmsg;
using capi_test::example;
using capi_test::open_text;
using capi_test::residual_manifest;

namespace {

// The P prior (kp = 2 V/cm, u0 = 5 V) on the double tank, with task ranges
// and an action scale the tests can recompute by hand.
const char *const kPriorTask =
    "[plant]\nplugin = \"double_tank\"\n\n"
    "[prior]\nplugin = \"p_controller\"\nkp = 2.0\nu0 = 5.0\n\n"
    "[task]\nepisode_steps = 20\nsetpoint_min = 1.0\nsetpoint_max = 9.0\n"
    "initial_state_min = 0.0\ninitial_state_max = 5.0\naction_scale = 1.5\n";

// No prior: u = action_offset + action_scale * a.
const char *const kPlainTask =
    "[plant]\nplugin = \"double_tank\"\n\n"
    "[task]\nepisode_steps = 20\naction_scale = 2.0\naction_offset = 3.0\n";

struct Sample {
  std::vector<double> x = std::vector<double>(2), y = std::vector<double>(1), r = std::vector<double>(1),
                      u = std::vector<double>(1);
  uint32_t step = 0;
};

Sample signals(uint64_t h) {
  Sample s;
  const int32_t st =
      aidrl_env_signals(h, s.x.data(), 2, s.y.data(), 1, s.r.data(), 1, s.u.data(), 1, &s.step);
  INFO(errmsg(h));
  REQUIRE(st == AIDRL_OK);
  return s;
}

std::vector<double> reset(uint64_t h, uint64_t seed) {
  std::vector<double> obs(3, -99.0);
  const int32_t st = aidrl_env_reset(h, seed, obs.data(), 3);
  INFO(errmsg(h));
  REQUIRE(st == AIDRL_OK);
  return obs;
}

// One step; returns the reward and fills obs.
double step(uint64_t h, double a, std::vector<double> &obs, int32_t &truncated) {
  double reward = 1.0;
  int32_t terminated = 7;
  const int32_t st = aidrl_env_step(h, &a, 1, obs.data(), 3, &reward, &terminated, &truncated);
  INFO(errmsg(h));
  REQUIRE(st == AIDRL_OK);
  CHECK(terminated == 0);
  return reward;
}

// A whole episode's rewards for the actions a_t = amplitude * sin(t).
std::vector<double> episode(uint64_t h, uint64_t seed, double amplitude) {
  reset(h, seed);
  std::vector<double> obs(3), rewards;
  int32_t truncated = 0;
  for (int t = 0; !truncated; ++t) rewards.push_back(step(h, amplitude * std::sin(t), obs, truncated));
  return rewards;
}

}  // namespace

TEST_CASE("env sizes are the task's observation and the plant's inputs", "[capi][env]") {
  const uint64_t h = open_text(kPriorTask);
  uint32_t n_obs = 0, n_action = 0, episode_steps = 0;
  REQUIRE(aidrl_env_sizes(h, &n_obs, &n_action, &episode_steps) == AIDRL_OK);
  CHECK(n_obs == 3);  // x1, x2 and the set point (docs/observation.md)
  CHECK(n_action == 1);
  CHECK(episode_steps == 20);
  CHECK(aidrl_env_sizes(h, nullptr, nullptr, nullptr) == AIDRL_OK);
  CHECK(aidrl_env_sizes(0, &n_obs, &n_action, &episode_steps) == AIDRL_E_INVALID_HANDLE);
  aidrl_close(h);
}

TEST_CASE("env reset draws the set point and start state from its seed", "[capi][env]") {
  const uint64_t h = open_text(kPriorTask);
  const std::vector<double> a = reset(h, 11);
  const Sample s = signals(h);
  CHECK(s.step == 0);
  CHECK(s.r[0] >= 1.0);
  CHECK(s.r[0] <= 9.0);
  for (double x : s.x) {
    CHECK(x >= 0.0);
    CHECK(x <= 5.0);
  }
  // The set point entry maps [setpoint_min, setpoint_max] onto [-1, 1].
  CHECK(a[2] == Approx(2.0 * (s.r[0] - 1.0) / 8.0 - 1.0).margin(1e-12));
  CHECK(reset(h, 11) == a);
  CHECK(reset(h, 12) != a);
  aidrl_close(h);
}

TEST_CASE("env step applies u = u_prior + action_scale * a and the task's reward", "[capi][env]") {
  const uint64_t h = open_text(kPriorTask);
  reset(h, 5);
  std::vector<double> obs(3);
  int32_t truncated = 1;
  for (double a : {0.0, 0.4, -0.7}) {
    const Sample before = signals(h);
    const double reward = step(h, a, obs, truncated);
    const Sample after = signals(h);
    const double u = 2.0 * (before.r[0] - before.y[0]) + 5.0 + 1.5 * a;
    CHECK(after.u[0] == Approx(std::clamp(u, 0.0, 10.0)).margin(1e-12));
    CHECK(reward == Approx(-std::fabs(after.r[0] - after.y[0])).margin(1e-12));
    CHECK(after.step == before.step + 1);
    CHECK(truncated == 0);
  }
  aidrl_close(h);
}

TEST_CASE("env step without a prior is action_offset + action_scale * a", "[capi][env]") {
  const uint64_t h = open_text(kPlainTask);
  reset(h, 3);
  std::vector<double> obs(3);
  int32_t truncated = 0;
  step(h, 1.25, obs, truncated);
  CHECK(signals(h).u[0] == Approx(3.0 + 2.0 * 1.25).margin(1e-12));
  step(h, -10.0, obs, truncated);
  CHECK(signals(h).u[0] == 0.0);  // saturated by the plant
  aidrl_close(h);
}

TEST_CASE("an env episode is truncated after episode_steps and is repeatable", "[capi][env]") {
  const uint64_t h = open_text(kPriorTask);
  const std::vector<double> first = episode(h, 42, 0.5);
  CHECK(first.size() == 20);
  CHECK(signals(h).step == 20);
  double a = 0.0, reward = 0.0;
  std::vector<double> obs(3);
  CHECK(aidrl_env_step(h, &a, 1, obs.data(), 3, &reward, nullptr, nullptr) == AIDRL_E_BAD_STATE);
  CHECK(errmsg(h) ==
        "aidrl_env_step: the episode ended after 20 samples ([task] episode_steps); call "
        "aidrl_env_reset to start an episode");
  CHECK(episode(h, 42, 0.5) == first);
  CHECK(episode(h, 42, 0.0) != first);
  aidrl_close(h);
}

TEST_CASE("env faults are refused with a message and change nothing", "[capi][env]") {
  const uint64_t h = open_text(kPriorTask);
  double a = 0.0, reward = 0.0;
  int32_t terminated = 0, truncated = 0;
  std::vector<double> obs(3), x(2);
  CHECK(aidrl_env_step(h, &a, 1, obs.data(), 3, &reward, &terminated, &truncated) == AIDRL_E_BAD_STATE);
  CHECK(errmsg(h).find("no episode is running") != std::string::npos);
  CHECK(aidrl_env_signals(h, x.data(), 2, nullptr, 0, nullptr, 0, nullptr, 0, nullptr) == AIDRL_E_BAD_STATE);
  CHECK(aidrl_env_reset(h, 1, nullptr, 3) == AIDRL_E_INVALID_ARG);
  CHECK(errmsg(h) == "aidrl_env_reset: obs is NULL");
  CHECK(aidrl_env_reset(h, 1, obs.data(), 2) == AIDRL_E_INVALID_ARG);
  CHECK(errmsg(h) == "aidrl_env_reset: obs has length 2, the task's n_obs is 3");
  CHECK(aidrl_env_reset(0, 1, obs.data(), 3) == AIDRL_E_INVALID_HANDLE);

  reset(h, 1);
  const Sample start = signals(h);
  CHECK(aidrl_env_step(h, nullptr, 1, obs.data(), 3, &reward, nullptr, nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(errmsg(h) == "aidrl_env_step: action is NULL");
  CHECK(aidrl_env_step(h, &a, 2, obs.data(), 3, &reward, nullptr, nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(errmsg(h) == "aidrl_env_step: action has length 2, the plant's n_input is 1");
  CHECK(aidrl_env_step(h, &a, 1, obs.data(), 4, &reward, nullptr, nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(aidrl_env_step(h, &a, 1, nullptr, 3, &reward, nullptr, nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(aidrl_env_step(h, &a, 1, obs.data(), 3, nullptr, nullptr, nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(errmsg(h) == "aidrl_env_step: reward is NULL");
  for (double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    CHECK(aidrl_env_step(h, &bad, 1, obs.data(), 3, &reward, nullptr, nullptr) == AIDRL_E_INVALID_ARG);
    CHECK(errmsg(h) == "aidrl_env_step: action[0] is not finite");
  }
  CHECK(aidrl_env_signals(h, x.data(), 3, nullptr, 0, nullptr, 0, nullptr, 0, nullptr) ==
        AIDRL_E_INVALID_ARG);
  CHECK(errmsg(h) == "aidrl_env_signals: x has length 3, the plant's n_state is 2");
  const Sample after = signals(h);  // none of the refused calls stepped the plant
  CHECK(after.step == 0);
  CHECK(after.x == start.x);
  aidrl_close(h);
}

TEST_CASE("evaluation and the caller-owned loop end an env episode", "[capi][env]") {
  const uint64_t h = open_text(kPriorTask);
  double a = 0.0, reward = 0.0, u = 0.0;
  std::vector<double> obs(3);
  const double x[2] = {1.0, 1.0}, y = 1.0, r = 2.0;
  SECTION("aidrl_evaluate") {
    reset(h, 1);
    REQUIRE(aidrl_evaluate(h, nullptr, nullptr, nullptr, nullptr) == AIDRL_OK);
  }
  SECTION("aidrl_control_step") {
    reset(h, 1);
    REQUIRE(aidrl_control_step(h, x, 2, &y, 1, &r, 1, &u, 1) == AIDRL_OK);
  }
  SECTION("aidrl_reset") {
    reset(h, 1);
    REQUIRE(aidrl_reset(h) == AIDRL_OK);
  }
  CHECK(aidrl_env_step(h, &a, 1, obs.data(), 3, &reward, nullptr, nullptr) == AIDRL_E_BAD_STATE);
  CHECK(errmsg(h).find("call aidrl_env_reset") != std::string::npos);
  reset(h, 1);  // starts over
  CHECK(aidrl_env_step(h, &a, 1, obs.data(), 3, &reward, nullptr, nullptr) == AIDRL_OK);
  aidrl_close(h);
}

TEST_CASE("env episodes between training slices do not change the training run", "[capi][env]") {
  const uint64_t plain = open_text(residual_manifest(2000, 0));
  const uint64_t mixed = open_text(residual_manifest(2000, 0));
  uint64_t done = 0;
  REQUIRE(aidrl_train(plain, 1000, &done) == AIDRL_OK);
  REQUIRE(aidrl_train(plain, 1000, &done) == AIDRL_DONE);

  std::vector<double> obs(3);
  REQUIRE(aidrl_env_reset(mixed, 1, obs.data(), 3) == AIDRL_OK);  // seed 1 = the training seed
  double a = 0.3, reward = 0.0;
  REQUIRE(aidrl_env_step(mixed, &a, 1, obs.data(), 3, &reward, nullptr, nullptr) == AIDRL_OK);
  REQUIRE(aidrl_train(mixed, 1000, &done) == AIDRL_OK);
  CHECK(aidrl_env_step(mixed, &a, 1, obs.data(), 3, &reward, nullptr, nullptr) == AIDRL_E_BAD_STATE);
  REQUIRE(aidrl_env_reset(mixed, 99, obs.data(), 3) == AIDRL_OK);
  REQUIRE(aidrl_env_step(mixed, &a, 1, obs.data(), 3, &reward, nullptr, nullptr) == AIDRL_OK);
  REQUIRE(aidrl_train(mixed, 1000, &done) == AIDRL_DONE);

  double plain_return = 0.0, mixed_return = 1.0;
  REQUIRE(aidrl_evaluate(plain, &plain_return, nullptr, nullptr, nullptr) == AIDRL_OK);
  REQUIRE(aidrl_evaluate(mixed, &mixed_return, nullptr, nullptr, nullptr) == AIDRL_OK);
  CHECK(plain_return == mixed_return);
  aidrl_close(plain);
  aidrl_close(mixed);
}
