// aidrl_bench's FMU plant figures (fmu_bench.hpp).
#include "fmu_bench.hpp"

#include <aidrl/core/session.hpp>

#include <stdlib.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <vector>

namespace aidrl_bench {
namespace {

/// Best-of-5 mean time of one step (us) of the plant a [plant] section makes.
double step_us(const std::string &plant_section, int n) {
  aidrl::Session session(aidrl::Manifest::parse(plant_section, "<bench>", "."));
  aidrl::Plant &plant = session.plant();
  std::vector<double> x0{1.0, 1.0}, x(2), y(plant.info().n_output), ua(1), u{2.2};
  plant.reset(1, x0.data(), x.data(), y.data());
  double best = 1e30;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) plant.step(u.data(), x.data(), y.data(), ua.data());
    best = std::min(
        best, std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / n);
  }
  return best;
}

}  // namespace

void run_fmu_benchmark(const std::string &fmu_dir, bool quick) {
  const int n = quick ? 1000 : 100000;
  char cache_template[] = "/tmp/aidrl-fmu-bench-XXXXXX";
  if (mkdtemp(cache_template) == nullptr) throw std::runtime_error("cannot make a temporary folder");
  const std::string cache = cache_template;
  const double native = step_us("[plant]\nplugin = \"double_tank\"\n", n);
  std::printf("plant step, native double_tank: %.3f us\n", native);
  for (const char *name : {"double_tank_cs2", "double_tank_cs3", "double_tank_me2"}) {
    const std::string section =
        "[plant]\nplugin = \"fmu\"\npath = \"" + fmu_dir + "/" + name +
        ".fmu\"\ninputs = \"u\"\noutputs = \"x2\"\nstates = \"x1, x2\"\n"
        "state_min = [0, 0]\nstate_max = [10, 10]\noutput_min = [0]\noutput_max = [10]\n"
        "cache_dir = \"" +
        cache + "\"\n";
    const double us = step_us(section, n);
    std::printf("plant step, fmu %s: %.3f us (%.2fx the native plugin)\n", name, us, us / native);
  }
  std::filesystem::remove_all(cache);
}

}  // namespace aidrl_bench
