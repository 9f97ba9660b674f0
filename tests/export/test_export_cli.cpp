// `aidrl export` end to end, through the CLI: ResidualPPO trained on the
// double tank with the P prior and with the PI prior and integrated error,
// exported to C, ONNX and MATLAB and verified against the toolkit; the C
// export scored again through the exported_c prior; and every refusal.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "test_support.hpp"

using namespace aidrl_test;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

CommandResult run_aidrl(const std::string &args) {
  return run_command(shell_quote(cli_path()) + " " + args, true);
}

std::string example(const std::string &name) { return source_dir() + "/examples/" + name; }

/// A run folder of example trained for 3,000 samples (shared by the test
/// cases of one process: training is the slow part).
const std::string &trained_run(const std::string &example_name) {
  static TempDir dir;
  static std::map<std::string, std::string> runs;
  auto it = runs.find(example_name);
  if (it != runs.end()) return it->second;
  const std::string run = dir.path() + "/" + example_name;
  const CommandResult r =
      run_aidrl("train " + shell_quote(example(example_name)) + " --out " + shell_quote(run) +
                " --set training.total_steps=3000 --set training.eval_every=3000"
                " --set learner.critic_warmup_updates=0");
  INFO(r.output);
  REQUIRE(r.exit_status == 0);
  return runs.emplace(example_name, run).first->second;
}

nlohmann::json export_json(const std::string &run, const std::string &format, const std::string &out) {
  const CommandResult r =
      run_aidrl("export " + shell_quote(run) + " --manifest " + shell_quote(run + "/manifest.toml") +
                " --format " + format + " --out " + shell_quote(out) + " --verify --json");
  INFO(r.output);
  REQUIRE(r.exit_status == 0);
  return nlohmann::json::parse(r.output.substr(r.output.find('{')));
}

bool have_python_onnx() {
  return std::system("/usr/bin/python3 -c 'import onnx, numpy' >/dev/null 2>&1") == 0;
}
bool have_octave() { return std::system("command -v octave-cli >/dev/null 2>&1") == 0; }

}  // namespace

TEST_CASE("export: the P prior alone to C gives the reference figure -371.6515", "[export][cli]") {
  TempDir dir;
  const CommandResult r = run_aidrl("export --manifest " + shell_quote(example("p_prior.toml")) +
                                    " --format c --out " + shell_quote(dir.path()) + " --verify --json");
  INFO(r.output);
  REQUIRE(r.exit_status == 0);
  const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  CHECK(j["verify"]["exported"]["mean_return"].get<double>() == Approx(-371.6515).margin(5e-5));
  CHECK(j["verify"]["toolkit"]["mean_return"].get<double>() == Approx(-371.6515).margin(5e-5));
  CHECK(j["verify"]["max_input_difference"].get<double>() < 1e-5);
}

TEST_CASE(
    "export: ResidualPPO's C export equals the toolkit to 4 decimals, P prior and PI with integral error",
    "[export][cli]") {
  for (const char *name : {"residual_ppo.toml", "residual_ppo_pi_integral.toml"}) {
    TempDir out;
    const nlohmann::json v = export_json(trained_run(name), "c", out.path())["verify"];
    INFO(name << ": " << v.dump());
    CHECK(v["passed"].get<bool>());
    CHECK(v["max_input_difference"].get<double>() < 1e-5);
    CHECK(v["max_input_difference"].get<double>() > 0.0);  // float32 arithmetic, not a copy of the toolkit
    CHECK(v["samples"].get<int>() == 100 * 200);
    const double toolkit = v["toolkit"]["mean_return"], exported = v["exported"]["mean_return"];
    CHECK(std::round(toolkit * 1e4) == std::round(exported * 1e4));
    // The learner acted: the figure is not the prior's any more.
    CHECK(std::fabs(toolkit - (std::string(name) == "residual_ppo.toml" ? -371.6515 : -88.8753)) > 1.0);
    // Nothing is allocated and nothing but libm is called: no undefined symbol
    // other than the math functions.
    const CommandResult nm =
        run_command("nm -u " + shell_quote(out.path() + "/.verify/aidrl_controller.o"), true);
    if (nm.exit_status == 0) {
      CHECK_THAT(nm.output,
                 !Contains("malloc") && !Contains("calloc") && !Contains("free") && !Contains("printf"));
    }
  }
}

TEST_CASE("export: the ONNX export passes onnx.checker and matches the policy within 1e-5", "[export][cli]") {
  if (!have_python_onnx()) {
    WARN("SKIP: python3-onnx and python3-numpy are not installed");
    return;
  }
  for (const char *name : {"residual_ppo.toml", "residual_ppo_pi_integral.toml"}) {
    TempDir out;
    const nlohmann::json v = export_json(trained_run(name), "onnx", out.path())["verify"];
    INFO(name << ": " << v.dump());
    CHECK(v["onnx_checker_passed"].get<bool>());
    CHECK(v["max_input_difference"].get<double>() < 1e-5);
    CHECK(v["samples"].get<int>() > 1000);
  }
}

