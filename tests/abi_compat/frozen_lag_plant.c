/* A plant plugin built against the frozen plugin.h of ABI 1.0 and nothing
 * else (not against abi/include): what a plugin compiled when 1.0 was
 * released looks like to today's host. A first-order lag,
 *
 *     dx/dt = (gain * u - x) / tau,   y = x,
 *
 * sampled exactly (zero-order hold) every sample_time seconds, u in [0, 10] V. */
#include <aidrl/plugin_v1_0.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const aidrl_param_info p_tau = {sizeof(aidrl_param_info),
                                       AIDRL_PARAM_REAL,
                                       "tau",
                                       10.0,
                                       NULL,
                                       0.01,
                                       1e6,
                                       "s",
                                       "Time constant of the lag.",
                                       NULL,
                                       0};
static const aidrl_param_info p_gain = {sizeof(aidrl_param_info),
                                        AIDRL_PARAM_REAL,
                                        "gain",
                                        1.0,
                                        NULL,
                                        0.0,
                                        100.0,
                                        "cm/V",
                                        "Steady-state level per volt.",
                                        NULL,
                                        0};
static const aidrl_param_info p_ts = {sizeof(aidrl_param_info),
                                      AIDRL_PARAM_REAL,
                                      "sample_time",
                                      1.0,
                                      NULL,
                                      0.001,
                                      3600.0,
                                      "s",
                                      "Sample period.",
                                      NULL,
                                      0};
static const aidrl_param_info *const schema[] = {&p_tau, &p_gain, &p_ts};

static const double u_min[1] = {0.0}, u_max[1] = {10.0}, u_safe[1] = {0.0};
static const double x_min[1] = {0.0}, x_max[1] = {10.0};
static const char *const x_names[1] = {"x"}, *const y_names[1] = {"y"}, *const u_names[1] = {"u"};
static const char *const cm[1] = {"cm"}, *const volt[1] = {"V"};

struct aidrl_plant {
  aidrl_plant_info info;
  double a, gain, x;
  char error[128];
};

static aidrl_status lag_create(const aidrl_host *host, aidrl_plant **out, char *err, uint32_t err_cap) {
  double tau = 0, gain = 0, ts = 0;
  aidrl_plant *p;
  if (out == NULL) return AIDRL_E_INVALID_ARG;
  *out = NULL;
  if (host->param_real(host->ctx, "tau", &tau) != AIDRL_OK ||
      host->param_real(host->ctx, "gain", &gain) != AIDRL_OK ||
      host->param_real(host->ctx, "sample_time", &ts) != AIDRL_OK) {
    if (err != NULL && err_cap > 0) snprintf(err, err_cap, "frozen_lag: cannot read the parameters");
    return AIDRL_E_INVALID_ARG;
  }
  p = (aidrl_plant *)calloc(1, sizeof *p);
  if (p == NULL) return AIDRL_E_NOMEM;
  p->info.struct_size = sizeof p->info;
  p->info.flags = AIDRL_PLANT_FLAG_SIMULATOR;
  p->info.n_state = p->info.n_output = p->info.n_input = 1;
  p->info.sample_time_s = ts;
  p->info.input_min = u_min;
  p->info.input_max = u_max;
  p->info.input_safe = u_safe;
  p->info.state_min = p->info.output_min = x_min;
  p->info.state_max = p->info.output_max = x_max;
  p->info.state_names = x_names;
  p->info.output_names = y_names;
  p->info.input_names = u_names;
  p->info.state_units = p->info.output_units = cm;
  p->info.input_units = volt;
  p->a = exp(-ts / tau);
  p->gain = gain;
  if (host->log != NULL) host->log(host->ctx, AIDRL_LOG_DEBUG, "frozen_lag: created");
  *out = p;
  return AIDRL_OK;
}

static void lag_destroy(aidrl_plant *p) { free(p); }
static const char *lag_last_error(aidrl_plant *p) { return p->error; }
static const aidrl_plant_info *lag_info(aidrl_plant *p) { return &p->info; }

static aidrl_status lag_reset(aidrl_plant *p, uint64_t seed, const double *x0, uint32_t nx, double *x,
                              double *y) {
  p->error[0] = '\0';
  if (x0 != NULL && nx != 1) {
    snprintf(p->error, sizeof p->error, "frozen_lag: reset: nx = %u, expected 1", (unsigned)nx);
    return AIDRL_E_INVALID_ARG;
  }
  /* No noise: a random start is a fixed hash of the seed in [0, 10]. */
  p->x = x0 != NULL ? x0[0] : (double)(seed % 1001u) / 100.0;
  *x = *y = p->x;
  return AIDRL_OK;
}

static aidrl_status lag_step(aidrl_plant *p, const double *u, uint32_t nu, double *x, double *y,
                             double *u_applied) {
  double v;
  if (nu != 1) {
    snprintf(p->error, sizeof p->error, "frozen_lag: step: nu = %u, expected 1", (unsigned)nu);
    return AIDRL_E_INVALID_ARG;
  }
  v = u[0] < u_min[0] ? u_min[0] : (u[0] > u_max[0] ? u_max[0] : u[0]);
  p->x = p->a * p->x + (1.0 - p->a) * p->gain * v;
  *x = *y = p->x;
  *u_applied = v;
  return AIDRL_OK;
}

static const aidrl_plant_api api = {sizeof(aidrl_plant_api),
                                    lag_create,
                                    lag_destroy,
                                    lag_last_error,
                                    lag_info,
                                    lag_reset,
                                    lag_step,
                                    NULL,
                                    NULL};

static const aidrl_plugin_descriptor descriptor = {sizeof(aidrl_plugin_descriptor),
                                                   AIDRL_ABI_MAJOR,
                                                   AIDRL_ABI_MINOR,
                                                   AIDRL_KIND_PLANT,
                                                   "frozen_lag",
                                                   "1.0.0",
                                                   "First-order lag built against the frozen ABI 1.0 header",
                                                   sizeof schema / sizeof schema[0],
                                                   schema,
                                                   &api};

const aidrl_plugin_descriptor *aidrl_plugin_entry_v1(uint32_t host_abi_minor) {
  (void)host_abi_minor;
  return &descriptor;
}
