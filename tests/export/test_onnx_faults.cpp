// The ONNX export's fault paths: what it refuses to write, a damaged file,
// wrong expected values, bad samples, a missing or unusable python3; and
// the script's own --inputs mode (export/onnx ...).
#include <aidrl/core/controller_export.hpp>
#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/onnx_check.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <sys/stat.h>
#include <unistd.h>

#include "support/child_process.hpp"
#include "support/files.hpp"
#include "test_onnx_support.hpp"

using namespace aidrl;
using Catch::Matchers::Contains;
using onnx_test::PriorKind;

namespace {

const std::vector<LayerActivation> kTanh = {LayerActivation::Tanh, LayerActivation::Tanh,
                                            LayerActivation::Identity};

/// Sets an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char *name, const std::string &value) : name_(name) {
    if (const char *old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_)
      ::setenv(name_, old_->c_str(), 1);
    else
      ::unsetenv(name_);
  }

 private:
  const char *name_;
  std::optional<std::string> old_;
};

ControllerModel p_model() { return onnx_test::tank_model(PriorKind::P, true, kTanh, 11); }

}  // namespace

TEST_CASE("onnx faults: no policy, a bad name or an inconsistent network is refused", "[export][onnx]") {
  aidrl_test::TempDir dir("onnx-faults");
  ControllerModel m = p_model();
  m.policy.reset();
  CHECK_THROWS_WITH(write_onnx_export(m, dir.path(), "ctl"),
                    Contains("has no policy") && Contains("--format c or matlab"));
  CHECK_THROWS_WITH(write_onnx_export(p_model(), dir.path(), "Ctl"),
                    Contains("must start with a lower-case letter"));
  m = p_model();
  m.policy->layers[1].n_in = 7;
  CHECK_THROWS_WITH(write_onnx_export(m, dir.path(), "ctl"), Contains("policy layer 1 does not fit"));
  m = p_model();
  m.action_scale = {1.0, 2.0};
  CHECK_THROWS_WITH(write_onnx_export(m, dir.path(), "ctl"), Contains("one per input"));
  m = p_model();
  m.observation[1].of = 2;
  CHECK_THROWS_WITH(write_onnx_export(m, dir.path(), "ctl"),
                    Contains("observation entry 1 (of 2) indexes no signal"));
  m = p_model();
  m.integral_error = false;
  CHECK_THROWS_WITH(write_onnx_export(m, dir.path(), "ctl"), Contains("observation entry 3 (of 0)"));
  m = p_model();
  m.prior->pairing = {1};
  CHECK_THROWS_WITH(write_onnx_export(m, dir.path(), "ctl"), Contains("each pairing an output below 1"));
  CHECK_FALSE(std::ifstream(dir.file("ctl.onnx")).good());
}

TEST_CASE("onnx faults: a truncated file fails the checker with its message", "[export][onnx]") {
  aidrl_test::TempDir dir("onnx-faults");
  const ControllerModel m = p_model();
  write_onnx_export(m, dir.path(), "ctl");
  const std::string bytes = aidrl_test::read_text(dir.file("ctl.onnx"));
  REQUIRE(bytes.size() > 1000);
  write_file_atomic(dir.file("ctl.onnx"), bytes.substr(0, bytes.size() / 2));
  const auto r = onnx_test::check_or_skip(dir.path(), "ctl", onnx_test::closed_loop(m, 10, 1));
  if (!r) return;
  INFO(r->output);
  CHECK_FALSE(r->checker_passed);
  CHECK(std::isinf(r->max_abs_difference));
  CHECK_THAT(r->output, Contains("checker: FAILED on " + dir.file("ctl.onnx")));
}

TEST_CASE("onnx faults: wrong expected values give their difference", "[export][onnx]") {
  aidrl_test::TempDir dir("onnx-faults");
  const ControllerModel m = p_model();
  write_onnx_export(m, dir.path(), "ctl");
  std::vector<OnnxSample> samples = onnx_test::closed_loop(m, 200, 2);
  samples[123].u[0] += 0.01;
  const auto r = onnx_test::check_or_skip(dir.path(), "ctl", samples);
  if (!r) return;
  INFO(r->output);
  CHECK(r->checker_passed);
  CHECK(r->samples == 200);
  CHECK(r->max_abs_difference == Approx(0.01).margin(1e-5));
  CHECK_THAT(r->output, Contains("FAILED: above the tolerance 1e-05"));
}

