// The dispatcher's view of the chosen path, for gemm.cpp.
#ifndef AIDRL_NN_KERNEL_DISPATCH_HPP
#define AIDRL_NN_KERNEL_DISPATCH_HPP

#include "kernels/kernel_table.hpp"

namespace aidrl::nn {

/** The kernels of the chosen path, or null for the generic path (Eigen).
 *  Cheap after the first call (one atomic load). */
const kernels::KernelTable *active_kernels();

/** The kernels every pass of the library uses: active_kernels(), or none
 *  at all in a build with AIDRL_NN_EIGEN_GEMM (the benchmark's all-Eigen
 *  comparison). */
inline const kernels::KernelTable *kernels_in_use() {
#ifdef AIDRL_NN_EIGEN_GEMM
  return nullptr;
#else
  return active_kernels();
#endif
}

}  // namespace aidrl::nn

#endif  // AIDRL_NN_KERNEL_DISPATCH_HPP
