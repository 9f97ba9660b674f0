/// @file export_verification.hpp
/// Checking an exported controller against the toolkit's own control step
/// (`aidrl export --verify` and the tests): the deployed controller drives
/// the session's plant over the fixed evaluation set, and at every sample
/// the toolkit's ClosedLoop::control_at computes its input from the same
/// measurements, so the two differ only by the export's arithmetic.
#pragma once

#include <aidrl/core/deployed_controller.hpp>
#include <aidrl/core/evaluation.hpp>
#include <aidrl/core/session.hpp>

#include <cstdint>
#include <vector>

namespace aidrl {

/// What a side-by-side run found.
struct ExportVerification {
  double max_input_difference = 0.0;  ///< max |u_deployed - u_toolkit| over every sample and input
  int worst_episode = -1;             ///< the evaluation episode (its file index) of that maximum
  int worst_step = -1;                ///< ... its sample
  uint32_t worst_input = 0;           ///< ... and the input
  uint64_t samples = 0;               ///< control steps compared
  EvalResult deployed;                ///< the deployed controller's closed-loop figures
};

/// Runs deployed in closed loop with session's plant over its evaluation
/// set (the same seeds, start states, set points and steps as evaluate()),
/// comparing with the toolkit's control step of the session's prior and
/// learner at every sample. Stops on the session's stop flag
/// (StopRequested). No safety supervisor acts in either.
ExportVerification verify_deployed(Session &session, DeployedController &deployed);

/// One sample of the toolkit's closed loop, for checking an export that
/// has no memory of its own (ONNX): the measurements and integrated error
/// before the step, and the input parts the toolkit computed from them.
struct ControlSample {
  std::vector<double> x, y, r, z;  ///< state, output, set point, integrated error
  std::vector<double> u_residual;  ///< action_scale .* the learner's action
  std::vector<double> u;           ///< the whole input asked for
};

/// Samples of the toolkit's own evaluation run: every stride-th sample of
/// the first max_episodes episodes of the evaluation set.
std::vector<ControlSample> sample_control_steps(Session &session, int max_episodes, int stride);

}  // namespace aidrl
