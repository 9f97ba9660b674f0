#include "nn/adam.hpp"

#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "kernel_dispatch.hpp"

namespace aidrl::nn {

template <class S>
Adam<S>::Adam(const AdamConfig &config, Index n, std::vector<AdamGroup> groups)
    : config_(config), m_(Vector<S>::Zero(n)), v_(Vector<S>::Zero(n)), groups_(std::move(groups)) {
  for (const AdamGroup &g : groups_)
    if (g.begin < 0 || g.begin > g.end || g.end > n)
      throw std::invalid_argument("Adam: group outside the parameter array");
}

template <class S>
void Adam<S>::step(std::size_t g, S *params, const S *grads) {
  AdamGroup &group = groups_.at(g);
  const Index n = group.end - group.begin;
  const int64_t t = ++group.step;
  // Scalars in double, as PyTorch computes them in Python floats.
  const double bias1 = 1.0 - std::pow(config_.beta1, static_cast<double>(t));
  const double bias2 = 1.0 - std::pow(config_.beta2, static_cast<double>(t));
  const S step_size = static_cast<S>(config_.learning_rate / bias1);
  const S inv_sqrt_bias2 = static_cast<S>(1.0 / std::sqrt(bias2));
  // 1 - beta in double first, as PyTorch passes it: 1 - 0.999f would carry
  // a relative error of 1e-5 into the second moment.
  const S b1 = static_cast<S>(config_.beta1), b2 = static_cast<S>(config_.beta2);
  const S c1 = static_cast<S>(1.0 - config_.beta1), c2 = static_cast<S>(1.0 - config_.beta2);
  const S eps = static_cast<S>(config_.eps);

  if (const kernels::KernelTable *t = kernels_in_use()) {
    const kernels::AdamArgs<S> args{params + group.begin,
                                    m_.data() + group.begin,
                                    v_.data() + group.begin,
                                    grads + group.begin,
                                    n,
                                    b1,
                                    c1,
                                    b2,
                                    c2,
                                    step_size,
                                    inv_sqrt_bias2,
                                    eps};
    if constexpr (std::is_same_v<S, float>)
      t->adam_f32(args);
    else
      t->adam_f64(args);
    return;
  }
  using Array = Eigen::Array<S, Eigen::Dynamic, 1>;
  Eigen::Map<Array> p(params + group.begin, n), m(m_.data() + group.begin, n), v(v_.data() + group.begin, n);
  const Eigen::Map<const Array> gr(grads + group.begin, n);
  m = b1 * m + c1 * gr;
  v = b2 * v + c2 * gr.square();
  p -= step_size * m / (v.sqrt() * inv_sqrt_bias2 + eps);
}

template class Adam<float>;
template class Adam<double>;

}  // namespace aidrl::nn
