// The dispatcher's view of the chosen path, for gemm.cpp.
#ifndef AIDRL_NN_KERNEL_DISPATCH_HPP
#define AIDRL_NN_KERNEL_DISPATCH_HPP

#include "kernels/kernel_table.hpp"

namespace aidrl::nn {

/** The kernels of the chosen path, or null for the generic path (Eigen).
 *  Cheap after the first call (one atomic load). */
const kernels::KernelTable *active_kernels();

}  // namespace aidrl::nn

#endif  // AIDRL_NN_KERNEL_DISPATCH_HPP
