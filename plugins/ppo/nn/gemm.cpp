#include "nn/gemm.hpp"

#include <Eigen/Core>

// Eigen's packet types (__m512 ...) carry attributes that GCC drops when
// they are template arguments; Eigen does the same internally. Harmless.
#pragma GCC diagnostic ignored "-Wignored-attributes"

namespace aidrl::nn {
namespace {

#if !defined(AIDRL_NN_EIGEN_GEMM) && defined(EIGEN_VECTORIZE) && \
    EIGEN_ARCH_DEFAULT_NUMBER_OF_REGISTERS >= 32
constexpr bool kHaveKernel = true;
#else
constexpr bool kHaveKernel = false;
#endif

namespace ei = Eigen::internal;

/** Rows of C per register tile, in packets, and columns per tile. 4 x 6 =
 *  24 accumulators + 4 A packets fit the 32 registers, with B's elements
 *  broadcast from memory (embedded in the FMA). */
constexpr int kTilePackets = 4;
constexpr int kTileCols = 6;

/**
 * One register tile: C[0:MP*P, 0:NC] (+)= A[0:MP*P, 0:k] * B[0:k, 0:NC] (+ bias),
 * where A is column-major with column stride lda and element (kk, j) of B is
 * b[kk * bk + j * bj]. Fully unrolled over the tile so the accumulators
 * stay in registers.
 */
template <class S, int MP, int NC>
EIGEN_ALWAYS_INLINE void tile(const S* __restrict a, Index lda, const S* __restrict b, Index bk,
                              Index bj, Index k, S* __restrict c, Index ldc, bool accumulate,
                              const S* __restrict bias) {
  using Packet = typename ei::packet_traits<S>::type;
  constexpr int P = ei::packet_traits<S>::size;
  Packet acc[MP][NC];
#pragma GCC unroll 8
  for (int j = 0; j < NC; ++j)
#pragma GCC unroll 8
    for (int i = 0; i < MP; ++i) acc[i][j] = ei::pset1<Packet>(S(0));
  for (Index kk = 0; kk < k; ++kk) {
    Packet av[MP];
#pragma GCC unroll 8
    for (int i = 0; i < MP; ++i) av[i] = ei::ploadu<Packet>(a + kk * lda + i * P);
#pragma GCC unroll 8
    for (int j = 0; j < NC; ++j) {
      const Packet bv = ei::pset1<Packet>(b[kk * bk + j * bj]);
#pragma GCC unroll 8
      for (int i = 0; i < MP; ++i) acc[i][j] = ei::pmadd(av[i], bv, acc[i][j]);
    }
  }
#pragma GCC unroll 8
  for (int j = 0; j < NC; ++j)
#pragma GCC unroll 8
    for (int i = 0; i < MP; ++i) {
      S* out = c + j * ldc + i * P;
      Packet v = acc[i][j];
      if (bias != nullptr) v = ei::padd(v, ei::ploadu<Packet>(bias + i * P));
      if (accumulate) v = ei::padd(v, ei::ploadu<Packet>(out));
      ei::pstoreu(out, v);
    }
}

/** A strip of MP*P rows of C across all n columns: full tiles, then one
 *  narrower tile for the remaining n % kTileCols columns. */
template <class S, int MP>
void strip(const S* a, Index lda, const S* b, Index bk, Index bj, Index k, Index n, S* c,
           Index ldc, bool accumulate, const S* bias) {
  Index j = 0;
  for (; j + kTileCols <= n; j += kTileCols)
    tile<S, MP, kTileCols>(a, lda, b + j * bj, bk, bj, k, c + j * ldc, ldc, accumulate, bias);
  const S* bj0 = b + j * bj;
  S* cj0 = c + j * ldc;
  switch (n - j) {
    case 1: tile<S, MP, 1>(a, lda, bj0, bk, bj, k, cj0, ldc, accumulate, bias); break;
    case 2: tile<S, MP, 2>(a, lda, bj0, bk, bj, k, cj0, ldc, accumulate, bias); break;
    case 3: tile<S, MP, 3>(a, lda, bj0, bk, bj, k, cj0, ldc, accumulate, bias); break;
    case 4: tile<S, MP, 4>(a, lda, bj0, bk, bj, k, cj0, ldc, accumulate, bias); break;
    case 5: tile<S, MP, 5>(a, lda, bj0, bk, bj, k, cj0, ldc, accumulate, bias); break;
    default: break;
  }
}

template <class S>
void kernel_gemm(MatrixRef<S>& c, const ConstMatrixRef<S>& a, const ConstMatrixRef<S>& b, Op op_b,
                 bool accumulate, const S* bias) {
  constexpr int P = ei::packet_traits<S>::size;
  const Index m = c.rows(), n = c.cols(), k = a.cols();
  // Element (kk, j) of op(B): B(kk, j) or B(j, kk).
  const Index bk = op_b == Op::kNormal ? 1 : b.outerStride();
  const Index bj = op_b == Op::kNormal ? b.outerStride() : 1;
  // Rows strip by strip: A's strip (at most 64 x k) stays in L1 while the
  // strip sweeps across B, which is read once per strip from L2.
  Index i = 0;
  for (; i + kTilePackets * P <= m; i += kTilePackets * P)
    strip<S, kTilePackets>(a.data() + i, a.outerStride(), b.data(), bk, bj, k, n, c.data() + i,
                           c.outerStride(), accumulate, bias ? bias + i : nullptr);
  for (; i + 2 * P <= m; i += 2 * P)
    strip<S, 2>(a.data() + i, a.outerStride(), b.data(), bk, bj, k, n, c.data() + i,
                c.outerStride(), accumulate, bias ? bias + i : nullptr);
  for (; i < m; i += P)
    strip<S, 1>(a.data() + i, a.outerStride(), b.data(), bk, bj, k, n, c.data() + i,
                c.outerStride(), accumulate, bias ? bias + i : nullptr);
}

template <class S>
void eigen_gemm(MatrixRef<S>& c, const ConstMatrixRef<S>& a, const ConstMatrixRef<S>& b, Op op_b,
                bool accumulate, const S* bias) {
  if (op_b == Op::kNormal) {
    if (accumulate) c.noalias() += a * b;
    else c.noalias() = a * b;
  } else {
    if (accumulate) c.noalias() += a * b.transpose();
    else c.noalias() = a * b.transpose();
  }
  if (bias != nullptr) c.colwise() += ConstVectorMap<S>(bias, c.rows());
}

}  // namespace

template <class S>
bool gemm_uses_kernel(Index m) {
  return kHaveKernel && m % ei::packet_traits<S>::size == 0;
}

template <class S>
void gemm(MatrixRef<S> c, const ConstMatrixRef<S>& a, const ConstMatrixRef<S>& b, Op op_b,
          bool accumulate, const S* row_bias) {
  eigen_assert(a.rows() == c.rows());
  eigen_assert(op_b == Op::kNormal ? (b.rows() == a.cols() && b.cols() == c.cols())
                                   : (b.cols() == a.cols() && b.rows() == c.cols()));
  if (c.size() == 0) return;
  if (a.cols() == 0) {  // empty inner dimension: the product is zero
    if (!accumulate) c.setZero();
    if (row_bias != nullptr) c.colwise() += ConstVectorMap<S>(row_bias, c.rows());
    return;
  }
  if constexpr (kHaveKernel) {
    if (gemm_uses_kernel<S>(c.rows())) return kernel_gemm(c, a, b, op_b, accumulate, row_bias);
  }
  eigen_gemm(c, a, b, op_b, accumulate, row_bias);
}

template <class S>
void transpose_into(MatrixRef<S> dst, const ConstMatrixRef<S>& src) {
  eigen_assert(dst.rows() == src.cols() && dst.cols() == src.rows());
  // Eigen's generic transposed copy runs at about a quarter of the speed of
  // in-register P x P tile transposes (4.8 vs 1.2 us for 128 x 128 floats).
  if constexpr (kHaveKernel) {
    constexpr int P = ei::packet_traits<S>::size;
    using Packet = typename ei::packet_traits<S>::type;
    if (src.rows() % P == 0 && src.cols() % P == 0) {
      for (Index j = 0; j < src.cols(); j += P)
        for (Index i = 0; i < src.rows(); i += P) {
          ei::PacketBlock<Packet, P> block;
          for (int q = 0; q < P; ++q)
            block.packet[q] = ei::ploadu<Packet>(src.data() + (j + q) * src.outerStride() + i);
          ei::ptranspose(block);
          for (int q = 0; q < P; ++q)
            ei::pstoreu(dst.data() + (i + q) * dst.outerStride() + j, block.packet[q]);
        }
      return;
    }
  }
  dst.noalias() = src.transpose();
}

template void gemm<float>(MatrixRef<float>, const ConstMatrixRef<float>&,
                          const ConstMatrixRef<float>&, Op, bool, const float*);
template void gemm<double>(MatrixRef<double>, const ConstMatrixRef<double>&,
                           const ConstMatrixRef<double>&, Op, bool, const double*);
template void transpose_into<float>(MatrixRef<float>, const ConstMatrixRef<float>&);
template void transpose_into<double>(MatrixRef<double>, const ConstMatrixRef<double>&);
template bool gemm_uses_kernel<float>(Index);
template bool gemm_uses_kernel<double>(Index);

}  // namespace aidrl::nn
