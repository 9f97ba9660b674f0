/**
 * @file quadruple_tank_plugin.cpp
 * The quadruple-tank plant (docs/quadruple-tank.md) as an aidrl plugin: its
 * parameter schema, the two published settings and a plant class over
 * QuadrupleTankModel, which the SDK wraps into the C table. The host has
 * validated every parameter against the schema and the SDK has checked
 * every pointer and length, so what is checked here is what neither can:
 * the relations the model requires, the "-1 = the setting's value" rule of
 * k1, k2, gamma1, gamma2, and the values of x0 and u.
 */
#include "quadruple_tank_model.hpp"

#include <aidrl/sdk/sdk.hpp>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

using aidrl::quadruple_tank::kMinimumPhase;
using aidrl::quadruple_tank::kNonMinimumPhase;
using aidrl::quadruple_tank::kOutputCount;
using aidrl::quadruple_tank::kPumpCount;
using aidrl::quadruple_tank::kTankCount;
using aidrl::quadruple_tank::Levels;
using aidrl::quadruple_tank::OperatingPoint;
using aidrl::quadruple_tank::Parameters;
using aidrl::quadruple_tank::QuadrupleTankModel;
using aidrl::quadruple_tank::Voltages;
using aidrl::sdk::Error;
using aidrl::sdk::format_number;
using aidrl::sdk::int_param;
using aidrl::sdk::kUnbounded;
using aidrl::sdk::real_param;
using aidrl::sdk::SeededRandom;
using aidrl::sdk::text_param;

