/**
 * @file double_tank_plugin.cpp
 * ABI glue of the double-tank plant: descriptor, parameter schema and the
 * aidrl_plant_api functions over DoubleTankModel. The physics lives in
 * double_tank_model.cpp; this file only converts between the C boundary
 * and the model and checks what comes across.
 */
#include "double_tank_model.hpp"

#include <aidrl/plugin.h>
#include <aidrl/plugin_support.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

using aidrl::double_tank::DoubleTankModel;
using aidrl::double_tank::Levels;
using aidrl::double_tank::Parameters;
using aidrl::sdk::SeededRandom;
using aidrl::plugin::Error;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/** The defaults of the schema are those of the model (docs/canonical-task.md). */
constexpr Parameters kDefaults{};

constexpr aidrl_param_info real_param(const char *name, double default_value, double min_value,
                                      double max_value, const char *unit, const char *doc,
                                      uint32_t flags = 0) {
  return {sizeof(aidrl_param_info), AIDRL_PARAM_REAL, name, default_value, nullptr, min_value,
          max_value, unit, doc, nullptr, flags, 0};
}

constexpr aidrl_param_info kSchema[] = {
    real_param("c1", kDefaults.c1, 0.0, 1.0, "",
               "Outlet hole area over tank cross-section of the upper tank. Sets how fast the "
               "upper tank drains; vary it for model ensembles.",
               AIDRL_PARAM_FLAG_VARIES),
    real_param("c2", kDefaults.c2, 0.0, 1.0, "",
               "Outlet hole area over tank cross-section of the lower tank. Sets how fast the "
               "lower tank drains; vary it for model ensembles.",
               AIDRL_PARAM_FLAG_VARIES),
    real_param("g", kDefaults.g, 0.0, kInf, "cm/s^2",
               "Gravitational acceleration in the outflow law c*sqrt(2*g*level).",
               AIDRL_PARAM_FLAG_VARIES),
    real_param("k", kDefaults.k, 0.0, kInf, "cm/(V*s)",
               "Pump constant over tank cross-section: level rise rate per volt of pump input. "
               "Vary it for model ensembles.",
               AIDRL_PARAM_FLAG_VARIES),
    real_param("u_min", kDefaults.u_min, -kInf, kInf, "V",
               "Lowest pump voltage; the plant saturates its input to [u_min, u_max]."),
    real_param("u_max", kDefaults.u_max, -kInf, kInf, "V",
               "Highest pump voltage; the plant saturates its input to [u_min, u_max]."),
    real_param("sample_time", kDefaults.sample_time, 1e-6, kInf, "s",
               "Sample period: the input is held constant for this long per step."),
    {sizeof(aidrl_param_info), AIDRL_PARAM_INT, "substeps", static_cast<double>(kDefaults.substeps),
     nullptr, 1.0, 1e6, "",
     "Number of equal RK4 substeps per sample period; more is more accurate and slower.", nullptr,
     0, 0},
    real_param("process_noise_std", kDefaults.process_noise_std, 0.0, kInf, "cm",
               "Standard deviation of Gaussian noise added to each level once per sample "
               "(0 = deterministic). Drawn from the reset seed."),
    real_param("overflow_level", kDefaults.overflow_level, 0.0, kInf, "cm",
               "Tank height at which a tank overflows (0 = no overflow model). Upper-tank spill "
               "partly falls into the lower tank, lower-tank spill is lost."),
    real_param("overflow_to_lower", kDefaults.overflow_to_lower, 0.0, 1.0, "",
               "Fraction of the upper tank's overflow that falls into the lower tank; the rest is "
               "lost. Used only when overflow_level > 0."),
    real_param("level_max_nominal", kDefaults.level_max_nominal, 1e-6, kInf, "cm",
               "Upper end of the nominal level range [0, level_max_nominal], used to normalise "
               "observations and to draw random initial levels and set points."),
    real_param("safe_input", kDefaults.safe_input, -kInf, kInf, "V",
               "Pump voltage that leaves the process safe (pump off); must lie in "
               "[u_min, u_max]."),
};
constexpr std::size_t kParamCount = sizeof kSchema / sizeof kSchema[0];

template <std::size_t N>
constexpr std::array<const aidrl_param_info *, N> pointers_to(const aidrl_param_info (&entries)[N]) {
  std::array<const aidrl_param_info *, N> p{};
  for (std::size_t i = 0; i < N; ++i) p[i] = &entries[i];
  return p;
}
constexpr auto kSchemaPointers = pointers_to(kSchema);

