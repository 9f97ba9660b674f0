// Shared helpers of the fmu plugin's tests.
#include "test_fmu_support.hpp"

#include <fstream>
#include <sstream>

namespace fmu_test {

std::string plugin_path() { return AIDRL_FMU_PLUGIN; }
std::string plugin_dir() { return AIDRL_FMU_PLUGIN_DIR; }
std::string cli_path() { return AIDRL_TEST_CLI; }
std::string source_dir() { return AIDRL_SOURCE_DIR; }

FmuHost::FmuHost(const std::string &fmu_name, bool double_tank_variables) : host(plugin_path()) {
  host.set("path", fmu(fmu_name));
  host.set("cache_dir", cache.path());
  if (!double_tank_variables) return;
  host.set("inputs", "u");
  host.set("outputs", "x2");
  host.set("states", "x1, x2");
}

Plant::Plant(aidrl::PluginHost &host) : instance_(host.create_plant()) {
  if (!instance_.ok()) return;
  x.assign(info().n_state, -1.0);
  y.assign(info().n_output, -1.0);
  u_applied.assign(info().n_input, -1.0);
}

aidrl_status Plant::reset(const std::vector<double> *x0, uint64_t seed) {
  return instance_.api().reset(instance_.get(), seed, x0 != nullptr ? x0->data() : nullptr,
                               x0 != nullptr ? static_cast<uint32_t>(x0->size()) : 0, x.data(), y.data());
}

aidrl_status Plant::step(const std::vector<double> &u) {
  return instance_.api().step(instance_.get(), u.data(), static_cast<uint32_t>(u.size()), x.data(), y.data(),
                              u_applied.data());
}

std::string p_prior_manifest(const std::string &fmu_file, const std::string &cache,
                             const std::string &extra) {
  return "[plant]\nplugin = \"fmu\"\npath = \"" + fmu_file + "\"\ninputs = \"u\"\noutputs = \"x2\"\n" +
         "states = \"x1, x2\"\nstate_min = [0, 0]\nstate_max = [10, 10]\noutput_min = [0]\noutput_max = [10]\n" +
         "cache_dir = \"" + cache + "\"\n" + extra +
         "\n[prior]\nplugin = \"p_controller\"\nkp = 2.0\nu0 = 5.0\n\n[task]\nepisode_steps = 200\n\n"
         "[evaluation]\nepisodes = \"" +
         source_dir() + "/examples/data/double_tank_eval_episodes.csv\"\n";
}

std::string small_eval_set(const std::string &dir, int n) {
  std::ifstream in(source_dir() + "/examples/data/double_tank_eval_episodes.csv");
  std::ostringstream out;
  std::string line;
  for (int i = 0; i <= n && std::getline(in, line); ++i) out << line << "\n";
  const std::string path = dir + "/eval_small.csv";
  std::ofstream(path) << out.str();
  return path;
}

}  // namespace fmu_test
