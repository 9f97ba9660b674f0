/**
 * @file grad_clip.hpp
 * Global gradient-norm clipping as torch.nn.utils.clip_grad_norm_ does it:
 * one L2 norm over all the given gradients, and if it exceeds max_norm every
 * gradient is scaled by max_norm / (norm + 1e-6).
 */
#ifndef AIDRL_NN_GRAD_CLIP_HPP
#define AIDRL_NN_GRAD_CLIP_HPP

#include <cmath>
#include <initializer_list>
#include <utility>

#include "nn/tensor.hpp"

namespace aidrl::nn {

/** A range [begin, end) of a flat gradient array. */
using Segment = std::pair<Index, Index>;

/** L2 norm over the segments of grads: each segment's squared norm in S
 *  (vectorised; PyTorch also takes per-tensor norms in the tensor's type),
 *  their sum in double. */
template <class S>
double global_norm(const S *grads, std::initializer_list<Segment> segments) {
  double sq = 0.0;
  for (const Segment &s : segments)
    sq += static_cast<double>(ConstVectorMap<S>(grads + s.first, s.second - s.first).squaredNorm());
  return std::sqrt(sq);
}

/** Clips the segments of grads to a global norm of max_norm and returns the
 *  norm before clipping. The 1e-6 is PyTorch's, so a clipped norm is
 *  max_norm * norm / (norm + 1e-6), not exactly max_norm. */
template <class S>
double clip_global_norm(S *grads, std::initializer_list<Segment> segments, double max_norm) {
  const double norm = global_norm(grads, segments);
  const double coef = max_norm / (norm + 1e-6);
  if (coef < 1.0) {
    const S c = static_cast<S>(coef);
    for (const Segment &s : segments) VectorMap<S>(grads + s.first, s.second - s.first) *= c;
  }
  return norm;
}

}  // namespace aidrl::nn

#endif  // AIDRL_NN_GRAD_CLIP_HPP
