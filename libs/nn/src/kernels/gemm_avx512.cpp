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

// After the kernels it takes the addresses of.
#include "kernels/make_table.hpp"

namespace {

struct Avx512Float {
  using Scalar = float;
  using Packet = __m512;
  static constexpr int kSize = 16;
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
  static Packet abs(Packet a) { return _mm512_abs_ps(a); }
  static Packet select_less(Packet a, Packet b, Packet if_less, Packet otherwise) {
    return _mm512_mask_blend_ps(_mm512_cmp_ps_mask(a, b, _CMP_LT_OQ), otherwise, if_less);
  }
};

struct Avx512Double {
  using Scalar = double;
  using Packet = __m512d;
  static constexpr int kSize = 8;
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
  static Packet select_less(Packet a, Packet b, Packet if_less, Packet otherwise) {
    return _mm512_mask_blend_pd(_mm512_cmp_pd_mask(a, b, _CMP_LT_OQ), otherwise, if_less);
  }
};

}  // namespace
}  // namespace avx512

const KernelTable &avx512_table() {
  // 4 x 6 tiles: 24 accumulators and 4 A packets in the 32 registers.
  static constexpr KernelTable table = avx512::make_table<avx512::Avx512Float, avx512::Avx512Double, 4>();
  return table;
}

}  // namespace aidrl::nn::kernels
