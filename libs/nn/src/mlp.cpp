#include "nn/mlp.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace aidrl::nn {

template <class S>
Mlp<S>::Mlp(const MlpSpec &spec, Index param_offset, Index max_batch) : spec_(spec) {
  if (spec.n_in < 1 || spec.n_out < 1 || max_batch < 1)
    throw std::invalid_argument("Mlp: sizes must be positive");
  Index cursor = align_up<S>(param_offset);
  offset_ = cursor;
  Index in = spec.n_in, widest_in = 1, widest_out = 1;
  std::vector<Index> outs = spec.hidden;
  outs.push_back(spec.n_out);
  for (const Index out : outs) {
    if (out < 1) throw std::invalid_argument("Mlp: layer widths must be positive");
    DenseLayout l;
    l.in = in;
    l.out = out;
    l.w_offset = align_up<S>(cursor);
    l.b_offset = align_up<S>(l.w_offset + out * in);
    cursor = l.b_offset + out;
    layers_.push_back(l);
    widest_in = std::max(widest_in, in);
    widest_out = std::max(widest_out, out);
    in = out;
  }
  end_ = align_up<S>(cursor);
  wt_.setZero(widest_in, widest_out);
  hidden_.resize(spec.hidden.size());
  reserve_batch(max_batch);
}

template <class S>
void Mlp<S>::reserve_batch(Index max_batch) {
  if (max_batch <= max_batch_) return;
  max_batch_ = max_batch;
  Index widest = std::max(spec_.n_in, spec_.n_out);
  for (const Index h : spec_.hidden) widest = std::max(widest, h);
  input_.setZero(spec_.n_in, max_batch);
  for (std::size_t l = 0; l < hidden_.size(); ++l) hidden_[l].setZero(spec_.hidden[l], max_batch);
  output_.setZero(spec_.n_out, max_batch);
  grad_a_.setZero(widest, max_batch);
  grad_b_.setZero(widest, max_batch);
}

template <class S>
Index Mlp<S>::n_params() const {
  Index n = 0;
  for (const DenseLayout &l : layers_) n += l.out * l.in + l.out;
  return n;
}

template <class S>
ConstMatrixRef<S> Mlp<S>::forward(const S *params, const ConstMatrixRef<S> &x) {
  const Index batch = x.cols();
  eigen_assert(x.rows() == spec_.n_in && batch >= 1 && batch <= max_batch_);
  batch_ = batch;
  input_.leftCols(batch) = x;
  const std::size_t n_hidden = hidden_.size();
  for (std::size_t l = 0; l < n_hidden; ++l) {
    auto h = hidden_[l].leftCols(batch);
    const Epilogue act = forward_epilogue(spec_.activation);
    if (l == 0)
      dense_forward<S>(layers_[l], params, input_.leftCols(batch), h, act);
    else
      dense_forward<S>(layers_[l], params, hidden_[l - 1].leftCols(batch), h, act);
  }
  auto out = output_.leftCols(batch);
  if (n_hidden == 0)
    dense_forward<S>(layers_.back(), params, input_.leftCols(batch), out);
  else
    dense_forward<S>(layers_.back(), params, hidden_.back().leftCols(batch), out);
  return out;
}

template <class S>
void Mlp<S>::backward(const S *params, const ConstMatrixRef<S> &d_out, S *grads) {
  backward(params, d_out, grads, nullptr);
}

template <class S>
void Mlp<S>::backward(const S *params, const ConstMatrixRef<S> &d_out, S *grads, S *d_input) {
  const Index batch = batch_;
  eigen_assert(d_out.rows() == spec_.n_out && d_out.cols() == batch);
  Matrix<S> *dz = &grad_a_;  // dLoss/dZ of the current layer
  Matrix<S> *dx = &grad_b_;  // dLoss/dZ of the layer below, being formed
  dz->topLeftCorner(spec_.n_out, batch) = d_out;
  for (std::size_t l = layers_.size(); l-- > 0;) {
    const DenseLayout &layer = layers_[l];
    const auto dz_l = dz->topLeftCorner(layer.out, batch);
    if (l == 0) {
      if (grads != nullptr) dense_backward_params<S>(layer, dz_l, input_.leftCols(batch), grads);
      if (d_input != nullptr)
        dense_backward_input<S>(layer, params, dz_l, MatrixMap<S>(d_input, layer.in, batch), wt_);
      break;
    }
    const auto below = hidden_[l - 1].leftCols(batch);
    if (grads != nullptr) dense_backward_params<S>(layer, dz_l, below, grads);
    // dZ of the layer below in one product: (W^T dZ) * act'(below).
    auto dh = dx->topLeftCorner(layer.in, batch);
    dense_backward_input<S>(layer, params, dz_l, dh, wt_, backward_epilogue(spec_.activation), below.data(),
                            hidden_[l - 1].outerStride());
    std::swap(dz, dx);
  }
}

template class Mlp<float>;
template class Mlp<double>;

}  // namespace aidrl::nn
