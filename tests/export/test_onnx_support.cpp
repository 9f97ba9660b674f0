// The models and the closed loop of test_onnx_support.hpp.
#include "test_onnx_support.hpp"

#include <aidrl/core/errors.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

using namespace aidrl;

namespace onnx_test {

namespace {

DenseLayerModel random_layer(uint32_t n_in, uint32_t n_out, LayerActivation a, std::mt19937 &rng) {
  std::uniform_real_distribution<double> w(-1.0, 1.0), b(-0.3, 0.3);
  DenseLayerModel l;
  l.n_in = n_in;
  l.n_out = n_out;
  l.activation = a;
  for (uint32_t i = 0; i < n_in * n_out; ++i) l.weights.push_back(w(rng));
  for (uint32_t i = 0; i < n_out; ++i) l.bias.push_back(b(rng));
  return l;
}

PolicyModel random_policy(uint32_t n_obs, uint32_t n_act, const std::vector<LayerActivation> &a,
                          unsigned seed) {
  std::mt19937 rng(seed);
  PolicyModel p;
  p.layers = {random_layer(n_obs, 8, a.at(0), rng), random_layer(8, 8, a.at(1), rng),
              random_layer(8, n_act, a.at(2), rng)};
  return p;
}

ObservationEntry mapped(ObservationEntry::Kind kind, uint32_t of, double lo, double hi) {
  ObservationEntry e;
  e.kind = kind;
  e.of = of;
  e.lo = lo;
  e.hi = hi;
  return e;
}

ObservationEntry integral(uint32_t of, double scale, double clip) {
  ObservationEntry e;
  e.kind = ObservationEntry::Kind::IntegralError;
  e.of = of;
  e.scale = scale;
  e.clip = clip;
  return e;
}

PriorLaw law(uint32_t n, double ki, AntiWindupScheme scheme) {
  PriorLaw l;
  for (uint32_t k = 0; k < n; ++k) l.pairing.push_back(n - 1 - k);
  l.kp.assign(n, 2.0);
  l.ki.assign(n, ki);
  l.u0.assign(n, 5.0);
  l.u_min.assign(n, 0.0);
  l.u_max.assign(n, 10.0);
  l.anti_windup = scheme;
  l.tracking_gain = 0.5;
  l.sample_time_s = 2.0;
  l.clamp = true;
  return l;
}

ControllerProvenance provenance() {
  ControllerProvenance p;
  p.aidrl_version = "0.0.test";
  p.manifest_path = "manifests/onnx_test.toml";
  p.manifest_hash = "0123abcd4567ef89";
  p.plant_plugin = "lag_plant";
  p.learner_plugin = "ppo";
  p.checkpoint = "run/final.ckpt";
  p.trained_steps = 50000;
  return p;
}

/// The model's float32 policy on obs, as ControllerModelRunner runs it.
std::vector<double> policy_of(const PolicyModel &p, std::vector<double> a) {
  for (const DenseLayerModel &l : p.layers) {
    std::vector<double> b(l.n_out);
    for (uint32_t o = 0; o < l.n_out; ++o) {
      float sum = static_cast<float>(l.bias[o]);
      for (uint32_t i = 0; i < l.n_in; ++i)
        sum += static_cast<float>(l.weights[o * l.n_in + i]) * static_cast<float>(a[i]);
      if (l.activation == LayerActivation::Tanh) sum = std::tanh(sum);
      if (l.activation == LayerActivation::Relu) sum = std::max(sum, 0.0f);
      b[o] = sum;
    }
    a = b;
  }
  return a;
}

std::vector<double> observation_of(const ControllerModel &m, const std::vector<double> &x,
                                   const std::vector<double> &r, const std::vector<double> &z) {
  std::vector<double> obs;
  for (const ObservationEntry &o : m.observation) {
    if (o.kind == ObservationEntry::Kind::IntegralError) {
      const double v = z[o.of] / o.scale;
      obs.push_back(o.clip > 0 ? std::clamp(v, -o.clip, o.clip) : v);
    } else {
      const double s = o.kind == ObservationEntry::Kind::State ? x[o.of] : r[o.of];
      obs.push_back(2.0 * (s - o.lo) / (o.hi - o.lo) - 1.0);
    }
  }
  return obs;
}

}  // namespace

ControllerModel tank_model(PriorKind prior, bool integral_error,
                           const std::vector<LayerActivation> &activations, unsigned seed,
                           AntiWindupScheme scheme) {
  ControllerModel m;
  m.states = {{"h1", "cm", 0.0, 20.0}, {"h2", "cm", 0.0, 20.0}};
  m.outputs = {{"h2", "cm", 0.0, 20.0}};
  m.inputs = {{"pump", "V", 0.0, 10.0}};
  m.sample_time_s = 2.0;
  if (prior == PriorKind::P) m.prior = law(1, 0.0, AntiWindupScheme::None);
  if (prior == PriorKind::PI) m.prior = law(1, 0.1, scheme);
  m.action_offset = {5.0};
  using K = ObservationEntry::Kind;
  m.observation = {mapped(K::State, 0, 0.0, 20.0), mapped(K::State, 1, 0.0, 20.0),
                   mapped(K::Setpoint, 0, 0.0, 20.0)};
  if (integral_error) m.observation.push_back(integral(0, 100.0, 3.0));
  m.integral_error = integral_error;
  m.policy = random_policy(m.n_obs(), 1, activations, seed);
  m.action_scale = {2.5};
  m.provenance = provenance();
  if (prior != PriorKind::None)
    m.provenance.prior_plugin = prior == PriorKind::P ? "p_controller" : "pi_controller";
  return m;
}

ControllerModel crossed_model(unsigned seed) {
  ControllerModel m;
  m.states = {{"level_a", "cm", 0.0, 20.0}, {"level_b", "cm", 0.0, 20.0}};
  m.outputs = m.states;
  m.inputs = {{"pump_a", "V", 0.0, 10.0}, {"pump_b", "V", 0.0, 5.0}};
  m.sample_time_s = 2.0;
  m.prior = law(2, 0.0, AntiWindupScheme::None);
  m.prior->u_max = {10.0, 5.0};
  using K = ObservationEntry::Kind;
  m.observation = {integral(1, 50.0, 3.0),          mapped(K::Setpoint, 1, 0.0, 20.0),
                   mapped(K::State, 0, -5.0, 25.0), mapped(K::Setpoint, 0, 0.0, 20.0),
                   mapped(K::State, 1, 0.0, 20.0),  integral(0, 100.0, 0.0)};
  m.integral_error = true;
  m.policy = random_policy(m.n_obs(), 2,
                           {LayerActivation::Tanh, LayerActivation::Relu, LayerActivation::Identity}, seed);
  m.action_scale = {2.5, 1.0};
  m.provenance = provenance();
  m.provenance.prior_plugin = "p_controller";
  return m;
}

std::vector<OnnxSample> closed_loop(const ControllerModel &m, int steps, unsigned seed) {
  const uint32_t nx = m.n_state(), ny = m.n_output(), nu = m.n_input();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  ControllerModelRunner runner(m);
  std::vector<double> x(nx, 5.0), r(ny), y(ny), z(ny, 0.0), u(nu), uc(nu);
  const bool with_y = m.prior && !m.prior->has_memory();
  std::vector<OnnxSample> out;
  for (int t = 0; t < steps; ++t) {
    if (t % 40 == 0)
      for (uint32_t j = 0; j < ny; ++j) {
        const double c = uniform(rng);  // a third at each end of the range, so both bounds are hit
        r[j] = c < 1.0 / 3 ? m.outputs[j].min : c < 2.0 / 3 ? m.outputs[j].max : 20.0 * uniform(rng);
      }
    for (uint32_t j = 0; j < ny; ++j) y[j] = x[nx - ny + j];
    if (m.integral_error && t > 0)
      for (uint32_t j = 0; j < ny; ++j) {
        const double e = r[j] - y[j];
        const bool held =
            nu == ny && ((uc[j] >= m.inputs[j].max && e > 0) || (uc[j] <= m.inputs[j].min && e < 0));
        if (!held) z[j] += e * m.sample_time_s;
      }
    runner.step(x.data(), y.data(), r.data(), u.data());
    OnnxSample s;
    s.x = x;
    s.r = r;
    if (with_y) s.y = y;
    if (m.integral_error) s.z = z;
    const std::vector<double> a = policy_of(*m.policy, observation_of(m, x, r, z));
    for (uint32_t k = 0; k < nu; ++k) s.u_residual.push_back(m.action_scale[k] * a[k]);
    s.u = u;
    out.push_back(s);
    for (uint32_t k = 0; k < nu; ++k) uc[k] = std::clamp(u[k], m.inputs[k].min, m.inputs[k].max);
    std::vector<double> next = x;  // first-order lags: state i < nu from input nu-1-i, the rest in a chain
    for (uint32_t i = 0; i < nx; ++i) next[i] += 0.1 * ((i < nu ? 2.0 * uc[nu - 1 - i] : x[i - nu]) - x[i]);
    x = next;
  }
  return out;
}

std::optional<OnnxCheckResult> check_or_skip(const std::string &dir, const std::string &name,
                                             const std::vector<OnnxSample> &samples) {
  try {
    return check_onnx_export(dir, name, samples);
  } catch (const Error &e) {
    const std::string what = e.what();
    if (what.find("apt-get install") == std::string::npos) throw;
    std::cout << "SKIP: " << what << "\n";
    return std::nullopt;
  }
}

}  // namespace onnx_test
