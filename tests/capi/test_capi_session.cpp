// A session through the C API: sizes, the control step, evaluation,
// training in slices, the stop request, checkpoints and progress.
#include "support.hpp"

#include <aidrl/aidrl.h>

#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <fstream>
#include <thread>
#include <vector>

using capi_test::errmsg;
using capi_test::example;
using capi_test::open_text;
using capi_test::residual_manifest;

namespace {

// Opens a session or fails the test with the library's message.
uint64_t open_file(const std::string &name) {
  uint64_t h = 0;
  const int32_t st = aidrl_open_file(example(name).c_str(), &h);
  INFO(errmsg(0));
  REQUIRE(st == AIDRL_OK);
  return h;
}

struct Figures {
  double mean_return = 0, std_return = 0, mean_abs = 0, std_abs = 0;
};

Figures evaluate(uint64_t h) {
  Figures f;
  const int32_t st = aidrl_evaluate(h, &f.mean_return, &f.std_return, &f.mean_abs, &f.std_abs);
  INFO(errmsg(h));
  REQUIRE(st == AIDRL_OK);
  return f;
}

}  // namespace

TEST_CASE("sizes, sample time and input bounds of the double tank", "[capi]") {
  const uint64_t h = open_file("p_prior.toml");
  uint32_t nx = 0, ny = 0, nu = 0;
  REQUIRE(aidrl_sizes(h, &nx, &ny, &nu) == AIDRL_OK);
  CHECK(nx == 2);
  CHECK(ny == 1);
  CHECK(nu == 1);
  CHECK(aidrl_sizes(h, nullptr, nullptr, nullptr) == AIDRL_OK);
  double ts = 0, lo = -1, hi = -1;
  REQUIRE(aidrl_sample_time(h, &ts) == AIDRL_OK);
  CHECK(ts == 2.0);
  CHECK(aidrl_sample_time(h, nullptr) == AIDRL_E_INVALID_ARG);
  REQUIRE(aidrl_input_bounds(h, 0, &lo, &hi) == AIDRL_OK);
  CHECK(lo == 0.0);
  CHECK(hi == 10.0);
  CHECK(aidrl_input_bounds(h, 1, &lo, &hi) == AIDRL_E_INVALID_ARG);
  CHECK(errmsg(h).find("the plant has 1 input") != std::string::npos);
  aidrl_close(h);
}

TEST_CASE("the control step is the prior's law when there is no learner", "[capi]") {
  const uint64_t h = open_file("p_prior.toml");
  REQUIRE(aidrl_reset(h) == AIDRL_OK);
  const double x[2] = {3.0, 4.0};
  const double y = 4.0;
  for (double r : {0.0, 4.0, 7.5, 9.0}) {
    double u = 0.0;
    REQUIRE(aidrl_control_step(h, x, 2, &y, 1, &r, 1, &u, 1) == AIDRL_OK);
    CHECK(u == Approx(2.0 * (r - y) + 5.0));  // kp = 2 V/cm, u0 = 5 V; not saturated
  }
  SECTION("bad arguments leave u unchanged and say why") {
    double u = 42.0, r = 1.0, nan = std::nan("");
    CHECK(aidrl_control_step(h, nullptr, 2, &y, 1, &r, 1, &u, 1) == AIDRL_E_INVALID_ARG);
    CHECK(errmsg(h) == "aidrl_control_step: x is NULL");
    CHECK(aidrl_control_step(h, x, 2, &y, 1, &r, 2, &u, 1) == AIDRL_E_INVALID_ARG);
    CHECK(aidrl_control_step(h, x, 2, &y, 1, &r, 1, &u, 0) == AIDRL_E_INVALID_ARG);
    CHECK(aidrl_control_step(h, x, 2, &y, 1, &nan, 1, &u, 1) == AIDRL_E_INVALID_ARG);
    CHECK(errmsg(h) == "aidrl_control_step: r[0] is not finite");
    CHECK(u == 42.0);
  }
  aidrl_close(h);
}

