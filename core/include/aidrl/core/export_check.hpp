/// @file export_check.hpp
/// `aidrl export --verify` for each format: the C export compiled and run
/// side by side with the toolkit in closed loop (with its step time, stack
/// and flash), the MATLAB export the same way in octave-cli, and the ONNX
/// model through onnx.checker and an independent numpy evaluation.
#pragma once

#include <aidrl/core/controller_model.hpp>
#include <aidrl/core/evaluation.hpp>
#include <aidrl/core/session.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aidrl {

/// What --verify found for one export.
struct ExportCheck {
  std::string format;                  ///< "c", "matlab", "onnx"
  double tolerance = 1e-5;             ///< largest input difference that passes (input unit)
  double max_input_difference = 0.0;   ///< over every sample compared
  uint64_t samples = 0;                ///< samples compared
  std::string worst;                   ///< where the maximum was ("episode 3, sample 17, input u")
  std::optional<EvalResult> toolkit;   ///< the toolkit's own evaluation (c, matlab)
  std::optional<EvalResult> deployed;  ///< the export's closed-loop evaluation (c, matlab)
  double step_ns = 0.0;                ///< c: mean time of one step, compiled for baseline x86-64
  double native_step_ns = 0.0;         ///< c: the same, compiled with -march=native
  uint64_t stack_bytes = 0, text_bytes = 0, data_bytes = 0;  ///< c: as compiled here
  bool onnx_checker_passed = false;                          ///< onnx: onnx.checker.check_model
  std::string tool_output;                                   ///< what the compiler or checker printed
  /// Whether the export passed: the difference within the tolerance and
  /// (c, matlab) the two mean returns equal to 4 decimals.
  bool passed() const;
};

/// Verifies the export <dir>/<name>.* of model in format. work_dir holds
/// build products (the compiled C export); it is created if needed.
/// Throws Error when a tool the check needs is missing (cc, octave-cli,
/// python3-onnx), saying how to install it.
ExportCheck check_export(Session &session, const ControllerModel &model, const std::string &format,
                         const std::string &dir, const std::string &name, const std::string &work_dir);

}  // namespace aidrl
