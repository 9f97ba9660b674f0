/**
 * @file kernel_path.hpp
 * Which instruction set the GEMM and transpose kernels run on, chosen at
 * run time.
 *
 * The library is built for baseline x86-64, so one binary runs on every
 * x86-64 CPU; the hot kernels are compiled three times (AVX-512, AVX2 + FMA,
 * and generic: Eigen's own product for baseline x86-64) and the first use
 * picks the widest one the CPU (and the operating system) supports. The
 * environment variable AIDRL_KERNEL=avx512|avx2|generic|auto forces a path,
 * for tests, valgrind (which has no AVX-512) and comparisons; a path the CPU
 * lacks, or a value that is not one of these, falls back to the best path
 * and says so in kernel_path_reason(), which the learner plugins log.
 */
#ifndef AIDRL_NN_KERNEL_PATH_HPP
#define AIDRL_NN_KERNEL_PATH_HPP

#include <string>

namespace aidrl::nn {

/** The instruction-set paths of the kernels, narrowest first. */
enum class KernelPath {
  kGeneric,  ///< Eigen's product, compiled for baseline x86-64 (SSE2)
  kAvx2,     ///< the register-blocked kernel on AVX2 + FMA (16 registers)
  kAvx512,   ///< the register-blocked kernel on AVX-512F (32 registers)
};

/** Every path, narrowest first. */
inline constexpr KernelPath kKernelPaths[] = {KernelPath::kGeneric, KernelPath::kAvx2, KernelPath::kAvx512};

/** "generic", "avx2" or "avx512": the names AIDRL_KERNEL takes. */
const char *kernel_path_name(KernelPath path);

/** True when this CPU and OS can run the path (generic always can). */
bool cpu_supports(KernelPath path);

/** The widest path this CPU supports. */
KernelPath best_kernel_path();

/** The path in use. The first call reads AIDRL_KERNEL; later calls return
 *  what it chose or what use_kernel_path() set. */
KernelPath kernel_path();

/** Why kernel_path() is what it is, in one line, e.g. "avx2: the widest
 *  this CPU supports" or "avx2: AIDRL_KERNEL=avx512 asks for a path this CPU
 *  lacks". */
std::string kernel_path_reason();

/** True when AIDRL_KERNEL holds something that could not be honoured (an
 *  unknown name, or a path the CPU lacks): worth a warning. */
bool kernel_path_request_refused();

/** Switches every later product to `path` (tests and benchmarks compare
 *  paths in one process). Returns false, and changes nothing, when the CPU
 *  lacks it. Not for use while another thread runs products. */
bool use_kernel_path(KernelPath path);

}  // namespace aidrl::nn

#endif  // AIDRL_NN_KERNEL_PATH_HPP
