/**
 * @file pi_controller_plugin.cpp
 * The pi_controller prior's C table: a discrete PI law with anti-windup
 * (pi_law.hpp) whose gains come from the manifest or from tune() (NLopt on
 * the simulation plant the host lends, tuner.hpp).
 *
 * Like the P prior it runs one loop per output/input pair with shared
 * gains, so it needs a plant with as many outputs as inputs, and it uses the
 * output only (the state is ignored). Anti-windup and clamping need the
 * plant's input bounds.
 */
#include "config.hpp"
#include "format.hpp"
#include "pi_law.hpp"
#include "schema.hpp"
#include "tuner.hpp"

#include <aidrl/plugin.h>
#include <aidrl/plugin_support.hpp>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using aidrl::plugin::Error;
using namespace aidrl::pi_controller;

namespace {

/** The input bounds of plant, checked: anti-windup and clamping compare
 *  against them, so they must be there and make sense. Unbounded (±inf)
 *  entries are allowed when neither is in use. */
void read_bounds(const aidrl_plant_info &plant, const Config &config, std::vector<double> &lo,
                 std::vector<double> &hi) {
  const uint32_t n = plant.n_input;
  const bool needed = config.law.anti_windup != AntiWindup::none || config.law.clamp_output;
  if (plant.input_min == nullptr || plant.input_max == nullptr) {
    if (needed)
      throw Error(AIDRL_E_INVALID_ARG,
                  std::string("pi_controller: anti_windup = ") +
                      anti_windup_name(config.law.anti_windup) +
                      (config.law.clamp_output ? " and clamp" : "") +
                      " need the plant's input bounds, which it does not give");
    lo.assign(n, -HUGE_VAL);
    hi.assign(n, HUGE_VAL);
    return;
  }
  lo.assign(plant.input_min, plant.input_min + n);
  hi.assign(plant.input_max, plant.input_max + n);
  for (uint32_t i = 0; i < n; ++i)
    if (std::isnan(lo[i]) || std::isnan(hi[i]) || !(lo[i] < hi[i]))
      throw Error(AIDRL_E_INVALID_ARG, "pi_controller: the plant's input " + std::to_string(i) +
                                           " has bounds [" + number(lo[i]) + ", " + number(hi[i]) +
                                           "]; need input_min < input_max");
}

PiLaw make_law(const aidrl_plant_info *plant, const Config &config) {
  if (plant == nullptr) throw Error(AIDRL_E_INVALID_ARG, "pi_controller: plant info is NULL");
  if (plant->n_output != plant->n_input || plant->n_input == 0)
    throw Error(AIDRL_E_INVALID_ARG,
                "pi_controller: needs a plant with as many outputs as inputs (one PI loop per "
                "channel), got n_output = " +
                    std::to_string(plant->n_output) +
                    " and n_input = " + std::to_string(plant->n_input));
  if (!(plant->sample_time_s > 0.0) || !std::isfinite(plant->sample_time_s))
    throw Error(AIDRL_E_INVALID_ARG,
                "pi_controller: the plant's sample_time_s must be finite and > 0, got " +
                    number(plant->sample_time_s));
  std::vector<double> lo, hi;
  read_bounds(*plant, config, lo, hi);
  return PiLaw(config.law, config.gains, plant->sample_time_s, std::move(lo), std::move(hi));
}

}  // namespace

/** One PI prior: the host it logs to, its settings and the running law. */
struct aidrl_prior {
  aidrl_prior(const aidrl_host *h, const aidrl_plant_info *p)
      : host(h), config(read_config(h)), law(make_law(p, config)), plant(*p) {}

  /** Host services (valid until the instance is destroyed). */
  const aidrl_host *host;
  /** Manifest values; config.gains follows the law after tune(). */
  Config config;
  /** The law compute() runs. */
  PiLaw law;
  /** The plant info create() got (its arrays are not used after create). */
  aidrl_plant_info plant;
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
  return aidrl::plugin::guarded(prior->last_error, [&] {
    prior->law.reset();
    return AIDRL_OK;
  });
}

