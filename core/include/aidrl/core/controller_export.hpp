/// @file controller_export.hpp
/// Writing a ControllerModel out as code that runs without aidrl: C99, a
/// MATLAB/Octave function, or an ONNX model (docs/deploying.md). Each
/// writer puts its files into an existing folder, each file written
/// atomically (io.hpp), and returns their paths in the order written.
#pragma once

#include <aidrl/core/controller_model.hpp>

#include <string>
#include <vector>

namespace aidrl {

/// Whether name can prefix the exported identifiers and files: a C
/// identifier of lower-case letters, digits and '_', starting with a
/// letter, at most 40 characters. Returns "" or what is wrong with it.
std::string export_name_problem(const std::string &name);

/// <dir>/<name>.h and <dir>/<name>.c: C99 (and C89) without heap or
/// dependencies beyond <math.h>, float32 weights as static const arrays,
/// the controller's memory in the struct <name>_state, and
/// <name>_init/_reset/_step (docs/deploying.md, "The C interface").
std::vector<std::string> write_c_export(const ControllerModel &model, const std::string &dir,
                                        const std::string &name);

/// <dir>/<name>.m (with <dir>/<name>_weights.m, a function returning the
/// weights struct): a function file that MATLAB and Octave run, with the C
/// export's interface ([u, state] = <name>(state, x, y, r); state =
/// <name>() for a fresh one).
std::vector<std::string> write_matlab_export(const ControllerModel &model, const std::string &dir,
                                             const std::string &name);

/// <dir>/<name>.onnx: the policy with its observation and action scaling
/// (inputs x, r and, with integral_error, z; output u_residual), opset 13.
/// A stateless prior (no memory) is included too (input y, output u);
/// otherwise the prior stays outside and the model's doc_string says so.
/// Throws Error when the model has no policy (a prior alone is exported
/// to C or MATLAB).
std::vector<std::string> write_onnx_export(const ControllerModel &model, const std::string &dir,
                                           const std::string &name);

}  // namespace aidrl
