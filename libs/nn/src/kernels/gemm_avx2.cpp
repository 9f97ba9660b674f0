// The kernels for AVX2 + FMA. Built with -mavx2 -mfma (libs/nn/CMakeLists.txt):
// call them only when the CPU has both (kernel_path.cpp checks).
#include <immintrin.h>

#include "kernels/kernel_table.hpp"

namespace aidrl::nn::kernels {
namespace avx2 {

#include "kernels/avx2_vectors.hpp"
#include "kernels/elementwise.hpp"
#include "kernels/register_tile.hpp"

namespace {

void gemm_f32(const GemmArgs<float> &g) { register_blocked_gemm<Avx2Float, 2, 8>(g); }
void gemm_f64(const GemmArgs<double> &g) { register_blocked_gemm<Avx2Double, 2, 8>(g); }

}  // namespace
}  // namespace avx2

const KernelTable &avx2_table() {
  static const KernelTable table{avx2::Avx2Float::kSize,
                                 avx2::Avx2Double::kSize,
                                 8,
                                 4,
                                 &avx2::gemm_f32,
                                 &avx2::gemm_f64,
                                 &avx2::transpose_float_8x8,
                                 &avx2::transpose_double_4x4,
                                 &avx2::row_sums<avx2::Avx2Float>,
                                 &avx2::row_sums<avx2::Avx2Double>,
                                 &avx2::adam_step<avx2::Avx2Float>,
                                 &avx2::adam_step<avx2::Avx2Double>};
  return table;
}

}  // namespace aidrl::nn::kernels
