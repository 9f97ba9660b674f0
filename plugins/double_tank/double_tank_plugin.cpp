/**
 * @file double_tank_plugin.cpp
 * The double-tank plant as an aidrl plugin: its parameter schema and a
 * plant class over DoubleTankModel, which the SDK wraps into the C table.
 * The physics lives in libs/double_tank_model; this file only converts
 * between the boundary and the model. The host has validated every
 * parameter against the schema and the SDK has checked every pointer and
 * length, so what is checked here is what neither can: the relations the
 * model requires and the values of x0 and u.
 */
#include "double_tank_model.hpp"
#include "double_tank_signals.hpp"

#include <aidrl/sdk/sdk.hpp>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

using aidrl::double_tank::DoubleTankInfo;
using aidrl::double_tank::DoubleTankModel;
using aidrl::double_tank::Levels;
using aidrl::double_tank::Parameters;
using aidrl::sdk::Error;
using aidrl::sdk::format_number;
using aidrl::sdk::int_param;
using aidrl::sdk::kUnbounded;
using aidrl::sdk::real_param;
using aidrl::sdk::SeededRandom;

namespace {

/** The defaults of the schema are those of the model (docs/canonical-task.md). */
constexpr Parameters kDefaults{};

constexpr aidrl_param_info kParams[] = {
    real_param("c1", kDefaults.c1, 0.0, 1.0, "",
               "Outlet hole area over tank cross-section of the upper tank. Sets how fast the "
               "upper tank drains; vary it for model ensembles.",
               AIDRL_PARAM_FLAG_VARIES),
    real_param("c2", kDefaults.c2, 0.0, 1.0, "",
               "Outlet hole area over tank cross-section of the lower tank. Sets how fast the "
               "lower tank drains; vary it for model ensembles.",
               AIDRL_PARAM_FLAG_VARIES),
    real_param("g", kDefaults.g, 0.0, kUnbounded, "cm/s^2",
               "Gravitational acceleration in the outflow law c*sqrt(2*g*level).", AIDRL_PARAM_FLAG_VARIES),
    real_param("k", kDefaults.k, 0.0, kUnbounded, "cm/(V*s)",
               "Pump constant over tank cross-section: level rise rate per volt of pump input. "
               "Vary it for model ensembles.",
               AIDRL_PARAM_FLAG_VARIES),
    real_param("u_min", kDefaults.u_min, -kUnbounded, kUnbounded, "V",
               "Lowest pump voltage; the plant saturates its input to [u_min, u_max]."),
    real_param("u_max", kDefaults.u_max, -kUnbounded, kUnbounded, "V",
               "Highest pump voltage; the plant saturates its input to [u_min, u_max]."),
    real_param("sample_time", kDefaults.sample_time, 1e-6, kUnbounded, "s",
               "Sample period: the input is held constant for this long per step."),
    int_param("substeps", static_cast<double>(kDefaults.substeps), 1.0, 1e6, "",
              "Number of equal RK4 substeps per sample period; more is more accurate and slower."),
    real_param("process_noise_std", kDefaults.process_noise_std, 0.0, kUnbounded, "cm",
               "Standard deviation of Gaussian noise added to each level once per sample "
               "(0 = deterministic). Drawn from the reset seed."),
    real_param("overflow_level", kDefaults.overflow_level, 0.0, kUnbounded, "cm",
               "Tank height at which a tank overflows (0 = no overflow model). Upper-tank spill "
               "partly falls into the lower tank, lower-tank spill is lost."),
    real_param("overflow_to_lower", kDefaults.overflow_to_lower, 0.0, 1.0, "",
               "Fraction of the upper tank's overflow that falls into the lower tank; the rest is "
               "lost. Used only when overflow_level > 0."),
    real_param("level_max_nominal", kDefaults.level_max_nominal, 1e-6, kUnbounded, "cm",
               "Upper end of the nominal level range [0, level_max_nominal], used to normalise "
               "observations and to draw random initial levels and set points."),
    real_param("safe_input", kDefaults.safe_input, -kUnbounded, kUnbounded, "V",
               "Pump voltage that leaves the process safe (pump off); must lie in "
               "[u_min, u_max]."),
};
constexpr auto kSchema = aidrl::sdk::schema_of(kParams);

/** The parameters set_param() changes between episodes (those flagged
 *  AIDRL_PARAM_FLAG_VARIES above) and where each lives in Parameters. */
struct VaryingParam {
  const char *name;
  double Parameters::*member;
};
constexpr VaryingParam kVarying[] = {
    {"c1", &Parameters::c1}, {"c2", &Parameters::c2}, {"g", &Parameters::g}, {"k", &Parameters::k}};

bool in_schema(const char *name) {
  for (const aidrl_param_info &p : kParams)
    if (std::strcmp(p.name, name) == 0) return true;
  return false;
}

/** The resolved parameters, as the host validated them. */
Parameters read_parameters(const aidrl_host *host) {
  const aidrl::sdk::Params params(host);
  Parameters p;
  p.c1 = params.real("c1");
  p.c2 = params.real("c2");
  p.g = params.real("g");
  p.k = params.real("k");
  p.u_min = params.real("u_min");
  p.u_max = params.real("u_max");
  p.sample_time = params.real("sample_time");
  p.substeps = params.integer("substeps");
  p.process_noise_std = params.real("process_noise_std");
  p.overflow_level = params.real("overflow_level");
  p.overflow_to_lower = params.real("overflow_to_lower");
  p.level_max_nominal = params.real("level_max_nominal");
  p.safe_input = params.real("safe_input");
  return p;
}

/** The model for p. The model checks the relations between parameters
 *  (u_min < u_max, safe_input in range, ...); its std::invalid_argument
 *  becomes AIDRL_E_INVALID_ARG (the SDK maps other exceptions to
 *  AIDRL_E_INTERNAL). */
DoubleTankModel make_model(const Parameters &p) {
  return aidrl::sdk::model_or_invalid_arg([&] { return DoubleTankModel(p); });
}

/** One double-tank simulator: the model, the current levels and the
 *  generator of the running episode. */
class DoubleTank {
 public:
  explicit DoubleTank(const aidrl_host *host) : DoubleTank(read_parameters(host)) {}

