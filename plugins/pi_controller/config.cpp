/**
 * @file config.cpp
 * Reading the manifest values (config.hpp).
 */
#include "config.hpp"

#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/format.hpp>
#include <aidrl/sdk/params.hpp>

#include <optional>
#include <string>

namespace aidrl::pi_controller {
namespace {

using aidrl::sdk::Error;
using aidrl::sdk::format_number;
using aidrl::sdk::Params;

/** The search range [lo_name, hi_name]. The host has bounded each end; that
 *  the range is not empty is a relation between two parameters, so it is
 *  checked here. */
Bounds search_range(const Params &params, const char *lo_name, const char *hi_name) {
  const Bounds b{params.real(lo_name), params.real(hi_name)};
  if (!(b.min < b.max))
    throw Error(AIDRL_E_INVALID_ARG, std::string(lo_name) + " (" + format_number(b.min) + ") must be below " +
                                         hi_name + " (" + format_number(b.max) +
                                         "): the tuner searches in [" + lo_name + ", " + hi_name + "]");
  return b;
}

/** An OPTIONAL real: std::nullopt when the manifest leaves it out (the host
 *  answers AIDRL_E_DISCARD, as plugin.h specifies for an unset optional). */
std::optional<double> optional_real(const aidrl_host *host, const char *name) {
  double v = 0.0;
  const aidrl_status s = host->param_real(host->ctx, name, &v);
  if (s == AIDRL_E_DISCARD) return std::nullopt;
  if (s < 0) throw Error(s, std::string("parameter '") + name + "' could not be read");
  return v;
}

/** The message for a choice the schema does not list: the host checks
 *  every STRING against the schema's choices, so only a host that skipped
 *  that check gets here. */
[[noreturn]] void not_a_choice(const char *name, const std::string &value, const char *choices) {
  throw Error(AIDRL_E_INVALID_ARG, std::string(name) + " = '" + value + "' is not one of " + choices +
                                       " (the host did not check it against the schema)");
}

AntiWindup anti_windup(const Params &params) {
  const std::string scheme = params.text("anti_windup");
  const std::optional<AntiWindup> aw = parse_anti_windup(scheme);
  if (!aw) not_a_choice("anti_windup", scheme, kAntiWindupChoices);
  return *aw;
}

/** The algorithm called value, the value of parameter name. */
const AlgorithmInfo *named_algorithm(const char *name, const std::string &value, const char *choices) {
  const AlgorithmInfo *a = find_algorithm(value);
  if (a == nullptr) not_a_choice(name, value, choices);
  return a;
}

/** The polish after a global search; NULL for "none". */
const AlgorithmInfo *polish_algorithm(const Params &params) {
  const std::string value = params.text("tune_polish_algorithm");
  if (value == "none") return nullptr;
  return named_algorithm("tune_polish_algorithm", value, kPolishChoices);
}

LawSettings read_law(const aidrl_host *host, const Params &params) {
  LawSettings law;
  law.anti_windup = anti_windup(params);
  law.tracking_gain = params.real("tracking_gain");
  law.clamp_output = params.boolean("clamp");
  law.start_input = optional_real(host, "start_input");
  return law;
}

TuneSettings read_tuning(const Params &params) {
  TuneSettings t;
  t.kp = search_range(params, "kp_min", "kp_max");
  t.ki = search_range(params, "ki_min", "ki_max");
  t.tune_u0 = params.boolean("tune_u0");
  t.u0 = search_range(params, "u0_min", "u0_max");
  t.weights.input_variation = params.real("tune_tv_weight");
  t.weights.overshoot = params.real("tune_overshoot_weight");
  t.algorithm = named_algorithm("tune_algorithm", params.text("tune_algorithm"), kAlgorithmChoices);
  t.polish = polish_algorithm(params);
  t.max_evaluations = params.integer("tune_max_evaluations");
  t.polish_fraction = params.real("tune_polish_fraction");
  t.xtol_rel = params.real("tune_xtol_rel");
  t.ftol_rel = params.real("tune_ftol_rel");
  t.log_every = params.integer("tune_log_every");
  return t;
}

}  // namespace

Config read_config(const aidrl_host *host) {
  const Params params(host);
  Config c;
  c.gains = {params.real("kp"), params.real("ki"), params.real("u0")};
  c.law = read_law(host, params);
  c.tune = read_tuning(params);
  return c;
}

}  // namespace aidrl::pi_controller
