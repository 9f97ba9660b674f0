// Models built by hand for the ONNX export's tests (a double-tank-like
// plant: 2 states, 1 output, 1 input, Ts = 2 s, input in [0, 10]; and a
// crossed 2 x 2 one), a closed-loop-like sequence of samples with the
// expected outputs, and the check run that skips without python3-onnx.
#pragma once

#include <aidrl/core/controller_model.hpp>
#include <aidrl/core/onnx_check.hpp>

#include <optional>
#include <string>
#include <vector>

namespace onnx_test {

enum class PriorKind { None, P, PI };

/// The 1-input model: observation [x0, x1, r0] (+ z0 with integral_error),
/// a random [obs -> 8 -> 8 -> 1] float32 network with the activations given
/// (three: two hidden, one output).
aidrl::ControllerModel tank_model(PriorKind prior, bool integral_error,
                                  const std::vector<aidrl::LayerActivation> &activations, unsigned seed,
                                  aidrl::AntiWindupScheme scheme = aidrl::AntiWindupScheme::Conditional);

/// Two inputs, two outputs (y = x), pairing {1, 0}, bounds [0, 10] and
/// [0, 5], observation in a shuffled order [z1, r1, x0, r0, x1, z0] with
/// clips 3 and none.
aidrl::ControllerModel crossed_model(unsigned seed);

/// steps samples of a closed loop (lags driven by the runner's clamped u,
/// set-point changes every 40 steps, many at the range ends so the input
/// hits both bounds): x, r, y (with a P law), z (integral_error, integrated
/// as the runner does), the expected u_residual from the model's float32
/// policy and the runner's u.
std::vector<aidrl::OnnxSample> closed_loop(const aidrl::ControllerModel &m, int steps, unsigned seed);

/// check_onnx_export, or nullopt after printing "SKIP: ..." when python3,
/// numpy or onnx is missing.
std::optional<aidrl::OnnxCheckResult> check_or_skip(const std::string &dir, const std::string &name,
                                                    const std::vector<aidrl::OnnxSample> &samples);

}  // namespace onnx_test
