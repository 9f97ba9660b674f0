/**
 * @file epilogue.hpp
 * What a product applies to each element of its result before storing it.
 * Kept apart from gemm.hpp (and free of Eigen) because the instruction-set
 * kernels, which must not include Eigen, need it too.
 */
#ifndef AIDRL_NN_EPILOGUE_HPP
#define AIDRL_NN_EPILOGUE_HPP

namespace aidrl::nn {

/** What gemm() applies to each element of the result before storing it.
 *  Fusing it into the store saves a pass over C, which at these sizes costs
 *  as much as a tenth of the product. */
enum class Epilogue {
  kNone,      ///< store the value
  kTanh,      ///< store tanh(value) (a hidden layer's forward pass)
  kRelu,      ///< store max(0, value)
  kTanhGrad,  ///< store value * (1 - H^2): dZ of a tanh layer with output H
  kReluGrad,  ///< store value * [H > 0]: dZ of a ReLU layer with output H
};

}  // namespace aidrl::nn

#endif  // AIDRL_NN_EPILOGUE_HPP