const aidrl_param_info *find_param(const char *name) {
  if (name == nullptr) return nullptr;
  for (const aidrl_param_info &p : kSchema)
    if (std::strcmp(p.name, name) == 0) return &p;
  return nullptr;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

/** Reads one parameter and checks it against its own schema entry, so a
 *  host that skipped validation still gets a message naming the key. */
double read_checked(const aidrl::plugin::Params &params, const char *name) {
  const aidrl_param_info &info = *find_param(name);
  const double v = params.real(name);
  if (!std::isfinite(v))
    throw Error(AIDRL_E_INVALID_ARG, std::string("double_tank: parameter '") + name +
                                         "' must be finite, got " + number(v));
  if (v < info.min_value || v > info.max_value)
    throw Error(AIDRL_E_INVALID_ARG, std::string("double_tank: parameter '") + name + "' = " +
                                         number(v) + " is outside [" + number(info.min_value) +
                                         ", " + number(info.max_value) + "] " + info.unit);
  if (info.type == AIDRL_PARAM_INT && v != std::floor(v))
    throw Error(AIDRL_E_INVALID_ARG, std::string("double_tank: parameter '") + name +
                                         "' must be an integer, got " + number(v));
  return v;
}

Parameters read_parameters(const aidrl_host *host) {
  const aidrl::plugin::Params params(host);
  Parameters p;
  p.c1 = read_checked(params, "c1");
  p.c2 = read_checked(params, "c2");
  p.g = read_checked(params, "g");
  p.k = read_checked(params, "k");
  p.u_min = read_checked(params, "u_min");
  p.u_max = read_checked(params, "u_max");
  p.sample_time = read_checked(params, "sample_time");
  p.substeps = static_cast<std::int64_t>(read_checked(params, "substeps"));
  p.process_noise_std = read_checked(params, "process_noise_std");
  p.overflow_level = read_checked(params, "overflow_level");
  p.overflow_to_lower = read_checked(params, "overflow_to_lower");
  p.level_max_nominal = read_checked(params, "level_max_nominal");
  p.safe_input = read_checked(params, "safe_input");
  return p;
}

/** The model for p; its std::invalid_argument becomes AIDRL_E_INVALID_ARG
 *  (plugin_support maps other exceptions to AIDRL_E_INTERNAL). */
DoubleTankModel make_model(const Parameters &p) {
  try {
    return DoubleTankModel(p);
  } catch (const std::invalid_argument &e) {
    throw Error(AIDRL_E_INVALID_ARG, e.what());
  }
}

void require_pointer(const void *p, const char *what) {
  if (p == nullptr) throw Error(AIDRL_E_INVALID_ARG, std::string("double_tank: ") + what + " is NULL");
}

const char *const kStateNames[] = {"x1", "x2"};
const char *const kStateUnits[] = {"cm", "cm"};
const char *const kOutputNames[] = {"x2"};
const char *const kOutputUnits[] = {"cm"};
const char *const kInputNames[] = {"u"};
const char *const kInputUnits[] = {"V"};

}  // namespace

/** One double-tank simulator: the model, the current levels and the
 *  generator of the running episode. */
struct aidrl_plant {
  explicit aidrl_plant(const Parameters &p) : model(make_model(p)), pending(p) {
    shape.input_min[0] = p.u_min;
    shape.input_max[0] = p.u_max;
    shape.input_safe[0] = p.safe_input;
    shape.state_max[0] = shape.state_max[1] = p.level_max_nominal;
    shape.output_max[0] = p.level_max_nominal;
    shape.link(AIDRL_PLANT_FLAG_SIMULATOR, p.sample_time, {kStateNames, kStateUnits, kOutputNames, kOutputUnits, kInputNames, kInputUnits});
  }

  /** The model of the running episode. */
  DoubleTankModel model;
  /** Parameters for the next episode: set_param() writes here, reset()
   *  rebuilds the model from it. */
  Parameters pending;
  /** Current levels (cm). */
  Levels levels;
  /** Generator of the running episode (initial state, process noise). */
  SeededRandom random;
  /** Text of the last failed call. */
  std::string last_error;
  /** Sizes and ranges returned by info(). */
  aidrl::plugin::PlantInfoStore<2, 1, 1> shape;
};

