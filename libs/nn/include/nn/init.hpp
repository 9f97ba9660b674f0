/**
 * @file init.hpp
 * Weight initialisation of dense layers, as the reference implementation
 * (Stable-Baselines3 over PyTorch) does it.
 */
#ifndef AIDRL_NN_INIT_HPP
#define AIDRL_NN_INIT_HPP

#include "nn/mlp.hpp"
#include "nn/random.hpp"
#include "nn/tensor.hpp"

namespace aidrl::nn {

/**
 * A (rows x cols) matrix with orthonormal rows or columns, whichever are
 * fewer, times gain: W W^T = gain^2 I if rows <= cols, else W^T W = gain^2 I.
 * Like torch.nn.init.orthogonal_: Q of the QR factorisation of a standard
 * normal matrix (of the taller orientation), with the signs of R's diagonal
 * folded in so that Q is Haar-distributed.
 */
Matrix<double> orthogonal(Rng &rng, Index rows, Index cols, double gain);

/** How to initialise the layers of an MLP. */
struct MlpInit {
  bool orthogonal = true;    ///< orthogonal weights, zero biases (else PyTorch's default)
  double hidden_gain = 1.0;  ///< gain of every hidden layer
  double output_gain = 1.0;  ///< gain of the output layer
  bool zero_output = false;  ///< output layer weights and bias exactly zero
};

/**
 * Initialises every layer of net in params, in layer order, drawing from rng.
 * Orthogonal: weights orthogonal(gain), biases zero. Otherwise PyTorch's
 * nn.Linear default: weights and biases uniform in +-1/sqrt(fan_in).
 * zero_output sets the last layer to zero after drawing (so the draws of the
 * other layers do not depend on it).
 */
template <class S>
void init_mlp(const Mlp<S> &net, S *params, Rng &rng, const MlpInit &init);

extern template void init_mlp<float>(const Mlp<float> &, float *, Rng &, const MlpInit &);
extern template void init_mlp<double>(const Mlp<double> &, double *, Rng &, const MlpInit &);

}  // namespace aidrl::nn

#endif  // AIDRL_NN_INIT_HPP
