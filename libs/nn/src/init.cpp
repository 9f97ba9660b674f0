#include "nn/init.hpp"

#include <Eigen/QR>
#include <cmath>

namespace aidrl::nn {

Matrix<double> orthogonal(Rng &rng, Index rows, Index cols, double gain) {
  const bool wide = rows < cols;
  const Index tall_rows = wide ? cols : rows, tall_cols = wide ? rows : cols;
  Matrix<double> a(tall_rows, tall_cols);
  for (Index j = 0; j < tall_cols; ++j)
    for (Index i = 0; i < tall_rows; ++i) a(i, j) = rng.normal();
  const Eigen::HouseholderQR<Matrix<double>> qr(a);
  Matrix<double> q = qr.householderQ() * Matrix<double>::Identity(tall_rows, tall_cols);
  const Matrix<double> r = qr.matrixQR().topLeftCorner(tall_cols, tall_cols);
  for (Index j = 0; j < tall_cols; ++j)
    if (r(j, j) < 0.0) q.col(j) = -q.col(j);
  q *= gain;
  if (wide) return q.transpose();
  return q;
}

template <class S>
void init_mlp(const Mlp<S> &net, S *params, Rng &rng, const MlpInit &init) {
  const auto &layers = net.layers();
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const DenseLayout &layer = layers[l];
    MatrixMap<S> w(params + layer.w_offset, layer.out, layer.in);
    VectorMap<S> b(params + layer.b_offset, layer.out);
    const bool output = l + 1 == layers.size();
    if (init.orthogonal) {
      w = orthogonal(rng, layer.out, layer.in, output ? init.output_gain : init.hidden_gain)
              .template cast<S>();
      b.setZero();
    } else {
      const double bound = 1.0 / std::sqrt(static_cast<double>(layer.in));
      for (Index j = 0; j < layer.in; ++j)
        for (Index i = 0; i < layer.out; ++i) w(i, j) = static_cast<S>(rng.uniform(-bound, bound));
      for (Index i = 0; i < layer.out; ++i) b(i) = static_cast<S>(rng.uniform(-bound, bound));
    }
    if (output && init.zero_output) {
      w.setZero();
      b.setZero();
    }
  }
}

template void init_mlp<float>(const Mlp<float> &, float *, Rng &, const MlpInit &);
template void init_mlp<double>(const Mlp<double> &, double *, Rng &, const MlpInit &);

}  // namespace aidrl::nn
