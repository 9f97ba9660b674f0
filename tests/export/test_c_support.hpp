// Hand-built controller models for the C export's tests, and the loop that
// runs an export next to ControllerModelRunner.
#pragma once

#include <aidrl/core/controller_model.hpp>

#include <string>
#include <vector>

namespace c_export_test {

/// A double-tank-like model: 2 states, 1 output, 1 input in [0, 10], Ts = 2 s.
aidrl::ControllerModel tank_model();
/// The P law kp = 2, u0 = 5 over the model's input bounds.
aidrl::PriorLaw p_law(double ts = 2.0);
/// A PI law (kp 2, ki 0.05, u0 5) with the given anti-windup scheme.
aidrl::PriorLaw pi_law(aidrl::AntiWindupScheme scheme, double ts = 2.0);
/// The observation x1, x2, r (and z with integral) on [0, 20], z / 100 clipped to 3.
void observe_states_and_setpoint(aidrl::ControllerModel &m, bool integral);
/// A random network obs -> hidden... -> n_out.
aidrl::PolicyModel random_policy(uint32_t n_obs, const std::vector<uint32_t> &hidden, uint32_t n_out,
                                 aidrl::LayerActivation hidden_act, aidrl::LayerActivation out_act,
                                 uint32_t seed);

/// Exports model into a fresh folder under dir, builds it and returns the .so.
std::string export_and_build(const aidrl::ControllerModel &model, const std::string &dir,
                             const std::string &name);

/// max |u_export - u_runner| over steps of a lag driven by the export's u,
/// set points hitting both input bounds, a reset half way. Measurements are
/// rounded to float for both when float_inputs (the export's own arithmetic
/// alone), else the runner sees the unrounded doubles.
double max_difference(const aidrl::ControllerModel &model, const std::string &so, const std::string &name,
                      int steps, bool float_inputs = true);

}  // namespace c_export_test
