// write_onnx_export on hand-built models, checked by the export's own
// script: onnx.checker (full check) and its numpy interpreter of the file's
// graph against the reference runner over 1000 closed-loop steps, float32
// tolerance 1e-5 (export/onnx ...).
#include <aidrl/core/controller_export.hpp>
#include <aidrl/core/onnx_check.hpp>

#include <catch2/catch.hpp>

#include <iostream>

#include "support/files.hpp"
#include "test_onnx_support.hpp"

using namespace aidrl;
using onnx_test::PriorKind;

namespace {

const std::vector<LayerActivation> kTanh = {LayerActivation::Tanh, LayerActivation::Tanh,
                                            LayerActivation::Identity};
const std::vector<LayerActivation> kReluTanh = {LayerActivation::Relu, LayerActivation::Relu,
                                                LayerActivation::Tanh};

/// Writes m as "ctl" into a fresh folder, runs the check on 1000 closed-loop
/// steps and returns the result (nullopt: skipped); the .onnx bytes in onnx.
std::optional<OnnxCheckResult> export_and_check(const ControllerModel &m, const std::string &label,
                                                std::string *onnx = nullptr) {
  aidrl_test::TempDir dir("onnx-export");
  const std::vector<std::string> files = write_onnx_export(m, dir.path(), "ctl");
  REQUIRE(files == std::vector<std::string>{dir.file("ctl.onnx"), dir.file("ctl_check.py")});
  if (onnx) *onnx = aidrl_test::read_text(files[0]);
  auto r = onnx_test::check_or_skip(dir.path(), "ctl", onnx_test::closed_loop(m, 1000, 7));
  if (r)
    std::cout << label << ": max |onnx - expected| = " << r->max_abs_difference << " over " << r->samples
              << " samples\n";
  return r;
}

}  // namespace

TEST_CASE("onnx: a P law and a tanh network give u_residual and u as the runner", "[export][onnx]") {
  std::string bytes;
  const auto r =
      export_and_check(onnx_test::tank_model(PriorKind::P, false, kTanh, 1), "P law, tanh", &bytes);
  if (!r) return;
  INFO(r->output);
  CHECK(r->checker_passed);
  CHECK(r->samples == 1000);
  CHECK(r->max_abs_difference < 1e-5);
  CHECK(r->output.find("max_abs_difference u_residual:") != std::string::npos);
  CHECK(r->output.find("max_abs_difference u:") != std::string::npos);
  CHECK(r->output.find("opset ai.onnx:13") != std::string::npos);
  // The provenance and the prior's description travel in the file.
  for (const char *text : {"aidrl_version", "0.0.test", "manifest_hash", "0123abcd4567ef89", "sample_time_s",
                           "output_units", "pump", "The prior's P law is included", "kp=2"})
    CHECK(bytes.find(text) != std::string::npos);
}

TEST_CASE("onnx: integral error (z input, clipped) with a relu network and a tanh output", "[export][onnx]") {
  const auto r = export_and_check(onnx_test::tank_model(PriorKind::P, true, kReluTanh, 2),
                                  "P law, integral error, relu");
  if (!r) return;
  INFO(r->output);
  CHECK(r->checker_passed);
  CHECK(r->samples == 1000);
  CHECK(r->max_abs_difference < 1e-5);
}

TEST_CASE("onnx: without a prior u = action_offset + u_residual", "[export][onnx]") {
  std::string bytes;
  const auto r = export_and_check(onnx_test::tank_model(PriorKind::None, true, kTanh, 3), "no prior", &bytes);
  if (!r) return;
  INFO(r->output);
  CHECK(r->checker_passed);
  CHECK(r->max_abs_difference < 1e-5);
  CHECK(r->output.find("max_abs_difference u:") != std::string::npos);
  CHECK(bytes.find("u = action_offset + u_residual") != std::string::npos);
}

TEST_CASE("onnx: a PI prior stays outside, only u_residual is exported", "[export][onnx]") {
  for (AntiWindupScheme scheme :
       {AntiWindupScheme::None, AntiWindupScheme::Conditional, AntiWindupScheme::BackCalculation}) {
    std::string bytes;
    const auto r =
        export_and_check(onnx_test::tank_model(PriorKind::PI, true, kTanh, 4, scheme),
                         "PI prior outside, scheme " + std::to_string(static_cast<int>(scheme)), &bytes);
    if (!r) return;
    INFO(r->output);
    CHECK(r->checker_passed);
    CHECK(r->max_abs_difference < 1e-5);
    // The runner's u is not an output here: the script says it ignored it.
    CHECK(r->output.find("ignored column u_0") != std::string::npos);
    CHECK(r->output.find("max_abs_difference u:") == std::string::npos);
    CHECK(bytes.find("stays outside this model") != std::string::npos);
    CHECK(bytes.find("u = u_prior + u_residual") != std::string::npos);
  }
}

TEST_CASE("onnx: two crossed loops, per-loop bounds and a shuffled observation", "[export][onnx]") {
  const auto r = export_and_check(onnx_test::crossed_model(5), "crossed 2x2");
  if (!r) return;
  INFO(r->output);
  CHECK(r->checker_passed);
  CHECK(r->samples == 1000);
  CHECK(r->max_abs_difference < 1e-5);
}
