// The C export's step time (aidrl export --format c), printed by aidrl_bench.
#pragma once

#include <string>

namespace aidrl_bench {

/// Exports the manifest's controller (untrained learner: the same network
/// shape and so the same cost as a trained one) to C, compiles it for
/// baseline x86-64 and for this CPU, and prints the time of one step of
/// each, the stack bound and the flash.
void run_export_benchmark(const std::string &manifest_path, bool quick);

}  // namespace aidrl_bench