namespace {

constexpr Parameters kDefaults{};
constexpr uint32_t kVaries = AIDRL_PARAM_FLAG_VARIES;
/** The value of k1, k2, gamma1 and gamma2 that means "the setting's". */
constexpr double kFromSetting = -1.0;

constexpr aidrl_param_info kParams[] = {
    text_param("setting", kMinimumPhase.name,
               "The paper's operating point: minimum_phase (P-, gamma1 + gamma2 = 1.3) or non_minimum_phase "
               "(P+, gamma1 + gamma2 = 0.77, a zero in the right half plane). Sets k1, k2, gamma1, gamma2 "
               "and the start state.",
               "minimum_phase|non_minimum_phase"),
    real_param("k1", kFromSetting, kFromSetting, kUnbounded, "cm^3/(V*s)",
               "Pump 1 constant; -1 takes the setting's (3.33 minimum phase, 3.14 non-minimum phase).",
               kVaries),
    real_param("k2", kFromSetting, kFromSetting, kUnbounded, "cm^3/(V*s)",
               "Pump 2 constant; -1 takes the setting's (3.35 minimum phase, 3.29 non-minimum phase).",
               kVaries),
    real_param("gamma1", kFromSetting, kFromSetting, 1.0, "",
               "Fraction of pump 1's flow into tank 1 (the rest goes to tank 4); -1 takes the setting's "
               "(0.70 minimum phase, 0.43 non-minimum phase).",
               kVaries),
    real_param("gamma2", kFromSetting, kFromSetting, 1.0, "",
               "Fraction of pump 2's flow into tank 2 (the rest goes to tank 3); -1 takes the setting's "
               "(0.60 minimum phase, 0.34 non-minimum phase).",
               kVaries),
    real_param("cross_section1", kDefaults.A[0], 0.0, kUnbounded, "cm^2",
               "Cross-section A1 of tank 1 (lower left)."),
    real_param("cross_section2", kDefaults.A[1], 0.0, kUnbounded, "cm^2",
               "Cross-section A2 of tank 2 (lower right)."),
    real_param("cross_section3", kDefaults.A[2], 0.0, kUnbounded, "cm^2",
               "Cross-section A3 of tank 3 (above tank 1)."),
    real_param("cross_section4", kDefaults.A[3], 0.0, kUnbounded, "cm^2",
               "Cross-section A4 of tank 4 (above tank 2)."),
    real_param("a1", kDefaults.a[0], 0.0, kUnbounded, "cm^2", "Outlet hole of tank 1.", kVaries),
    real_param("a2", kDefaults.a[1], 0.0, kUnbounded, "cm^2", "Outlet hole of tank 2.", kVaries),
    real_param("a3", kDefaults.a[2], 0.0, kUnbounded, "cm^2", "Outlet hole of tank 3 (drains into tank 1).",
               kVaries),
    real_param("a4", kDefaults.a[3], 0.0, kUnbounded, "cm^2", "Outlet hole of tank 4 (drains into tank 2).",
               kVaries),
    real_param("g", kDefaults.g, 0.0, kUnbounded, "cm/s^2",
               "Gravitational acceleration in the outflow law a*sqrt(2*g*h).", kVaries),
    real_param("u_min", kDefaults.u_min, -kUnbounded, kUnbounded, "V",
               "Lowest pump voltage; the plant saturates both inputs to [u_min, u_max]."),
    real_param("u_max", kDefaults.u_max, -kUnbounded, kUnbounded, "V",
               "Highest pump voltage; the plant saturates both inputs to [u_min, u_max]."),
    real_param("sample_time", kDefaults.sample_time, 1e-6, kUnbounded, "s",
               "Sample period: the inputs are held constant for this long per step."),
    int_param("substeps", static_cast<double>(kDefaults.substeps), 1.0, 1e6, "",
              "Number of equal RK4 substeps per sample period; more is more accurate and slower."),
    real_param(
        "process_noise_std", kDefaults.process_noise_std, 0.0, kUnbounded, "cm",
        "Standard deviation of Gaussian noise added to each level once per sample (0 = deterministic). "
        "Drawn from the reset seed."),
    real_param("measurement_noise_std", kDefaults.measurement_noise_std, 0.0, kUnbounded, "cm",
               "Standard deviation of Gaussian noise added to each measured output h1, h2 (0 = exact). "
               "Drawn from the reset seed."),
    real_param("overflow_level", kDefaults.overflow_level, 0.0, kUnbounded, "cm",
               "Tank height at which a tank overflows (0 = no overflow model). An upper tank's spill partly "
               "falls into the lower tank below it, a lower tank's spill is lost."),
    real_param("overflow_to_lower", kDefaults.overflow_to_lower, 0.0, 1.0, "",
               "Fraction of an upper tank's overflow that falls into the lower tank; the rest is lost. Used "
               "only when overflow_level > 0."),
    real_param("level_max_nominal", kDefaults.level_max_nominal, 1e-6, kUnbounded, "cm",
               "Upper end of the nominal level range [0, level_max_nominal] of every tank: normalises "
               "observations and bounds drawn initial levels."),
    real_param("output_min_nominal", kDefaults.output_min_nominal, 0.0, kUnbounded, "cm",
               "Lower end of the nominal range of h1 and h2 (set points are drawn in it)."),
    real_param("output_max_nominal", kDefaults.output_max_nominal, 0.0, kUnbounded, "cm",
               "Upper end of the nominal range of h1 and h2. The default [8, 16] cm is held at steady state "
               "with both pumps in [0, 10] V and no upper tank above 15 cm, in both settings."),
    real_param("safe_input", kDefaults.safe_input, -kUnbounded, kUnbounded, "V",
               "Pump voltage that leaves the process safe (pumps off); must lie in [u_min, u_max]."),
};
constexpr auto kSchema = aidrl::sdk::schema_of(kParams);

/** The parameters set_param() changes between episodes (those flagged
 *  AIDRL_PARAM_FLAG_VARIES above) and where each lives in Parameters. */
struct VaryingParam {
  const char *name;
  double *(*member)(Parameters &);
};
constexpr VaryingParam kVarying[] = {{"k1", [](Parameters &p) { return &p.k1; }},
                                     {"k2", [](Parameters &p) { return &p.k2; }},
                                     {"gamma1", [](Parameters &p) { return &p.gamma1; }},
                                     {"gamma2", [](Parameters &p) { return &p.gamma2; }},
                                     {"a1", [](Parameters &p) { return &p.a[0]; }},
                                     {"a2", [](Parameters &p) { return &p.a[1]; }},
                                     {"a3", [](Parameters &p) { return &p.a[2]; }},
                                     {"a4", [](Parameters &p) { return &p.a[3]; }},
                                     {"g", [](Parameters &p) { return &p.g; }}};

bool in_schema(const char *name) {
  for (const aidrl_param_info &p : kParams)
    if (std::strcmp(p.name, name) == 0) return true;
  return false;
}

const OperatingPoint &setting_named(const std::string &name) {
  // The host has checked the value against the schema's choices.
  return name == kNonMinimumPhase.name ? kNonMinimumPhase : kMinimumPhase;
}

/** The setting's value of k1, k2, gamma1 or gamma2, or nullptr for another name. */
const double *setting_value(const OperatingPoint &s, const char *name) {
  if (std::strcmp(name, "k1") == 0) return &s.k1;
  if (std::strcmp(name, "k2") == 0) return &s.k2;
  if (std::strcmp(name, "gamma1") == 0) return &s.gamma1;
  if (std::strcmp(name, "gamma2") == 0) return &s.gamma2;
  return nullptr;
}

/** value of the overridable parameter name: -1 is the setting's value, any
 *  other negative value is a mistake the schema's range lets through. */
double resolve_override(const OperatingPoint &s, const char *name, double value) {
  const double *from_setting = setting_value(s, name);
  if (from_setting == nullptr) return value;
  if (value == kFromSetting) return *from_setting;
  if (value < 0.0)
    throw Error(AIDRL_E_INVALID_ARG,
                std::string(name) + " = " + format_number(value) + " is negative; give " +
                    (name[0] == 'k' ? "a pump constant >= 0" : "a fraction in [0, 1]") + ", or -1 for the " +
                    s.name + " setting's " + format_number(*from_setting));
  return value;
}

void read_overridable(const aidrl::sdk::Params &params, const OperatingPoint &s, Parameters &p) {
  p.k1 = resolve_override(s, "k1", params.real("k1"));
  p.k2 = resolve_override(s, "k2", params.real("k2"));
  p.gamma1 = resolve_override(s, "gamma1", params.real("gamma1"));
  p.gamma2 = resolve_override(s, "gamma2", params.real("gamma2"));
}

void read_tanks(const aidrl::sdk::Params &params, Parameters &p) {
  const char *const area_keys[kTankCount] = {"cross_section1", "cross_section2", "cross_section3",
                                             "cross_section4"};
  const char *const hole_keys[kTankCount] = {"a1", "a2", "a3", "a4"};
  for (std::size_t i = 0; i < kTankCount; ++i) {
    p.A[i] = params.real(area_keys[i]);
    p.a[i] = params.real(hole_keys[i]);
  }
  p.g = params.real("g");
}

/** The resolved parameters, as the host validated them. */
Parameters read_parameters(const aidrl::sdk::Params &params, const OperatingPoint &s) {
  Parameters p;
  read_overridable(params, s, p);
  read_tanks(params, p);
  p.u_min = params.real("u_min");
  p.u_max = params.real("u_max");
  p.sample_time = params.real("sample_time");
  p.substeps = params.integer("substeps");
  p.process_noise_std = params.real("process_noise_std");
  p.measurement_noise_std = params.real("measurement_noise_std");
  p.overflow_level = params.real("overflow_level");
  p.overflow_to_lower = params.real("overflow_to_lower");
  p.level_max_nominal = params.real("level_max_nominal");
  p.output_min_nominal = params.real("output_min_nominal");
  p.output_max_nominal = params.real("output_max_nominal");
  p.safe_input = params.real("safe_input");
  return p;
}

/** The model for p; its checks' std::invalid_argument becomes AIDRL_E_INVALID_ARG. */
QuadrupleTankModel make_model(const Parameters &p) {
  return aidrl::sdk::model_or_invalid_arg([&] { return QuadrupleTankModel(p); });
}

using QuadrupleTankInfo = aidrl::sdk::PlantInfoStore<kTankCount, kOutputCount, kPumpCount>;

/** One quadruple-tank simulator: the model, the current levels and the
 *  generator of the running episode. */
class QuadrupleTank {
 public:
  explicit QuadrupleTank(const aidrl_host *host) : QuadrupleTank(aidrl::sdk::Params(host)) {}