aidrl_status prior_compute(aidrl_prior *prior, const double *x, uint32_t nx, const double *y,
                           uint32_t ny, const double *r, uint32_t nr, double *u, uint32_t nu) {
  (void)x;  // the law uses the output only
  return aidrl::plugin::guarded(prior->last_error, [&] {
    const uint32_t m = prior->plant.n_input;
    aidrl::plugin::check_length("pi_controller: compute: x", nx, prior->plant.n_state);
    aidrl::plugin::check_length("pi_controller: compute: y", ny, m);
    aidrl::plugin::check_length("pi_controller: compute: r", nr, m);
    aidrl::plugin::check_length("pi_controller: compute: u", nu, m);
    if (y == nullptr || r == nullptr || u == nullptr)
      throw Error(AIDRL_E_INVALID_ARG, "pi_controller: compute: y, r and u must not be NULL");
    // Checked before the law runs, so a rejected call leaves the integrator
    // unchanged (AIDRL_E_INVALID_ARG promises an unchanged instance).
    for (uint32_t i = 0; i < m; ++i)
      if (!std::isfinite(y[i]) || !std::isfinite(r[i]))
        throw Error(AIDRL_E_INVALID_ARG, "pi_controller: compute: channel " + std::to_string(i) +
                                             ": y = " + number(y[i]) + ", r = " + number(r[i]) +
                                             " must be finite");
    prior->law.compute(y, r, u);
    return AIDRL_OK;
  });
}

aidrl_status prior_tune(aidrl_prior *prior, const aidrl_tuning_plant *plant) {
  return aidrl::plugin::guarded(prior->last_error, [&] {
    check_tuning_plant(plant, prior->plant);
    const aidrl_host *host = prior->host;
    const LogFn log = [host](int32_t level, const std::string &message) {
      if (host->log != nullptr) host->log(host->ctx, level, message.c_str());
    };
    const StopFn stop = [host] {
      return host->stop_requested != nullptr && host->stop_requested(host->ctx) != 0;
    };
    const TuneReport report = tune_gains(prior->law, *plant, prior->config.tune, log, stop);
    prior->law.set_gains(report.after);
    prior->config.gains = report.after;
    return AIDRL_OK;
  });
}

aidrl_status prior_get_param(aidrl_prior *prior, const char *name, double *value) {
  return aidrl::plugin::guarded(prior->last_error, [&] {
    if (name == nullptr || value == nullptr)
      throw Error(AIDRL_E_INVALID_ARG, "pi_controller: get_param: name and value must not be NULL");
    const Gains &g = prior->law.gains();
    if (std::strcmp(name, "kp") == 0) {
      *value = g.kp;
    } else if (std::strcmp(name, "ki") == 0) {
      *value = g.ki;
    } else if (std::strcmp(name, "u0") == 0) {
      *value = g.u0;
    } else if (std::strcmp(name, "tracking_gain") == 0) {
      *value = prior->law.settings().tracking_gain;
    } else {
      throw Error(AIDRL_E_INVALID_ARG,
                  std::string("pi_controller: get_param: no real parameter '") + name +
                      "' (kp, ki, u0, tracking_gain)");
    }
    return AIDRL_OK;
  });
}

const aidrl_prior_api kApi = {
    sizeof(aidrl_prior_api), prior_create, prior_destroy,   prior_last_error, prior_reset,
    prior_compute,           prior_tune,   prior_get_param,
};

const aidrl_plugin_descriptor kDescriptor = {
    sizeof(aidrl_plugin_descriptor),
    AIDRL_ABI_MAJOR,
    AIDRL_ABI_MINOR,
    AIDRL_KIND_PRIOR,
    "pi_controller",
    "0.1.0",
    "PI prior u = kp*e + ki*sum(e*Ts) + u0 with anti-windup, gains set or tuned with NLopt",
    schema_size(),
    schema(),
    &kApi,
};

}  // namespace

const aidrl_plugin_descriptor *aidrl_plugin_entry_v1(uint32_t host_abi_minor) {
  (void)host_abi_minor;  // minor 0 has nothing to leave out for older hosts
  return &kDescriptor;
}
