// The fmu plant's step against the native double_tank, printed by aidrl_bench.
#pragma once

#include <string>

namespace aidrl_bench {

/// Times one plant step of the double tank as the native plugin and as
/// each test FMU in fmu_dir (FMI 2.0 CS and ME, FMI 3.0 CS), through the
/// core's Plant, as training drives it.
void run_fmu_benchmark(const std::string &fmu_dir, bool quick);

}  // namespace aidrl_bench
