// The kernels for AVX2 + FMA. Built with -mavx2 -mfma (libs/nn/CMakeLists.txt):
// call them only when the CPU has both (kernel_path.cpp checks).
#include <immintrin.h>

#include "kernels/kernel_table.hpp"

namespace aidrl::nn::kernels {
namespace avx2 {

#include "kernels/avx2_vectors.hpp"
#include "kernels/elementwise.hpp"
#include "kernels/register_tile.hpp"

// After the kernels it takes the addresses of.
#include "kernels/make_table.hpp"

}  // namespace avx2

const KernelTable &avx2_table() {
  // 2 x 6 tiles: 12 accumulators, 2 A packets and the broadcast in the 16 registers.
  static constexpr KernelTable table = avx2::make_table<avx2::Avx2Float, avx2::Avx2Double, 2>();
  return table;
}

}  // namespace aidrl::nn::kernels