  const aidrl_plant_info &info() const { return shape_.info; }

  void reset(uint64_t seed, const double *x0, double *x, double *y) {
    if (x0 != nullptr) check_levels(x0);
    // Everything that can fail is checked above, so a rejected reset leaves
    // the instance as it was.
    model_ = make_model(pending_);
    random_ = SeededRandom(seed);
    levels_ = x0 != nullptr ? model_.constrain(Levels{x0[0], x0[1], x0[2], x0[3]})
                            : model_.draw_initial_levels(random_);
    write_state(x, y);
  }

  void step(const double *u, double *x, double *y, double *u_applied) {
    for (std::size_t i = 0; i < kPumpCount; ++i)
      if (!std::isfinite(u[i]))
        throw Error(AIDRL_E_INVALID_ARG, "u[" + std::to_string(i) + "] = " + format_number(u[i]) +
                                             " V is not finite; state unchanged");
    const auto result = model_.step(levels_, Voltages{u[0], u[1]}, random_);
    levels_ = result.levels;
    write_state(x, y);
    u_applied[0] = result.u_applied[0];
    u_applied[1] = result.u_applied[1];
  }

  /** Changes k1, k2, gamma1, gamma2 (-1: the setting's), a1..a4 or g from
   *  the next reset on. */
  void set_param(const char *name, double value) {
    Parameters next = pending_;
    *varying_member(name)(next) = resolve_override(setting_, name, value);
    make_model(next);  // validates; throws before anything changes
    pending_ = next;
  }

