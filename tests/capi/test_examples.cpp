// The examples as users run them: the C program and the Octave MEX demo
// train, save a checkpoint and print their figures; the `aidrl` CLI on the
// same manifest and checkpoint must print the same figures.
#include "support.hpp"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <map>
#include <string>

using capi_test::example;
using capi_test::key_values;
using capi_test::quote;
using capi_test::run;

namespace {

nlohmann::json cli_json(const std::string &args) {
  const capi_test::RunResult r = run(quote(capi_test::cli_path()) + " " + args + " --json");
  INFO(args << "\n" << r.out);
  REQUIRE(r.exit_code == 0);
  return nlohmann::json::parse(r.out);
}

double at(const std::map<std::string, double> &kv, const std::string &key) {
  INFO("key " << key);
  REQUIRE(kv.count(key) == 1);
  return kv.at(key);
}

// Figures printed with 10 decimals against the CLI's full-precision JSON.
void check_evaluation(const std::map<std::string, double> &kv, const nlohmann::json &cli) {
  CHECK(at(kv, "mean_return") == Approx(cli["mean_return"].get<double>()).margin(1e-8));
  CHECK(at(kv, "std_return") == Approx(cli["std_return"].get<double>()).margin(1e-8));
  CHECK(at(kv, "mean_abs_error") == Approx(cli["mean_abs_error"].get<double>()).margin(1e-9));
  CHECK(at(kv, "std_abs_error") == Approx(cli["std_abs_error"].get<double>()).margin(1e-9));
}

}  // namespace

TEST_CASE("the C example agrees with the CLI", "[capi][examples]") {
  capi_test::TempDir tmp;
  const std::string ckpt = tmp.file("c_example.ckpt");
  const capi_test::RunResult r =
      run("cd " + quote(tmp.path()) + " && " + quote(AIDRL_TEST_C_EXAMPLE) + " " +
          quote(example("residual_ppo.toml")) + " --steps 5000 --slice 1000 --save " + quote(ckpt) +
          " --prior " + quote(example("p_prior.toml")));
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  const auto kv = key_values(r.out);
  CHECK(at(kv, "trained_steps") == 5000);
  // The unit comes from the plant through aidrl_signal_unit, not from the program.
  CHECK(r.out.find("output_unit: cm (IAE in cm*s)\n") != std::string::npos);

  // The evaluation of the trained learner, through the checkpoint.
  check_evaluation(kv, cli_json("evaluate " + quote(example("residual_ppo.toml")) + " --checkpoint " +
                                quote(ckpt) + " --csv ''"));

  // The caller-owned loop against the program's own plant model must track
  // exactly like the core's loop with the double_tank plugin.
  const nlohmann::json sim = cli_json("simulate " + quote(example("residual_ppo.toml")) + " --checkpoint " +
                                      quote(ckpt) + " --out " + quote(tmp.file("sim.csv")));
  CHECK(at(kv, "tracking_mean_abs_error") == Approx(sim["mean_abs_error"].get<double>()).margin(1e-8));
  CHECK(at(kv, "tracking_iae") == Approx(sim["iae"].get<double>()).margin(1e-5));  // printed with 6 decimals
  CHECK(sim["output_unit"] == "cm");
  const nlohmann::json prior =
      cli_json("simulate " + quote(example("p_prior.toml")) + " --out " + quote(tmp.file("prior.csv")));
  CHECK(at(kv, "prior_tracking_mean_abs_error") ==
        Approx(prior["mean_abs_error"].get<double>()).margin(1e-8));
}

#ifdef AIDRL_TEST_OCTAVE
TEST_CASE("the Octave MEX demo agrees with the CLI", "[capi][examples][octave]") {
  capi_test::TempDir tmp;
  const std::string ckpt = tmp.file("octave.ckpt");
  const std::string png = tmp.file("demo.png");
  const std::string script = "addpath(" + quote(AIDRL_TEST_MEX_DIR) + "); addpath(" +
                             quote(capi_test::source_dir() + "/examples/matlab") + "); aidrl_demo(" +
                             quote(example("residual_ppo.toml")) + ", 3000, " + quote(ckpt) + ", " +
                             quote(png) + ");";
  // Octave quotes strings with ' as the shell does; the script is passed in
  // double quotes, so none of the paths may hold one.
  const capi_test::RunResult r =
      run("cd " + quote(tmp.path()) + " && " + quote(AIDRL_TEST_OCTAVE) + " -qfWH --eval \"" + script + "\"");
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  const auto kv = key_values(r.out);
  CHECK(at(kv, "trained_steps") == 3000);
  CHECK(r.out.find("output_unit: cm\n") != std::string::npos);  // from aidrl_signals
  check_evaluation(kv, cli_json("evaluate " + quote(example("residual_ppo.toml")) + " --checkpoint " +
                                quote(ckpt) + " --csv ''"));
  const nlohmann::json sim = cli_json("simulate " + quote(example("residual_ppo.toml")) + " --checkpoint " +
                                      quote(ckpt) + " --out " + quote(tmp.file("sim.csv")));
  CHECK(at(kv, "tracking_mean_abs_error") == Approx(sim["mean_abs_error"].get<double>()).margin(1e-8));
  // Headless Octave may lack a graphics toolkit; then the demo says so.
  CHECK((r.out.find("plot = ") != std::string::npos || r.out.find("plot skipped: ") != std::string::npos));
}
#endif
