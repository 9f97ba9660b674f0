/**
 * @file pi_controller_plugin.cpp
 * The pi_controller prior: a discrete PI law with anti-windup (pi_law.hpp)
 * whose gains come from the manifest or from tune() (NLopt on the
 * simulation plant the host lends, tuner.hpp). The SDK's prior_api<>()
 * makes the C table around PiPrior, checking every pointer and length
 * before PiPrior sees them.
 *
 * Like the P prior it runs one loop per input, each with its own gains
 * and driven by the output `pairing` names (prior_loops.hpp), so it needs a
 * plant with as many outputs as inputs, and it uses the output only (the
 * state is ignored). Anti-windup and clamping need the plant's input
 * bounds.
 */
#include "config.hpp"
#include "pi_law.hpp"
#include "schema.hpp"
#include "tuner.hpp"

#include <aidrl/plugin.h>
#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/format.hpp>
#include <aidrl/sdk/law_description.hpp>
#include <aidrl/sdk/plugin_table.hpp>

#include <prior_loops.hpp>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace aidrl::pi_controller {
namespace {

using aidrl::sdk::Error;
using aidrl::sdk::format_number;

/** The settings that compare the output with the plant's input bounds, as
 *  manifest text ("anti_windup = \"conditional\" and clamp = true"); ""
 *  when none does. */
std::string settings_needing_bounds(const LawSettings &law) {
  std::string text;
  if (law.anti_windup != AntiWindup::none)
    text = std::string("anti_windup = \"") + anti_windup_name(law.anti_windup) + "\"";
  if (law.clamp_output) text += (text.empty() ? "" : " and ") + std::string("clamp = true");
  return text;
}

/** The input bounds of plant, checked: anti-windup and clamping compare
 *  against them, so they must be there and make sense. Unbounded (+-inf)
 *  entries are allowed when neither is in use. */
void read_bounds(const aidrl_plant_info &plant, const LawSettings &law, std::vector<double> &lo,
                 std::vector<double> &hi) {
  const uint32_t n = plant.n_input;
  if (plant.input_min == nullptr || plant.input_max == nullptr) {
    const std::string users = settings_needing_bounds(law);
    if (!users.empty())
      throw Error(AIDRL_E_INVALID_ARG,
                  "the plant gives no input bounds, and these settings need them: " + users +
                      "; set anti_windup = \"none\" and clamp = false for such a plant");
    lo.assign(n, -HUGE_VAL);
    hi.assign(n, HUGE_VAL);
    return;
  }
  lo.assign(plant.input_min, plant.input_min + n);
  hi.assign(plant.input_max, plant.input_max + n);
  for (uint32_t i = 0; i < n; ++i)
    if (std::isnan(lo[i]) || std::isnan(hi[i]) || !(lo[i] < hi[i]))
      throw Error(AIDRL_E_INVALID_ARG, "the plant's input " + std::to_string(i) + " has bounds [" +
                                           format_number(lo[i]) + ", " + format_number(hi[i]) +
                                           "]; need input_min < input_max");
}

/** The number of loops of plant, which must have one input per output and
 *  a sample time the integrator can use. */
uint32_t loops_of(const aidrl_plant_info &plant) {
  if (plant.n_output != plant.n_input || plant.n_input == 0)
    throw Error(AIDRL_E_INVALID_ARG, "the plant has n_output = " + std::to_string(plant.n_output) +
                                         " and n_input = " + std::to_string(plant.n_input) +
                                         "; this prior needs as many outputs as inputs, at least "
                                         "one (one PI loop per input)");
  if (!(plant.sample_time_s > 0.0) || !std::isfinite(plant.sample_time_s))
    throw Error(AIDRL_E_INVALID_ARG, "the plant's sample_time_s must be finite and > 0, got " +
                                         format_number(plant.sample_time_s));
  return plant.n_input;
}

/** The law for plant (checked by loops_of) with config's settings. */
PiLaw make_law(const aidrl_plant_info &plant, const Config &config) {
  std::vector<double> lo, hi;
  read_bounds(plant, config.law, lo, hi);
  return PiLaw(config.law, config.gains, config.pairing, plant.sample_time_s, std::move(lo), std::move(hi));
}

/** The value of one gain of g by its name; nullptr for another name. */
const double *gain_named(const Gains &g, const std::string &name) {
  if (name == "kp") return &g.kp;
  if (name == "ki") return &g.ki;
  if (name == "u0") return &g.u0;
  return nullptr;
}

/** plugin.h's AIDRL_ANTI_WINDUP_* code of scheme. */
int32_t anti_windup_code(AntiWindup scheme) {
  switch (scheme) {
    case AntiWindup::conditional: return AIDRL_ANTI_WINDUP_CONDITIONAL;
    case AntiWindup::back_calculation: return AIDRL_ANTI_WINDUP_BACK_CALCULATION;
    case AntiWindup::none: return AIDRL_ANTI_WINDUP_NONE;
  }
  return AIDRL_ANTI_WINDUP_NONE;
}

/** Sets d to the law compute() runs: its gains in use (tuned ones after
 *  tune()), settings, bounds and sample period. */
void describe(const PiLaw &law, aidrl::sdk::LawDescription &d) {
  d.pairing.assign(law.pairing().begin(), law.pairing().end());
  d.kp.clear();
  d.ki.clear();
  d.u0.clear();
  for (const Gains &g : law.gains()) {
    d.kp.push_back(g.kp);
    d.ki.push_back(g.ki);
    d.u0.push_back(g.u0);
  }
  d.u_min = law.u_min();
  d.u_max = law.u_max();
  const LawSettings &s = law.settings();
  d.start_input = s.start_input.value_or(std::vector<double>{});
  d.anti_windup = anti_windup_code(s.anti_windup);
  d.tracking_gain = s.tracking_gain;
  d.sample_time_s = law.sample_time_s();
  d.clamp = s.clamp_output;
}

/** One PI prior: the host it logs to, its settings and the running law. */
class PiPrior {
 public:
  /** Throws Error when a setting or the plant does not suit the law. */
  PiPrior(const aidrl_host *host, const aidrl_plant_info &plant)
      : host_(host),
        config_(read_config(host, loops_of(plant))),
        law_(make_law(plant, config_)),
        plant_(plant) {}