 private:
  explicit QuadrupleTank(const aidrl::sdk::Params &params)
      : setting_(setting_named(params.text("setting"))),
        model_(make_model(read_parameters(params, setting_))),
        pending_(model_.parameters()) {
    const Parameters &p = pending_;
    for (std::size_t i = 0; i < kPumpCount; ++i) {
      shape_.input_min[i] = p.u_min;
      shape_.input_max[i] = p.u_max;
      shape_.input_safe[i] = p.safe_input;
    }
    for (std::size_t i = 0; i < kTankCount; ++i) shape_.state_max[i] = p.level_max_nominal;
    for (std::size_t i = 0; i < kOutputCount; ++i) {
      shape_.output_min[i] = p.output_min_nominal;
      shape_.output_max[i] = p.output_max_nominal;
    }
    shape_.link(AIDRL_PLANT_FLAG_SIMULATOR, p.sample_time,
                {{"h1", "h2", "h3", "h4"},
                 {"cm", "cm", "cm", "cm"},
                 {"h1", "h2"},
                 {"cm", "cm"},
                 {"v1", "v2"},
                 {"V", "V"}});
    declare_start_state();
  }

  /** The start state is the process at rest at the setting's pump
   *  voltages v0: the equilibrium of these equations (within 0.2 cm of the
   *  paper's levels, which were measured on the rig), so a tracking run
   *  starts with no transient of its own at the point the paper linearises. */
  void declare_start_state() {
    const Levels rest = model_.constrain(model_.steady_state(setting_.v0));
    shape_.set_state_start({rest[0], rest[1], rest[2], rest[3]});
  }

  static void check_levels(const double *x0) {
    for (std::size_t i = 0; i < kTankCount; ++i)
      if (!std::isfinite(x0[i]) || x0[i] < 0.0)
        throw Error(AIDRL_E_INVALID_ARG, "x0[" + std::to_string(i) + "] = " + format_number(x0[i]) +
                                             " cm is not a level (finite and >= 0)");
  }

  static double *(*varying_member(const char *name))(Parameters &) {
    for (const VaryingParam &v : kVarying)
      if (std::strcmp(v.name, name) == 0) return v.member;
    const std::string what = in_schema(name) ? "'" + std::string(name) + "' is fixed at create"
                                             : "unknown parameter '" + std::string(name) + "'";
    throw Error(AIDRL_E_INVALID_ARG,
                what + "; only k1, k2, gamma1, gamma2, a1..a4 and g vary between episodes");
  }

  void write_state(double *x, double *y) {
    for (std::size_t i = 0; i < kTankCount; ++i) x[i] = levels_[i];
    const auto measured = model_.measure(levels_, random_);
    y[0] = measured[0];
    y[1] = measured[1];
  }

  /** The operating point `setting` selected. */
  const OperatingPoint &setting_;
  /** The model of the running episode. */
  QuadrupleTankModel model_;
  /** Parameters for the next episode: set_param() writes here, reset()
   *  rebuilds the model from it. */
  Parameters pending_;
  /** Current levels h1..h4 (cm). */
  Levels levels_{};
  /** Generator of the running episode (initial state, process and measurement noise). */
  SeededRandom random_;
  /** Sizes, ranges and names returned by info(). */
  QuadrupleTankInfo shape_;
};

constexpr aidrl_plant_api kApi = aidrl::sdk::plant_api<QuadrupleTank>();

constexpr aidrl_plugin_descriptor kDescriptor = aidrl::sdk::make_descriptor(
    AIDRL_KIND_PLANT, "quadruple_tank", "0.1.0",
    "Johansson's quadruple-tank process (IEEE TCST 2000; docs/quadruple-tank.md): four tanks, two pumps, "
    "outputs the lower levels, minimum- or non-minimum-phase setting; RK4 with input saturation, optional "
    "noise and overflow",
    kSchema, &kApi);

}  // namespace

AIDRL_SDK_ENTRY(kDescriptor)
