// aidrl_bench's C export figures (export_bench.hpp).
#include "export_bench.hpp"

#include <aidrl/core/c_export_build.hpp>
#include <aidrl/core/controller_export.hpp>
#include <aidrl/core/controller_model.hpp>
#include <aidrl/core/session.hpp>

#include <compiled_controller.hpp>

#include <stdlib.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <vector>

namespace aidrl_bench {
namespace {

/// Best-of-5 mean time of one step (ns) of the compiled export at library.
double step_ns(const std::string &library, int n) {
  aidrl::compiled_controller::CompiledController c(library, "aidrl_controller");
  std::vector<double> x(c.n_state(), 3.0), y(c.n_output(), 4.0), r(c.n_output(), 5.0), u(c.n_input());
  c.reset();
  double best = 1e30;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) {
      y[0] = 4.0 + 1e-6 * (i % 100);
      c.step(x.data(), y.data(), r.data(), u.data());
    }
    best = std::min(
        best, std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / n);
  }
  return best;
}

}  // namespace

void run_export_benchmark(const std::string &manifest_path, bool quick) {
  aidrl::Session session(aidrl::Manifest::load(manifest_path));
  const aidrl::ControllerModel model =
      aidrl::describe_controller(session.plant(), session.prior(), session.learner(), session.task(), {});
  char dir_template[] = "/tmp/aidrl-export-bench-XXXXXX";
  if (mkdtemp(dir_template) == nullptr) throw std::runtime_error("cannot make a temporary folder");
  const std::string dir = dir_template;
  aidrl::write_c_export(model, dir, "aidrl_controller");
  const aidrl::CExportBuild build = aidrl::build_c_export(dir, "aidrl_controller", dir);
  const std::string native = aidrl::build_c_export_native(dir, "aidrl_controller", dir);
  const int n = quick ? 1000 : 100000;
  std::printf("C export step (prior + policy, -O3, baseline x86-64): %.0f ns\n",
              step_ns(build.shared_object, n));
  std::printf("C export step (the same, -O3 -march=native): %.0f ns\n", step_ns(native, n));
  std::printf(
      "C export memory: stack %llu bytes, flash %llu bytes read-only (code and weights) + %llu data\n",
      static_cast<unsigned long long>(build.stack_bytes), static_cast<unsigned long long>(build.text_bytes),
      static_cast<unsigned long long>(build.data_bytes));
  std::filesystem::remove_all(dir);
}

}  // namespace aidrl_bench
