// Test-side interpreters of the ABI 1.2 descriptions (plugin.h), written
// from the header's text and nothing else, so that a plugin's describe_law()
// or describe_policy() can be checked against its own compute() or act():
//  - LawReference runs an aidrl_prior_law (AIDRL_LAW_PI_LOOPS) step by step;
//  - policy_reference() runs an aidrl_policy_network in its precision.
// Header-only; include as "support/description_reference.hpp".
#ifndef AIDRL_TESTS_SUPPORT_DESCRIPTION_REFERENCE_HPP
#define AIDRL_TESTS_SUPPORT_DESCRIPTION_REFERENCE_HPP

#include <aidrl/plugin.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace aidrl_test {

/** One PI loop per input as plugin.h's AIDRL_LAW_PI_LOOPS text defines it.
 *  Copies the law's arrays, so the description may change afterwards. */
class LawReference {
 public:
  explicit LawReference(const aidrl_prior_law &law)
      : law_(law),
        pairing_(law.pairing, law.pairing + law.n_loops),
        kp_(law.kp, law.kp + law.n_loops),
        ki_(law.ki, law.ki + law.n_loops),
        u0_(law.u0, law.u0 + law.n_loops),
        u_min_(law.u_min, law.u_min + law.n_loops),
        u_max_(law.u_max, law.u_max + law.n_loops),
        q_(law.n_loops, 0.0) {
    if (law.start_input != nullptr) start_.assign(law.start_input, law.start_input + law.n_loops);
  }

  /** After reset: empty integrators, the next step is the first. */
  void reset() {
    std::fill(q_.begin(), q_.end(), 0.0);
    first_ = true;
  }

  /** One sample: y and r per output, u per loop. */
  void step(const double *y, const double *r, double *u) {
    for (std::size_t k = 0; k < q_.size(); ++k) {
      const std::size_t j = static_cast<std::size_t>(pairing_[k]);
      const double e = r[j] - y[j];
      const double v = first_ && !start_.empty() ? bumpless(k, e) : loop(k, e);
      u[k] = law_.clamp != 0 ? std::min(std::max(v, u_min_[k]), u_max_[k]) : v;
    }
    first_ = false;
  }

 private:
  double bumpless(std::size_t k, double e) {
    q_[k] = start_[k] - kp_[k] * e - u0_[k];
    return start_[k];
  }

  /** w = kp*e + q + ki*Ts*e + u0, q += ki*Ts*e, except as anti_windup says;
   *  with ki = 0 the integral term stays as it is. */
  double loop(std::size_t k, double e) {
    const double p = kp_[k] * e;
    if (ki_[k] == 0.0) return p + q_[k] + u0_[k];
    const double dq = ki_[k] * law_.sample_time_s * e;
    const double w = p + q_[k] + dq + u0_[k];
    const bool above = w > u_max_[k], below = w < u_min_[k];
    if (law_.anti_windup == AIDRL_ANTI_WINDUP_CONDITIONAL && ((above && dq > 0.0) || (below && dq < 0.0)))
      return p + q_[k] + u0_[k];
    if (law_.anti_windup == AIDRL_ANTI_WINDUP_BACK_CALCULATION && (above || below)) {
      const double a = law_.tracking_gain * law_.sample_time_s;
      const double v = (w + a * (above ? u_max_[k] : u_min_[k])) / (1.0 + a);
      q_[k] = v - p - u0_[k];
      return v;
    }
    q_[k] += dq;
    return w;
  }

  aidrl_prior_law law_;
  std::vector<double> pairing_, kp_, ki_, u0_, u_min_, u_max_, start_, q_;
  bool first_ = true;
};

/** The activation of plugin.h's AIDRL_ACTIVATION_* code. */
template <class S>
S activate(int32_t activation, S v) {
  if (activation == AIDRL_ACTIVATION_TANH) return std::tanh(v);
  if (activation == AIDRL_ACTIVATION_RELU) return v > S(0) ? v : S(0);
  return v;
}

/** The network's output for obs, every sum and activation in S. */
template <class S>
std::vector<double> run_layers(const aidrl_policy_network &policy, const double *obs) {
  const aidrl_dense_layer &first = *policy.layers[0];
  std::vector<S> in(obs, obs + first.n_in), out;
  for (uint32_t l = 0; l < policy.n_layers; ++l) {
    const aidrl_dense_layer &layer = *policy.layers[l];
    out.assign(layer.n_out, S(0));
    for (uint32_t o = 0; o < layer.n_out; ++o) {
      S sum = static_cast<S>(layer.bias[o]);
      for (uint32_t i = 0; i < layer.n_in; ++i)
        sum += static_cast<S>(layer.weights[std::size_t(o) * layer.n_in + i]) * in[i];
      out[o] = activate(layer.activation, sum);
    }
    in.swap(out);
  }
  return std::vector<double>(in.begin(), in.end());
}

/** The policy's action for obs (n_obs values) in the precision it names. */
inline std::vector<double> policy_reference(const aidrl_policy_network &policy, const double *obs) {
  return policy.precision == AIDRL_PRECISION_FLOAT32 ? run_layers<float>(policy, obs)
                                                     : run_layers<double>(policy, obs);
}

/** A host-owned struct T with a chosen struct_size at the start of a
 *  buffer 16 bytes longer than sizeof(T) (a later host's larger struct),
 *  every other byte set to kSentinel, to see what a plugin writes. */
template <class T>
class SentinelStruct {
 public:
  static constexpr unsigned char kSentinel = 0xA5;
  static constexpr std::size_t kBytes = sizeof(T) + 16;

  explicit SentinelStruct(uint32_t struct_size) {
    std::fill(bytes_, bytes_ + kBytes, kSentinel);
    get()->struct_size = struct_size;
  }
  T *get() { return reinterpret_cast<T *>(bytes_); }
  /** Whether every byte in [from, to) still holds the sentinel. */
  bool untouched(std::size_t from, std::size_t to = kBytes) const {
    return std::all_of(bytes_ + from, bytes_ + to, [](unsigned char b) { return b == kSentinel; });
  }

 private:
  alignas(8) unsigned char bytes_[kBytes];
};

}  // namespace aidrl_test

#endif  // AIDRL_TESTS_SUPPORT_DESCRIPTION_REFERENCE_HPP
