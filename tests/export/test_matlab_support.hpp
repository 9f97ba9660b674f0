/// @file test_matlab_support.hpp
/// Hand-built controller models and a closed-loop-like driver for the tests
/// of the MATLAB export run in octave-cli (test_matlab_*.cpp).
#pragma once

#include <aidrl/core/controller_model.hpp>
#include <aidrl/core/deployed_controller.hpp>

#include <string>

namespace matlab_test {

enum class PriorKind { None, P, PI };
enum class NetKind { None, Tanh, ReluTanhOut };

/// What a hand-built model holds: 2 states (cm), 1 output, 1 input [0, 10] V, Ts = 2 s
/// (or two of each).
struct ModelSpec {
  PriorKind prior = PriorKind::P;
  aidrl::AntiWindupScheme scheme = aidrl::AntiWindupScheme::None;
  bool start_input = false;
  bool integral_error = false;
  NetKind net = NetKind::Tanh;
  bool float32 = true;
  bool two_loops = false;  ///< 2 outputs (y = x) and 2 inputs, the PI loops paired crossed
};

aidrl::ControllerModel make_model(const ModelSpec &spec);

/// A fresh folder under the system's temporary folder, removed with the object.
struct TempDir {
  explicit TempDir(const std::string &tag);
  ~TempDir();
  TempDir(const TempDir &) = delete;
  TempDir &operator=(const TempDir &) = delete;
  std::string path;
};

/// What run_closed_loop measured.
struct LoopResult {
  double max_du = 0.0;  ///< max |u_export - u_runner|
  int steps = 0;
  int at_max = 0, at_min = 0;  ///< steps whose input sat at a bound
  double steps_per_s = 0.0;    ///< of the exported controller alone
};

/// Drives the exported controller and the reference runner side by side for
/// `steps` steps: a two-tank-like linear plant fed the export's own
/// (saturated) u, set points that change every 60 steps between values that
/// drive u to both bounds, and a reset of both halfway.
LoopResult run_closed_loop(const aidrl::ControllerModel &model, aidrl::DeployedController &exported,
                           int steps);

/// Whether octave-cli is on PATH.
bool octave_on_path();

/// No child process is left, reaped or not (waitpid says ECHILD).
bool no_children_left();

std::string read_text(const std::string &path);
void write_text(const std::string &path, const std::string &text);

}  // namespace matlab_test
