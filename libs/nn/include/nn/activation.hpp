/**
 * @file activation.hpp
 * Hidden-layer nonlinearities and their backward pass.
 *
 * The backward pass takes the layer's *output* H, not its input Z: for tanh
 * dZ = dH * (1 - H^2) and for ReLU dZ = dH * [H > 0], so the forward pass
 * keeps only H and no pre-activation buffer.
 */
#ifndef AIDRL_NN_ACTIVATION_HPP
#define AIDRL_NN_ACTIVATION_HPP

#include <stdexcept>
#include <string>

#include "nn/gemm.hpp"
#include "nn/tensor.hpp"

namespace aidrl::nn {

/** Nonlinearity of the hidden layers. */
enum class Activation {
  kTanh,  ///< hyperbolic tangent (the paper's choice)
  kRelu,  ///< max(0, z)
};

/** "tanh" or "relu"; throws std::invalid_argument otherwise. */
inline Activation parse_activation(const std::string &name) {
  if (name == "tanh") return Activation::kTanh;
  if (name == "relu") return Activation::kRelu;
  throw std::invalid_argument("unknown activation '" + name + "' (expected tanh or relu)");
}

/** The manifest name of an activation. */
inline const char *activation_name(Activation act) { return act == Activation::kTanh ? "tanh" : "relu"; }

/** The GEMM epilogue that applies act in a layer's forward product. */
inline Epilogue forward_epilogue(Activation act) {
  return act == Activation::kTanh ? Epilogue::kTanh : Epilogue::kRelu;
}

/** The GEMM epilogue that multiplies by act'(Z), from the output H, in the
 *  product that forms the layer's dH. */
inline Epilogue backward_epilogue(Activation act) {
  return act == Activation::kTanh ? Epilogue::kTanhGrad : Epilogue::kReluGrad;
}

/** H = act(Z) in place (z holds Z on entry and H on return). */
template <class S>
void activate_in_place(MatrixRef<S> z, Activation act) {
  if (act == Activation::kTanh)
    z.array() = z.array().tanh();
  else
    z.array() = z.array().max(S(0));
}

/** dZ = dH * act'(Z), computed from the output H; d holds dH on entry and
 *  dZ on return. */
template <class S>
void backprop_activation_in_place(MatrixRef<S> d, const ConstMatrixRef<S> &h, Activation act) {
  if (act == Activation::kTanh)
    d.array() *= S(1) - h.array().square();
  else
    d.array() = (h.array() > S(0)).select(d.array(), S(0));
}

}  // namespace aidrl::nn

#endif  // AIDRL_NN_ACTIVATION_HPP
