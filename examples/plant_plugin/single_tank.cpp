/**
 * @file single_tank.cpp
 * An aidrl plant plugin written the way a user writes one, outside the aidrl
 * source tree: one tank with a pump and a free outlet,
 *
 *     dx/dt = -outlet * sqrt(2 g max(x, 0)) + pump_gain * u,   y = x,
 *
 * level x in cm, pump voltage u saturated to [0, u_max] V, sampled every
 * sample_time seconds with RK4 substeps. It needs only the installed
 * headers: aidrl/plugin.h (the ABI) and the C++ SDK over it, aidrl/sdk/.
 * docs/writing-a-plugin.md walks through it.
 */
#include <aidrl/sdk/sdk.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

using aidrl::sdk::Error;
using aidrl::sdk::format_number;
using aidrl::sdk::real_param;

namespace {

constexpr double kG = 981.0;  // cm/s^2
constexpr int kSubsteps = 10;

// The parameter schema: static, readable before any instance exists, so the
// host checks a manifest (unknown key, wrong type, out of range) before the
// plugin creates anything. Every default is a sensible tank.
constexpr aidrl_param_info kParams[] = {
    real_param("outlet", 0.0019, 1e-6, 1.0, "", "Outlet area over tank cross-section; larger drains faster."),
    real_param("pump_gain", 0.12, 1e-6, 10.0, "cm/(V*s)",
               "Level rise per second per volt of pump input (pump flow over tank area). May vary per "
               "training episode (model ensembles).",
               AIDRL_PARAM_FLAG_VARIES),
    real_param("u_max", 10.0, 0.1, 1000.0, "V",
               "Highest pump voltage; the plant saturates the input to [0, u_max]."),
    real_param("sample_time", 2.0, 1e-3, 3600.0, "s", "Sample period: the input is held for this long."),
    real_param("level_max", 10.0, 0.1, 1000.0, "cm",
               "Upper end of the nominal level range (set points, initial levels, observation scaling)."),
};
constexpr auto kSchema = aidrl::sdk::schema_of(kParams);

const char *const kLevel[] = {"level"};
const char *const kCm[] = {"cm"};
const char *const kPump[] = {"pump"};
const char *const kVolt[] = {"V"};

/** One tank. The SDK wraps it into the C function table: it checks every
 *  pointer and length, maps exceptions to status codes and keeps the
 *  message last_error() returns, so the class holds only the physics. */
class SingleTank {
 public:
  explicit SingleTank(const aidrl_host *host) {
    const aidrl::sdk::Params params(host);  // the host has resolved and validated them
    outlet_ = params.real("outlet");
    pump_gain_ = params.real("pump_gain");
    sample_time_ = params.real("sample_time");
    shape_.input_max[0] = params.real("u_max");  // input_min and input_safe stay 0: pump off
    shape_.state_max[0] = shape_.output_max[0] = params.real("level_max");
    // link() copies the names and units: a braced list of any arrays is safe.
    shape_.link(AIDRL_PLANT_FLAG_SIMULATOR, sample_time_, {kLevel, kCm, kLevel, kCm, kPump, kVolt});
    // The state the tank rests in: empty. Tracking runs (aidrl simulate,
    // aidrl report) start there; without it the host would start from the
    // middle of the nominal range.
    shape_.set_state_start({0.0});
    params.log(AIDRL_LOG_DEBUG,
               "outlet " + format_number(outlet_) + ", pump_gain " + format_number(pump_gain_) + " cm/(V*s)");
  }

  const aidrl_plant_info &info() const { return shape_.info; }

  void reset(uint64_t seed, const double *x0, double *x, double *y) {
    if (x0 != nullptr && !(x0[0] >= 0.0))
      throw Error(AIDRL_E_INVALID_ARG, "x0[0] = " + format_number(x0[0]) + " cm: the level must be >= 0 cm");
    // Without a given state: a level drawn from the seed (the host's randomness).
    level_ = x0 != nullptr ? x0[0] : shape_.state_max[0] * static_cast<double>(seed % 10007u) / 10006.0;
    x[0] = y[0] = level_;
  }

  void step(const double *u, double *x, double *y, double *u_applied) {
    if (std::isnan(u[0])) throw Error(AIDRL_E_INVALID_ARG, "u is NaN; give a pump voltage");
    const double v = std::min(std::max(u[0], shape_.input_min[0]), shape_.input_max[0]);  // pump saturates
    advance(v);
    x[0] = y[0] = level_;
    u_applied[0] = v;
  }

  // Optional: lets the host redraw pump_gain per training episode (a [task]
  // ensemble, whose range the host does not check against the schema).
  void set_param(const char *name, double value) {
    if (std::strcmp(name, "pump_gain") != 0)
      throw Error(AIDRL_E_INVALID_ARG, std::string("only pump_gain may vary, not '") + name + "'");
    if (!(value > 0.0 && std::isfinite(value)))
      throw Error(AIDRL_E_INVALID_ARG, "pump_gain must be finite and > 0, got " + format_number(value));
    pump_gain_ = value;
  }

 private:
  double derivative(double x, double u) const {
    return -outlet_ * std::sqrt(2.0 * kG * std::max(x, 0.0)) + pump_gain_ * u;
  }

  // One sample with the input held: RK4 substeps, the level clamped at 0
  // after each (a tank cannot hold a negative level).
  void advance(double u) {
    const double h = sample_time_ / kSubsteps;
    for (int i = 0; i < kSubsteps; ++i) {
      const double k1 = derivative(level_, u);
      const double k2 = derivative(level_ + 0.5 * h * k1, u);
      const double k3 = derivative(level_ + 0.5 * h * k2, u);
      const double k4 = derivative(level_ + h * k3, u);
      level_ = std::max(level_ + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4), 0.0);
    }
  }

  double outlet_ = 0, pump_gain_ = 0, sample_time_ = 0;
  double level_ = 0.0;
  aidrl::sdk::PlantInfoStore<1, 1, 1> shape_;  // the aidrl_plant_info and the arrays it points to
};

constexpr aidrl_plant_api kApi = aidrl::sdk::plant_api<SingleTank>();  // no safe_stop: NULL

constexpr aidrl_plugin_descriptor kDescriptor = aidrl::sdk::make_descriptor(
    AIDRL_KIND_PLANT, "single_tank", "1.0.0",
    "One tank with a pump and a free outlet (RK4), an out-of-tree example plant", kSchema, &kApi);

}  // namespace

AIDRL_SDK_ENTRY(kDescriptor)  // the one exported symbol, aidrl_plugin_entry_v1()