TEST_CASE("export: the MATLAB export gives the same evaluation in octave-cli", "[export][cli]") {
  if (!have_octave()) {
    WARN("SKIP: octave-cli is not installed");
    return;
  }
  for (const char *name : {"residual_ppo.toml", "residual_ppo_pi_integral.toml"}) {
    TempDir out;
    const nlohmann::json v = export_json(trained_run(name), "matlab", out.path())["verify"];
    INFO(name << ": " << v.dump());
    CHECK(v["max_input_difference"].get<double>() < 1e-5);
    const double toolkit = v["toolkit"]["mean_return"], exported = v["exported"]["mean_return"];
    CHECK(std::round(toolkit * 1e4) == std::round(exported * 1e4));
  }
}

TEST_CASE("export: aidrl evaluate scores the compiled C export through exported_c as the original",
          "[export][cli]") {
  const std::string run = trained_run("residual_ppo.toml");
  TempDir out;
  export_json(run, "c", out.path());
  const std::string so = out.path() + "/controller.so";
  REQUIRE(run_command("cc -std=c99 -O2 -fPIC -shared " + shell_quote(out.path() + "/aidrl_controller.c") +
                          " -o " + shell_quote(so) + " -lm",
                      true)
              .exit_status == 0);
  const std::string manifest = out.path() + "/deployed.toml";
  std::ofstream(manifest)
      << "[plant]\nplugin = \"double_tank\"\n\n[prior]\nplugin = \"exported_c\"\nlibrary = \"" << so
      << "\"\n\n[task]\nepisode_steps = 200\naction_scale = 5.0\n\n"
      << "[evaluation]\nepisodes = \"" << example("data/double_tank_eval_episodes.csv") << "\"\n";
  const CommandResult deployed = run_aidrl("evaluate " + shell_quote(manifest) + " --json --csv ''");
  const CommandResult original =
      run_aidrl("evaluate " + shell_quote(run + "/manifest.toml") + " --checkpoint " +
                shell_quote(run + "/final.ckpt") + " --json --csv ''");
  INFO(deployed.output << "\n" << original.output);
  REQUIRE(deployed.exit_status == 0);
  REQUIRE(original.exit_status == 0);
  const double a = nlohmann::json::parse(deployed.output)["mean_return"];
  const double b = nlohmann::json::parse(original.output)["mean_return"];
  CHECK(std::round(a * 1e4) == std::round(b * 1e4));
}

TEST_CASE("export: refusals say what is wrong and write nothing", "[export][cli][errors]") {
  TempDir out;
  const std::string p_prior = shell_quote(example("p_prior.toml"));
  const std::string to = " --format c --out " + shell_quote(out.path());
  SECTION("a file already there is kept") {
    std::ofstream(out.path() + "/aidrl_controller.h") << "mine\n";
    const CommandResult r = run_aidrl("export --manifest " + p_prior + to);
    CHECK(r.exit_status == 1);
    CHECK_THAT(r.output, Contains("aidrl_controller.h") && Contains("already exists") && Contains("--force"));
    CHECK(read_text(out.path() + "/aidrl_controller.h") == "mine\n");
    CHECK_FALSE(fs::exists(out.path() + "/aidrl_controller.c"));
    CHECK(run_aidrl("export --manifest " + p_prior + to + " --force").exit_status == 0);
    CHECK(read_text(out.path() + "/aidrl_controller.h") != "mine\n");
    return;
  }
  SECTION("a learner manifest without its run") {
    const CommandResult r = run_aidrl("export --manifest " + shell_quote(example("residual_ppo.toml")) + to);
    CHECK(r.exit_status == 1);
    CHECK_THAT(r.output, Contains("has a [learner]") && Contains("run folder or checkpoint"));
  }
  SECTION("a run for a manifest without a learner") {
    const CommandResult r = run_aidrl("export " + shell_quote(out.path()) + " --manifest " + p_prior + to);
    CHECK(r.exit_status == 1);
    CHECK_THAT(r.output, Contains("has no [learner]"));
  }
  SECTION("a run folder without a checkpoint") {
    TempDir empty;
    const CommandResult r = run_aidrl("export " + shell_quote(empty.path()) + " --manifest " +
                                      shell_quote(example("residual_ppo.toml")) + to);
    CHECK(r.exit_status == 1);
    CHECK_THAT(r.output, Contains("holds no checkpoint"));
  }
  SECTION("a name that is no C identifier") {
    const CommandResult r = run_aidrl("export --manifest " + p_prior + to + " --name Bad-Name");
    CHECK(r.exit_status == 1);
    CHECK_THAT(r.output, Contains("--name") && Contains("lower-case letter"));
  }
  SECTION("an unknown format") {
    const CommandResult r =
        run_aidrl("export --manifest " + p_prior + " --format fortran --out " + shell_quote(out.path()));
    CHECK(r.exit_status == 2);
    CHECK_THAT(r.output, Contains("fortran"));
  }
  CHECK_FALSE(fs::exists(out.path() + "/aidrl_controller.c"));
}