namespace {

aidrl_status plant_create(const aidrl_host *host, aidrl_plant **out, char *err, uint32_t err_cap) {
  return aidrl::plugin::guarded_create(out, err, err_cap,
                                       [&] { return new aidrl_plant(read_parameters(host)); });
}

void plant_destroy(aidrl_plant *plant) { delete plant; }

const char *plant_last_error(aidrl_plant *plant) { return plant->last_error.c_str(); }

const aidrl_plant_info *plant_info(aidrl_plant *plant) { return &plant->shape.info; }

void write_state(const aidrl_plant &plant, double *x, double *y) {
  x[0] = plant.levels.x1;
  x[1] = plant.levels.x2;
  y[0] = plant.levels.x2;
}

aidrl_status plant_reset(aidrl_plant *plant, uint64_t seed, const double *x0, uint32_t nx,
                         double *x, double *y) {
  return aidrl::plugin::guarded(plant->last_error, [&] {
    require_pointer(x, "reset: x");
    require_pointer(y, "reset: y");
    if (x0 != nullptr) {
      aidrl::plugin::check_length("double_tank: reset: x0", nx, 2);
      for (uint32_t i = 0; i < 2; ++i)
        if (!std::isfinite(x0[i]) || x0[i] < 0.0)
          throw Error(AIDRL_E_INVALID_ARG, "double_tank: reset: x0[" + std::to_string(i) +
                                               "] = " + number(x0[i]) +
                                               " cm is not a level (finite and >= 0)");
    }
    // Everything that can fail is checked above, so a rejected reset leaves
    // the instance as it was.
    plant->model = make_model(plant->pending);
    plant->random = SeededRandom(seed);
    plant->levels = x0 != nullptr ? plant->model.constrain(Levels{x0[0], x0[1]})
                                  : plant->model.draw_initial_levels(plant->random);
    write_state(*plant, x, y);
    return AIDRL_OK;
  });
}

aidrl_status plant_step(aidrl_plant *plant, const double *u, uint32_t nu, double *x, double *y,
                        double *u_applied) {
  return aidrl::plugin::guarded(plant->last_error, [&] {
    require_pointer(u, "step: u");
    require_pointer(x, "step: x");
    require_pointer(y, "step: y");
    require_pointer(u_applied, "step: u_applied");
    aidrl::plugin::check_length("double_tank: step: u", nu, 1);
    if (!std::isfinite(u[0]))
      throw Error(AIDRL_E_INVALID_ARG,
                  "double_tank: step: u = " + number(u[0]) + " V is not finite; state unchanged");
    const auto result = plant->model.step(plant->levels, u[0], plant->random);
    plant->levels = result.levels;
    write_state(*plant, x, y);
    u_applied[0] = result.u_applied;
    return AIDRL_OK;
  });
}

aidrl_status plant_set_param(aidrl_plant *plant, const char *name, double value) {
  return aidrl::plugin::guarded(plant->last_error, [&] {
    const aidrl_param_info *info = find_param(name);
    if (info == nullptr)
      throw Error(AIDRL_E_INVALID_ARG, std::string("double_tank: set_param: unknown parameter '") +
                                           (name != nullptr ? name : "(null)") + "'");
    if ((info->flags & AIDRL_PARAM_FLAG_VARIES) == 0)
      throw Error(AIDRL_E_INVALID_ARG, std::string("double_tank: set_param: '") + name +
                                           "' is fixed at create; only c1, c2, g and k vary");
    Parameters next = plant->pending;
    if (std::strcmp(name, "c1") == 0) next.c1 = value;
    if (std::strcmp(name, "c2") == 0) next.c2 = value;
    if (std::strcmp(name, "g") == 0) next.g = value;
    if (std::strcmp(name, "k") == 0) next.k = value;
    make_model(next);  // validates; throws before anything changes
    plant->pending = next;
    return AIDRL_OK;
  });
}

const aidrl_plant_api kApi = {
    sizeof(aidrl_plant_api), plant_create, plant_destroy, plant_last_error, plant_info,
    plant_reset,             plant_step,   nullptr,       plant_set_param,
};

const aidrl_plugin_descriptor kDescriptor = {
    sizeof(aidrl_plugin_descriptor),
    AIDRL_ABI_MAJOR,
    AIDRL_ABI_MINOR,
    AIDRL_KIND_PLANT,
    "double_tank",
    "0.1.0",
    "Two stacked tanks with a pump (docs/canonical-task.md): RK4 simulator with input saturation, optional "
    "process noise and overflow",
    static_cast<uint32_t>(kParamCount),
    kSchemaPointers.data(),
    &kApi,
};

}  // namespace

const aidrl_plugin_descriptor *aidrl_plugin_entry_v1(uint32_t host_abi_minor) {
  (void)host_abi_minor;  // minor 0 has nothing to leave out for older hosts
  return &kDescriptor;
}