  const aidrl_plant_info &info() const { return shape_.info; }

  void reset(uint64_t seed, const double *x0, double *x, double *y) {
    if (x0 != nullptr) check_levels(x0);
    // Everything that can fail is checked above, so a rejected reset leaves
    // the instance as it was.
    model_ = make_model(pending_);
    random_ = SeededRandom(seed);
    levels_ = x0 != nullptr ? model_.constrain(Levels{x0[0], x0[1]}) : model_.draw_initial_levels(random_);
    write_state(x, y);
  }

  void step(const double *u, double *x, double *y, double *u_applied) {
    if (!std::isfinite(u[0]))
      throw Error(AIDRL_E_INVALID_ARG, "u = " + format_number(u[0]) + " V is not finite; state unchanged");
    const auto result = model_.step(levels_, u[0], random_);
    levels_ = result.levels;
    write_state(x, y);
    u_applied[0] = result.u_applied;
  }

  /** Changes c1, c2, g or k from the next reset on. */
  void set_param(const char *name, double value) {
    Parameters next = pending_;
    next.*varying_member(name) = value;
    make_model(next);  // validates; throws before anything changes
    pending_ = next;
  }

 private:
  explicit DoubleTank(const Parameters &p) : model_(make_model(p)), pending_(p) {
    shape_.input_min[0] = p.u_min;
    shape_.input_max[0] = p.u_max;
    shape_.input_safe[0] = p.safe_input;
    shape_.state_max[0] = shape_.state_max[1] = p.level_max_nominal;
    shape_.output_max[0] = p.level_max_nominal;
    shape_.link(AIDRL_PLANT_FLAG_SIMULATOR, p.sample_time, aidrl::double_tank::kSignalNames);
    // The paper's tracking run starts from empty tanks.
    shape_.set_state_start({0.0, 0.0});
  }

  static void check_levels(const double *x0) {
    for (int i = 0; i < 2; ++i)
      if (!std::isfinite(x0[i]) || x0[i] < 0.0)
        throw Error(AIDRL_E_INVALID_ARG, "x0[" + std::to_string(i) + "] = " + format_number(x0[i]) +
                                             " cm is not a level (finite and >= 0)");
  }

  static double Parameters::*varying_member(const char *name) {
    for (const VaryingParam &v : kVarying)
      if (std::strcmp(v.name, name) == 0) return v.member;
    const std::string what = in_schema(name) ? "'" + std::string(name) + "' is fixed at create"
                                             : "unknown parameter '" + std::string(name) + "'";
    throw Error(AIDRL_E_INVALID_ARG, what + "; only c1, c2, g and k vary between episodes");
  }

  void write_state(double *x, double *y) const {
    x[0] = levels_.x1;
    x[1] = levels_.x2;
    y[0] = levels_.x2;
  }

  /** The model of the running episode. */
  DoubleTankModel model_;
  /** Parameters for the next episode: set_param() writes here, reset()
   *  rebuilds the model from it. */
  Parameters pending_;
  /** Current levels (cm). */
  Levels levels_;
  /** Generator of the running episode (initial state, process noise). */
  SeededRandom random_;
  /** Sizes, ranges and names returned by info(). */
  DoubleTankInfo shape_;
};

constexpr aidrl_plant_api kApi = aidrl::sdk::plant_api<DoubleTank>();

constexpr aidrl_plugin_descriptor kDescriptor = aidrl::sdk::make_descriptor(
    AIDRL_KIND_PLANT, "double_tank", "0.1.0",
    "Two stacked tanks with a pump (docs/canonical-task.md): RK4 simulator with input saturation, optional "
    "process noise and overflow",
    kSchema, &kApi);

}  // namespace

AIDRL_SDK_ENTRY(kDescriptor)
