#include "test_c_support.hpp"

#include <aidrl/core/c_export_build.hpp>
#include <aidrl/core/controller_export.hpp>
#include <aidrl/core/io.hpp>

#include <compiled_controller.hpp>

#include <algorithm>
#include <cmath>
#include <random>

namespace c_export_test {

using namespace aidrl;

ControllerModel tank_model() {
  ControllerModel m;
  m.states = {{"x1", "cm", 0.0, 20.0}, {"x2", "cm", 0.0, 20.0}};
  m.outputs = {{"x2", "cm", 0.0, 20.0}};
  m.inputs = {{"u", "V", 0.0, 10.0}};
  m.sample_time_s = 2.0;
  m.action_offset = {5.0};
  m.action_scale = {2.0};
  m.provenance = {"0.4.0", "lag.toml", "abc123", "lag_plant", "", "", "", 0};
  return m;
}

PriorLaw p_law(double ts) {
  PriorLaw law;
  law.pairing = {0};
  law.kp = {2.0};
  law.ki = {0.0};
  law.u0 = {5.0};
  law.u_min = {0.0};
  law.u_max = {10.0};
  law.sample_time_s = ts;
  return law;
}

PriorLaw pi_law(AntiWindupScheme scheme, double ts) {
  PriorLaw law = p_law(ts);
  law.ki = {0.05};
  law.anti_windup = scheme;
  law.tracking_gain = 0.5;
  return law;
}

void observe_states_and_setpoint(ControllerModel &m, bool integral) {
  using K = ObservationEntry::Kind;
  m.observation = {{K::State, 0, 0.0, 20.0, 0.0, 0.0},
                   {K::State, 1, 0.0, 20.0, 0.0, 0.0},
                   {K::Setpoint, 0, 0.0, 20.0, 0.0, 0.0}};
  if (integral) m.observation.push_back({K::IntegralError, 0, 0.0, 0.0, 100.0, 3.0});
  m.integral_error = integral;
}

PolicyModel random_policy(uint32_t n_obs, const std::vector<uint32_t> &hidden, uint32_t n_out,
                          LayerActivation hidden_act, LayerActivation out_act, uint32_t seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  PolicyModel p;
  std::vector<uint32_t> sizes = {n_obs};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(n_out);
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    DenseLayerModel layer;
    layer.n_in = sizes[l];
    layer.n_out = sizes[l + 1];
    layer.activation = l + 2 == sizes.size() ? out_act : hidden_act;
    for (uint32_t i = 0; i < layer.n_in * layer.n_out; ++i)
      layer.weights.push_back(normal(gen) / std::sqrt(static_cast<double>(layer.n_in)));
    for (uint32_t i = 0; i < layer.n_out; ++i) layer.bias.push_back(0.1 * normal(gen));
    p.layers.push_back(layer);
  }
  return p;
}

std::string export_and_build(const ControllerModel &model, const std::string &dir, const std::string &name) {
  static int count = 0;
  const std::string out = dir + "/export" + std::to_string(++count);
  make_dirs(out);
  write_c_export(model, out, name);
  return build_c_export(out, name, out).shared_object;
}

namespace {

// The set point of step t: long holds at the ends and inside the range.
double setpoint_at(int t) {
  const double levels[] = {12.0, 20.0, 0.0, 3.0, 18.0, 9.5, 0.5};
  return levels[(t / 150) % 7];
}

}  // namespace

double max_difference(const ControllerModel &model, const std::string &so, const std::string &name, int steps,
                      bool float_inputs) {
  compiled_controller::CompiledController exported(so, name,
                                                   {model.n_state(), model.n_output(), model.n_input()});
  ControllerModelRunner runner(model);
  // volatile: GCC 12 at -O3 was seen to drop the float round trip here.
  auto sensed = [&](double v) {
    volatile float f = static_cast<float>(v);
    return float_inputs ? static_cast<double>(f) : v;
  };
  double x[2] = {4.0, 6.0}, worst = 0.0;
  for (int t = 0; t < steps; ++t) {
    if (t == steps / 2) {
      exported.reset();
      runner.reset();
    }
    const double xs[2] = {sensed(x[0]), sensed(x[1])}, y[1] = {xs[1]}, r[1] = {sensed(setpoint_at(t))};
    double ue[1], ur[1];
    exported.step(xs, y, r, ue);
    runner.step(xs, y, r, ur);
    worst = std::max(worst, std::fabs(ue[0] - ur[0]));
    const double u = std::clamp(ue[0], model.inputs[0].min, model.inputs[0].max);
    x[0] += 0.2 * (2.0 * u - x[0]);
    x[1] += 0.2 * (x[0] - x[1]);
  }
  return worst;
}

}  // namespace c_export_test
