/**
 * @file mlp.hpp
 * A multilayer perceptron (dense layers, a hidden nonlinearity, a linear
 * output) with hand-written backpropagation over whole minibatches.
 *
 * The network does not own its parameters: it knows where its layers sit in
 * a flat array (starting at param_offset()), so several networks and extra
 * parameters share one array, one gradient array and one optimiser. It owns
 * the workspaces of its passes, sized once for max_batch columns, so
 * forward() and backward() never allocate.
 */
#ifndef AIDRL_NN_MLP_HPP
#define AIDRL_NN_MLP_HPP

#include <vector>

#include "nn/activation.hpp"
#include "nn/dense.hpp"
#include "nn/tensor.hpp"

namespace aidrl::nn {

/** Architecture of an MLP. */
struct MlpSpec {
  Index n_in = 0;                             ///< input features
  std::vector<Index> hidden;                  ///< width of each hidden layer (may be empty)
  Index n_out = 0;                            ///< outputs (linear)
  Activation activation = Activation::kTanh;  ///< hidden nonlinearity
};

/** An MLP over a flat parameter array. */
template <class S>
class Mlp {
 public:
  /** Lays the layers out from param_offset (rounded up to the tensor
   *  alignment) and sizes the workspaces for batches of up to max_batch. */
  Mlp(const MlpSpec &spec, Index param_offset, Index max_batch);

  /** The architecture. */
  const MlpSpec &spec() const { return spec_; }
  /** The layers in order; the last one is the linear output layer. */
  const std::vector<DenseLayout> &layers() const { return layers_; }
  /** First element of this network in the flat array. */
  Index param_offset() const { return offset_; }
  /** One past its last element (aligned, so the next tensor can start
   *  there); padding between tensors is never read or written. */
  Index param_end() const { return end_; }
  /** Number of trainable parameters (without padding). */
  Index n_params() const;
  /** Largest batch the workspaces hold. */
  Index max_batch() const { return max_batch_; }
  /** Grows the workspaces to hold batches of max_batch (never shrinks).
   *  Allocates: call it outside the training loop. */
  void reserve_batch(Index max_batch);

  /** Forward pass over the columns of x (n_in x B, 1 <= B <= max_batch).
   *  Keeps the input and every hidden activation for backward(). The
   *  returned output (n_out x B) lives in the workspace until the next
   *  call. */
  ConstMatrixRef<S> forward(const S *params, const ConstMatrixRef<S> &x);

  /** Backward pass of the last forward(): given dLoss/dOutput (n_out x B),
   *  writes dLoss/dParameters into grads at this network's offsets
   *  (overwriting). */
  void backward(const S *params, const ConstMatrixRef<S> &d_out, S *grads);
  /** The same backward pass, also (or only) through to the input: with
   *  grads NULL no parameter gradient is formed (an actor's loss through a
   *  critic needs dQ/da, not the critic's own gradients, and skipping them
   *  halves the pass); with d_input not NULL, dLoss/dInput (n_in x B,
   *  contiguous column-major) is written there (overwriting). */
  void backward(const S *params, const ConstMatrixRef<S> &d_out, S *grads, S *d_input);

 private:
  MlpSpec spec_;
  std::vector<DenseLayout> layers_;
  Index offset_ = 0, end_ = 0, max_batch_ = 0, batch_ = 0;
  Matrix<S> input_;                // n_in x max_batch
  std::vector<Matrix<S>> hidden_;  // H_l, width_l x max_batch
  Matrix<S> output_;               // n_out x max_batch
  Matrix<S> grad_a_, grad_b_;      // dZ ping-pong, max width x max_batch
  Matrix<S> wt_;                   // W^T scratch, max in x max out
};

extern template class Mlp<float>;
extern template class Mlp<double>;

}  // namespace aidrl::nn

#endif  // AIDRL_NN_MLP_HPP
