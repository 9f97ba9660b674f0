/**
 * @file config.cpp
 * Reading the manifest values (config.hpp).
 */
#include "config.hpp"

#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/format.hpp>
#include <aidrl/sdk/params.hpp>

#include <prior_loops.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace aidrl::pi_controller {
namespace {

using aidrl::prior_loops::read_per_loop;
using aidrl::sdk::Error;
using aidrl::sdk::format_number;
using aidrl::sdk::Params;

/** "kp_min" for a single loop, "kp_min[1]" for loop 1 of several. */
std::string loop_key(const char *name, std::size_t loop, std::size_t n_loops) {
  return n_loops == 1 ? std::string(name) : std::string(name) + "[" + std::to_string(loop) + "]";
}

/** The search range [lo_name, hi_name] of each loop. The host has bounded
 *  each end; that the range is not empty is a relation between two
 *  parameters, so it is checked here. */
std::vector<Bounds> search_ranges(const Params &params, const char *lo_name, const char *hi_name,
                                  uint32_t n_loops) {
  const std::vector<double> lo = read_per_loop(params, lo_name, n_loops);
  const std::vector<double> hi = read_per_loop(params, hi_name, n_loops);
  std::vector<Bounds> ranges(n_loops);
  for (uint32_t k = 0; k < n_loops; ++k) {
    ranges[k] = {lo[k], hi[k]};
    if (lo[k] < hi[k]) continue;
    const std::string lo_key = loop_key(lo_name, k, n_loops), hi_key = loop_key(hi_name, k, n_loops);
    throw Error(AIDRL_E_INVALID_ARG, lo_key + " (" + format_number(lo[k]) + ") must be below " + hi_key +
                                         " (" + format_number(hi[k]) + "): the tuner searches in [" + lo_key +
                                         ", " + hi_key + "]");
  }
  return ranges;
}

/** An OPTIONAL per-loop list: std::nullopt when the manifest leaves it out
 *  (the host answers AIDRL_E_DISCARD, as plugin.h specifies for an unset
 *  optional). */
std::optional<std::vector<double>> optional_per_loop(const aidrl_host *host, const char *name,
                                                     uint32_t n_loops) {
  uint32_t count = 0;
  const aidrl_status s = host->param_list(host->ctx, name, nullptr, 0, &count);
  if (s == AIDRL_E_DISCARD) return std::nullopt;
  if (s < 0) throw Error(s, std::string("parameter '") + name + "' could not be read");
  return read_per_loop(Params(host), name, n_loops);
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

LawSettings read_law(const aidrl_host *host, const Params &params, uint32_t n_loops) {
  LawSettings law;
  law.anti_windup = anti_windup(params);
  law.tracking_gain = params.real("tracking_gain");
  law.clamp_output = params.boolean("clamp");
  law.start_input = optional_per_loop(host, "start_input", n_loops);
  return law;
}

LoopGains read_gains(const Params &params, uint32_t n_loops) {
  const std::vector<double> kp = read_per_loop(params, "kp", n_loops);
  const std::vector<double> ki = read_per_loop(params, "ki", n_loops);
  const std::vector<double> u0 = read_per_loop(params, "u0", n_loops);
  LoopGains gains(n_loops);
  for (uint32_t k = 0; k < n_loops; ++k) gains[k] = {kp[k], ki[k], u0[k]};
  return gains;
}

TuneSettings read_tuning(const Params &params, uint32_t n_loops) {
  TuneSettings t;
  t.kp = search_ranges(params, "kp_min", "kp_max", n_loops);
  t.ki = search_ranges(params, "ki_min", "ki_max", n_loops);
  t.tune_u0 = params.boolean("tune_u0");
  t.u0 = search_ranges(params, "u0_min", "u0_max", n_loops);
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

Config read_config(const aidrl_host *host, uint32_t n_loops) {
  const Params params(host);
  Config c;
  c.gains = read_gains(params, n_loops);
  c.pairing = aidrl::prior_loops::read_pairing(params, n_loops, n_loops);
  c.law = read_law(host, params, n_loops);
  c.tune = read_tuning(params, n_loops);
  return c;
}

}  // namespace aidrl::pi_controller
