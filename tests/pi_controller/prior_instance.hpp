// A pi_controller instance created by the one plugin host, destroyed with
// the object, plus a one-channel compute() for hand-computation tests.
#ifndef AIDRL_TESTS_PRIOR_INSTANCE_HPP
#define AIDRL_TESTS_PRIOR_INSTANCE_HPP

#include <aidrl/core/plugin_host.hpp>
#include <aidrl/plugin.h>

#include <cmath>
#include <string>

namespace pi_test {

/** A plant info with input bounds [0, 10] V and Ts = 2 s, as the double
 *  tank gives, for n_state states and n_channels outputs and inputs. */
struct FakePlantInfo {
  /** Sizes as given; bounds as the double tank's. */
  explicit FakePlantInfo(uint32_t n_state = 2, uint32_t n_channels = 1) {
    info.struct_size = sizeof(aidrl_plant_info);
    info.flags = AIDRL_PLANT_FLAG_SIMULATOR;
    info.n_state = n_state;
    info.n_output = n_channels;
    info.n_input = n_channels;
    info.sample_time_s = 2.0;
    info.input_min = u_min;
    info.input_max = u_max;
  }
  FakePlantInfo(const FakePlantInfo &) = delete;
  FakePlantInfo &operator=(const FakePlantInfo &) = delete;
  /** Lower input bounds (V). */
  double u_min[3] = {0.0, 0.0, 0.0};
  /** Upper input bounds (V). */
  double u_max[3] = {10.0, 10.0, 10.0};
  /** The info handed to create(). */
  aidrl_plant_info info{};
};

/** A prior created by host for plant (which must outlive it); check
 *  create_status() first. */
class PriorInstance {
 public:
  PriorInstance(aidrl::PluginHost &host, const aidrl_plant_info &plant)
      : instance_(host.create_prior(plant)) {}

  /** What create() returned. */
  aidrl_status create_status() const { return instance_.status(); }
  /** The message create() wrote ("" on success). */
  const std::string &create_error() const { return instance_.error(); }
  /** The handle (NULL if create failed). */
  aidrl_prior *get() const { return instance_.get(); }
  /** The C table. */
  const aidrl_prior_api &api() const { return instance_.api(); }
  /** last_error() of the instance. */
  std::string last_error() const { return instance_.last_error(); }
  /** The host services the instance was created with (for raw create() calls). */
  const aidrl_host *host() const { return instance_.host(); }

  /** reset() through the table. */
  aidrl_status reset() { return api().reset(get()); }
  /** u for one channel of a 2-state plant; NaN unless the call succeeded. */
  double compute(double y, double r) {
    const double x[2] = {0.0, y};
    double u = std::nan("");
    last_status_ = api().compute(get(), x, 2, &y, 1, &r, 1, &u, 1);
    return last_status_ == AIDRL_OK ? u : std::nan("");
  }
  /** Status of the last compute(). */
  aidrl_status last_status() const { return last_status_; }
  /** get_param(name); NaN if it fails. */
  double param(const char *name) const {
    double v = std::nan("");
    return api().get_param(get(), name, &v) == AIDRL_OK ? v : std::nan("");
  }
  /** tune() through the table. */
  aidrl_status tune(const aidrl_tuning_plant *plant) { return api().tune(get(), plant); }

 private:
  aidrl::PriorInstance instance_;
  aidrl_status last_status_ = AIDRL_E_INTERNAL;
};

}  // namespace pi_test

#endif  // AIDRL_TESTS_PRIOR_INSTANCE_HPP
