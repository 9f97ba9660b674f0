/// @file onnx_check.hpp
/// Checking an ONNX export (write_onnx_export) outside aidrl's own code:
/// its <name>_check.py runs onnx.checker on the file and evaluates the
/// graph with numpy on samples whose expected outputs the caller computed
/// (ControllerModelRunner, or the policy directly).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace aidrl {

/// One evaluation of the exported graph and what it should give.
struct OnnxSample {
  std::vector<double> x;  ///< states, n_state
  std::vector<double> y;  ///< outputs, n_output: only for a model with a P prior (input y); else empty
  std::vector<double> r;  ///< set points, n_output
  std::vector<double> z;  ///< integrated error, n_output: only with integral_error; else empty
  std::vector<double> u_residual;  ///< expected action_scale * policy(observation), n_input
  std::vector<double> u;           ///< expected u (n_input), or empty; a model without output u ignores it
};

/// What the check found.
struct OnnxCheckResult {
  bool checker_passed = false;      ///< onnx.checker (full check) accepted the file
  double max_abs_difference = 0.0;  ///< over every compared output and sample (infinity: a NaN)
  std::size_t samples = 0;          ///< rows compared
  std::string output;               ///< the script's messages
};

/// Runs python3 <dir>/<name>_check.py --compare on samples (written to a
/// temporary CSV) at its default tolerance 1e-5: the result says whether
/// the checker passed and the largest difference. The interpreter is
/// $AIDRL_PYTHON when set, else the first python3 on PATH that has numpy
/// and onnx. Throws Error naming what is
/// missing (python3, numpy, onnx: "apt-get install python3-onnx"), for
/// samples of unequal sizes or none, and when the script cannot run the
/// comparison (its message, e.g. a column the model needs).
OnnxCheckResult check_onnx_export(const std::string &dir, const std::string &name,
                                  const std::vector<OnnxSample> &samples);

}  // namespace aidrl
