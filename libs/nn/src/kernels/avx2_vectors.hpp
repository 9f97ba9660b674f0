/**
 * @file avx2_vectors.hpp
 * AVX2 + FMA vector traits for register_tile.hpp and elementwise.hpp, and
 * the in-register block transposes. Included by gemm_avx2.cpp and (for the
 * transposes) gemm_avx512.cpp, each inside its own namespace; needs
 * <immintrin.h> and kernel_table.hpp first.
 */
// No include guard on purpose: included once per ISA, inside its namespace.

namespace {

struct Avx2Float {
  using Scalar = float;
  using Packet = __m256;
  static constexpr int kSize = 8;
  static Packet load(const float *p) { return _mm256_loadu_ps(p); }
  static void store(float *p, Packet v) { _mm256_storeu_ps(p, v); }
  static Packet set1(float x) { return _mm256_set1_ps(x); }
  static Packet zero() { return _mm256_setzero_ps(); }
  static Packet add(Packet a, Packet b) { return _mm256_add_ps(a, b); }
  static Packet sub(Packet a, Packet b) { return _mm256_sub_ps(a, b); }
  static Packet mul(Packet a, Packet b) { return _mm256_mul_ps(a, b); }
  static Packet fmadd(Packet a, Packet b, Packet c) { return _mm256_fmadd_ps(a, b, c); }
  static Packet div(Packet a, Packet b) { return _mm256_div_ps(a, b); }
  static Packet sqrt(Packet a) { return _mm256_sqrt_ps(a); }
  // Operand order as Eigen's pmax/pmin, so NaNs propagate the same way.
  static Packet max(Packet a, Packet b) { return _mm256_max_ps(b, a); }
  static Packet min(Packet a, Packet b) { return _mm256_min_ps(b, a); }
  static Packet abs(Packet a) { return _mm256_and_ps(a, _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff))); }
  /** a < b ? if_less : otherwise, lane by lane (ordered: false for NaN). */
  static Packet select_less(Packet a, Packet b, Packet if_less, Packet otherwise) {
    return _mm256_blendv_ps(otherwise, if_less, _mm256_cmp_ps(a, b, _CMP_LT_OQ));
  }
};

struct Avx2Double {
  using Scalar = double;
  using Packet = __m256d;
  static constexpr int kSize = 4;
  static Packet load(const double *p) { return _mm256_loadu_pd(p); }
  static void store(double *p, Packet v) { _mm256_storeu_pd(p, v); }
  static Packet set1(double x) { return _mm256_set1_pd(x); }
  static Packet zero() { return _mm256_setzero_pd(); }
  static Packet add(Packet a, Packet b) { return _mm256_add_pd(a, b); }
  static Packet sub(Packet a, Packet b) { return _mm256_sub_pd(a, b); }
  static Packet mul(Packet a, Packet b) { return _mm256_mul_pd(a, b); }
  static Packet fmadd(Packet a, Packet b, Packet c) { return _mm256_fmadd_pd(a, b, c); }
  static Packet div(Packet a, Packet b) { return _mm256_div_pd(a, b); }
  static Packet sqrt(Packet a) { return _mm256_sqrt_pd(a); }
  static Packet max(Packet a, Packet b) { return _mm256_max_pd(b, a); }
  static Packet select_less(Packet a, Packet b, Packet if_less, Packet otherwise) {
    return _mm256_blendv_pd(otherwise, if_less, _mm256_cmp_pd(a, b, _CMP_LT_OQ));
  }
};

/** dst = src^T, 8 x 8 float blocks transposed in registers (Eigen's generic
 *  transposed copy runs at about a quarter of this speed: 4.8 against 1.2 us
 *  for 128 x 128 floats). */
void transpose_float_8x8(const float *src, Index rows, Index cols, Index src_stride, float *dst,
                         Index dst_stride) {
  for (Index j = 0; j < cols; j += 8)
    for (Index i = 0; i < rows; i += 8) {
      __m256 r[8], t[8];
      for (int q = 0; q < 8; ++q) r[q] = _mm256_loadu_ps(src + (j + q) * src_stride + i);
      for (int q = 0; q < 8; q += 2) {
        t[q] = _mm256_unpacklo_ps(r[q], r[q + 1]);
        t[q + 1] = _mm256_unpackhi_ps(r[q], r[q + 1]);
      }
      for (int q = 0; q < 8; q += 4) {
        r[q] = _mm256_shuffle_ps(t[q], t[q + 2], _MM_SHUFFLE(1, 0, 1, 0));
        r[q + 1] = _mm256_shuffle_ps(t[q], t[q + 2], _MM_SHUFFLE(3, 2, 3, 2));
        r[q + 2] = _mm256_shuffle_ps(t[q + 1], t[q + 3], _MM_SHUFFLE(1, 0, 1, 0));
        r[q + 3] = _mm256_shuffle_ps(t[q + 1], t[q + 3], _MM_SHUFFLE(3, 2, 3, 2));
      }
      for (int q = 0; q < 4; ++q) {
        t[q] = _mm256_permute2f128_ps(r[q], r[q + 4], 0x20);
        t[q + 4] = _mm256_permute2f128_ps(r[q], r[q + 4], 0x31);
      }
      for (int q = 0; q < 8; ++q) _mm256_storeu_ps(dst + (i + q) * dst_stride + j, t[q]);
    }
}

/** dst = src^T in 4 x 4 double blocks. */
void transpose_double_4x4(const double *src, Index rows, Index cols, Index src_stride, double *dst,
                          Index dst_stride) {
  for (Index j = 0; j < cols; j += 4)
    for (Index i = 0; i < rows; i += 4) {
      __m256d r[4], t[4];
      for (int q = 0; q < 4; ++q) r[q] = _mm256_loadu_pd(src + (j + q) * src_stride + i);
      t[0] = _mm256_unpacklo_pd(r[0], r[1]);
      t[1] = _mm256_unpackhi_pd(r[0], r[1]);
      t[2] = _mm256_unpacklo_pd(r[2], r[3]);
      t[3] = _mm256_unpackhi_pd(r[2], r[3]);
      r[0] = _mm256_permute2f128_pd(t[0], t[2], 0x20);
      r[1] = _mm256_permute2f128_pd(t[1], t[3], 0x20);
      r[2] = _mm256_permute2f128_pd(t[0], t[2], 0x31);
      r[3] = _mm256_permute2f128_pd(t[1], t[3], 0x31);
      for (int q = 0; q < 4; ++q) _mm256_storeu_pd(dst + (i + q) * dst_stride + j, r[q]);
    }
}

}  // namespace