TEST_CASE("evaluate gives docs/canonical-task.md's reference figure for the P prior", "[capi]") {
  const uint64_t h = open_file("p_prior.toml");
  uint32_t n = 0;
  CHECK(aidrl_evaluation_episodes(h, nullptr, nullptr, 0, &n) == AIDRL_E_BAD_STATE);
  const Figures f = evaluate(h);
  CHECK(f.mean_return == Approx(-371.6515).margin(1e-4));
  CHECK(f.mean_abs == Approx(1.858258).margin(1e-6));
  CHECK(f.std_return > 0);
  CHECK(f.std_abs == Approx(f.std_return / 200).epsilon(1e-9));

  std::vector<double> returns(100), errors(100);
  REQUIRE(aidrl_evaluation_episodes(h, returns.data(), errors.data(), 100, &n) == AIDRL_OK);
  CHECK(n == 100);
  double sum = 0;
  for (double r : returns) sum += r;
  CHECK(sum / 100 == Approx(f.mean_return));
  CHECK(errors[7] == Approx(-returns[7] / 200));
  std::vector<double> few(10), few_errors(10);
  CHECK(aidrl_evaluation_episodes(h, few.data(), few_errors.data(), 10, &n) == AIDRL_INCOMPLETE);
  CHECK(n == 100);
  CHECK(few[9] == returns[9]);
  CHECK(aidrl_evaluation_episodes(h, nullptr, nullptr, 10, &n) == AIDRL_E_INVALID_ARG);

  int32_t has_eval = 0;
  double last_return = 0, last_abs = 0;
  REQUIRE(aidrl_progress(h, nullptr, nullptr, nullptr, &has_eval, &last_return, &last_abs) == AIDRL_OK);
  CHECK(has_eval == 1);
  CHECK(last_return == f.mean_return);
  CHECK(last_abs == f.mean_abs);
  aidrl_close(h);
}

TEST_CASE("a session without a learner cannot train or save", "[capi]") {
  const uint64_t h = open_file("p_prior.toml");
  uint64_t done = 9;
  CHECK(aidrl_train(h, 1000, &done) == AIDRL_E_UNSUPPORTED);
  CHECK(done == 0);
  CHECK(errmsg(h).find("no [learner] section") != std::string::npos);
  CHECK(aidrl_save(h, "/tmp/aidrl-never.ckpt") == AIDRL_E_UNSUPPORTED);
  CHECK(aidrl_load(h, "/tmp/aidrl-never.ckpt") == AIDRL_E_UNSUPPORTED);
  uint64_t total = 9;
  REQUIRE(aidrl_progress(h, nullptr, &total, nullptr, nullptr, nullptr, nullptr) == AIDRL_OK);
  CHECK(total == 0);
  aidrl_close(h);
}

TEST_CASE("training runs in slices of whole updates up to total_steps", "[capi]") {
  const uint64_t h = open_text(residual_manifest(3000, 0));
  uint64_t steps = 0, total = 0, updates = 0, done = 0;
  int32_t has_eval = 0;
  double last_return = 0, last_abs = 0;
  REQUIRE(aidrl_progress(h, &steps, &total, &updates, &has_eval, nullptr, nullptr) == AIDRL_OK);
  CHECK(steps == 0);
  CHECK(total == 3000);
  CHECK(has_eval == 0);

  CHECK(aidrl_train(h, 1000, &done) == AIDRL_OK);
  CHECK(done == 1000);
  // The first call evaluated the untrained policy: exactly the P prior.
  REQUIRE(aidrl_progress(h, &steps, nullptr, &updates, &has_eval, &last_return, &last_abs) == AIDRL_OK);
  CHECK(steps == 1000);
  CHECK(updates == 1);
  CHECK(has_eval == 1);
  CHECK(last_return == Approx(-371.6515).margin(1e-4));

  CHECK(aidrl_train(h, 1, &done) == AIDRL_OK);  // rounded up to one update
  CHECK(done == 1000);
  CHECK(aidrl_train(h, 5000, &done) == AIDRL_DONE);  // capped at total_steps
  CHECK(done == 1000);
  CHECK(aidrl_train(h, 1000, &done) == AIDRL_DONE);
  CHECK(done == 0);
  REQUIRE(aidrl_progress(h, &steps, &total, &updates, &has_eval, &last_return, &last_abs) == AIDRL_OK);
  CHECK(steps == 3000);
  CHECK(updates == 3);
  // The final evaluation is the trained policy's, the same as evaluate().
  const Figures f = evaluate(h);
  CHECK(last_return == f.mean_return);
  CHECK(last_abs == f.mean_abs);
  aidrl_close(h);
}

TEST_CASE("the same manifest trains to the same figures", "[capi]") {
  const uint64_t a = open_text(residual_manifest(2000, 0));
  const uint64_t b = open_text(residual_manifest(2000, 0));
  uint64_t done = 0;
  REQUIRE(aidrl_train(a, 2000, &done) == AIDRL_DONE);
  // b in two slices: slicing must not change the run.
  REQUIRE(aidrl_train(b, 1000, &done) == AIDRL_OK);
  REQUIRE(aidrl_train(b, 1000, &done) == AIDRL_DONE);
  CHECK(evaluate(a).mean_return == evaluate(b).mean_return);
  aidrl_close(a);
  aidrl_close(b);
}

