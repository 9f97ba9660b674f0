/// @file deployed_controller.hpp
/// An exported controller run outside the toolkit's own code (a compiled C
/// export, the MATLAB export in octave-cli), seen through one interface so
/// that `aidrl export --verify` runs each the same way: side by side with
/// the toolkit's control step, in closed loop with the plant.
#pragma once

#include <string>

namespace aidrl {

/// One running exported controller.
class DeployedController {
 public:
  virtual ~DeployedController() = default;
  /// Clears the controller's memory (a new episode).
  virtual void reset() = 0;
  /// One control step: measured state x, output y, set point r -> input u.
  virtual void step(const double *x, const double *y, const double *r, double *u) = 0;
  /// What it is, for messages ("C export build/x.so", "octave-cli x.m").
  virtual std::string describe() const = 0;
};

}  // namespace aidrl
