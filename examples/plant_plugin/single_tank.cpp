/**
 * @file single_tank.cpp
 * An aidrl plant plugin written the way a user writes one, outside the aidrl
 * source tree: one tank with a pump and a free outlet,
 *
 *     dx/dt = -outlet * sqrt(2 g max(x, 0)) + pump_gain * u,   y = x,
 *
 * level x in cm, pump voltage u saturated to [0, u_max] V, sampled every
 * sample_time seconds with RK4 substeps. It needs only the installed
 * headers: aidrl/plugin.h (the ABI) and aidrl/plugin_support.hpp (optional
 * C++ helpers). docs/writing-a-plugin.md walks through it.
 */
#include <aidrl/plugin.h>
#include <aidrl/plugin_support.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

using aidrl::plugin::Error;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kG = 981.0;  // cm/s^2

// The parameter schema: static, readable before any instance exists, so a
// manifest is checked (unknown key, wrong type, out of range) before the
// plugin creates anything. Every default is a sensible tank.
constexpr aidrl_param_info kOutlet = {
    sizeof(aidrl_param_info), AIDRL_PARAM_REAL, "outlet", 0.0019, nullptr, 1e-6, 1.0, "",
    "Outlet area over tank cross-section; larger drains faster.", nullptr, 0, 0};
constexpr aidrl_param_info kPumpGain = {
    sizeof(aidrl_param_info), AIDRL_PARAM_REAL, "pump_gain", 0.12, nullptr, 1e-6, 10.0, "cm/(V*s)",
    "Level rise per second per volt of pump input (pump flow over tank area). May vary per training episode "
    "(model ensembles).",
    nullptr, AIDRL_PARAM_FLAG_VARIES, 0};
constexpr aidrl_param_info kUMax = {
    sizeof(aidrl_param_info), AIDRL_PARAM_REAL, "u_max", 10.0, nullptr, 0.1, 1000.0, "V",
    "Highest pump voltage; the plant saturates the input to [0, u_max].", nullptr, 0, 0};
constexpr aidrl_param_info kSampleTime = {
    sizeof(aidrl_param_info), AIDRL_PARAM_REAL, "sample_time", 2.0, nullptr, 1e-3, 3600.0, "s",
    "Sample period: the input is held for this long.", nullptr, 0, 0};
constexpr aidrl_param_info kLevelMax = {
    sizeof(aidrl_param_info), AIDRL_PARAM_REAL, "level_max", 10.0, nullptr, 0.1, 1000.0, "cm",
    "Upper end of the nominal level range (set points, initial levels, observation scaling).", nullptr, 0, 0};
const aidrl_param_info *const kSchema[] = {&kOutlet, &kPumpGain, &kUMax, &kSampleTime, &kLevelMax};

constexpr int kSubsteps = 10;
const char *const kStateNames[] = {"level"};
const char *const kCm[] = {"cm"};
const char *const kInputNames[] = {"pump"};
const char *const kVolt[] = {"V"};

}  // namespace

/** One tank. The plugin defines the opaque struct the ABI declares. */
struct aidrl_plant {
  explicit aidrl_plant(const aidrl_host *host) {
    const aidrl::plugin::Params params(host);  // the host resolved and checked them
    outlet = params.real("outlet");
    pump_gain = params.real("pump_gain");
    u_max[0] = params.real("u_max");
    sample_time = params.real("sample_time");
    level_max[0] = params.real("level_max");
    info.struct_size = sizeof info;
    info.flags = AIDRL_PLANT_FLAG_SIMULATOR;  // it can start from any state
    info.n_state = info.n_output = info.n_input = 1;
    info.sample_time_s = sample_time;
    info.input_min = u_min;
    info.input_max = u_max;
    info.input_safe = u_min;  // pump off
    info.state_min = info.output_min = level_min;
    info.state_max = info.output_max = level_max;
    info.state_names = info.output_names = kStateNames;
    info.state_units = info.output_units = kCm;
    info.input_names = kInputNames;
    info.input_units = kVolt;
    params.log(AIDRL_LOG_DEBUG, "single_tank: outlet " + std::to_string(outlet) + ", pump_gain " +
                                    std::to_string(pump_gain) + " cm/(V*s)");
  }

  double derivative(double x, double u) const {
    return -outlet * std::sqrt(2.0 * kG * std::max(x, 0.0)) + pump_gain * u;
  }

