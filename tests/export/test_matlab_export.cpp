// The MATLAB export run in octave-cli through OctaveController, against the
// reference runner (ControllerModelRunner) on a closed-loop-like sequence.
#include "test_matlab_support.hpp"

#include <aidrl/core/controller_export.hpp>
#include <aidrl/core/octave_controller.hpp>

#include <catch2/catch.hpp>

#include <cstdio>
#include <regex>
#include <sstream>

using aidrl::AntiWindupScheme;
using Catch::Matchers::Contains;
using namespace matlab_test;

namespace {

/// Exports spec's model, runs it against the runner and checks the match.
LoopResult check_export(const ModelSpec &spec, const std::string &tag, int steps = 1200) {
  const aidrl::ControllerModel model = make_model(spec);
  TempDir dir(tag);
  const std::vector<std::string> files = aidrl::write_matlab_export(model, dir.path, "ctl");
  REQUIRE(files.back() == dir.path + "/ctl.m");
  REQUIRE(files.size() == (model.policy ? 2u : 1u));
  LoopResult res;
  {
    aidrl::OctaveController octave(dir.path, "ctl", model.n_state(), model.n_output(), model.n_input());
    res = run_closed_loop(model, octave, steps);
  }
  std::printf("matlab export %-28s max |du| %.3g over %d steps (%d at max, %d at min), %.0f steps/s\n",
              tag.c_str(), res.max_du, res.steps, res.at_max, res.at_min, res.steps_per_s);
  CHECK(res.steps >= 1000);
  CHECK(res.max_du < (spec.net != NetKind::None && spec.float32 ? 1e-5 : 1e-9));
  // The sequence is only a test of the anti-windup if u meets both bounds.
  CHECK(res.at_max > 0);
  CHECK(res.at_min > 0);
  CHECK(no_children_left());
  return res;
}

/// The code of a .m file without its comments and quoted strings.
std::string code_only(const std::string &text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    line = std::regex_replace(line, std::regex("'[^']*'"), "''");
    out += line.substr(0, line.find('%')) + "\n";
  }
  return out;
}

}  // namespace

TEST_CASE("MATLAB export: the P prior with the tanh learner matches the runner", "[export][matlab][octave]") {
  check_export({PriorKind::P, AntiWindupScheme::None, false, false, NetKind::Tanh, true}, "p_tanh");
}

TEST_CASE("MATLAB export: PI prior, every anti-windup scheme, with and without integral error",
          "[export][matlab][octave]") {
  for (AntiWindupScheme s :
       {AntiWindupScheme::None, AntiWindupScheme::Conditional, AntiWindupScheme::BackCalculation})
    for (bool integral : {false, true}) {
      const std::string tag = "pi_aw" + std::to_string(static_cast<int>(s)) + (integral ? "_z" : "");
      check_export({PriorKind::PI, s, false, integral, NetKind::Tanh, true}, tag);
    }
}

TEST_CASE("MATLAB export: a bumpless start input and a relu net with a tanh output",
          "[export][matlab][octave]") {
  check_export({PriorKind::PI, AntiWindupScheme::Conditional, true, true, NetKind::ReluTanhOut, true},
               "pi_start_relu");
}

TEST_CASE("MATLAB export: the prior alone, and the learner without a prior", "[export][matlab][octave]") {
  check_export({PriorKind::PI, AntiWindupScheme::BackCalculation, false, false, NetKind::None, true},
               "prior_alone");
  check_export({PriorKind::P, AntiWindupScheme::None, false, false, NetKind::None, true}, "p_alone");
  check_export({PriorKind::None, AntiWindupScheme::None, false, true, NetKind::Tanh, true}, "learner_alone");
}

TEST_CASE("MATLAB export: two crossed PI loops with two integrated errors and a two-output net",
          "[export][matlab][octave]") {
  ModelSpec spec{PriorKind::PI, AntiWindupScheme::Conditional, true, true, NetKind::Tanh, true};
  spec.two_loops = true;
  check_export(spec, "two_loops_aw1");
  spec.scheme = AntiWindupScheme::BackCalculation;
  spec.start_input = false;
  check_export(spec, "two_loops_aw2");
  spec.prior = PriorKind::None;
  check_export(spec, "two_loops_learner_alone");
}