TEST_CASE("onnx faults: samples without an input's columns or of unequal sizes", "[export][onnx]") {
  aidrl_test::TempDir dir("onnx-faults");
  const ControllerModel m = p_model();
  write_onnx_export(m, dir.path(), "ctl");
  std::vector<OnnxSample> samples = onnx_test::closed_loop(m, 20, 3);
  CHECK_THROWS_WITH(check_onnx_export(dir.path(), "ctl", {}), Contains("no samples"));
  std::vector<OnnxSample> ragged = samples;
  ragged[5].r.push_back(1.0);
  CHECK_THROWS_WITH(check_onnx_export(dir.path(), "ctl", ragged),
                    Contains("sample 5 has 2 r values, sample 0 has 1"));
  CHECK_THROWS_WITH(check_onnx_export(dir.path(), "nothing_here", samples),
                    Contains("nothing_here_check.py"));
  for (OnnxSample &s : samples) s.z.clear();
  try {
    if (!onnx_test::check_or_skip(dir.path(), "ctl", samples)) return;
    FAIL("a CSV without z was accepted");
  } catch (const Error &e) {
    CHECK_THAT(e.what(), Contains("could not compare (exit status 4)") && Contains("no column z_0"));
  }
}

TEST_CASE("onnx faults: no python3, AIDRL_PYTHON unusable or without numpy and onnx", "[export][onnx]") {
  aidrl_test::TempDir dir("onnx-faults");
  const ControllerModel m = p_model();
  write_onnx_export(m, dir.path(), "ctl");
  const std::vector<OnnxSample> samples = onnx_test::closed_loop(m, 5, 4);
  {
    ScopedEnv no_forced("AIDRL_PYTHON", ""), path("PATH", dir.path());
    CHECK_THROWS_WITH(
        check_onnx_export(dir.path(), "ctl", samples),
        Contains("needs python3, and there is none on PATH") && Contains("apt-get install python3"));
  }
  {
    ScopedEnv env("AIDRL_PYTHON", dir.file("no_python"));
    CHECK_THROWS_WITH(check_onnx_export(dir.path(), "ctl", samples),
                      Contains("AIDRL_PYTHON='" + dir.file("no_python") + "' is not an executable file"));
  }
  {
    // An interpreter that ends with "above the tolerance" but no figures.
    write_file_atomic(dir.file("early_exit"), "#!/bin/sh\necho interrupted\nexit 1\n");
    ::chmod(dir.file("early_exit").c_str(), 0755);
    ScopedEnv env("AIDRL_PYTHON", dir.file("early_exit"));
    CHECK_THROWS_WITH(check_onnx_export(dir.path(), "ctl", samples),
                      Contains("could not compare (exit status 1): interrupted"));
  }
  if (::access("/usr/bin/python3", X_OK) != 0) return;
  // -S leaves out site-packages: the script then finds no numpy.
  write_file_atomic(dir.file("bare_python"), "#!/bin/sh\nexec /usr/bin/python3 -S \"$@\"\n");
  ::chmod(dir.file("bare_python").c_str(), 0755);
  ScopedEnv env("AIDRL_PYTHON", dir.file("bare_python"));
  CHECK_THROWS_WITH(check_onnx_export(dir.path(), "ctl", samples),
                    Contains("needs python3 with numpy and onnx") &&
                        Contains("missing python module numpy: apt-get install python3-numpy"));
}

TEST_CASE("onnx: the script's --inputs mode writes the outputs as CSV", "[export][onnx]") {
  aidrl_test::TempDir dir("onnx-inputs");
  const ControllerModel m = onnx_test::tank_model(PriorKind::None, false, kTanh, 12);
  write_onnx_export(m, dir.path(), "ctl");
  if (!onnx_test::check_or_skip(dir.path(), "ctl", onnx_test::closed_loop(m, 3, 5))) return;
  if (::access("/usr/bin/python3", X_OK) != 0) return;
  const OnnxSample first = onnx_test::closed_loop(m, 1, 5)[0];
  write_file_atomic(dir.file("in.csv"), "x_0,x_1,r_0\n" + csv_number(first.x[0]) + "," +
                                            csv_number(first.x[1]) + "," + csv_number(first.r[0]) +
                                            "\n0,0,10\n");
  const char *forced = std::getenv("AIDRL_PYTHON");
  aidrl_test::ChildProcess child(
      forced && *forced ? forced : "/usr/bin/python3",
      {dir.file("ctl_check.py"), "--inputs", dir.file("in.csv"), "--out", dir.file("out.csv")},
      dir.file("stdout"), dir.file("stderr"));
  const auto status = child.wait_for(60.0);
  REQUIRE(status);
  INFO(aidrl_test::read_text(dir.file("stderr")));
  REQUIRE(status->exited);
  CHECK(status->code == 0);
  const std::string out = aidrl_test::read_text(dir.file("out.csv"));
  REQUIRE(out.substr(0, out.find('\n')) == "u_residual_0,u_0");
  // The first row is the first closed-loop sample: its expected values.
  double res = 0, u = 0;
  REQUIRE(std::sscanf(out.c_str() + out.find('\n') + 1, "%lf,%lf", &res, &u) == 2);
  CHECK(res == Approx(first.u_residual[0]).margin(1e-5));
  CHECK(u == Approx(first.u[0]).margin(1e-5));
  CHECK(res != 0.0);
  CHECK(std::count(out.begin(), out.end(), '\n') == 3);
}
