/**
 * @file gemm.hpp
 * The matrix products of the hot path: C = A * op(B) with an optional
 * per-row bias and accumulation, and a fast square-tile transpose.
 *
 * Why not just Eigen's product: at the sizes of the paper's networks
 * (128 x 128 weights times 128 x 256 minibatches) Eigen 3.4's GEMM reaches
 * about 150 GFLOP/s on one core of the target machine (an AVX-512 EPYC),
 * because it repacks both operands on every call and its 48 x 4 register
 * tile leaves half of the 32 vector registers unused. The operands here
 * already sit in L1/L2, so a 64 x 6 register tile that streams A's columns
 * and broadcasts B's elements straight from memory runs at about 225 GFLOP/s
 * (the FMA peak measured on that core is 231). See tests/ppo/ppo_bench.cpp.
 *
 * The kernel is written with intrinsics once per instruction set (AVX-512F:
 * a 64 x 6 float tile; AVX2 + FMA: a 16 x 6 tile, 86 against Eigen's 48
 * GFLOP/s at 256 x 256 x 256 floats on one AVX2 EPYC core) and the path is
 * chosen at run time from the CPU (kernel_path.hpp; AIDRL_KERNEL forces
 * one). The kernel serves products whose A has a row count that is a
 * multiple of the path's packet (a single column of C, act()'s batch of
 * one, in taller single-column tiles); everything else, the generic path, and a build with
 * AIDRL_NN_EIGEN_GEMM defined go to Eigen's product (which honours EIGEN_USE_BLAS).
 */
#ifndef AIDRL_NN_GEMM_HPP
#define AIDRL_NN_GEMM_HPP

#include "nn/epilogue.hpp"
#include "nn/tensor.hpp"

namespace aidrl::nn {

/** How the right operand B enters a product. */
enum class Op {
  kNormal,      ///< use B as given
  kTransposed,  ///< use B^T
};

/** Optional parts of a product: accumulation, bias, epilogue. */
template <class S>
struct GemmOptions {
  bool accumulate = false;              ///< add the product to C instead of replacing C
  const S *row_bias = nullptr;          ///< if set, row_bias[i] is added to row i of C
  Epilogue epilogue = Epilogue::kNone;  ///< applied last, after bias and accumulation
  const S *h = nullptr;                 ///< H for the *Grad epilogues: same shape as C
  Index h_stride = 0;                   ///< column stride of H
};

/**
 * C = epilogue(A * op(B) + bias + (accumulate ? C : 0)).
 * A is (m x k), op(B) is (k x n), C is (m x n); C must not alias A or B
 * (H may alias nothing written either). Never allocates.
 */
template <class S>
void gemm(MatrixRef<S> c, const ConstMatrixRef<S> &a, const ConstMatrixRef<S> &b, Op op_b,
          const GemmOptions<S> &options = {});

/** dst = src^T without allocating (dst must be src.cols() x src.rows()). */
template <class S>
void transpose_into(MatrixRef<S> dst, const ConstMatrixRef<S> &src);

/** out = the row sums of A (out has A.rows() entries): the bias gradient
 *  db = dZ 1, on the current kernel path. */
template <class S>
void row_sums_into(S *out, const ConstMatrixRef<S> &a);

/** True when gemm() uses the register-blocked kernel of the current path
 *  (kernel_path()) for an A with m rows (everything goes to Eigen on the
 *  generic path). Exposed for tests and the benchmark. */
template <class S>
bool gemm_uses_kernel(Index m);

extern template void gemm<float>(MatrixRef<float>, const ConstMatrixRef<float> &,
                                 const ConstMatrixRef<float> &, Op, const GemmOptions<float> &);
extern template void gemm<double>(MatrixRef<double>, const ConstMatrixRef<double> &,
                                  const ConstMatrixRef<double> &, Op, const GemmOptions<double> &);
extern template void transpose_into<float>(MatrixRef<float>, const ConstMatrixRef<float> &);
extern template void transpose_into<double>(MatrixRef<double>, const ConstMatrixRef<double> &);
extern template void row_sums_into<float>(float *, const ConstMatrixRef<float> &);
extern template void row_sums_into<double>(double *, const ConstMatrixRef<double> &);
extern template bool gemm_uses_kernel<float>(Index);
extern template bool gemm_uses_kernel<double>(Index);

}  // namespace aidrl::nn

#endif  // AIDRL_NN_GEMM_HPP
