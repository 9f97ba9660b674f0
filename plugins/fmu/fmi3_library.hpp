/**
 * @file fmi3_library.hpp
 * An FMI 3.0 co-simulation FMU's binary with the functions aidrl calls,
 * and one instance of it: instantiation with the log callback, fmi3Reset
 * (or free and instantiate again) between episodes, initialisation with
 * start values, and fmi3SetFloat64 / fmi3GetFloat64.
 */
#ifndef AIDRL_FMU_FMI3_LIBRARY_HPP
#define AIDRL_FMU_FMI3_LIBRARY_HPP

#include "fmi/aidrl_fmi3.h"
#include "fmu_binary.hpp"
#include "fmu_simulation.hpp"

#include <memory>
#include <string>
#include <vector>

namespace aidrl::fmu {

/** The FMI 3.0 co-simulation functions aidrl calls. */
struct Fmi3Api {
  fmi3GetVersionTYPE *get_version = nullptr;
  fmi3InstantiateCoSimulationTYPE *instantiate = nullptr;
  fmi3FreeInstanceTYPE *free_instance = nullptr;
  fmi3EnterInitializationModeTYPE *enter_initialization_mode = nullptr;
  fmi3ExitInitializationModeTYPE *exit_initialization_mode = nullptr;
  fmi3ResetTYPE *reset = nullptr;
  fmi3GetFloat64TYPE *get_float64 = nullptr;
  fmi3SetFloat64TYPE *set_float64 = nullptr;
  fmi3DoStepTYPE *do_step = nullptr;
};

/** One FMI 3.0 co-simulation instance and the binary it lives in. */
class Fmi3Instance {
 public:
  explicit Fmi3Instance(const SimulationSetup &setup);
  ~Fmi3Instance();
  Fmi3Instance(const Fmi3Instance &) = delete;
  Fmi3Instance &operator=(const Fmi3Instance &) = delete;

  const Fmi3Api &api() const { return api_; }
  fmi3Instance instance() const { return instance_; }
  FmuBinary &binary() { return *binary_; }

  /** Back to the instantiated state, start values set, initialised (t = 0). */
  void start_episode(const std::vector<StartValue> &starts);
  void set_float64(const std::vector<uint32_t> &vrs, const double *values);
  void get_float64(const std::vector<uint32_t> &vrs, double *out);

 private:
  void load_api();
  void instantiate();
  void free_instance() noexcept;
  void back_to_instantiated();

  const ModelDescription &md_;
  std::string resource_path_;
  FmuLog &log_;
  std::unique_ptr<FmuBinary> binary_;
  Fmi3Api api_;
  fmi3Instance instance_ = nullptr;
  /** Freshly instantiated: no episode has touched it yet. */
  bool pristine_ = false;
};

}  // namespace aidrl::fmu

#endif  // AIDRL_FMU_FMI3_LIBRARY_HPP
