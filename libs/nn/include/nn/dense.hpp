/**
 * @file dense.hpp
 * One dense (fully connected) layer Z = W X + b over a whole minibatch,
 * with its parameters stored in a flat array (see tensor.hpp for the
 * batch-as-columns layout).
 */
#ifndef AIDRL_NN_DENSE_HPP
#define AIDRL_NN_DENSE_HPP

#include "nn/gemm.hpp"
#include "nn/tensor.hpp"

namespace aidrl::nn {

/** Shape of a dense layer and where W (out x in, column-major) and b (out)
 *  sit in a flat parameter array. */
struct DenseLayout {
  Index in = 0;        ///< input features
  Index out = 0;       ///< output features
  Index w_offset = 0;  ///< first element of W
  Index b_offset = 0;  ///< first element of b
};

/** The layer's weight matrix inside a flat array. */
template <class S>
ConstMatrixMap<S> dense_weights(const DenseLayout &l, const S *params) {
  return ConstMatrixMap<S>(params + l.w_offset, l.out, l.in);
}

/** Z = epilogue(W X + b) for the columns of x (in x B); z is (out x B).
 *  The bias add and the activation happen in the GEMM's store, not as more
 *  passes over Z. */
template <class S>
void dense_forward(const DenseLayout &l, const S *params, const ConstMatrixRef<S> &x, MatrixRef<S> z,
                   Epilogue epilogue = Epilogue::kNone) {
  GemmOptions<S> o;
  o.row_bias = params + l.b_offset;
  o.epilogue = epilogue;
  gemm<S>(z, dense_weights(l, params), x, Op::kNormal, o);
}

/** Parameter gradients of the layer from dZ (out x B) and the layer's input
 *  X (in x B): dW = dZ X^T and db = dZ 1 are written (overwritten) into
 *  grads at the layer's offsets. */
template <class S>
void dense_backward_params(const DenseLayout &l, const ConstMatrixRef<S> &dz, const ConstMatrixRef<S> &x,
                           S *grads) {
  gemm<S>(MatrixMap<S>(grads + l.w_offset, l.out, l.in), dz, x, Op::kTransposed);
  // A separate pass (1.2 us for 128 x 256 floats): fusing it into the dW
  // product would need a row of ones appended to X.
  row_sums_into<S>(grads + l.b_offset, dz);
}

/** Input gradient dX = W^T dZ (in x B). wt_scratch (at least in x out) receives
 *  W^T first, because the GEMM kernel wants its left operand column-major.
 *  With a *Grad epilogue and the layer input's own activation output h
 *  (in x B), it returns that layer's dZ instead, in the same pass. */
template <class S>
void dense_backward_input(const DenseLayout &l, const S *params, const ConstMatrixRef<S> &dz, MatrixRef<S> dx,
                          MatrixRef<S> wt_scratch, Epilogue epilogue = Epilogue::kNone, const S *h = nullptr,
                          Index h_stride = 0) {
  auto wt = wt_scratch.topLeftCorner(l.in, l.out);
  transpose_into<S>(wt, dense_weights(l, params));
  GemmOptions<S> o;
  o.epilogue = epilogue;
  o.h = h;
  o.h_stride = h_stride;
  gemm<S>(dx, wt, dz, Op::kNormal, o);
}

}  // namespace aidrl::nn

#endif  // AIDRL_NN_DENSE_HPP
