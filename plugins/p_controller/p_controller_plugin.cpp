/**
 * @file p_controller_plugin.cpp
 * The P prior of docs/canonical-task.md as an aidrl prior plugin:
 *
 *     u_i = kp * (r_i - y_i) + u0        for each channel i
 *
 * with kp = 2 V/cm and u0 = 5 V by default. The paper prints a minus sign
 * in front of kp; with the double tank that drives the level away from the
 * set point (more pump voltage raises the level), so it is a typo and is
 * not reproduced. The prior pairs output i with input i, so it needs a
 * plant with as many outputs as inputs.
 */
#include <aidrl/sdk/sdk.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using aidrl::sdk::bool_param;
using aidrl::sdk::Error;
using aidrl::sdk::format_number;
using aidrl::sdk::kUnbounded;
using aidrl::sdk::real_param;

namespace {

constexpr aidrl_param_info kParams[] = {
    real_param("kp", 2.0, -kUnbounded, kUnbounded, "V/cm",
               "Proportional gain from level error (r - y) to pump voltage."),
    real_param("u0", 5.0, -kUnbounded, kUnbounded, "V",
               "Input offset: the prior's output at zero error (the paper's feed-forward voltage)."),
    bool_param("clamp", false,
               "When true, limit u to the plant's input bounds; by default the plant saturates instead, "
               "which leaves room for a residual learner."),
};
constexpr auto kSchema = aidrl::sdk::schema_of(kParams);

/** A gain read from the host. Its schema range is unbounded, which admits
 *  an infinite value, and an infinite gain gives no usable input. */
double read_finite(const aidrl::sdk::Params &params, const char *name, const char *unit) {
  const double v = params.real(name);
  if (!std::isfinite(v))
    throw Error(AIDRL_E_INVALID_ARG,
                std::string("parameter '") + name + "' must be finite, got " + format_number(v) + " " + unit);
  return v;
}

/** One P prior: its gains and, when clamping, a copy of the input bounds. */
class PController {
 public:
  PController(const aidrl_host *host, const aidrl_plant_info &plant) : channels_(plant.n_input) {
    if (plant.n_output != plant.n_input || plant.n_input == 0)
      throw Error(AIDRL_E_INVALID_ARG,
                  "needs a plant with as many outputs as inputs (one P loop per channel), got n_output = " +
                      std::to_string(plant.n_output) + " and n_input = " + std::to_string(plant.n_input));
    const aidrl::sdk::Params params(host);
    kp_ = read_finite(params, "kp", "V/cm");
    u0_ = read_finite(params, "u0", "V");
    if (params.boolean("clamp")) keep_input_bounds(plant);
  }

  /** A P law has no memory: nothing to clear. */
  void reset() {}

  /** u from y and r; the law does not use the state x. */
  void compute(const double * /*x*/, const double *y, const double *r, double *u) {
    for (uint32_t i = 0; i < channels_; ++i)
      if (!std::isfinite(y[i]) || !std::isfinite(r[i]))
        throw Error(AIDRL_E_INVALID_ARG, "channel " + std::to_string(i) + ": y = " + format_number(y[i]) +
                                             ", r = " + format_number(r[i]) + " must be finite");
    for (uint32_t i = 0; i < channels_; ++i) {
      const double ui = kp_ * (r[i] - y[i]) + u0_;
      u[i] = u_min_.empty() ? ui : std::min(std::max(ui, u_min_[i]), u_max_[i]);
    }
  }

  double get_param(const char *name) const {
    if (std::strcmp(name, "kp") == 0) return kp_;
    if (std::strcmp(name, "u0") == 0) return u0_;
    throw Error(AIDRL_E_INVALID_ARG, std::string("no real parameter '") + name + "' (kp, u0)");
  }

 private:
  void keep_input_bounds(const aidrl_plant_info &plant) {
    if (plant.input_min == nullptr || plant.input_max == nullptr)
      throw Error(AIDRL_E_INVALID_ARG, "clamp = true needs the plant's input bounds, and its info has none");
    u_min_.assign(plant.input_min, plant.input_min + channels_);
    u_max_.assign(plant.input_max, plant.input_max + channels_);
  }

  /** Number of P loops (= n_input = n_output). */
  uint32_t channels_;
  /** Proportional gain (V/cm). */
  double kp_ = 0.0;
  /** Input at zero error (V). */
  double u0_ = 0.0;
  /** Input bounds per channel when clamping; empty otherwise. */
  std::vector<double> u_min_, u_max_;
};

constexpr aidrl_prior_api kApi = aidrl::sdk::prior_api<PController>();

constexpr aidrl_plugin_descriptor kDescriptor = aidrl::sdk::make_descriptor(
    AIDRL_KIND_PRIOR, "p_controller", "0.1.0",
    "Proportional prior controller u = kp*(r - y) + u0, one loop per output/input pair", kSchema, &kApi);

}  // namespace

AIDRL_SDK_ENTRY(kDescriptor)