TEST_CASE("a stop request from another thread ends the running train call", "[capi]") {
  const uint64_t h = open_text(residual_manifest(1000000, 0));
  SECTION("while it runs") {
    // Catch2's assertions are not thread-safe: the helper thread only
    // records what it saw.
    std::atomic<int32_t> progress_status{AIDRL_OK}, stop_status{1234};
    std::thread stopper([&] {
      uint64_t steps = 0;
      while (steps < 2000 && progress_status == AIDRL_OK) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        progress_status = aidrl_progress(h, &steps, nullptr, nullptr, nullptr, nullptr, nullptr);
      }
      stop_status = aidrl_request_stop(h);
    });
    uint64_t done = 0;
    const int32_t st = aidrl_train(h, 1000000, &done);
    stopper.join();
    CHECK(progress_status == AIDRL_OK);
    CHECK(stop_status == AIDRL_OK);
    CHECK(st == AIDRL_STOPPED);
    CHECK(done >= 2000);
    CHECK(done < 1000000);
    // Consumed: the next call trains again.
    CHECK(aidrl_train(h, 1000, &done) == AIDRL_OK);
    CHECK(done == 1000);
  }
  SECTION("made before the call, it is kept for the next call") {
    REQUIRE(aidrl_request_stop(h) == AIDRL_OK);
    uint64_t done = 9;
    CHECK(aidrl_train(h, 1000, &done) == AIDRL_STOPPED);
    CHECK(done == 0);
    CHECK(aidrl_train(h, 1000, &done) == AIDRL_OK);
    CHECK(done == 1000);
  }
  aidrl_close(h);
}

TEST_CASE("close waits for a train call running on another thread", "[capi]") {
  const uint64_t h = open_text(residual_manifest(1000000, 0));
  std::atomic<int32_t> status{1234};
  std::thread trainer([&] {
    uint64_t done = 0;
    status = aidrl_train(h, 1000000, &done);
  });
  uint64_t steps = 0;
  while (steps < 1000 && aidrl_progress(h, &steps, nullptr, nullptr, nullptr, nullptr, nullptr) == AIDRL_OK)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  CHECK(aidrl_close(h) == AIDRL_OK);
  trainer.join();
  CHECK(status.load() == AIDRL_STOPPED);
  uint32_t n = 0;
  CHECK(aidrl_sizes(h, &n, &n, &n) == AIDRL_E_INVALID_HANDLE);
}

TEST_CASE("save and load carry the whole training state", "[capi]") {
  capi_test::TempDir tmp;
  const std::string ckpt = tmp.file("a.ckpt");
  const uint64_t a = open_text(residual_manifest(4000, 0));
  uint64_t done = 0;
  REQUIRE(aidrl_train(a, 2000, &done) == AIDRL_OK);
  REQUIRE(aidrl_save(a, ckpt.c_str()) == AIDRL_OK);
  const Figures fa = evaluate(a);

  const uint64_t b = open_text(residual_manifest(4000, 0));
  const Figures fresh = evaluate(b);
  CHECK(fresh.mean_return != fa.mean_return);
  REQUIRE(aidrl_load(b, ckpt.c_str()) == AIDRL_OK);
  uint64_t steps = 0, updates = 0;
  int32_t has_eval = 1;
  REQUIRE(aidrl_progress(b, &steps, nullptr, &updates, &has_eval, nullptr, nullptr) == AIDRL_OK);
  CHECK(steps == 2000);
  CHECK(updates == 2);
  CHECK(has_eval == 0);
  CHECK(evaluate(b).mean_return == fa.mean_return);

  // Continuing both from the same state gives the same run, bit for bit.
  REQUIRE(aidrl_train(a, 2000, &done) == AIDRL_DONE);
  REQUIRE(aidrl_train(b, 2000, &done) == AIDRL_DONE);
  CHECK(evaluate(b).mean_return == evaluate(a).mean_return);

  SECTION("a missing or corrupt file is an error and changes nothing") {
    const double before = evaluate(b).mean_return;
    CHECK(aidrl_load(b, tmp.file("missing.ckpt").c_str()) == AIDRL_E_IO);
    CHECK(errmsg(b).find("missing.ckpt") != std::string::npos);
    {
      std::ofstream out(tmp.file("bad.ckpt"), std::ios::binary);
      out << "not a checkpoint at all";
    }
    CHECK(aidrl_load(b, tmp.file("bad.ckpt").c_str()) == AIDRL_E_FORMAT);
    CHECK(aidrl_load(b, nullptr) == AIDRL_E_INVALID_ARG);
    CHECK(aidrl_save(b, "") == AIDRL_E_INVALID_ARG);
    CHECK(aidrl_save(b, "/nonexistent-dir/x.ckpt") == AIDRL_E_IO);
    CHECK(evaluate(b).mean_return == before);
  }
  aidrl_close(a);
  aidrl_close(b);
}
