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
#include <aidrl/plugin.h>
#include <aidrl/plugin_support.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

using aidrl::plugin::Error;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

constexpr aidrl_param_info kKp = {
    sizeof(aidrl_param_info), AIDRL_PARAM_REAL, "kp", 2.0, nullptr, -kInf, kInf, "V/cm",
    "Proportional gain from level error (r - y) to pump voltage.", nullptr, 0, 0};
constexpr aidrl_param_info kU0 = {
    sizeof(aidrl_param_info), AIDRL_PARAM_REAL, "u0", 5.0, nullptr, -kInf, kInf, "V",
    "Input offset: the prior's output at zero error (the paper's feed-forward voltage).", nullptr,
    0, 0};
constexpr aidrl_param_info kClamp = {
    sizeof(aidrl_param_info), AIDRL_PARAM_BOOL, "clamp", 0.0, nullptr, 0.0, 1.0, "",
    "When true, limit u to the plant's input bounds; by default the plant saturates instead, "
    "which leaves room for a residual learner.",
    nullptr, 0, 0};
const aidrl_param_info *const kSchema[] = {&kKp, &kU0, &kClamp};

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

double read_finite(const aidrl::plugin::Params &params, const char *name) {
  const double v = params.real(name);
  if (!std::isfinite(v))
    throw Error(AIDRL_E_INVALID_ARG, std::string("p_controller: parameter '") + name +
                                         "' must be finite, got " + number(v));
  return v;
}

}  // namespace

/** One P prior: its gains and, when clamping, a copy of the input bounds. */
struct aidrl_prior {
  aidrl_prior(const aidrl_host *host, const aidrl_plant_info *plant) {
    if (plant == nullptr) throw Error(AIDRL_E_INVALID_ARG, "p_controller: plant info is NULL");
    if (plant->n_output != plant->n_input || plant->n_input == 0)
      throw Error(AIDRL_E_INVALID_ARG,
                  "p_controller: needs a plant with as many outputs as inputs (one P loop per "
                  "channel), got n_output = " +
                      std::to_string(plant->n_output) +
                      " and n_input = " + std::to_string(plant->n_input));
    const aidrl::plugin::Params params(host);
    kp = read_finite(params, "kp");
    u0 = read_finite(params, "u0");
    const double clamp_value = params.real("clamp");
    if (clamp_value != 0.0 && clamp_value != 1.0)
      throw Error(AIDRL_E_INVALID_ARG,
                  "p_controller: parameter 'clamp' must be 0 or 1, got " + number(clamp_value));
    clamp = clamp_value != 0.0;
    n_state = plant->n_state;
    n_channels = plant->n_input;
    if (clamp) {
      if (plant->input_min == nullptr || plant->input_max == nullptr)
        throw Error(AIDRL_E_INVALID_ARG, "p_controller: clamp needs the plant's input bounds");
      u_min.assign(plant->input_min, plant->input_min + n_channels);
      u_max.assign(plant->input_max, plant->input_max + n_channels);
    }
  }

  /** Proportional gain (V/cm). */
  double kp = 0.0;
  /** Input at zero error (V). */
  double u0 = 0.0;
  /** Whether u is limited to [u_min, u_max]. */
  bool clamp = false;
  /** Plant state length, to check compute()'s nx. */
  uint32_t n_state = 0;
  /** Number of P loops (= n_input = n_output). */
  uint32_t n_channels = 0;
  /** Input bounds per channel, filled only when clamping. */
  std::vector<double> u_min, u_max;
  /** Text of the last failed call. */
  std::string last_error;
};

namespace {

aidrl_status prior_create(const aidrl_host *host, const aidrl_plant_info *plant, aidrl_prior **out,
                          char *err, uint32_t err_cap) {
  return aidrl::plugin::guarded_create(out, err, err_cap,
                                       [&] { return new aidrl_prior(host, plant); });
}

void prior_destroy(aidrl_prior *prior) { delete prior; }

const char *prior_last_error(aidrl_prior *prior) { return prior->last_error.c_str(); }

aidrl_status prior_reset(aidrl_prior *prior) {
  // A P law has no memory: nothing to clear.
  return aidrl::plugin::guarded(prior->last_error, [] { return AIDRL_OK; });
}

aidrl_status prior_compute(aidrl_prior *prior, const double *x, uint32_t nx, const double *y,
                           uint32_t ny, const double *r, uint32_t nr, double *u, uint32_t nu) {
  (void)x;  // the law uses the output only
  return aidrl::plugin::guarded(prior->last_error, [&] {
    aidrl::plugin::check_length("p_controller: compute: x", nx, prior->n_state);
    aidrl::plugin::check_length("p_controller: compute: y", ny, prior->n_channels);
    aidrl::plugin::check_length("p_controller: compute: r", nr, prior->n_channels);
    aidrl::plugin::check_length("p_controller: compute: u", nu, prior->n_channels);
    if (y == nullptr || r == nullptr || u == nullptr)
      throw Error(AIDRL_E_INVALID_ARG, "p_controller: compute: y, r and u must not be NULL");
    for (uint32_t i = 0; i < prior->n_channels; ++i)
      if (!std::isfinite(y[i]) || !std::isfinite(r[i]))
        throw Error(AIDRL_E_INVALID_ARG, "p_controller: compute: channel " + std::to_string(i) +
                                             ": y = " + number(y[i]) + ", r = " + number(r[i]) +
                                             " must be finite");
    for (uint32_t i = 0; i < prior->n_channels; ++i) {
      double ui = prior->kp * (r[i] - y[i]) + prior->u0;
      if (prior->clamp) ui = std::min(std::max(ui, prior->u_min[i]), prior->u_max[i]);
      u[i] = ui;
    }
    return AIDRL_OK;
  });
}

aidrl_status prior_get_param(aidrl_prior *prior, const char *name, double *value) {
  return aidrl::plugin::guarded(prior->last_error, [&] {
    if (name == nullptr || value == nullptr)
      throw Error(AIDRL_E_INVALID_ARG, "p_controller: get_param: name and value must not be NULL");
    if (std::strcmp(name, "kp") == 0) {
      *value = prior->kp;
    } else if (std::strcmp(name, "u0") == 0) {
      *value = prior->u0;
    } else {
      throw Error(AIDRL_E_INVALID_ARG, std::string("p_controller: get_param: no real parameter '") +
                                           name + "' (kp, u0)");
    }
    return AIDRL_OK;
  });
}

const aidrl_prior_api kApi = {
    sizeof(aidrl_prior_api), prior_create, prior_destroy, prior_last_error, prior_reset,
    prior_compute,           nullptr,      prior_get_param,
};

const aidrl_plugin_descriptor kDescriptor = {
    sizeof(aidrl_plugin_descriptor),
    AIDRL_ABI_MAJOR,
    AIDRL_ABI_MINOR,
    AIDRL_KIND_PRIOR,
    "p_controller",
    "0.1.0",
    "Proportional prior controller u = kp*(r - y) + u0, one loop per output/input pair",
    static_cast<uint32_t>(sizeof kSchema / sizeof kSchema[0]),
    kSchema,
    &kApi,
};

}  // namespace

const aidrl_plugin_descriptor *aidrl_plugin_entry_v1(uint32_t host_abi_minor) {
  (void)host_abi_minor;  // minor 0 has nothing to leave out for older hosts
  return &kDescriptor;
}
