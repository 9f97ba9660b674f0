#include "test_matlab_support.hpp"

#include <aidrl/core/controller_model.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace matlab_test {

namespace {

aidrl::DenseLayerModel random_layer(std::mt19937 &rng, uint32_t n_in, uint32_t n_out,
                                    aidrl::LayerActivation act, bool float32) {
  std::uniform_real_distribution<double> d(-0.9, 0.9);
  aidrl::DenseLayerModel l;
  l.n_in = n_in, l.n_out = n_out, l.activation = act;
  // A float32 learner holds floats: the model carries them as doubles.
  auto draw = [&] { return float32 ? static_cast<double>(static_cast<float>(d(rng))) : d(rng); };
  for (uint32_t i = 0; i < n_in * n_out; ++i) l.weights.push_back(draw());
  for (uint32_t i = 0; i < n_out; ++i) l.bias.push_back(0.3 * draw());
  return l;
}

aidrl::PriorLaw make_law(const ModelSpec &spec) {
  aidrl::PriorLaw law;
  const bool p_law = spec.prior == PriorKind::P;
  law.pairing = {0};
  law.kp = {p_law ? 2.0 : (spec.two_loops ? 2.5 : 1.5)};
  law.ki = {p_law ? 0.0 : 0.05};
  law.u0 = {5.0};
  law.u_min = {0.0};
  law.u_max = {10.0};
  if (spec.start_input) law.start_input = std::vector<double>{4.0};
  if (spec.two_loops) {
    // Crossed: input 1 is driven by output 2 and input 2 by output 1.
    law.pairing = {1, 0};
    law.kp.push_back(p_law ? 2.0 : 2.5);
    law.ki.push_back(p_law ? 0.0 : 0.04);
    law.u0.push_back(4.0);
    law.u_min.push_back(0.0);
    law.u_max.push_back(10.0);
    if (spec.start_input) law.start_input->push_back(6.0);
  }
  law.anti_windup = spec.scheme;
  law.tracking_gain = 0.1;
  law.sample_time_s = 2.0;
  law.clamp = true;
  return law;
}

aidrl::ObservationEntry entry(aidrl::ObservationEntry::Kind kind, uint32_t of) {
  aidrl::ObservationEntry e;
  e.kind = kind, e.of = of, e.lo = 0.0, e.hi = 20.0;
  if (kind == aidrl::ObservationEntry::Kind::IntegralError) e.lo = e.hi = 0.0, e.scale = 100.0, e.clip = 3.0;
  return e;
}

aidrl::PolicyModel make_policy(const ModelSpec &spec, uint32_t n_obs, uint32_t n_act) {
  std::mt19937 rng(spec.net == NetKind::Tanh ? 11 : 23);
  const bool relu = spec.net == NetKind::ReluTanhOut;
  const auto hidden = relu ? aidrl::LayerActivation::Relu : aidrl::LayerActivation::Tanh;
  aidrl::PolicyModel p;
  p.float32 = spec.float32;
  p.layers.push_back(random_layer(rng, n_obs, 8, hidden, spec.float32));
  p.layers.push_back(random_layer(rng, 8, 8, hidden, spec.float32));
  p.layers.push_back(random_layer(
      rng, 8, n_act, relu ? aidrl::LayerActivation::Tanh : aidrl::LayerActivation::Identity, spec.float32));
  return p;
}

}  // namespace

