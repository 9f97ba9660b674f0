/// @file controller_model.cpp
/// describe_controller(): the plugins' ABI 1.2 descriptions, checked and
/// copied into a ControllerModel together with the task's observation and
/// action maps. A description is a plugin's word about its own compute() or
/// act(); everything the host can check (sizes, indices, finiteness, a
/// chain of layers that fits) is checked here, so a bad description fails
/// with the plugin's name instead of producing a wrong export.
#include <aidrl/core/controller_model.hpp>
#include <aidrl/core/errors.hpp>

#include <cmath>
#include <string>

namespace aidrl {
namespace {

/// Throws Error "<who>: <what>".
[[noreturn]] void bad_description(const std::string &who, const std::string &what) {
  throw Error(who + ": " + what + " (a bug in the plugin's description; export refused)");
}

std::vector<double> copy_finite(const std::string &who, const char *what, const double *p, std::size_t n,
                                bool allow_infinite = false) {
  if (p == nullptr) bad_description(who, std::string(what) + " is NULL");
  std::vector<double> out(p, p + n);
  for (std::size_t i = 0; i < n; ++i)
    if (std::isnan(out[i]) || (!allow_infinite && std::isinf(out[i])))
      bad_description(who, std::string(what) + "[" + std::to_string(i) + "] is not finite");
  return out;
}

PriorLaw law_of(Prior &prior, const PlantInfo &plant) {
  const std::string who = "prior '" + prior.library().name() + "'";
  aidrl_prior_law raw{};
  prior.describe_law(raw);
  if (raw.form != AIDRL_LAW_PI_LOOPS)
    bad_description(who, "law form " + std::to_string(raw.form) + " is not AIDRL_LAW_PI_LOOPS");
  if (raw.n_loops != plant.n_input || plant.n_input != plant.n_output)
    bad_description(who, std::to_string(raw.n_loops) + " loops for a plant with " +
                             std::to_string(plant.n_input) + " inputs and " + std::to_string(plant.n_output) +
                             " outputs");
  const std::size_t n = raw.n_loops;
  PriorLaw law;
  for (double p : copy_finite(who, "pairing", raw.pairing, n)) {
    if (p < 0 || p >= plant.n_output || p != std::floor(p))
      bad_description(who, "pairing names output " + std::to_string(p) + ", not an output index");
    law.pairing.push_back(static_cast<uint32_t>(p));
  }
  law.kp = copy_finite(who, "kp", raw.kp, n);
  law.ki = copy_finite(who, "ki", raw.ki, n);
  law.u0 = copy_finite(who, "u0", raw.u0, n);
  law.u_min = copy_finite(who, "u_min", raw.u_min, n, true);
  law.u_max = copy_finite(who, "u_max", raw.u_max, n, true);
  if (raw.start_input != nullptr) law.start_input = copy_finite(who, "start_input", raw.start_input, n);
  if (raw.anti_windup < AIDRL_ANTI_WINDUP_NONE || raw.anti_windup > AIDRL_ANTI_WINDUP_BACK_CALCULATION)
    bad_description(who, "anti_windup " + std::to_string(raw.anti_windup) + " is not a known scheme");
  law.anti_windup = static_cast<AntiWindupScheme>(raw.anti_windup);
  law.tracking_gain = raw.tracking_gain;
  law.sample_time_s = raw.sample_time_s;
  if (!std::isfinite(law.tracking_gain) || law.tracking_gain < 0)
    bad_description(who, "tracking_gain must be finite and >= 0");
  if (!(law.sample_time_s > 0) || !std::isfinite(law.sample_time_s))
    bad_description(who, "sample_time_s must be finite and > 0");
  law.clamp = raw.clamp != 0;
  return law;
}

DenseLayerModel layer_of(const std::string &who, const aidrl_dense_layer *raw, std::size_t index) {
  const std::string at = "layer " + std::to_string(index);
  if (raw == nullptr) bad_description(who, at + " is NULL");
  if (raw->struct_size < AIDRL_DENSE_LAYER_SIZE_V1_2)
    bad_description(who, at + " has struct_size " + std::to_string(raw->struct_size) + ", below ABI 1.2's " +
                             std::to_string(AIDRL_DENSE_LAYER_SIZE_V1_2));
  if (raw->n_in == 0 || raw->n_out == 0) bad_description(who, at + " has no inputs or no outputs");
  if (raw->activation < AIDRL_ACTIVATION_IDENTITY || raw->activation > AIDRL_ACTIVATION_RELU)
    bad_description(who, at + " has unknown activation " + std::to_string(raw->activation));
  DenseLayerModel l;
  l.n_in = raw->n_in;
  l.n_out = raw->n_out;
  l.activation = static_cast<LayerActivation>(raw->activation);
  l.weights = copy_finite(who, (at + " weights").c_str(), raw->weights, std::size_t(l.n_in) * l.n_out);
  l.bias = copy_finite(who, (at + " bias").c_str(), raw->bias, l.n_out);
  return l;
}

PolicyModel policy_of(Learner &learner) {
  const std::string who = "learner '" + learner.library().name() + "'";
  aidrl_policy_network raw{};
  learner.describe_policy(raw);
  if (raw.n_layers == 0 || raw.layers == nullptr) bad_description(who, "the policy has no layers");
  if (raw.precision != AIDRL_PRECISION_FLOAT32 && raw.precision != AIDRL_PRECISION_FLOAT64)
    bad_description(who, "unknown precision " + std::to_string(raw.precision));
  PolicyModel policy;
  policy.float32 = raw.precision == AIDRL_PRECISION_FLOAT32;
  uint32_t width = learner.n_obs();
  for (uint32_t i = 0; i < raw.n_layers; ++i) {
    policy.layers.push_back(layer_of(who, raw.layers[i], i));
    if (policy.layers.back().n_in != width)
      bad_description(who, "layer " + std::to_string(i) + " takes " +
                               std::to_string(policy.layers.back().n_in) +
                               " inputs, the layer before it gives " + std::to_string(width));
    width = policy.layers.back().n_out;
  }
  if (width != learner.n_action())
    bad_description(who, "the last layer gives " + std::to_string(width) + " outputs for " +
                             std::to_string(learner.n_action()) + " actions");
  return policy;
}

std::vector<SignalModel> signals(const std::vector<std::string> &names, const std::vector<std::string> &units,
                                 const std::vector<double> &lo, const std::vector<double> &hi) {
  std::vector<SignalModel> out;
  for (std::size_t i = 0; i < names.size(); ++i) out.push_back({names[i], units[i], lo[i], hi[i]});
  return out;
}

}  // namespace

ControllerModel describe_controller(Plant &plant, Prior *prior, Learner *learner, const Task &task,
                                    ControllerProvenance provenance) {
  const PlantInfo &info = plant.info();
  ControllerModel m;
  m.states = signals(info.state_names, info.state_units, info.state_min, info.state_max);
  m.outputs = signals(info.output_names, info.output_units, info.output_min, info.output_max);
  m.inputs = signals(info.input_names, info.input_units, info.input_min, info.input_max);
  m.sample_time_s = info.sample_time_s;
  if (prior != nullptr) m.prior = law_of(*prior, info);
  m.action_offset = task.action_offset;
  m.action_scale = task.action_scale;
  m.integral_error = learner != nullptr && task.integral_error;
  if (learner != nullptr) {
    m.observation = task.observation_layout(info);
    m.policy = policy_of(*learner);
  }
  m.provenance = std::move(provenance);
  return m;
}

}  // namespace aidrl
