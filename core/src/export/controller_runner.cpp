/// @file controller_runner.cpp
/// ControllerModelRunner: the control step of controller_model.hpp read
/// literally, in double precision except for the policy, which runs in the
/// learner's own precision so that a float32 learner's export can be
/// checked against it to float rounding.
#include <aidrl/core/controller_model.hpp>

#include <algorithm>
#include <cmath>

namespace aidrl {

bool PriorLaw::has_memory() const {
  if (start_input) return true;
  return std::any_of(ki.begin(), ki.end(), [](double k) { return k != 0.0; });
}

namespace {

/// One loop of the PI law (plugin.h, AIDRL_LAW_PI_LOOPS); q is its integral term.
double pi_loop(const PriorLaw &law, std::size_t k, double e, double &q) {
  const double p = law.kp[k] * e;
  if (law.ki[k] == 0.0) return p + q + law.u0[k];
  const double dq = law.ki[k] * law.sample_time_s * e;
  const double w = p + q + dq + law.u0[k];
  switch (law.anti_windup) {
    case AntiWindupScheme::None: q += dq; return w;
    case AntiWindupScheme::Conditional:
      if ((w > law.u_max[k] && dq > 0.0) || (w < law.u_min[k] && dq < 0.0)) return p + q + law.u0[k];
      q += dq;
      return w;
    case AntiWindupScheme::BackCalculation: {
      if (w >= law.u_min[k] && w <= law.u_max[k]) {
        q += dq;
        return w;
      }
      const double a = law.tracking_gain * law.sample_time_s;
      const double bound = w > law.u_max[k] ? law.u_max[k] : law.u_min[k];
      const double v = (w + a * bound) / (1.0 + a);
      q = v - p - law.u0[k];
      return v;
    }
  }
  return w;
}

template <class S>
S activate(LayerActivation a, S v) {
  switch (a) {
    case LayerActivation::Identity: return v;
    case LayerActivation::Tanh: return std::tanh(v);
    case LayerActivation::Relu: return v > S(0) ? v : S(0);
  }
  return v;
}

/// The policy's layers in precision S over in (n_obs), leaving the action
/// in out; a and b are scratch of the widest layer.
template <class S>
void run_policy(const PolicyModel &policy, const double *in, std::vector<double> &a, std::vector<double> &b) {
  std::copy(in, in + policy.layers.front().n_in, a.begin());
  for (const DenseLayerModel &l : policy.layers) {
    for (uint32_t o = 0; o < l.n_out; ++o) {
      S sum = static_cast<S>(l.bias[o]);
      const double *w = l.weights.data() + static_cast<std::size_t>(o) * l.n_in;
      for (uint32_t i = 0; i < l.n_in; ++i) sum += static_cast<S>(w[i]) * static_cast<S>(a[i]);
      b[o] = static_cast<double>(activate(l.activation, sum));
    }
    a.swap(b);
  }
}

std::size_t widest(const ControllerModel &m) {
  std::size_t n = m.n_obs();
  if (m.policy)
    for (const DenseLayerModel &l : m.policy->layers) n = std::max<std::size_t>(n, l.n_out);
  return n;
}

}  // namespace

ControllerModelRunner::ControllerModelRunner(const ControllerModel &model)
    : model_(model),
      z_(model.n_output()),
      q_(model.n_input()),
      u_clamped_(model.n_input()),
      obs_(model.n_obs()),
      act_a_(widest(model)),
      act_b_(widest(model)) {
  reset();
}

void ControllerModelRunner::reset() {
  std::fill(z_.begin(), z_.end(), 0.0);
  std::fill(q_.begin(), q_.end(), 0.0);
  started_ = false;
}

void ControllerModelRunner::step(const double *x, const double *y, const double *r, double *u) {
  const ControllerModel &m = model_;
  const uint32_t ny = m.n_output(), nu = m.n_input();
  if (m.integral_error && started_)
    for (uint32_t j = 0; j < ny; ++j) {
      const double e = r[j] - y[j];
      const bool held = nu == ny && ((u_clamped_[j] >= m.inputs[j].max && e > 0) ||
                                     (u_clamped_[j] <= m.inputs[j].min && e < 0));
      if (!held) z_[j] += e * m.sample_time_s;
    }
  for (uint32_t i = 0; i < m.n_obs(); ++i) {
    const ObservationEntry &o = m.observation[i];
    if (o.kind == ObservationEntry::Kind::IntegralError) {
      const double v = z_[o.of] / o.scale;
      obs_[i] = o.clip > 0.0 ? std::clamp(v, -o.clip, o.clip) : v;
    } else {
      const double s = o.kind == ObservationEntry::Kind::State ? x[o.of] : r[o.of];
      obs_[i] = 2.0 * (s - o.lo) / (o.hi - o.lo) - 1.0;
    }
  }
  if (m.prior) {
    const PriorLaw &law = *m.prior;
    for (uint32_t k = 0; k < nu; ++k) {
      const double e = r[law.pairing[k]] - y[law.pairing[k]];
      double v;
      if (!started_ && law.start_input) {
        v = (*law.start_input)[k];
        q_[k] = v - law.kp[k] * e - law.u0[k];
      } else {
        v = pi_loop(law, k, e, q_[k]);
      }
      u[k] = law.clamp ? std::clamp(v, law.u_min[k], law.u_max[k]) : v;
    }
  } else {
    std::copy(m.action_offset.begin(), m.action_offset.end(), u);
  }
  if (m.policy) {
    if (m.policy->float32)
      run_policy<float>(*m.policy, obs_.data(), act_a_, act_b_);
    else
      run_policy<double>(*m.policy, obs_.data(), act_a_, act_b_);
    for (uint32_t k = 0; k < nu; ++k) u[k] += m.action_scale[k] * act_a_[k];
  }
  for (uint32_t k = 0; k < nu; ++k) u_clamped_[k] = std::clamp(u[k], m.inputs[k].min, m.inputs[k].max);
  started_ = true;
}

}  // namespace aidrl
