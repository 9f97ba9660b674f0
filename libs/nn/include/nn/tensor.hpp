/**
 * @file tensor.hpp
 * Eigen type aliases shared by the neural-network module.
 *
 * Layout convention of the whole module: a minibatch is a matrix with one
 * column per sample (features x batch, column-major), so a dense layer is
 * Z = W * X with W of shape (out x in). Each column of an activation matrix
 * is contiguous, which is what the GEMM kernel and the per-sample gathers
 * want.
 */
#ifndef AIDRL_NN_TENSOR_HPP
#define AIDRL_NN_TENSOR_HPP

#include <Eigen/Core>

namespace aidrl::nn {

/** Index type of the module (Eigen's). */
using Index = Eigen::Index;

/** Dynamic column-major matrix. */
template <class S>
using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
/** Dynamic column vector. */
template <class S>
using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;
/** Dynamic row vector (one value per sample of a batch). */
template <class S>
using RowVector = Eigen::Matrix<S, 1, Eigen::Dynamic>;

/** Writable view of a column-major matrix or block (no copy). */
template <class S>
using MatrixRef = Eigen::Ref<Matrix<S>>;
/** Read-only view of a column-major matrix or block. Bind it only to
 *  matrices, maps and column blocks: an expression would be copied. */
template <class S>
using ConstMatrixRef = Eigen::Ref<const Matrix<S>>;
/** Writable view of a column vector. */
template <class S>
using VectorRef = Eigen::Ref<Vector<S>>;
/** Read-only view of a column vector. */
template <class S>
using ConstVectorRef = Eigen::Ref<const Vector<S>>;
/** Writable view of a row vector. */
template <class S>
using RowVectorRef = Eigen::Ref<RowVector<S>>;
/** Read-only view of a row vector. */
template <class S>
using ConstRowVectorRef = Eigen::Ref<const RowVector<S>>;

/** Map of a (out x in) weight matrix stored contiguously in a flat array. */
template <class S>
using MatrixMap = Eigen::Map<Matrix<S>>;
/** Read-only map of a weight matrix. */
template <class S>
using ConstMatrixMap = Eigen::Map<const Matrix<S>>;
/** Map of a bias or other vector stored in a flat array. */
template <class S>
using VectorMap = Eigen::Map<Vector<S>>;
/** Read-only map of a vector. */
template <class S>
using ConstVectorMap = Eigen::Map<const Vector<S>>;

/** Every tensor in a flat parameter array starts on a 64-byte boundary
 *  (Eigen allocates with 64-byte alignment under AVX-512), so that the
 *  columns of a 128-row weight matrix are cache-line aligned. The maps
 *  themselves do not promise alignment, so other builds stay correct. */
template <class S>
constexpr Index kAlignScalars = 64 / static_cast<Index>(sizeof(S));

/** n rounded up to the tensor alignment of S. */
template <class S>
constexpr Index align_up(Index n) {
  return (n + kAlignScalars<S> - 1) / kAlignScalars<S> * kAlignScalars<S>;
}

}  // namespace aidrl::nn

#endif  // AIDRL_NN_TENSOR_HPP
