/**
 * @file kernel_table.hpp
 * The contract between the dispatcher (gemm.cpp, kernel_path.cpp) and the
 * instruction-set kernels (gemm_avx2.cpp, gemm_avx512.cpp).
 *
 * Plain pointers and sizes only: the kernel translation units are compiled
 * with -mavx2 / -mavx512f and must not include Eigen or any other header
 * whose inline functions the linker could then merge with the baseline
 * copies of the rest of the library (one AVX-512 copy of an Eigen template
 * chosen by the linker would crash every other CPU).
 */
#ifndef AIDRL_NN_KERNELS_KERNEL_TABLE_HPP
#define AIDRL_NN_KERNELS_KERNEL_TABLE_HPP

#include <cstddef>

#include "nn/epilogue.hpp"

namespace aidrl::nn::kernels {

using Index = std::ptrdiff_t;

/** C = epilogue(A * op(B) + bias + (accumulate ? C : 0)), C being m x n. */
template <class S>
struct GemmArgs {
  const S *a;  ///< A, m x k, column-major with column stride lda
  Index lda;
  const S *b;  ///< element (kk, j) of op(B) is b[kk * bk + j * bj]
  Index bk, bj;
  S *c;  ///< C, column-major with column stride ldc
  Index ldc;
  Index m, n, k;      ///< m a multiple of the table's packet size, n > 1, k > 0
  const S *row_bias;  ///< null, or m values added to the rows
  const S *h;         ///< H of the *Grad epilogues (same shape as C), else null
  Index h_stride;
  bool accumulate;
  Epilogue epilogue;  ///< kTanh is applied for float only; the caller does double
};

/** dst = src^T for a rows x cols src whose sizes are multiples of the
 *  table's transpose block. */
template <class S>
using TransposeFn = void (*)(const S *src, Index rows, Index cols, Index src_stride, S *dst,
                             Index dst_stride);

/** One Adam step over n parameters (adam.cpp computes the scalars). */
template <class S>
struct AdamArgs {
  S *p, *m, *v;
  const S *g;
  Index n;
  S b1, c1, b2, c2, step_size, inv_sqrt_bias2, eps;
};

/** out = the row sums of a rows x cols column-major A (any sizes). */
template <class S>
using RowSumsFn = void (*)(const S *a, Index rows, Index cols, Index lda, S *out);

/** One instruction set's kernels. */
struct KernelTable {
  int float_packet;   ///< gemm_f32 needs m % float_packet == 0
  int double_packet;  ///< gemm_f64 needs m % double_packet == 0
  int float_block;    ///< transpose_f32 needs rows and cols % float_block == 0
  int double_block;   ///< likewise for transpose_f64
  void (*gemm_f32)(const GemmArgs<float> &);
  void (*gemm_f64)(const GemmArgs<double> &);
  TransposeFn<float> transpose_f32;
  TransposeFn<double> transpose_f64;
  RowSumsFn<float> row_sums_f32;
  RowSumsFn<double> row_sums_f64;
  void (*adam_f32)(const AdamArgs<float> &);
  void (*adam_f64)(const AdamArgs<double> &);
};

/** Defined in gemm_avx2.cpp (built with -mavx2 -mfma): call its functions
 *  only when the CPU has AVX2 and FMA. */
const KernelTable &avx2_table();
/** Defined in gemm_avx512.cpp (built with -mavx512f): only on AVX-512F. */
const KernelTable &avx512_table();

}  // namespace aidrl::nn::kernels

#endif  // AIDRL_NN_KERNELS_KERNEL_TABLE_HPP
