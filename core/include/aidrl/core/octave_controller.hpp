/// @file octave_controller.hpp
/// The MATLAB export (write_matlab_export) run in octave-cli, one control
/// step per call, so that `aidrl export --verify` and the tests can drive
/// the very file a user deploys.
#pragma once

#include <aidrl/core/deployed_controller.hpp>

#include <cstdint>
#include <memory>
#include <string>

namespace aidrl {

/// Starts `octave-cli --no-gui --quiet --norc` (found on PATH; a clear
/// error saying "apt-get install octave" when absent) with its working
/// folder and path set to dir, and drives <name>.m one step per request over
/// pipes: the host writes one line of x, y, r (%.17g), octave answers one
/// line of u. The driver script is passed with --eval: nothing is written
/// anywhere. Octave's errors (a syntax error in the export, a wrong size)
/// become an Error quoting octave's stderr; a child that exits is detected
/// at once (EOF, EPIPE with SIGPIPE blocked for the write); an answer that
/// takes longer than the timeout kills the child. After any of these the
/// controller is dead: every later call throws. The destructor closes the
/// pipes and reaps the child on every path.
class OctaveController : public DeployedController {
 public:
  /// Starts octave and runs `state = <name>()` once, so a file octave cannot
  /// parse fails here. Throws Error (octave-cli missing, no <dir>/<name>.m,
  /// octave's message for an export it cannot run, no answer in time).
  OctaveController(const std::string &dir, const std::string &name, uint32_t n_state, uint32_t n_output,
                   uint32_t n_input, double timeout_s = 30.0);
  ~OctaveController() override;
  OctaveController(const OctaveController &) = delete;
  OctaveController &operator=(const OctaveController &) = delete;

  void reset() override;
  void step(const double *x, const double *y, const double *r, double *u) override;
  std::string describe() const override;

  /// The process id of the running octave-cli, or 0 once it has ended.
  int pid() const;

 private:
  struct Child;
  std::unique_ptr<Child> child_;
  std::string file_;  ///< <dir>/<name>.m, for messages
  uint32_t n_state_, n_output_, n_input_;
  double timeout_s_;
  std::string line_;  ///< the request being written, kept to avoid an allocation per step
};

}  // namespace aidrl
