// OctaveController's fault paths: each ends in an Error that says what
// octave said, within a bounded time, and leaves no child process behind.
#include "test_matlab_support.hpp"

#include <aidrl/core/controller_export.hpp>
#include <aidrl/core/errors.hpp>
#include <aidrl/core/octave_controller.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <optional>

using Catch::Matchers::Contains;
using namespace matlab_test;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// A stand-in export: u = x(1), but x(1) > 5 runs `trouble` first; it prints
/// a line of its own each step (a missing ';' in a real file).
void write_stand_in(const std::string &dir, const std::string &name, const std::string &trouble) {
  write_text(dir + "/" + name + ".m",
             "function [u, state] = " + name +
                 "(state, x, y, r)\n"
                 "  if nargin == 0\n    u = struct('n', 0);\n    state = u;\n    return;\n  end\n"
                 "  disp('stray output')\n"
                 "  if x(1) > 5\n    " +
                 trouble + "\n  end\n  u = x(1);\n  state.n = state.n + 1;\nend\n");
}

bool is_zombie(int pid) {
  const std::string stat = read_text("/proc/" + std::to_string(pid) + "/stat");
  const std::size_t close = stat.rfind(')');
  return close != std::string::npos && stat.compare(close, 4, ") Z ") == 0;
}

std::string step_error(aidrl::OctaveController &c, double x0) {
  const double x[2] = {x0, 0.0}, y[1] = {0.0}, r[1] = {0.0};
  double u[1];
  try {
    c.step(x, y, r, u);
  } catch (const aidrl::Error &e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("Octave controller: an export with a syntax error fails at start with octave's message",
          "[export][matlab][octave]") {
  TempDir dir("syntax_error");
  aidrl::write_matlab_export(make_model({}), dir.path, "ctl");
  std::string text = read_text(dir.path + "/ctl.m");
  text.replace(text.find("  Ts = 2;"), 9, "  Ts = = 2;");
  write_text(dir.path + "/ctl.m", text);
  const auto t0 = std::chrono::steady_clock::now();
  try {
    aidrl::OctaveController c(dir.path, "ctl", 2, 1, 1);
    FAIL("no error for a file octave cannot parse");
  } catch (const aidrl::Error &e) {
    CHECK_THAT(e.what(), Contains("parse error"));
    CHECK_THAT(e.what(), Contains(dir.path + "/ctl.m"));
    CHECK_THAT(e.what(), Contains("Ts = = 2"));
    CHECK_THAT(e.what(), Contains("Fix the file or export it again"));
  }
  CHECK(seconds_since(t0) < 30.0);
  CHECK(no_children_left());
}

TEST_CASE("Octave controller: octave exiting mid-run is an error, at once, and the controller stays dead",
          "[export][matlab][octave]") {
  TempDir dir("exit");
  write_stand_in(dir.path, "quitter", "fprintf(2, 'quitting on purpose\\n');\n    exit(3);");
  aidrl::OctaveController c(dir.path, "quitter", 2, 1, 1);
  CHECK(step_error(c, 1.0) == "");
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = step_error(c, 6.0);
  CHECK(seconds_since(t0) < 10.0);
  CHECK_THAT(e, Contains("octave-cli exited"));
  CHECK_THAT(e, Contains("exit status 3"));
  CHECK_THAT(e, Contains("quitting on purpose"));
  CHECK_THAT(e, Contains("stray output"));
  CHECK(c.pid() == 0);
  CHECK(no_children_left());
  CHECK_THAT(step_error(c, 1.0), Contains("no longer running"));
  CHECK_THROWS_WITH(c.reset(), Contains("no longer running"));
}

TEST_CASE("Octave controller: a child killed from outside is an EPIPE, not a SIGPIPE",
          "[export][matlab][octave]") {
  TempDir dir("killed");
  write_stand_in(dir.path, "victim", "");
  aidrl::OctaveController c(dir.path, "victim", 2, 1, 1);
  CHECK(step_error(c, 1.0) == "");
  REQUIRE(c.pid() > 0);
  const int pid = c.pid();
  ::kill(pid, SIGKILL);
  // Let the child die (a zombie, not reaped here) so that the write, not the
  // read, meets the closed pipe.
  for (int i = 0; i < 400 && !is_zombie(pid); ++i) usleep(5000);
  REQUIRE(is_zombie(pid));
  const std::string e = step_error(c, 1.0);
  CHECK_THAT(e, Contains("octave-cli exited"));
  CHECK_THAT(e, Contains("killed by signal 9"));
  sigset_t pending;
  sigpending(&pending);
  CHECK(sigismember(&pending, SIGPIPE) == 0);
  CHECK(no_children_left());
}

TEST_CASE("Octave controller: much output on stderr does not block a step", "[export][matlab][octave]") {
  TempDir dir("stderr");
  write_stand_in(dir.path, "chatty", "fprintf(2, repmat('x', 1, 300000));");
  aidrl::OctaveController c(dir.path, "chatty", 2, 1, 1, 20.0);
  for (int i = 0; i < 3; ++i) CHECK(step_error(c, 6.0) == "");
}

TEST_CASE("Octave controller: an answer that is not u is an error", "[export][matlab][octave]") {
  TempDir dir("garbled");
  write_stand_in(dir.path, "garbled", "disp('aidrl-u not a number');");
  aidrl::OctaveController c(dir.path, "garbled", 2, 1, 1);
  CHECK(step_error(c, 1.0) == "");
  const std::string e = step_error(c, 6.0);
  CHECK_THAT(e, Contains("answered 'aidrl-u not a number', not the 1 values of u"));
  CHECK(c.pid() == 0);
  CHECK(no_children_left());
}

TEST_CASE("Octave controller: a step that takes too long is stopped after the timeout",
          "[export][matlab][octave]") {
  TempDir dir("timeout");
  write_stand_in(dir.path, "sleeper", "pause(60);");
  aidrl::OctaveController c(dir.path, "sleeper", 2, 1, 1, 1.0);
  CHECK(step_error(c, 1.0) == "");
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = step_error(c, 6.0);
  const double took = seconds_since(t0);
  CHECK(took >= 0.9);
  CHECK(took < 10.0);
  CHECK_THAT(e, Contains("gave no answer within 1 s"));
  CHECK_THAT(e, Contains("killed by signal 9"));
  CHECK(no_children_left());
}

TEST_CASE("Octave controller: wrong dimensions are octave's error, quoted", "[export][matlab][octave]") {
  TempDir dir("dims");
  aidrl::write_matlab_export(make_model({}), dir.path, "ctl");
  SECTION("three states for a two-state export") {
    aidrl::OctaveController c(dir.path, "ctl", 3, 1, 1);
    const double x[3] = {1, 2, 3}, y[1] = {1}, r[1] = {2};
    double u[1];
    CHECK_THROWS_WITH(c.step(x, y, r, u), Contains("ctl: x must be a numeric vector of 2 elements, got 3"));
  }
  SECTION("two inputs asked of a one-input export") {
    aidrl::OctaveController c(dir.path, "ctl", 2, 1, 2);
    const double x[2] = {1, 2}, y[1] = {1}, r[1] = {2};
    double u[2];
    CHECK_THROWS_WITH(c.step(x, y, r, u), Contains("ctl.m returned u with 1 elements, expected 2"));
  }
  CHECK(no_children_left());
}

TEST_CASE("Octave controller: a missing octave-cli, file or bad name is refused before starting",
          "[export][matlab]") {
  TempDir dir("missing");
  aidrl::write_matlab_export(make_model({}), dir.path, "ctl");
  CHECK_THROWS_WITH(aidrl::OctaveController(dir.path, "absent", 2, 1, 1),
                    Contains("cannot read '" + dir.path + "/absent.m'"));
  CHECK_THROWS_WITH(aidrl::OctaveController(dir.path, "Ctl", 2, 1, 1), Contains("lower-case"));
  CHECK_THROWS_WITH(aidrl::OctaveController(dir.path, "ctl", 2, 1, 1, 0.0), Contains("timeout"));
  const char *old = std::getenv("PATH");
  const std::optional<std::string> saved = old ? std::optional<std::string>(old) : std::nullopt;
  setenv("PATH", dir.path.c_str(), 1);
  std::string message;
  try {
    aidrl::OctaveController c(dir.path, "ctl", 2, 1, 1);
  } catch (const aidrl::Error &e) {
    message = e.what();
  }
  if (saved)
    setenv("PATH", saved->c_str(), 1);
  else
    unsetenv("PATH");
  CHECK_THAT(message, Contains("octave-cli was not found on PATH"));
  CHECK_THAT(message, Contains("apt-get install octave"));
}

TEST_CASE("MATLAB export: a bad name or an inconsistent model is refused", "[export][matlab]") {
  TempDir dir("refused");
  CHECK_THROWS_WITH(aidrl::write_matlab_export(make_model({}), dir.path, "9ctl"), Contains("lower-case"));
  aidrl::ControllerModel m = make_model({});
  m.policy->layers.back().n_out = 2;
  m.policy->layers.back().bias.push_back(0.0);
  m.policy->layers.back().weights.resize(16);
  CHECK_THROWS_WITH(aidrl::write_matlab_export(m, dir.path, "ctl"),
                    Contains("the policy's last layer has 2 outputs, not one per input"));
  m = make_model({});
  m.prior->kp.push_back(1.0);
  CHECK_THROWS_WITH(aidrl::write_matlab_export(m, dir.path, "ctl"),
                    Contains("the prior's law does not have one entry per input"));
}
