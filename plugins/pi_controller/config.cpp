/**
 * @file config.cpp
 * Reading and checking the manifest values (config.hpp).
 */
#include "config.hpp"

#include "format.hpp"

#include <aidrl/plugin_support.hpp>

#include <cmath>
#include <string>

namespace aidrl::pi_controller {
namespace {

using aidrl::plugin::Error;

[[noreturn]] void reject(const std::string &message) {
  throw Error(AIDRL_E_INVALID_ARG, "pi_controller: " + message);
}

double finite(const aidrl::plugin::Params &params, const char *name) {
  const double v = params.real(name);
  if (!std::isfinite(v))
    reject(std::string("parameter '") + name + "' must be finite, got " + number(v));
  return v;
}

double at_least(const aidrl::plugin::Params &params, const char *name, double lo) {
  const double v = finite(params, name);
  if (v < lo)
    reject(std::string("parameter '") + name + "' must be >= " + number(lo) + ", got " + number(v));
  return v;
}

bool boolean(const aidrl::plugin::Params &params, const char *name) {
  const double v = params.real(name);
  if (v != 0.0 && v != 1.0)
    reject(std::string("parameter '") + name + "' must be 0 or 1, got " + number(v));
  return v != 0.0;
}

Bounds bounds(const aidrl::plugin::Params &params, const char *lo_name, const char *hi_name) {
  const Bounds b{finite(params, lo_name), finite(params, hi_name)};
  if (!(b.min < b.max))
    reject(std::string(lo_name) + " (" + number(b.min) + ") must be below " + hi_name + " (" +
           number(b.max) + ")");
  return b;
}

/** An OPTIONAL real: std::nullopt when the manifest leaves it out (the host
 *  answers AIDRL_E_DISCARD, as plugin.h specifies for an unset optional). */
std::optional<double> optional_real(const aidrl_host *host, const char *name) {
  double v = 0.0;
  const aidrl_status s = host->param_real(host->ctx, name, &v);
  if (s == AIDRL_E_DISCARD) return std::nullopt;
  if (s < 0) reject(std::string("parameter '") + name + "' could not be read");
  if (!std::isfinite(v))
    reject(std::string("parameter '") + name + "' must be finite, got " + number(v));
  return v;
}

const AlgorithmInfo *algorithm(const aidrl::plugin::Params &params, const char *name,
                               const char *choices, bool allow_none) {
  const std::string value = params.text(name);
  if (allow_none && value == "none") return nullptr;
  const AlgorithmInfo *a = find_algorithm(value);
  if (a == nullptr || (allow_none && a->global))
    reject(std::string("parameter '") + name + "': unknown algorithm '" + value + "' (one of " +
           choices + ")");
  return a;
}

std::int64_t count(const aidrl::plugin::Params &params, const char *name, std::int64_t lo) {
  const std::int64_t v = params.integer(name);
  if (v < lo)
    reject(std::string("parameter '") + name + "' must be >= " + std::to_string(lo) + ", got " +
           std::to_string(v));
  return v;
}

/** The body of read_config(); parameter reads may throw the host's status. */
Config read_checked(const aidrl_host *host) {
  const aidrl::plugin::Params params(host);
  Config c;
  c.gains = {finite(params, "kp"), finite(params, "ki"), finite(params, "u0")};

  const std::string scheme = params.text("anti_windup");
  const std::optional<AntiWindup> aw = parse_anti_windup(scheme);
  if (!aw)
    reject("parameter 'anti_windup': unknown scheme '" + scheme +
           "' (one of conditional|back_calculation|none)");
  c.law.anti_windup = *aw;
  c.law.tracking_gain = at_least(params, "tracking_gain", 0.0);
  c.law.clamp_output = boolean(params, "clamp");
  c.law.start_input = optional_real(host, "start_input");

  TuneSettings &t = c.tune;
  t.kp = bounds(params, "kp_min", "kp_max");
  t.ki = bounds(params, "ki_min", "ki_max");
  t.tune_u0 = boolean(params, "tune_u0");
  t.u0 = bounds(params, "u0_min", "u0_max");
  t.weights.input_variation = at_least(params, "tune_tv_weight", 0.0);
  t.weights.overshoot = at_least(params, "tune_overshoot_weight", 0.0);
  t.algorithm = algorithm(params, "tune_algorithm", kAlgorithmChoices, false);
  t.polish = algorithm(params, "tune_polish_algorithm", kPolishChoices, true);
  t.max_evaluations = count(params, "tune_max_evaluations", 1);
  t.polish_fraction = at_least(params, "tune_polish_fraction", 0.0);
  if (t.polish_fraction > 1.0)
    reject("parameter 'tune_polish_fraction' must be <= 1, got " + number(t.polish_fraction));
  t.xtol_rel = at_least(params, "tune_xtol_rel", 0.0);
  t.ftol_rel = at_least(params, "tune_ftol_rel", 0.0);
  t.log_every = count(params, "tune_log_every", 0);
  return c;
}

}  // namespace

Config read_config(const aidrl_host *host) {
  try {
    return read_checked(host);
  } catch (const Error &e) {
    // A value the host could not give (unknown to it, or of another type):
    // say which plugin asked, and report it as the invalid argument it is.
    if (std::string(e.what()).rfind("pi_controller: ", 0) == 0) throw;
    reject(e.what());
  }
}

}  // namespace aidrl::pi_controller
