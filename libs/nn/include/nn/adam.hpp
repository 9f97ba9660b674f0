/**
 * @file adam.hpp
 * Adam over a flat parameter array, with PyTorch's update (the optimiser
 * of the reference implementation):
 *
 *     m = b1 m + (1 - b1) g,   v = b2 v + (1 - b2) g^2,
 *     p -= lr / (1 - b1^t) * m / (sqrt(v) / sqrt(1 - b2^t) + eps).
 *
 * The array is split into groups that keep their own step count t, so a
 * group can be frozen for a while (the policy during critic warm-up) and
 * still start with a correctly bias-corrected step, as PyTorch's per-
 * parameter step counts do when a parameter has no gradient.
 */
#ifndef AIDRL_NN_ADAM_HPP
#define AIDRL_NN_ADAM_HPP

#include <cstdint>
#include <vector>

#include "nn/tensor.hpp"

namespace aidrl::nn {

/** Adam's hyperparameters (PyTorch's defaults except eps, which the
 *  caller sets). */
struct AdamConfig {
  double learning_rate = 3e-4;  ///< step size
  double beta1 = 0.9;           ///< first-moment decay
  double beta2 = 0.999;         ///< second-moment decay
  double eps = 1e-8;            ///< added to the root of the second moment
};

/** A contiguous range [begin, end) of the flat array with its step count. */
struct AdamGroup {
  Index begin = 0;   ///< first element
  Index end = 0;     ///< one past the last element
  int64_t step = 0;  ///< steps taken by this group
};

/** Adam state (first and second moments) for a flat array. */
template <class S>
class Adam {
 public:
  /** Zero moments for n parameters split into the given groups. */
  Adam(const AdamConfig &config, Index n, std::vector<AdamGroup> groups);

  /** One step of group g: params and grads are the whole flat arrays. */
  void step(std::size_t g, S *params, const S *grads);

  /** The hyperparameters. */
  const AdamConfig &config() const { return config_; }
  /** First moments (whole array). */
  Vector<S> &m() { return m_; }
  /** Second moments (whole array). */
  Vector<S> &v() { return v_; }
  /** The groups and their step counts. */
  std::vector<AdamGroup> &groups() { return groups_; }
  /** First moments (read-only). */
  const Vector<S> &m() const { return m_; }
  /** Second moments (read-only). */
  const Vector<S> &v() const { return v_; }
  /** The groups (read-only). */
  const std::vector<AdamGroup> &groups() const { return groups_; }

 private:
  AdamConfig config_;
  Vector<S> m_, v_;
  std::vector<AdamGroup> groups_;
};

extern template class Adam<float>;
extern template class Adam<double>;

}  // namespace aidrl::nn

#endif  // AIDRL_NN_ADAM_HPP
