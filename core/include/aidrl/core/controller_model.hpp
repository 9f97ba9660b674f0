/// @file controller_model.hpp
/// The deployable controller of a manifest and its trained learner, as
/// plain data: the prior's law, the observation the learner sees, its
/// deterministic policy network and the map from its action to the input.
/// It is what `aidrl export` writes out (C, MATLAB, ONNX), described by
/// the plugins through the ABI 1.2 describe_law / describe_policy calls and
/// by the task, so no generator knows a plugin or a plant by name.
///
/// One control step, as ClosedLoop::control_at runs it (and so every
/// export): given the measured state x, output y and set point r,
///  1. from the second step after reset on, with integral_error, for each
///     output j: z_j += (r_j - y_j) * Ts, skipped (conditional anti-windup,
///     only when n_input == n_output) while the previous step's input,
///     clamped to [input_min, input_max], sat at input_max[j] with
///     r_j - y_j > 0 or at input_min[j] with r_j - y_j < 0;
///  2. obs = the observation entries of `observation` (x and r mapped from
///     [lo, hi] onto [-1, 1], z as clip(z / scale, +-clip));
///  3. u_prior = the prior's law (PriorLaw), or action_offset without one;
///  4. with a policy: u = u_prior + action_scale .* policy(obs), else u_prior;
///  5. the input asked for is u (the plant saturates); the clamped u is
///     kept for step 1 of the next call.
/// The safety supervisor is not part of the controller: a deployed target
/// keeps its own interlocks (docs/deploying.md).
#pragma once

#include <aidrl/core/task.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aidrl {

class Plant;
class Prior;
class Learner;

/// How a PI loop keeps its integrator from winding up (plugin.h's
/// AIDRL_ANTI_WINDUP_*).
enum class AntiWindupScheme { None = 0, Conditional = 1, BackCalculation = 2 };

/// A prior's law in plugin.h's AIDRL_LAW_PI_LOOPS form: one PI loop per
/// input (a P prior has ki = 0). Every vector has one entry per loop.
struct PriorLaw {
  std::vector<uint32_t> pairing;  ///< output whose error drives input k
  std::vector<double> kp, ki, u0;
  std::vector<double> u_min, u_max;                ///< bounds of anti-windup and clamp
  std::optional<std::vector<double>> start_input;  ///< bumpless first output
  AntiWindupScheme anti_windup = AntiWindupScheme::None;
  double tracking_gain = 0.0;  ///< 1/s, back-calculation only
  double sample_time_s = 0.0;  ///< Ts of the integrator
  bool clamp = false;          ///< output clamped to [u_min, u_max]
  /// Whether any loop integrates (a P law does not): then the law has memory.
  bool has_memory() const;
};

/// Activation of a dense layer (plugin.h's AIDRL_ACTIVATION_*).
enum class LayerActivation { Identity = 0, Tanh = 1, Relu = 2 };

/// One dense layer: out = activation(W * in + b).
struct DenseLayerModel {
  uint32_t n_in = 0, n_out = 0;
  LayerActivation activation = LayerActivation::Identity;
  std::vector<double> weights;  ///< n_out x n_in, row-major
  std::vector<double> bias;     ///< n_out
};

/// A learner's deterministic policy.
struct PolicyModel {
  std::vector<DenseLayerModel> layers;  ///< input first
  bool float32 = true;                  ///< the learner computes in single precision
};

/// Names, units and ranges of one signal of the plant.
struct SignalModel {
  std::string name, unit;
  double min = 0.0, max = 0.0;  ///< bounds of an input, nominal range otherwise
};

/// Where the controller came from: written into every export.
struct ControllerProvenance {
  std::string aidrl_version;   ///< e.g. "0.5.0"
  std::string manifest_path;   ///< as given on the command line
  std::string manifest_hash;   ///< hex digest of the manifest text
  std::string plant_plugin;    ///< e.g. "double_tank"
  std::string prior_plugin;    ///< "" without a prior
  std::string learner_plugin;  ///< "" without a learner
  std::string checkpoint;      ///< the checkpoint file the weights came from, or ""
  uint64_t trained_steps = 0;  ///< samples the learner had trained on
};

/// The whole deployable controller.
struct ControllerModel {
  std::vector<SignalModel> states, outputs, inputs;  ///< the plant's signals
  double sample_time_s = 0.0;
  std::optional<PriorLaw> prior;              ///< none: u_prior = action_offset
  std::vector<double> action_offset;          ///< per input, used without a prior
  std::vector<ObservationEntry> observation;  ///< the learner's input, in order
  bool integral_error = false;                ///< the observation integrates r - y
  std::optional<PolicyModel> policy;          ///< none: the prior alone
  std::vector<double> action_scale;           ///< per input
  ControllerProvenance provenance;

  uint32_t n_state() const { return static_cast<uint32_t>(states.size()); }
  uint32_t n_output() const { return static_cast<uint32_t>(outputs.size()); }
  uint32_t n_input() const { return static_cast<uint32_t>(inputs.size()); }
  uint32_t n_obs() const { return static_cast<uint32_t>(observation.size()); }
};

/// The controller of plant, prior and learner (either may be null) under
/// task. Throws Error naming the plugin when a prior or learner cannot
/// describe itself (a plugin built before ABI 1.2, or a configuration
/// outside the vocabulary), or when the description does not fit the
/// plant and task (sizes, a pairing out of range).
ControllerModel describe_controller(Plant &plant, Prior *prior, Learner *learner, const Task &task,
                                    ControllerProvenance provenance);

/// A reference interpreter of a ControllerModel in double precision (the
/// policy in the learner's own precision), the definition every export is
/// tested against. No allocation per step.
class ControllerModelRunner {
 public:
  explicit ControllerModelRunner(const ControllerModel &model);
  /// Clears the controller's memory (integrators, integrated error).
  void reset();
  /// One control step (x: n_state, y and r: n_output, u: n_input).
  void step(const double *x, const double *y, const double *r, double *u);

 private:
  const ControllerModel &model_;
  std::vector<double> z_, q_, u_clamped_, obs_, act_a_, act_b_;
  bool started_ = false;
};

}  // namespace aidrl
