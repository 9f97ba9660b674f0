/**
 * @file log_kernel_path.hpp
 * How a learner plugin tells the host which kernel path its products use.
 */
#ifndef AIDRL_NN_LOG_KERNEL_PATH_HPP
#define AIDRL_NN_LOG_KERNEL_PATH_HPP

#include <aidrl/sdk/params.hpp>

#include "nn/kernel_path.hpp"

namespace aidrl::nn {

/** Logs the path and why it was chosen through the host: at debug level,
 *  or as a warning when AIDRL_KERNEL asked for something that could not be
 *  honoured (so a forced comparison does not silently run the wrong path). */
inline void log_kernel_path(const aidrl::sdk::Params &params) {
  params.log(kernel_path_request_refused() ? AIDRL_LOG_WARNING : AIDRL_LOG_DEBUG,
             "GEMM kernel path " + kernel_path_reason());
}

}  // namespace aidrl::nn

#endif  // AIDRL_NN_LOG_KERNEL_PATH_HPP
