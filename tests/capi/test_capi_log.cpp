// Log messages by polling (the bounded queue) and the C-only callbacks of
// aidrl_callbacks.h.
#include "support.hpp"

#include "log_queue.hpp"

#include <aidrl/aidrl.h>
#include <aidrl/aidrl_callbacks.h>

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using capi_test::errmsg;
using capi_test::example;
using capi_test::open_text;
using capi_test::residual_manifest;

namespace {

std::vector<std::string> drain(uint64_t h) {
  std::vector<std::string> lines;
  char buf[1024];
  int32_t level = -1;
  int32_t st;
  while ((st = aidrl_log_pop(h, &level, buf, sizeof buf, nullptr)) != AIDRL_EMPTY) {
    REQUIRE(st == AIDRL_OK);
    lines.push_back(std::to_string(level) + " " + buf);
  }
  return lines;
}

}  // namespace

TEST_CASE("training queues one info line per evaluation", "[capi]") {
  const uint64_t h = open_text(residual_manifest(2000, 1000));
  CHECK(drain(h).empty());
  uint64_t done = 0;
  REQUIRE(aidrl_train(h, 2000, &done) == AIDRL_DONE);
  const std::vector<std::string> lines = drain(h);
  REQUIRE(lines.size() == 3);  // step 0, 1000, 2000
  CHECK(lines[0] == "1 evaluation: step 0 (0 updates): mean return -371.6515, mean |e| 1.858258 cm per step");
  CHECK(lines[2].rfind("1 evaluation: step 2000 (2 updates)", 0) == 0);

  SECTION("a level above info keeps them out") {
    REQUIRE(aidrl_set_log_level(h, AIDRL_LOG_WARNING) == AIDRL_OK);
    REQUIRE(aidrl_evaluate(h, nullptr, nullptr, nullptr, nullptr) == AIDRL_OK);
    CHECK(drain(h).empty());
    CHECK(aidrl_set_log_level(h, 5) == AIDRL_E_INVALID_ARG);
    CHECK(aidrl_set_log_level(h, -1) == AIDRL_E_INVALID_ARG);
  }
  aidrl_close(h);
}

TEST_CASE("log_pop truncates to the capacity and still removes the message", "[capi]") {
  const uint64_t h = open_text(residual_manifest(1000, 0));
  uint64_t done = 0;
  REQUIRE(aidrl_train(h, 1000, &done) == AIDRL_DONE);  // two evaluation lines
  char small[11];
  uint32_t needed = 0;
  int32_t level = -1;
  CHECK(aidrl_log_pop(h, &level, small, sizeof small, &needed) == AIDRL_INCOMPLETE);
  CHECK(std::string(small) == "evaluation");
  CHECK(needed > 40);
  CHECK(level == AIDRL_LOG_INFO);
  CHECK(aidrl_log_pop(h, nullptr, nullptr, 0, &needed) == AIDRL_INCOMPLETE);  // the second, discarded
  CHECK(aidrl_log_pop(h, &level, small, sizeof small, &needed) == AIDRL_EMPTY);
  CHECK(needed == 0);
  CHECK(small[0] == '\0');
  aidrl_close(h);
}

TEST_CASE("the queue keeps the latest messages and says how many it dropped", "[capi]") {
  aidrl::capi::LogQueue q;
  q.set_min_level(AIDRL_LOG_DEBUG);
  const std::size_t n = aidrl::capi::LogQueue::kCapacity + 10;
  for (std::size_t i = 0; i < n; ++i) q.log(AIDRL_LOG_DEBUG, "test", "message " + std::to_string(i));
  int32_t level = -1;
  std::string text;
  REQUIRE(q.pop(level, text));
  CHECK(level == AIDRL_LOG_WARNING);
  CHECK(text.find("10 older log message(s) dropped") != std::string::npos);
  REQUIRE(q.pop(level, text));
  CHECK(text == "test: message 10");
  std::size_t rest = 1;
  while (q.pop(level, text)) ++rest;
  CHECK(rest == aidrl::capi::LogQueue::kCapacity);
  CHECK(text == "test: message " + std::to_string(n - 1));
}

namespace {

struct Seen {
  std::vector<uint64_t> steps;
  std::vector<int32_t> has_eval;
  std::vector<std::string> log;
  uint64_t handle = 0;
  int32_t stop_status = 1234;
};

void on_progress(void *user, uint64_t steps, uint64_t total, int32_t has_eval, double, double) {
  auto *seen = static_cast<Seen *>(user);
  seen->steps.push_back(steps);
  seen->has_eval.push_back(has_eval);
  (void)total;
  // Allowed from inside: an any-thread call.
  if (steps >= 2000) seen->stop_status = aidrl_request_stop(seen->handle);
}

void on_log(void *user, int32_t level, const char *message) {
  static_cast<Seen *>(user)->log.push_back(std::to_string(level) + " " + message);
}

}  // namespace

TEST_CASE("C callbacks report progress and log lines, and may request a stop", "[capi]") {
  const uint64_t h = open_text(residual_manifest(10000, 0));
  Seen seen;
  seen.handle = h;
  REQUIRE(aidrl_set_progress_callback(h, on_progress, &seen) == AIDRL_OK);
  REQUIRE(aidrl_set_log_callback(h, on_log, &seen) == AIDRL_OK);
  uint64_t done = 0;
  CHECK(aidrl_train(h, 10000, &done) == AIDRL_STOPPED);
  CHECK(done == 2000);
  CHECK(seen.stop_status == AIDRL_OK);
  // The starting evaluation, then once per update (plus the train call's own
  // report when it returns).
  REQUIRE(seen.steps.size() >= 3);
  CHECK(seen.steps[0] == 0);
  CHECK(seen.has_eval[0] == 1);
  CHECK(seen.steps[1] == 1000);
  CHECK(seen.steps[2] == 2000);
  REQUIRE(seen.log.size() >= 2);
  CHECK(seen.log[0].rfind("1 evaluation: step 0", 0) == 0);
  CHECK(seen.log.back().find("stopped on request at step 2000") != std::string::npos);
  CHECK(drain(h).empty());  // the callback had them, not the queue

  REQUIRE(aidrl_set_progress_callback(h, nullptr, nullptr) == AIDRL_OK);
  REQUIRE(aidrl_set_log_callback(h, nullptr, nullptr) == AIDRL_OK);
  const std::size_t before = seen.steps.size();
  CHECK(aidrl_train(h, 1000, &done) == AIDRL_OK);
  CHECK(seen.steps.size() == before);
  CHECK(aidrl_set_progress_callback(0, on_progress, &seen) == AIDRL_E_INVALID_HANDLE);
  aidrl_close(h);
}
