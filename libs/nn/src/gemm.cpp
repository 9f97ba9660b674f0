#include "nn/gemm.hpp"

#include <Eigen/Core>
#include <type_traits>

// Eigen's packet types (__m512 ...) carry attributes that GCC drops when
// they are template arguments; Eigen does the same internally. Harmless.
#pragma GCC diagnostic ignored "-Wignored-attributes"

namespace aidrl::nn {
namespace {

// The kernel needs fused multiply-adds and at least 16 vector registers:
// AVX-512 (32 registers) or AVX2 with FMA (16). (Not tested through
// EIGEN_ARCH_DEFAULT_NUMBER_OF_REGISTERS, which is a sizeof() expression
// that #if cannot evaluate on targets without AVX.)
#if !defined(AIDRL_NN_EIGEN_GEMM) && (defined(EIGEN_VECTORIZE_AVX512) || defined(EIGEN_VECTORIZE_FMA))
constexpr bool kHaveKernel = true;
#else
constexpr bool kHaveKernel = false;
#endif

namespace ei = Eigen::internal;

/** Rows of C per register tile, in packets, and columns per tile.
 *  AVX-512: 4 x 6 = 24 accumulators + 4 A packets fit the 32 registers, with
 *  B's elements broadcast from memory (embedded in the FMA). Measured on an
 *  AVX-512 EPYC (128 x 128 x 256 floats): 4 x 4 gives 177 GFLOP/s, 4 x 5 and
 *  4 x 6 230, 4 x 7 228. AVX2: 2 x 6 = 12 accumulators + 2 A packets + the
 *  broadcast fit the 16 registers. Measured on an AVX2 EPYC (256 x 256 x
 *  256 floats): 2 x 6 86 GFLOP/s, 1 x 8 67, 3 x 4 62, 2 x 4 53; Eigen's
 *  product 48. */
constexpr int kTilePackets = EIGEN_ARCH_DEFAULT_NUMBER_OF_REGISTERS >= 32 ? 4 : 2;
constexpr int kTileCols = 6;

/** The store of one result packet: bias, accumulation, epilogue. h points
 *  at the same element of H as out does of C. */
template <class S, class Packet>
EIGEN_ALWAYS_INLINE void store(S *out, Packet v, const S *bias, const S *h, const GemmOptions<S> &o) {
  if (bias != nullptr) v = ei::padd(v, ei::ploadu<Packet>(bias));
  if (o.accumulate) v = ei::padd(v, ei::ploadu<Packet>(out));
  switch (o.epilogue) {
    case Epilogue::kNone: break;
    case Epilogue::kTanh:
      // The same rational approximation Eigen's array().tanh() uses for
      // float, so fused and unfused passes agree bit for bit. (Eigen 3.4 has
      // no packet tanh for double; the caller applies it afterwards.)
      if constexpr (std::is_same_v<S, float>) v = ei::ptanh(v);
      break;
    case Epilogue::kRelu: v = ei::pmax(v, ei::pzero(v)); break;
    case Epilogue::kTanhGrad: {
      const Packet hv = ei::ploadu<Packet>(h);
      v = ei::pmul(v, ei::psub(ei::pset1<Packet>(S(1)), ei::pmul(hv, hv)));
      break;
    }
    case Epilogue::kReluGrad: {
      const Packet hv = ei::ploadu<Packet>(h);
      v = ei::pselect(ei::pcmp_lt(ei::pzero(hv), hv), v, ei::pzero(v));
      break;
    }
  }
  ei::pstoreu(out, v);
}

/**
 * One register tile: C[0:MP*P, 0:NC] = A[0:MP*P, 0:k] * B[0:k, 0:NC], stored
 * through store(); A is column-major with column stride lda and element
 * (kk, j) of B is b[kk * bk + j * bj]. Fully unrolled over the tile so the
 * accumulators stay in registers.
 */
template <class S, int MP, int NC>
EIGEN_ALWAYS_INLINE void tile(const S *__restrict a, Index lda, const S *__restrict b, Index bk, Index bj,
                              Index k, S *__restrict c, Index ldc, const S *bias, const S *h,
                              const GemmOptions<S> &o) {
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
    for (int i = 0; i < MP; ++i)
      store<S, Packet>(c + j * ldc + i * P, acc[i][j], bias ? bias + i * P : nullptr,
                       h ? h + j * o.h_stride + i * P : nullptr, o);
}

/** A strip of MP*P rows of C across all n columns: full tiles, then one
 *  narrower tile for the remaining n % kTileCols columns. */
template <class S, int MP>
void strip(const S *a, Index lda, const S *b, Index bk, Index bj, Index k, Index n, S *c, Index ldc,
           const S *bias, const S *h, const GemmOptions<S> &o) {
  Index j = 0;
  const auto hj = [&](Index col) { return h ? h + col * o.h_stride : nullptr; };
  for (; j + kTileCols <= n; j += kTileCols)
    tile<S, MP, kTileCols>(a, lda, b + j * bj, bk, bj, k, c + j * ldc, ldc, bias, hj(j), o);
  const S *b0 = b + j * bj;
  S *c0 = c + j * ldc;
  const S *h0 = hj(j);
  switch (n - j) {
    case 1: tile<S, MP, 1>(a, lda, b0, bk, bj, k, c0, ldc, bias, h0, o); break;
    case 2: tile<S, MP, 2>(a, lda, b0, bk, bj, k, c0, ldc, bias, h0, o); break;
    case 3: tile<S, MP, 3>(a, lda, b0, bk, bj, k, c0, ldc, bias, h0, o); break;
    case 4: tile<S, MP, 4>(a, lda, b0, bk, bj, k, c0, ldc, bias, h0, o); break;
    case 5: tile<S, MP, 5>(a, lda, b0, bk, bj, k, c0, ldc, bias, h0, o); break;
    default: break;
  }
}

template <class S>
void kernel_gemm(MatrixRef<S> &c, const ConstMatrixRef<S> &a, const ConstMatrixRef<S> &b, Op op_b,
                 const GemmOptions<S> &o) {
  constexpr int P = ei::packet_traits<S>::size;
  const Index m = c.rows(), n = c.cols(), k = a.cols();
  // Element (kk, j) of op(B): B(kk, j) or B(j, kk).
  const Index bk = op_b == Op::kNormal ? 1 : b.outerStride();
  const Index bj = op_b == Op::kNormal ? b.outerStride() : 1;
  const auto at = [&](const S *base, Index row) { return base ? base + row : nullptr; };
  // Strip by strip: A's strip (at most 64 x k) stays in L1 while the strip
  // sweeps across B, which is read once per strip from L2.
  Index i = 0;
  for (; i + kTilePackets * P <= m; i += kTilePackets * P)
    strip<S, kTilePackets>(a.data() + i, a.outerStride(), b.data(), bk, bj, k, n, c.data() + i,
                           c.outerStride(), at(o.row_bias, i), at(o.h, i), o);
  for (; i + 2 * P <= m; i += 2 * P)
    strip<S, 2>(a.data() + i, a.outerStride(), b.data(), bk, bj, k, n, c.data() + i, c.outerStride(),
                at(o.row_bias, i), at(o.h, i), o);
  for (; i < m; i += P)
    strip<S, 1>(a.data() + i, a.outerStride(), b.data(), bk, bj, k, n, c.data() + i, c.outerStride(),
                at(o.row_bias, i), at(o.h, i), o);
}

/** The epilogue as a separate pass over C (Eigen's path, and tanh for
 *  double, which Eigen 3.4 does not vectorise). */
template <class S>
void epilogue_pass(MatrixRef<S> &c, const GemmOptions<S> &o) {
  const auto h = [&] {
    return Eigen::Map<const Matrix<S>, 0, Eigen::OuterStride<>>(o.h, c.rows(), c.cols(),
                                                                Eigen::OuterStride<>(o.h_stride));
  };
  switch (o.epilogue) {
    case Epilogue::kNone: break;
    case Epilogue::kTanh: c.array() = c.array().tanh(); break;
    case Epilogue::kRelu: c.array() = c.array().max(S(0)); break;
    case Epilogue::kTanhGrad: c.array() *= S(1) - h().array().square(); break;
    case Epilogue::kReluGrad: c.array() = (h().array() > S(0)).select(c.array(), S(0)); break;
  }
}

template <class S>
void eigen_gemm(MatrixRef<S> &c, const ConstMatrixRef<S> &a, const ConstMatrixRef<S> &b, Op op_b,
                const GemmOptions<S> &o) {
  if (op_b == Op::kNormal) {
    if (o.accumulate)
      c.noalias() += a * b;
    else
      c.noalias() = a * b;
  } else {
    if (o.accumulate)
      c.noalias() += a * b.transpose();
    else
      c.noalias() = a * b.transpose();
  }
  if (o.row_bias != nullptr) c.colwise() += ConstVectorMap<S>(o.row_bias, c.rows());
  epilogue_pass(c, o);
}

}  // namespace

template <class S>
bool gemm_uses_kernel(Index m) {
  return kHaveKernel && m % ei::packet_traits<S>::size == 0;
}

template <class S>
void gemm(MatrixRef<S> c, const ConstMatrixRef<S> &a, const ConstMatrixRef<S> &b, Op op_b,
          const GemmOptions<S> &options) {
  eigen_assert(a.rows() == c.rows());
  eigen_assert(op_b == Op::kNormal ? (b.rows() == a.cols() && b.cols() == c.cols())
                                   : (b.cols() == a.cols() && b.rows() == c.cols()));
  eigen_assert((options.epilogue != Epilogue::kTanhGrad && options.epilogue != Epilogue::kReluGrad) ||
               options.h != nullptr);
  if (c.size() == 0) return;
  if constexpr (kHaveKernel) {
    // A single column (act()'s batch of one) goes to Eigen's GEMV: the
    // kernel's 64 x 1 tile is bound by FMA latency along k (act(): 1.36 vs
    // 1.06 us measured).
    if (gemm_uses_kernel<S>(c.rows()) && a.cols() > 0 && c.cols() > 1) {
      kernel_gemm(c, a, b, op_b, options);
      if (!std::is_same_v<S, float> && options.epilogue == Epilogue::kTanh) c.array() = c.array().tanh();
      return;
    }
  }
  eigen_gemm(c, a, b, op_b, options);
}

template <class S>
void transpose_into(MatrixRef<S> dst, const ConstMatrixRef<S> &src) {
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

template void gemm<float>(MatrixRef<float>, const ConstMatrixRef<float> &, const ConstMatrixRef<float> &, Op,
                          const GemmOptions<float> &);
template void gemm<double>(MatrixRef<double>, const ConstMatrixRef<double> &, const ConstMatrixRef<double> &,
                           Op, const GemmOptions<double> &);
template void transpose_into<float>(MatrixRef<float>, const ConstMatrixRef<float> &);
template void transpose_into<double>(MatrixRef<double>, const ConstMatrixRef<double> &);
template bool gemm_uses_kernel<float>(Index);
template bool gemm_uses_kernel<double>(Index);

}  // namespace aidrl::nn
