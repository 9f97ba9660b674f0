/// @file export_check.cpp
/// check_export(): each format's verification (export_check.hpp).
#include <aidrl/core/c_export_build.hpp>
#include <aidrl/core/errors.hpp>
#include <aidrl/core/export_check.hpp>
#include <aidrl/core/export_verification.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/octave_controller.hpp>
#include <aidrl/core/onnx_check.hpp>

#include <compiled_controller.hpp>

#include <chrono>
#include <cmath>
#include <memory>

namespace aidrl {
namespace {

/// A compiled C export as a DeployedController.
class CompiledExport : public DeployedController {
 public:
  CompiledExport(const std::string &library, const std::string &name, const ControllerModel &m)
      : library_(library), controller_(library, name) {
    if (controller_.n_state() != m.n_state() || controller_.n_output() != m.n_output() ||
        controller_.n_input() != m.n_input())
      throw Error("the compiled export " + library +
                  " has other dimensions than the controller it was written from");
  }
  void reset() override { controller_.reset(); }
  void step(const double *x, const double *y, const double *r, double *u) override {
    controller_.step(x, y, r, u);
  }
  std::string describe() const override { return "the C export compiled into " + library_; }

 private:
  std::string library_;
  compiled_controller::CompiledController controller_;
};

/// Mean time of one step of c, on the evaluation set's first start (the
/// same measurements every call, so the figure is the step's own cost).
double time_step_ns(DeployedController &c, Session &session) {
  const EvalEpisode &e = session.eval_episodes().front();
  std::vector<double> y(session.plant().info().n_output, 0.0), u(session.plant().info().n_input);
  for (std::size_t j = 0; j < y.size(); ++j) y[j] = e.setpoint[j] * 0.9;
  c.reset();
  constexpr int kWarmup = 1000, kSteps = 200000;
  for (int i = 0; i < kWarmup; ++i) c.step(e.initial.data(), y.data(), e.setpoint.data(), u.data());
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < kSteps; ++i) c.step(e.initial.data(), y.data(), e.setpoint.data(), u.data());
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / kSteps;
}

std::string worst_of(const ExportVerification &v, const ControllerModel &m) {
  if (v.worst_episode < 0) return "";
  return "episode " + std::to_string(v.worst_episode) + ", sample " + std::to_string(v.worst_step) +
         ", input " + m.inputs[v.worst_input].name;
}

void closed_loop_check(ExportCheck &out, Session &session, const ControllerModel &m, DeployedController &c) {
  const ExportVerification v = verify_deployed(session, c);
  out.max_input_difference = v.max_input_difference;
  out.samples = v.samples;
  out.worst = worst_of(v, m);
  out.deployed = v.deployed;
  out.toolkit = session.evaluate();
}

void onnx_check(ExportCheck &out, Session &session, const std::string &dir, const std::string &name) {
  std::vector<OnnxSample> samples;
  for (ControlSample &s : sample_control_steps(session, 100, 7)) {
    OnnxSample o;
    o.x = std::move(s.x);
    o.y = std::move(s.y);
    o.r = std::move(s.r);
    o.z = std::move(s.z);
    o.u_residual = std::move(s.u_residual);
    o.u = std::move(s.u);
    samples.push_back(std::move(o));
  }
  const OnnxCheckResult r = check_onnx_export(dir, name, samples);
  out.onnx_checker_passed = r.checker_passed;
  out.max_input_difference = r.max_abs_difference;
  out.samples = r.samples;
  out.tool_output = r.output;
}

}  // namespace

bool ExportCheck::passed() const {
  if (!(max_input_difference <= tolerance)) return false;
  if (format == "onnx") return onnx_checker_passed;
  if (!toolkit || !deployed) return false;
  return std::fabs(toolkit->return_spread.mean - deployed->return_spread.mean) < 5e-5;
}

ExportCheck check_export(Session &session, const ControllerModel &model, const std::string &format,
                         const std::string &dir, const std::string &name, const std::string &work_dir) {
  ExportCheck out;
  out.format = format;
  if (format == "c") {
    make_dirs(work_dir);
    const CExportBuild build = build_c_export(dir, name, work_dir);
    out.stack_bytes = build.stack_bytes;
    out.text_bytes = build.text_bytes;
    out.data_bytes = build.data_bytes;
    out.tool_output = build.compiler_output;
    CompiledExport c(build.shared_object, name, model);
    closed_loop_check(out, session, model, c);
    out.step_ns = time_step_ns(c, session);
    CompiledExport native(build_c_export_native(dir, name, work_dir), name, model);
    out.native_step_ns = time_step_ns(native, session);
  } else if (format == "matlab") {
    OctaveController c(dir, name, model.n_state(), model.n_output(), model.n_input());
    closed_loop_check(out, session, model, c);
  } else if (format == "onnx") {
    onnx_check(out, session, dir, name);
  } else {
    throw Error("unknown export format '" + format + "'; use c, matlab or onnx");
  }
  return out;
}

}  // namespace aidrl