  void reset() { law_.reset(); }

  /** x is unused (the law reads the output only). */
  void compute(const double *x, const double *y, const double *r, double *u) {
    (void)x;
    // Checked before the law runs, so a rejected call leaves the integrator
    // unchanged (AIDRL_E_INVALID_ARG promises an unchanged instance).
    for (uint32_t i = 0; i < plant_.n_input; ++i)
      if (!std::isfinite(y[i]) || !std::isfinite(r[i]))
        throw Error(AIDRL_E_INVALID_ARG, "channel " + std::to_string(i) + ": y = " + format_number(y[i]) +
                                             ", r = " + format_number(r[i]) + " must be finite");
    law_.compute(y, r, u);
  }

  /** Replaces the gains with the best the search on plant found. */
  void tune(const aidrl_tuning_plant &plant) {
    check_tuning_plant(plant, plant_);
    const aidrl_host *host = host_;
    const LogFn log = [host](int32_t level, const std::string &message) {
      if (host->log != nullptr) host->log(host->ctx, level, message.c_str());
    };
    const StopFn stop = [host] {
      return host->stop_requested != nullptr && host->stop_requested(host->ctx) != 0;
    };
    const TuneReport report = tune_gains(law_, plant, config_.tune, log, stop);
    law_.set_gains(report.after);
    config_.gains = report.after;
  }

  /** The law in use, for export. */
  void describe_law(aidrl_prior_law &law) {
    describe(law_, description_);
    description_.fill(law);
  }

  /** The gains in use, "kp[k]" (loop k; "kp" is loop 0), "ki[k]",
   *  "u0[k]", and tracking_gain. */
  double get_param(const char *name) const {
    if (std::strcmp(name, "tracking_gain") == 0) return law_.settings().tracking_gain;
    const auto loop_name = aidrl::prior_loops::parse_loop_name(name);
    const LoopGains &gains = law_.gains();
    if (loop_name && gain_named(gains.front(), loop_name->parameter) != nullptr) {
      std::vector<double> values;
      for (const Gains &g : gains) values.push_back(*gain_named(g, loop_name->parameter));
      return aidrl::prior_loops::loop_value(*loop_name, values);
    }
    throw Error(AIDRL_E_INVALID_ARG, std::string("no real parameter '") + name +
                                         "' to read; get_param knows kp, ki, u0 (loop 0; kp[k], ki[k], "
                                         "u0[k] for loop k) and tracking_gain");
  }

 private:
  /** Host services (valid until the instance is destroyed). */
  const aidrl_host *host_;
  /** Manifest values; config_.gains follows the law after tune(). */
  Config config_;
  /** The law compute() runs. */
  PiLaw law_;
  /** The plant info create() got (its arrays are not used after create). */
  aidrl_plant_info plant_;
  /** What the last describe_law() pointed the host at. */
  aidrl::sdk::LawDescription description_;
};

constexpr aidrl_prior_api kApi = aidrl::sdk::prior_api<PiPrior>();

}  // namespace
}  // namespace aidrl::pi_controller

namespace {

constexpr aidrl_plugin_descriptor kDescriptor = aidrl::sdk::make_descriptor(
    AIDRL_KIND_PRIOR, "pi_controller", "0.2.0",
    "PI prior u = kp*e + ki*sum(e*Ts) + u0 with anti-windup, one loop per input, gains set or tuned with NLopt",
    aidrl::pi_controller::kSchema, &aidrl::pi_controller::kApi);

}  // namespace

AIDRL_SDK_ENTRY(kDescriptor)