  // One sample with the input held: RK4 substeps, the level clamped at 0
  // after each (a tank cannot hold a negative level).
  void advance(double u) {
    const double h = sample_time / kSubsteps;
    for (int i = 0; i < kSubsteps; ++i) {
      const double k1 = derivative(level, u);
      const double k2 = derivative(level + 0.5 * h * k1, u);
      const double k3 = derivative(level + 0.5 * h * k2, u);
      const double k4 = derivative(level + h * k3, u);
      level = std::max(level + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4), 0.0);
    }
  }

  double outlet = 0, pump_gain = 0, sample_time = 0;
  double u_min[1] = {0.0}, u_max[1] = {0.0}, level_min[1] = {0.0}, level_max[1] = {0.0};
  double level = 0.0;
  aidrl_plant_info info{};
  std::string last_error;  // what last_error() returns
};

namespace {

// Each function of the table runs its body through a guard: exceptions
// become status codes and last_error text, never cross the boundary.

aidrl_status create(const aidrl_host *host, aidrl_plant **out, char *err, uint32_t err_cap) {
  return aidrl::plugin::guarded_create(out, err, err_cap, [&] { return new aidrl_plant(host); });
}

void destroy(aidrl_plant *p) { delete p; }

const char *last_error(aidrl_plant *p) { return p->last_error.c_str(); }

const aidrl_plant_info *info(aidrl_plant *p) { return &p->info; }

aidrl_status reset(aidrl_plant *p, uint64_t seed, const double *x0, uint32_t nx, double *x, double *y) {
  return aidrl::plugin::guarded(p->last_error, [&] {
    if (x0 != nullptr) {
      aidrl::plugin::check_length("single_tank: reset: x0", nx, 1);
      if (!(x0[0] >= 0.0)) throw Error(AIDRL_E_INVALID_ARG, "single_tank: reset: the level must be >= 0 cm");
      p->level = x0[0];
    } else {
      // No state given: a level drawn from the seed (the host's randomness).
      p->level = p->level_max[0] * static_cast<double>(seed % 10007u) / 10006.0;
    }
    x[0] = y[0] = p->level;
    return AIDRL_OK;
  });
}

aidrl_status step(aidrl_plant *p, const double *u, uint32_t nu, double *x, double *y, double *u_applied) {
  return aidrl::plugin::guarded(p->last_error, [&] {
    aidrl::plugin::check_length("single_tank: step: u", nu, 1);
    if (std::isnan(u[0])) throw Error(AIDRL_E_INVALID_ARG, "single_tank: step: u is NaN");
    const double v = std::min(std::max(u[0], p->u_min[0]), p->u_max[0]);  // the pump saturates
    p->advance(v);
    x[0] = y[0] = p->level;
    u_applied[0] = v;
    return AIDRL_OK;
  });
}

// Optional: lets the host redraw pump_gain per training episode.
aidrl_status set_param(aidrl_plant *p, const char *name, double value) {
  return aidrl::plugin::guarded(p->last_error, [&] {
    if (name == nullptr || std::strcmp(name, "pump_gain") != 0)
      throw Error(AIDRL_E_INVALID_ARG, std::string("single_tank: only pump_gain may vary, not '") +
                                           (name ? name : "(null)") + "'");
    if (!(value > 0.0 && value < kInf)) throw Error(AIDRL_E_INVALID_ARG, "single_tank: pump_gain must be > 0");
    p->pump_gain = value;
    return AIDRL_OK;
  });
}

const aidrl_plant_api kApi = {sizeof(aidrl_plant_api), create, destroy, last_error, info, reset, step,
                              nullptr /* safe_stop: a simulator has nothing to make safe */, set_param};

const aidrl_plugin_descriptor kDescriptor = {
    sizeof(aidrl_plugin_descriptor),
    AIDRL_ABI_MAJOR,
    AIDRL_ABI_MINOR,
    AIDRL_KIND_PLANT,
    "single_tank",
    "1.0.0",
    "One tank with a pump and a free outlet (RK4), an out-of-tree example plant",
    static_cast<uint32_t>(sizeof kSchema / sizeof kSchema[0]),
    kSchema,
    &kApi,
};

}  // namespace

/** The one exported symbol. */
const aidrl_plugin_descriptor *aidrl_plugin_entry_v1(uint32_t host_abi_minor) {
  (void)host_abi_minor;  // ABI 1.0 has nothing to leave out for older hosts
  return &kDescriptor;
}
