// C API 1.1: the names, units and ranges of the plant's signals, and the
// figures of each output of an evaluation; with the CLI's JSON and text on
// the same two-output plant, whose units are nothing like the double tank's.
#include "support.hpp"

#include <aidrl/aidrl.h>

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <fstream>
#include <string>
#include <vector>

using capi_test::errmsg;
using capi_test::open_text;
using capi_test::quote;
using capi_test::TempDir;
using Catch::Contains;

namespace {

uint64_t open_double_tank() {
  return open_text("[plant]\nplugin = \"double_tank\"\n[prior]\nplugin = \"p_controller\"\n",
                   capi_test::source_dir() + "/examples");
}

std::string name_of(uint64_t h, int32_t signal, uint32_t index) {
  char buf[64] = "?";
  REQUIRE(aidrl_signal_name(h, signal, index, buf, sizeof buf, nullptr) == AIDRL_OK);
  return buf;
}

std::string unit_of(uint64_t h, int32_t signal, uint32_t index) {
  char buf[64] = "?";
  REQUIRE(aidrl_signal_unit(h, signal, index, buf, sizeof buf, nullptr) == AIDRL_OK);
  return buf;
}

// The fixture plant of two_output_plant_plugin.cpp with no prior and no
// learner (so u is the middle of each input range: 50 %, 10 mA), evaluated
// on two episodes of 4 steps.
struct TwoOutputSession {
  TempDir dir;
  std::string manifest = dir.file("two_outputs.toml");
  TwoOutputSession() {
    std::ofstream(dir.file("episodes.csv")) << "episode,setpoint_T,setpoint_p,T_0,p_0\n"
                                               "0,60,30,50,10\n"
                                               "1,45,4,50,10\n";
    std::ofstream(manifest) << "[plugins]\npath = [" << nlohmann::json(AIDRL_TEST_TWO_OUTPUT_DIR).dump()
                            << "]\n[plant]\nplugin = \"capi_two_outputs\"\n[task]\nepisode_steps = 4\n"
                               "[evaluation]\nepisodes = \"episodes.csv\"\n";
  }
  uint64_t open() const {
    uint64_t h = 0;
    const int32_t st = aidrl_open_file(manifest.c_str(), &h);
    INFO(errmsg(0));
    REQUIRE(st == AIDRL_OK);
    return h;
  }
};

}  // namespace

TEST_CASE("signal names, units and ranges are the double tank's own", "[capi][signals]") {
  const uint64_t h = open_double_tank();
  CHECK(name_of(h, AIDRL_SIGNAL_STATE, 0) == "x1");
  CHECK(name_of(h, AIDRL_SIGNAL_STATE, 1) == "x2");
  CHECK(name_of(h, AIDRL_SIGNAL_OUTPUT, 0) == "x2");
  CHECK(name_of(h, AIDRL_SIGNAL_INPUT, 0) == "u");
  CHECK(unit_of(h, AIDRL_SIGNAL_STATE, 1) == "cm");
  CHECK(unit_of(h, AIDRL_SIGNAL_OUTPUT, 0) == "cm");
  CHECK(unit_of(h, AIDRL_SIGNAL_INPUT, 0) == "V");
  double lo = -1, hi = -1;
  REQUIRE(aidrl_signal_range(h, AIDRL_SIGNAL_OUTPUT, 0, &lo, &hi) == AIDRL_OK);
  CHECK(lo == 0.0);
  CHECK(hi == 10.0);
  REQUIRE(aidrl_signal_range(h, AIDRL_SIGNAL_INPUT, 0, &lo, &hi) == AIDRL_OK);
  double in_lo = -1, in_hi = -1;
  REQUIRE(aidrl_input_bounds(h, 0, &in_lo, &in_hi) == AIDRL_OK);
  CHECK(lo == in_lo);
  CHECK(hi == in_hi);
  CHECK(aidrl_signal_range(h, AIDRL_SIGNAL_STATE, 0, nullptr, nullptr) == AIDRL_OK);
  aidrl_close(h);
}

