// The kernel path a no-allocation test needs. The guarantee is the
// kernels': the generic path (Eigen's product, also under
// AIDRL_KERNEL=generic) puts its packing blocks on the heap above 128 KB.
#ifndef AIDRL_TESTS_SUPPORT_WIDEST_KERNEL_PATH_HPP
#define AIDRL_TESTS_SUPPORT_WIDEST_KERNEL_PATH_HPP

#include "nn/kernel_path.hpp"

namespace aidrl_test {

/** Switches to the widest kernel path the CPU has, whatever AIDRL_KERNEL
 *  says; false when that is the generic path (nothing to check then). */
inline bool use_widest_kernel_path() {
  return aidrl::nn::use_kernel_path(aidrl::nn::best_kernel_path()) &&
         aidrl::nn::kernel_path() != aidrl::nn::KernelPath::kGeneric;
}

}  // namespace aidrl_test

#endif