TEST_CASE("MATLAB export: a double-precision network matches to double rounding",
          "[export][matlab][octave]") {
  check_export({PriorKind::PI, AntiWindupScheme::Conditional, false, true, NetKind::Tanh, false},
               "pi_tanh_f64");
}

TEST_CASE("MATLAB export: throughput of octave-cli over the pipes", "[export][matlab][octave]") {
  const LoopResult res = check_export(
      {PriorKind::PI, AntiWindupScheme::Conditional, false, true, NetKind::Tanh, true}, "throughput", 5000);
  // A few thousand per second on an idle machine; the bound only catches a
  // protocol that waits (a poll that sleeps, a missing flush).
  CHECK(res.steps_per_s > 100.0);
}

TEST_CASE("MATLAB export: the code uses only what MATLAB and Octave share", "[export][matlab]") {
  TempDir dir("syntax");
  ModelSpec spec{PriorKind::PI, AntiWindupScheme::BackCalculation, true, true, NetKind::ReluTanhOut, true};
  const aidrl::ControllerModel model = make_model(spec);
  for (const std::string &file : aidrl::write_matlab_export(model, dir.path, "ctl")) {
    const std::string code = code_only(read_text(file));
    INFO(file);
    for (const char *octave_only : {"#", "!=", "++", "+=", "-=", "endfunction", "endif", "endfor", "endwhile",
                                    "printf(", "\"", "!", "unwind_protect"})
      CHECK(code.find(octave_only) == std::string::npos);
  }
  const std::string step = read_text(dir.path + "/ctl.m");
  CHECK_THAT(step, Contains("function [u, state] = ctl(state, x, y, r)"));
  CHECK_THAT(step, Contains("single(obs)"));
  CHECK_THAT(read_text(dir.path + "/ctl_weights.m"), Contains("W.W1 = single(["));
}

TEST_CASE("MATLAB export: a signal name cannot end the comment it is printed in", "[export][matlab]") {
  TempDir dir("inject");
  aidrl::ControllerModel model = make_model({});
  model.states[0].name = "level1\nerror('injected')";
  model.provenance.manifest_path = "a\r\nerror('injected too')";
  aidrl::write_matlab_export(model, dir.path, "ctl");
  std::istringstream lines(read_text(dir.path + "/ctl.m"));
  int comment_lines = 0;
  for (std::string line; std::getline(lines, line);)
    if (line.find("injected") != std::string::npos) {
      INFO(line);
      CHECK(line.substr(0, line.find('%')).find("injected") == std::string::npos);
      ++comment_lines;
    }
  CHECK(comment_lines >= 2);
  CHECK_THAT(read_text(dir.path + "/ctl.m"), Contains("level1\\nerror('injected')"));
}

TEST_CASE("MATLAB export: help shows the interface, the sample time and the provenance",
          "[export][matlab][octave]") {
  TempDir dir("help");
  aidrl::write_matlab_export(make_model({}), dir.path, "ctl");
  const std::string out = dir.path + "/help.txt";
  const std::string cmd =
      "cd '" + dir.path + "' && octave-cli --no-gui --quiet --norc --eval 'help ctl' > '" + out + "' 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const std::string help = read_text(out);
  INFO(help);
  for (const char *needle :
       {"state = ctl() returns a fresh controller state", "[u, state] = ctl(state, x, y, r)", "Ts = 2 s",
        "x(1)  level1 [cm], nominal range [0, 20]", "u(1)  pump [V], bounds [0, 10]", "safety supervisor",
        "aidrl version: 0.0.test", "manifest: manifests/hand built.toml (hash 0123abcd)",
        "plant plugin: test_plant; prior plugin: test_prior; learner plugin: test_learner",
        "checkpoint: final.ckpt; trained steps: 1234", "single precision", "ctl_weights.m"})
    CHECK_THAT(help, Contains(needle));
}