TEST_CASE("signal text goes into a caller buffer with capacity and needed length", "[capi][signals]") {
  const uint64_t h = open_double_tank();
  uint32_t needed = 0;
  CHECK(aidrl_signal_unit(h, AIDRL_SIGNAL_OUTPUT, 0, nullptr, 0, &needed) == AIDRL_INCOMPLETE);
  CHECK(needed == 2);
  char buf[2] = {'?', '?'};
  CHECK(aidrl_signal_unit(h, AIDRL_SIGNAL_OUTPUT, 0, buf, sizeof buf, &needed) == AIDRL_INCOMPLETE);
  CHECK(std::string(buf) == "c");
  char fits[3] = "";
  CHECK(aidrl_signal_name(h, AIDRL_SIGNAL_STATE, 0, fits, sizeof fits, &needed) == AIDRL_OK);
  CHECK(std::string(fits) == "x1");
  CHECK(needed == 2);
  aidrl_close(h);
}

TEST_CASE("signal calls refuse an unknown vector, an index out of range and a NULL buffer",
          "[capi][signals]") {
  const uint64_t h = open_double_tank();
  char buf[16] = "unchanged";
  double lo = 42;
  CHECK(aidrl_signal_name(h, 3, 0, buf, sizeof buf, nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(errmsg(h) ==
        "aidrl_signal_name: signal 3 is not AIDRL_SIGNAL_STATE (0), AIDRL_SIGNAL_OUTPUT (1) or "
        "AIDRL_SIGNAL_INPUT (2)");
  CHECK(aidrl_signal_unit(h, AIDRL_SIGNAL_OUTPUT, 1, buf, sizeof buf, nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(errmsg(h) == "aidrl_signal_unit: output index 1 out of range: the plant has 1 output(s)");
  CHECK(aidrl_signal_range(h, AIDRL_SIGNAL_STATE, 2, &lo, nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(errmsg(h) == "aidrl_signal_range: state index 2 out of range: the plant has 2 state(s)");
  CHECK(aidrl_signal_range(h, -1, 0, &lo, nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(aidrl_signal_name(h, AIDRL_SIGNAL_INPUT, 0, nullptr, 8, nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(errmsg(h) == "aidrl_signal_name: buf is NULL but cap > 0");
  CHECK(std::string(buf) == "unchanged");
  CHECK(lo == 42);
  aidrl_close(h);
  CHECK(aidrl_signal_name(h, AIDRL_SIGNAL_INPUT, 0, buf, sizeof buf, nullptr) == AIDRL_E_INVALID_HANDLE);
  CHECK(aidrl_signal_range(0, AIDRL_SIGNAL_INPUT, 0, &lo, nullptr) == AIDRL_E_INVALID_HANDLE);
}

TEST_CASE("per-output figures of one output equal the summed ones", "[capi][signals]") {
  const uint64_t h =
      open_text(capi_test::residual_manifest(1000, 1000), capi_test::source_dir() + "/examples");
  double mean = -1, std = -1;
  uint32_t n = 9;
  CHECK(aidrl_evaluation_outputs(h, &mean, &std, 1, &n) == AIDRL_E_BAD_STATE);
  CHECK(errmsg(h) ==
        "aidrl_evaluation_outputs: no evaluation yet (call aidrl_evaluate or aidrl_train first)");
  double mr, sr, ma, sa;
  REQUIRE(aidrl_evaluate(h, &mr, &sr, &ma, &sa) == AIDRL_OK);
  REQUIRE(aidrl_evaluation_outputs(h, &mean, &std, 1, &n) == AIDRL_OK);
  CHECK(n == 1);
  CHECK(mean == Approx(ma).epsilon(1e-12));
  CHECK(std == Approx(sa).epsilon(1e-12));
  CHECK(aidrl_evaluation_outputs(h, nullptr, nullptr, 0, &n) == AIDRL_INCOMPLETE);
  CHECK(n == 1);
  CHECK(aidrl_evaluation_outputs(h, &mean, nullptr, 1, &n) == AIDRL_E_INVALID_ARG);
  CHECK(errmsg(h) ==
        "aidrl_evaluation_outputs: mean_abs_error and std_abs_error must not be NULL when cap > 0");
  aidrl_close(h);
  CHECK(aidrl_evaluation_outputs(h, &mean, &std, 1, &n) == AIDRL_E_INVALID_HANDLE);
  CHECK(aidrl_signal_unit(h, AIDRL_SIGNAL_OUTPUT, 0, nullptr, 0, nullptr) == AIDRL_E_INVALID_HANDLE);
}

TEST_CASE("a two-output plant: its names, units and each output's figures", "[capi][signals]") {
  const TwoOutputSession fixture;
  const uint64_t h = fixture.open();
  uint32_t nx = 0, ny = 0, nu = 0;
  REQUIRE(aidrl_sizes(h, &nx, &ny, &nu) == AIDRL_OK);
  CHECK((nx == 2 && ny == 2 && nu == 2));
  CHECK(name_of(h, AIDRL_SIGNAL_OUTPUT, 1) == "p");
  CHECK(unit_of(h, AIDRL_SIGNAL_OUTPUT, 0) ==
        "\xC2\xB0"
        "C");  // UTF-8, as the plant declares it
  CHECK(unit_of(h, AIDRL_SIGNAL_OUTPUT, 1) == "kPa");
  CHECK(name_of(h, AIDRL_SIGNAL_INPUT, 1) == "pump");
  CHECK(unit_of(h, AIDRL_SIGNAL_INPUT, 0) == "%");
  double lo = -1, hi = -1;
  REQUIRE(aidrl_signal_range(h, AIDRL_SIGNAL_STATE, 1, &lo, &hi) == AIDRL_OK);
  CHECK((lo == 0.0 && hi == 50.0));

  // u = (50 %, 10 mA) from the first step on, and x0 = u: every step's
  // errors are |r - (50, 10)|: (10, 20) in episode 0, (5, 6) in episode 1.
  double mr, sr, ma, sa;
  REQUIRE(aidrl_evaluate(h, &mr, &sr, &ma, &sa) == AIDRL_OK);
  CHECK(ma == Approx((30.0 + 11.0) / 2));
  CHECK(sa == Approx((30.0 - 11.0) / 2));
  CHECK(mr == Approx(-4 * (30.0 + 11.0) / 2));
  double mean[2] = {0, 0}, std[2] = {0, 0};
  uint32_t n = 0;
  REQUIRE(aidrl_evaluation_outputs(h, mean, std, 2, &n) == AIDRL_OK);
  CHECK(n == 2);
  CHECK(mean[0] == Approx(7.5));
  CHECK(std[0] == Approx(2.5));
  CHECK(mean[1] == Approx(13.0));
  CHECK(std[1] == Approx(7.0));
  double first = 0, first_std = 0;
  CHECK(aidrl_evaluation_outputs(h, &first, &first_std, 1, &n) == AIDRL_INCOMPLETE);
  CHECK(first == mean[0]);
  aidrl_close(h);
}

TEST_CASE("the CLI prints a two-output plant's units and each output's figures", "[capi][signals]") {
  const TwoOutputSession fixture;
  const capi_test::RunResult json = capi_test::run(quote(capi_test::cli_path()) + " evaluate " +
                                                   quote(fixture.manifest) + " --csv '' --json");
  INFO(json.out);
  REQUIRE(json.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(json.out);
  CHECK(j["mean_abs_error"].get<double>() == Approx(20.5));
  CHECK(j["output_unit"] == "mixed");
  CHECK(j["input_unit"] == "mixed");
  REQUIRE(j["outputs"].size() == 2);
  CHECK(j["outputs"][0]["name"] == "T");
  CHECK(j["outputs"][0]["unit"] ==
        "\xC2\xB0"
        "C");
  CHECK(j["outputs"][0]["mean_abs_error"].get<double>() == Approx(7.5));
  CHECK(j["outputs"][1]["name"] == "p");
  CHECK(j["outputs"][1]["unit"] == "kPa");
  CHECK(j["outputs"][1]["std_abs_error"].get<double>() == Approx(7.0));
  CHECK(json.out.find("_cm") == std::string::npos);

  const capi_test::RunResult text =
      capi_test::run(quote(capi_test::cli_path()) + " evaluate " + quote(fixture.manifest) + " --csv ''");
  INFO(text.out);
  REQUIRE(text.exit_code == 0);
  CHECK_THAT(text.out, Contains("mean |e| 20.500000 (mixed units) per step (std 9.500000) over 2 episodes"));
  CHECK_THAT(text.out, Contains("; per output: T 7.500000 \xC2\xB0"
                                "C, p 13.000000 kPa"));
  CHECK(text.out.find("cm") == std::string::npos);
}

TEST_CASE("the CLI's JSON of the double tank names its units beside unitless keys", "[capi][signals]") {
  const capi_test::RunResult r =
      capi_test::run(quote(capi_test::cli_path()) + " evaluate " + quote(capi_test::example("p_prior.toml")) +
                     " --csv '' --json");
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["mean_return"].get<double>() == Approx(-371.6515).margin(1e-4));
  CHECK(j["mean_abs_error"].get<double>() == Approx(1.858258).margin(1e-6));
  CHECK(j["output_unit"] == "cm");
  CHECK(j["input_unit"] == "V");
  CHECK(j.count("outputs") == 0);
  CHECK(j.count("mean_abs_error_cm") == 0);
}

TEST_CASE("train's progress lines and report's text print mean |e| in the plant's unit", "[capi][signals]") {
  SECTION("the double tank: cm") {
    TempDir dir;
    const std::string manifest = dir.file("residual.toml");
    // residual_manifest names its episodes relative to examples/.
    std::string text = capi_test::residual_manifest(1000, 1000);
    const std::string episodes = "\"data/double_tank_eval_episodes.csv\"";
    REQUIRE(text.find(episodes) != std::string::npos);
    text.replace(text.find(episodes), episodes.size(),
                 nlohmann::json(capi_test::example("data/double_tank_eval_episodes.csv")).dump());
    std::ofstream(manifest) << text;
    const capi_test::RunResult r = capi_test::run(quote(capi_test::cli_path()) + " train " + quote(manifest) +
                                                  " --out " + quote(dir.file("run")) + " 2>&1");
    INFO(r.out);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("aidrl: train: step 0/1000  update 0  ") &&
                          Contains("  eval mean return -371.652  mean |e| 1.8583 cm\n"));
    CHECK_THAT(r.out, Contains("  learner:     mean return ") && Contains(" cm per step (std "));
    const capi_test::RunResult report = capi_test::run(quote(capi_test::cli_path()) + " report " +
                                                       quote(dir.file("run")) + " --no-plots 2>&1");
    INFO(report.out);
    REQUIRE(report.exit_code == 0);
    CHECK_THAT(report.out, Contains(" cm per step (std ") && Contains(" across seeds\n"));
  }
  SECTION("two outputs in different units: mixed, and each output in its own") {
    const TwoOutputSession fixture;
    const std::string manifest = fixture.dir.file("train.toml");
    std::ofstream(manifest) << capi_test::read_text(fixture.manifest)
                            << "[learner]\nplugin = \"ppo\"\n"
                               "[training]\ntotal_steps = 8\nepisodes_per_update = 1\neval_every = 4\n";
    const capi_test::RunResult r = capi_test::run(quote(capi_test::cli_path()) + " train " + quote(manifest) +
                                                  " --out " + quote(fixture.dir.file("run")) + " 2>&1");
    INFO(r.out);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("aidrl: train: step 8/8  update 2  ") && Contains(" (mixed units)\n"));
    CHECK_THAT(r.out, Contains("; per output: T ") &&
                          Contains(" \xC2\xB0"
                                   "C, p ") &&
                          Contains(" kPa\n"));
    CHECK(r.out.find("cm") == std::string::npos);
    // The report opens the plant for its tracking run, so it knows the units.
    const capi_test::RunResult report =
        capi_test::run(quote(capi_test::cli_path()) + " report " + quote(fixture.dir.file("run")) +
                       " --no-plots --plugin-path " + quote(AIDRL_TEST_TWO_OUTPUT_DIR) + " 2>&1");
    INFO(report.out);
    REQUIRE(report.exit_code == 0);
    CHECK_THAT(report.out, Contains(" (mixed units) per step (std ") &&
                               Contains("across seeds; per output: T ") && Contains(" kPa (std "));
    CHECK(report.out.find("cm") == std::string::npos);
  }
}
