/**
 * @file register_tile.hpp
 * The register-blocked GEMM and the block transpose, generic in a vector
 * type. Each instruction-set translation unit includes this file inside a
 * namespace of its own (so nothing here can be merged with another ISA's
 * copy), after <immintrin.h> and kernel_table.hpp, and instantiates it with
 * its vector traits V:
 *
 *   V::Scalar, V::Packet, V::kSize (elements per packet); load, store
 *   (unaligned), set1, zero, add, sub, mul, div, fmadd(a, b, c) = a * b + c,
 *   max, select_less(a, b, x, y) = a < b ? x : y, and for float also min
 *   and abs (for the tanh).
 *
 * The tile: MP packets of rows times kTileCols columns of C held in
 * registers while k runs, A's column packets streamed, B's elements
 * broadcast. AVX-512: 4 x 6 = 24 accumulators + 4 A packets fit the 32
 * registers (measured on an AVX-512 EPYC, 128 x 128 x 256 floats: 4 x 4
 * 177 GFLOP/s, 4 x 5 and 4 x 6 230, 4 x 7 228). AVX2: 2 x 6 = 12
 * accumulators + 2 A packets + the broadcast fit the 16 registers (AVX2
 * EPYC, 256 x 256 x 256 floats: 2 x 6 86 GFLOP/s, 1 x 8 67, 3 x 4 62,
 * 2 x 4 53; Eigen's product 48).
 */
// No include guard on purpose: included once per ISA, inside its namespace.

