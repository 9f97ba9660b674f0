// The kernels for AVX-512F. Built with -mavx512f (libs/nn/CMakeLists.txt):
// call them only when the CPU has it (kernel_path.cpp checks). The GEMM
// uses 512-bit packets and a 4 x 6 tile; the transposes are AVX2's 8 x 8
// (4 x 4) blocks, which AVX-512F includes.
#include <immintrin.h>

#include "kernels/kernel_table.hpp"

namespace aidrl::nn::kernels {
namespace avx512 {

#include "kernels/avx2_vectors.hpp"
#include "kernels/elementwise.hpp"
#include "kernels/register_tile.hpp"

namespace {

struct Avx512Float {
  using Scalar = float;
  using Packet = __m512;
  static constexpr int kSize = 16;
  static constexpr bool kHasTanh = true;
  static Packet load(const float *p) { return _mm512_loadu_ps(p); }
  static void store(float *p, Packet v) { _mm512_storeu_ps(p, v); }
  static Packet set1(float x) { return _mm512_set1_ps(x); }
  static Packet zero() { return _mm512_setzero_ps(); }
  static Packet add(Packet a, Packet b) { return _mm512_add_ps(a, b); }
  static Packet sub(Packet a, Packet b) { return _mm512_sub_ps(a, b); }
  static Packet mul(Packet a, Packet b) { return _mm512_mul_ps(a, b); }
  static Packet fmadd(Packet a, Packet b, Packet c) { return _mm512_fmadd_ps(a, b, c); }
  static Packet div(Packet a, Packet b) { return _mm512_div_ps(a, b); }
  static Packet sqrt(Packet a) { return _mm512_sqrt_ps(a); }
  static Packet max(Packet a, Packet b) { return _mm512_max_ps(b, a); }  // Eigen's operand order
  static Packet min(Packet a, Packet b) { return _mm512_min_ps(b, a); }
  static Packet keep_where_positive(Packet v, Packet h) {
    return _mm512_maskz_mov_ps(_mm512_cmp_ps_mask(_mm512_setzero_ps(), h, _CMP_LT_OQ), v);
  }
  /** Avx2Float::tanh on 16 lanes (Eigen's generic_fast_tanh_float with FMA). */
  static Packet tanh(Packet a) {
    const Packet x = max(min(a, set1(7.99881172180175781f)), set1(-7.99881172180175781f));
    const __mmask16 tiny = _mm512_cmp_ps_mask(_mm512_abs_ps(a), set1(0.0004f), _CMP_LT_OQ);
    const Packet x2 = mul(x, x);
    Packet p = fmadd(x2, set1(-2.76076847742355e-16f), set1(2.00018790482477e-13f));
    p = fmadd(x2, p, set1(-8.60467152213735e-11f));
    p = fmadd(x2, p, set1(5.12229709037114e-08f));
    p = fmadd(x2, p, set1(1.48572235717979e-05f));
    p = fmadd(x2, p, set1(6.37261928875436e-04f));
    p = fmadd(x2, p, set1(4.89352455891786e-03f));
    p = mul(x, p);
    Packet q = fmadd(x2, set1(1.19825839466702e-06f), set1(1.18534705686654e-04f));
    q = fmadd(x2, q, set1(2.26843463243900e-03f));
    q = fmadd(x2, q, set1(4.89352518554385e-03f));
    return _mm512_mask_blend_ps(tiny, _mm512_div_ps(p, q), x);
  }
};

struct Avx512Double {
  using Scalar = double;
  using Packet = __m512d;
  static constexpr int kSize = 8;
  static constexpr bool kHasTanh = false;
  static Packet load(const double *p) { return _mm512_loadu_pd(p); }
  static void store(double *p, Packet v) { _mm512_storeu_pd(p, v); }
  static Packet set1(double x) { return _mm512_set1_pd(x); }
  static Packet zero() { return _mm512_setzero_pd(); }
  static Packet add(Packet a, Packet b) { return _mm512_add_pd(a, b); }
  static Packet sub(Packet a, Packet b) { return _mm512_sub_pd(a, b); }
  static Packet mul(Packet a, Packet b) { return _mm512_mul_pd(a, b); }
  static Packet fmadd(Packet a, Packet b, Packet c) { return _mm512_fmadd_pd(a, b, c); }
  static Packet div(Packet a, Packet b) { return _mm512_div_pd(a, b); }
  static Packet sqrt(Packet a) { return _mm512_sqrt_pd(a); }
  static Packet max(Packet a, Packet b) { return _mm512_max_pd(b, a); }
  static Packet keep_where_positive(Packet v, Packet h) {
    return _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(_mm512_setzero_pd(), h, _CMP_LT_OQ), v);
  }
  static Packet tanh(Packet a) { return a; }  // never called: kHasTanh is false
};

void gemm_f32(const GemmArgs<float> &g) { register_blocked_gemm<Avx512Float, 4, 8>(g); }
void gemm_f64(const GemmArgs<double> &g) { register_blocked_gemm<Avx512Double, 4, 8>(g); }

}  // namespace
}  // namespace avx512

const KernelTable &avx512_table() {
  static const KernelTable table{avx512::Avx512Float::kSize,
                                 avx512::Avx512Double::kSize,
                                 8,
                                 4,
                                 &avx512::gemm_f32,
                                 &avx512::gemm_f64,
                                 &avx512::transpose_float_8x8,
                                 &avx512::transpose_double_4x4,
                                 &avx512::row_sums<avx512::Avx512Float>,
                                 &avx512::row_sums<avx512::Avx512Double>,
                                 &avx512::adam_step<avx512::Avx512Float>,
                                 &avx512::adam_step<avx512::Avx512Double>};
  return table;
}

}  // namespace aidrl::nn::kernels
