// The off-policy section of aidrl_bench: env steps per second of residual
// SAC and TD3 at one gradient step per env step, the time of one gradient
// step, and the floor both would have at the GEMM rate measured here.
#pragma once

#include <string>

namespace aidrl_bench {

/** Prints the figures; source_dir holds examples/. Throws on a failed run. */
void run_offpolicy_benchmarks(const std::string &source_dir, bool quick);

}  // namespace aidrl_bench
