// What the fmu plugin's tests share: where the plugin, the CLI and the test
// FMUs are, a plugin host set up for one FMU with a private cache, and a
// manifest with an FMU as the plant.
#ifndef AIDRL_TESTS_FMU_TEST_FMU_SUPPORT_HPP
#define AIDRL_TESTS_FMU_TEST_FMU_SUPPORT_HPP

#include "support/files.hpp"
#include "test_fmus.hpp"

#include <aidrl/core/plugin_host.hpp>
#include <aidrl/plugin.h>

#include <memory>
#include <string>
#include <vector>

namespace fmu_test {

/** The built plugin (aidrl_fmu.so). */
std::string plugin_path();
/** The folder of the built plugins (for a Session's plugin_dirs). */
std::string plugin_dir();
/** The `aidrl` program. */
std::string cli_path();
/** The source tree. */
std::string source_dir();
/** A test FMU by name ("double_tank_cs2"). */
inline std::string fmu(const std::string &name) { return aidrl::test_fmus::fmu_path(name); }

/** A plugin host for the fmu plugin with path, the double tank's variables
 *  and a cache folder of its own (removed with the object). */
struct FmuHost {
  explicit FmuHost(const std::string &fmu_name, bool double_tank_variables = true);
  aidrl_test::TempDir cache{"fmu-cache"};
  aidrl::PluginHost host;
};

/** A plant instance with buffers sized from its info. */
class Plant {
 public:
  explicit Plant(aidrl::PluginHost &host);
  bool ok() const { return instance_.ok(); }
  const std::string &create_error() const { return instance_.error(); }
  aidrl_status create_status() const { return instance_.status(); }
  const aidrl_plant_info &info() const { return *instance_.api().info(instance_.get()); }
  std::string last_error() const { return instance_.last_error(); }
  aidrl_status reset(const std::vector<double> *x0 = nullptr, uint64_t seed = 1);
  aidrl_status step(const std::vector<double> &u);

  std::vector<double> x, y, u_applied;

 private:
  aidrl::PlantInstance instance_;
};

/** The manifest of examples/p_prior.toml with the FMU fmu_file as the plant
 *  (inputs u, output x2, states x1, x2, ranges [0, 10]), cache_dir cache
 *  and the shipped evaluation set; extra is appended to [plant]. */
std::string p_prior_manifest(const std::string &fmu_file, const std::string &cache,
                             const std::string &extra = "");

/** The first n episodes of the shipped evaluation set, written to dir. */
std::string small_eval_set(const std::string &dir, int n);

}  // namespace fmu_test

#endif  // AIDRL_TESTS_FMU_TEST_FMU_SUPPORT_HPP