aidrl::ControllerModel make_model(const ModelSpec &spec) {
  using Kind = aidrl::ObservationEntry::Kind;
  aidrl::ControllerModel m;
  m.states = {{"level1", "cm", 0.0, 20.0}, {"level2", "cm", 0.0, 20.0}};
  m.outputs = {{"level2", "cm", 0.0, 20.0}};
  m.inputs = {{"pump", "V", 0.0, 10.0}};
  m.action_offset = {5.0};
  // Without a prior the learner alone must drive u to its bounds.
  m.action_scale = {spec.prior == PriorKind::None ? 8.0 : 2.0};
  if (spec.two_loops) {
    m.outputs = {{"level1", "cm", 0.0, 20.0}, {"level2", "cm", 0.0, 20.0}};
    m.inputs = {{"pump_a", "V", 0.0, 10.0}, {"pump_b", "V", 0.0, 10.0}};
    m.action_offset.push_back(4.0);
    // A small residual, so that the PI loops still meet both bounds.
    m.action_scale = {spec.prior == PriorKind::None ? 8.0 : 0.5, spec.prior == PriorKind::None ? 6.0 : 0.5};
  }
  m.sample_time_s = 2.0;
  if (spec.prior != PriorKind::None) m.prior = make_law(spec);
  m.observation = {entry(Kind::State, 0), entry(Kind::State, 1)};
  for (uint32_t j = 0; j < m.n_output(); ++j) m.observation.push_back(entry(Kind::Setpoint, j));
  m.integral_error = spec.integral_error;
  if (spec.integral_error)
    for (uint32_t j = 0; j < m.n_output(); ++j) m.observation.push_back(entry(Kind::IntegralError, j));
  if (spec.net != NetKind::None) m.policy = make_policy(spec, m.n_obs(), m.n_input());
  m.provenance = {"0.0.test", "manifests/hand built.toml", "0123abcd", "test_plant", "", "", "", 1234};
  if (m.prior) m.provenance.prior_plugin = "test_prior";
  if (m.policy) m.provenance.learner_plugin = "test_learner", m.provenance.checkpoint = "final.ckpt";
  return m;
}

TempDir::TempDir(const std::string &tag) {
  std::string templ = (std::filesystem::temp_directory_path() / ("aidrl_" + tag + "_XXXXXX")).string();
  if (!mkdtemp(templ.data())) throw std::runtime_error("mkdtemp failed for " + templ);
  path = templ;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path, ec);
}

namespace {

/// A linear plant of two levels: with one input the lower level follows the
/// upper one (y = x2); with two, input 1 fills level 2 and input 2 level 1
/// (y = x), so the crossed pairing of the two-loop law is the right one.
void plant_step(double *x, const double *u, uint32_t nu, double *y) {
  if (nu == 1) {
    x[0] += 2.0 * (-0.04 * x[0] + 0.25 * u[0]);
    x[1] += 2.0 * (0.04 * x[0] - 0.04 * x[1]);
    y[0] = x[1];
  } else {
    x[0] += 2.0 * (-0.04 * x[0] + 0.2 * u[1]);
    x[1] += 2.0 * (-0.04 * x[1] + 0.2 * u[0]);
    y[0] = x[0], y[1] = x[1];
  }
}

}  // namespace

LoopResult run_closed_loop(const aidrl::ControllerModel &model, aidrl::DeployedController &exported,
                           int steps) {
  static const double setpoints[] = {3.0, 15.0, 1.0, 19.0, 8.0, 12.0, 0.5, 17.0, 5.0, 10.0};
  const uint32_t ny = model.n_output(), nu = model.n_input();
  aidrl::ControllerModelRunner runner(model);
  double x[2] = {2.0, 4.0}, y[2] = {0.0, 0.0}, r[2], u_ref[2], u_exp[2], u[2];
  y[0] = ny == 1 ? x[1] : x[0], y[1] = x[1];
  LoopResult res;
  std::chrono::duration<double> exported_time{0};
  for (int t = 0; t < steps; ++t) {
    if (t == steps / 2) {
      runner.reset();
      exported.reset();
    }
    for (uint32_t j = 0; j < ny; ++j) r[j] = setpoints[(t / 60 + 3 * j) % 10];
    runner.step(x, y, r, u_ref);
    const auto t0 = std::chrono::steady_clock::now();
    exported.step(x, y, r, u_exp);
    exported_time += std::chrono::steady_clock::now() - t0;
    for (uint32_t k = 0; k < nu; ++k) {
      res.max_du = std::max(res.max_du, std::fabs(u_exp[k] - u_ref[k]));
      if (std::isnan(u_exp[k]) != std::isnan(u_ref[k])) res.max_du = INFINITY;
      u[k] = std::clamp(u_exp[k], 0.0, 10.0);
      res.at_max += u[k] >= 10.0;
      res.at_min += u[k] <= 0.0;
    }
    plant_step(x, u, nu, y);
    ++res.steps;
  }
  res.steps_per_s = steps / exported_time.count();
  return res;
}

bool octave_on_path() {
  const char *path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && access((dir + "/octave-cli").c_str(), X_OK) == 0) return true;
  return false;
}

bool no_children_left() {
  errno = 0;
  return waitpid(-1, nullptr, WNOHANG) == -1 && errno == ECHILD;
}

std::string read_text(const std::string &path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void write_text(const std::string &path, const std::string &text) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << text;
}

}  // namespace matlab_test
