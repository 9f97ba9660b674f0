/**
 * @file make_table.hpp
 * One instruction set's KernelTable from its float and double vector
 * traits and its GEMM tile height (MP packets). Included, like
 * register_tile.hpp, once per ISA inside its namespace, after the kernels.
 * constexpr, so the table is constant-initialised: no code of the ISA runs
 * before the dispatcher has checked the CPU.
 */
// No include guard on purpose: included once per ISA, inside its namespace.

namespace {

template <class F, class D, int MP>
constexpr KernelTable make_table() {
  // Single-column products use 8-packet tiles (act()'s batch of one); the
  // transposes are AVX2's 8 x 8 and 4 x 4 blocks, which AVX-512F includes.
  return KernelTable{F::kSize,
                     D::kSize,
                     8,
                     4,
                     &register_blocked_gemm<F, MP, 8>,
                     &register_blocked_gemm<D, MP, 8>,
                     &transpose_float_8x8,
                     &transpose_double_4x4,
                     &row_sums<F>,
                     &row_sums<D>,
                     &adam_step<F>,
                     &adam_step<D>};
}

}  // namespace