namespace {

constexpr int kTileCols = 6;

/** Eigen 3.4's generic_fast_tanh_float as it compiles with FMA: its clamp,
 *  its rational approximation coefficient for coefficient, and x itself
 *  below 0.0004. Float only (Eigen 3.4 has no packet tanh for double
 *  either: gemm.cpp applies Eigen's afterwards). */
template <class V>
__attribute__((always_inline)) inline typename V::Packet fast_tanh(typename V::Packet a) {
  using Packet = typename V::Packet;
  const Packet x = V::max(V::min(a, V::set1(7.99881172180175781f)), V::set1(-7.99881172180175781f));
  const Packet x2 = V::mul(x, x);
  Packet p = V::fmadd(x2, V::set1(-2.76076847742355e-16f), V::set1(2.00018790482477e-13f));
  p = V::fmadd(x2, p, V::set1(-8.60467152213735e-11f));
  p = V::fmadd(x2, p, V::set1(5.12229709037114e-08f));
  p = V::fmadd(x2, p, V::set1(1.48572235717979e-05f));
  p = V::fmadd(x2, p, V::set1(6.37261928875436e-04f));
  p = V::fmadd(x2, p, V::set1(4.89352455891786e-03f));
  p = V::mul(x, p);
  Packet q = V::fmadd(x2, V::set1(1.19825839466702e-06f), V::set1(1.18534705686654e-04f));
  q = V::fmadd(x2, q, V::set1(2.26843463243900e-03f));
  q = V::fmadd(x2, q, V::set1(4.89352518554385e-03f));
  return V::select_less(V::abs(a), V::set1(0.0004f), x, V::div(p, q));
}

/** The store of one result packet: bias, accumulation, epilogue. h points
 *  at the same element of H as out does of C. */
template <class V>
__attribute__((always_inline)) inline void store_result(typename V::Scalar *out, typename V::Packet v,
                                                        const typename V::Scalar *bias,
                                                        const typename V::Scalar *h,
                                                        const GemmArgs<typename V::Scalar> &g) {
  using S = typename V::Scalar;
  if (bias != nullptr) v = V::add(v, V::load(bias));
  if (g.accumulate) v = V::add(v, V::load(out));
  switch (g.epilogue) {
    case Epilogue::kNone: break;
    case Epilogue::kTanh:
      if constexpr (sizeof(S) == sizeof(float)) v = fast_tanh<V>(v);
      break;
    case Epilogue::kRelu: v = V::max(v, V::zero()); break;
    case Epilogue::kTanhGrad: {
      const typename V::Packet hv = V::load(h);
      v = V::mul(v, V::sub(V::set1(S(1)), V::mul(hv, hv)));
      break;
    }
    case Epilogue::kReluGrad: v = V::select_less(V::zero(), V::load(h), v, V::zero()); break;
  }
  V::store(out, v);
}

/** C[row : row + MP*P, col : col + NC] through store_result(). Fully
 *  unrolled over the tile so the accumulators stay in registers. */
template <class V, int MP, int NC>
__attribute__((always_inline)) inline void tile(const GemmArgs<typename V::Scalar> &g, Index row, Index col) {
  using Packet = typename V::Packet;
  constexpr int P = V::kSize;
  const auto *__restrict a = g.a + row;
  const auto *__restrict b = g.b + col * g.bj;
  Packet acc[MP][NC];
#pragma GCC unroll 8
  for (int j = 0; j < NC; ++j)
#pragma GCC unroll 8
    for (int i = 0; i < MP; ++i) acc[i][j] = V::zero();
  for (Index kk = 0; kk < g.k; ++kk) {
    Packet av[MP];
#pragma GCC unroll 8
    for (int i = 0; i < MP; ++i) av[i] = V::load(a + kk * g.lda + i * P);
#pragma GCC unroll 8
    for (int j = 0; j < NC; ++j) {
      const Packet bv = V::set1(b[kk * g.bk + j * g.bj]);
#pragma GCC unroll 8
      for (int i = 0; i < MP; ++i) acc[i][j] = V::fmadd(av[i], bv, acc[i][j]);
    }
  }
#pragma GCC unroll 8
  for (int j = 0; j < NC; ++j)
#pragma GCC unroll 8
    for (int i = 0; i < MP; ++i) {
      const Index r = row + i * P, cc = col + j;
      store_result<V>(g.c + cc * g.ldc + r, acc[i][j], g.row_bias ? g.row_bias + r : nullptr,
                      g.h ? g.h + cc * g.h_stride + r : nullptr, g);
    }
}

/** A strip of MP*P rows of C across all n columns: full tiles, then one
 *  narrower tile for the remaining n % kTileCols columns. */
template <class V, int MP>
void strip(const GemmArgs<typename V::Scalar> &g, Index row) {
  Index j = 0;
  for (; j + kTileCols <= g.n; j += kTileCols) tile<V, MP, kTileCols>(g, row, j);
  switch (g.n - j) {
    case 1: tile<V, MP, 1>(g, row, j); break;
    case 2: tile<V, MP, 2>(g, row, j); break;
    case 3: tile<V, MP, 3>(g, row, j); break;
    case 4: tile<V, MP, 4>(g, row, j); break;
    case 5: tile<V, MP, 5>(g, row, j); break;
    default: break;
  }
}

/** A single column of C (a batch of one: act()), from row i on, in
 *  single-column tiles of MP packets, then halving. One column leaves the
 *  registers for more row packets, and more independent accumulators are
 *  what hides the FMA latency along k. */
template <class V, int MP>
void gemv_from(const GemmArgs<typename V::Scalar> &g, Index i) {
  for (; i + MP * V::kSize <= g.m; i += MP * V::kSize) tile<V, MP, 1>(g, i, 0);
  if constexpr (MP > 1) gemv_from<V, MP / 2>(g, i);
}

/** Strip by strip: A's strip (at most MP*P x k) stays in L1 while the strip
 *  sweeps across B, which is read once per strip from L2. A single column
 *  goes to gemv_from with GEMV_MP packets per tile. */
template <class V, int MP, int GEMV_MP>
void register_blocked_gemm(const GemmArgs<typename V::Scalar> &g) {
  constexpr int P = V::kSize;
  if (g.n == 1) return gemv_from<V, GEMV_MP>(g, 0);
  Index i = 0;
  for (; i + MP * P <= g.m; i += MP * P) strip<V, MP>(g, i);
  if constexpr (MP > 2)
    for (; i + 2 * P <= g.m; i += 2 * P) strip<V, 2>(g, i);
  for (; i < g.m; i += P) strip<V, 1>(g, i);
}

}  // namespace
