/*
 * The report tests' plant in °C and %: `outputs` (1 or 2) independent
 * heaters, each a first-order lag from its own input,
 *
 *     T_i[k+1] = a T_i[k] + (1 - a) (T_ambient + gain * P_i[k]),  a = exp(-Ts / tau),
 *
 * sampled exactly (zero-order hold), P_i in [0, 100] %, T_i in [20, 80] °C,
 * starting at ambient (20 °C, ABI 1.1 state_start). No noise: a report on it
 * is the same on every machine. Nothing in it is a double tank's: no cm, no V,
 * so any such text in a report on it comes from the host.
 */
#include <aidrl/plugin.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_OUTPUTS 2
#define SAMPLE_TIME 1.0
#define AMBIENT 20.0
#define GAIN 0.6 /* °C per %: 100 % holds 80 °C */

static const double kInputMin[MAX_OUTPUTS] = {0.0, 0.0}, kInputMax[MAX_OUTPUTS] = {100.0, 100.0};
static const double kInputSafe[MAX_OUTPUTS] = {0.0, 0.0};
static const double kTempMin[MAX_OUTPUTS] = {AMBIENT, AMBIENT}, kTempMax[MAX_OUTPUTS] = {80.0, 80.0};
static const double kStart[MAX_OUTPUTS] = {AMBIENT, AMBIENT};
static const char *const kTempNames[MAX_OUTPUTS] = {"T1", "T2"}, *const kPowerNames[MAX_OUTPUTS] = {"P1",
                                                                                                    "P2"};
static const char *const kCelsius[MAX_OUTPUTS] = {"°C", "°C"}, *const kPercent[MAX_OUTPUTS] = {"%", "%"};

struct aidrl_plant {
  aidrl_plant_info info;
  double a;
  double t[MAX_OUTPUTS];
  uint32_t n;
  int started;
  char error[160];
};

static aidrl_status fail(aidrl_plant *p, aidrl_status status, const char *message) {
  snprintf(p->error, sizeof p->error, "%s", message);
  return status;
}

static void fill_info(aidrl_plant *p) {
  aidrl_plant_info *i = &p->info;
  i->struct_size = sizeof *i;
  i->flags = AIDRL_PLANT_FLAG_SIMULATOR;
  i->n_state = i->n_output = i->n_input = p->n;
  i->sample_time_s = SAMPLE_TIME;
  i->input_min = kInputMin;
  i->input_max = kInputMax;
  i->input_safe = kInputSafe;
  i->state_min = i->output_min = kTempMin;
  i->state_max = i->output_max = kTempMax;
  i->state_names = i->output_names = kTempNames;
  i->input_names = kPowerNames;
  i->state_units = i->output_units = kCelsius;
  i->input_units = kPercent;
  i->state_start = kStart;
}

static aidrl_status create(const aidrl_host *host, aidrl_plant **out, char *err, uint32_t err_cap) {
  double outputs = 0.0, tau = 0.0;
  aidrl_plant *p;
  if (host == NULL || out == NULL) return AIDRL_E_INVALID_ARG;
  *out = NULL;
  if (host->param_real(host->ctx, "outputs", &outputs) != AIDRL_OK ||
      host->param_real(host->ctx, "tau", &tau) != AIDRL_OK) {
    if (err != NULL && err_cap > 0) snprintf(err, err_cap, "the host gives no value for outputs or tau");
    return AIDRL_E_INVALID_ARG;
  }
  p = (aidrl_plant *)calloc(1, sizeof *p);
  if (p == NULL) return AIDRL_E_NOMEM;
  p->n = (uint32_t)outputs;
  p->a = exp(-SAMPLE_TIME / tau);
  fill_info(p);
  *out = p;
  return AIDRL_OK;
}

static void destroy(aidrl_plant *p) { free(p); }
static const char *last_error(aidrl_plant *p) { return p->error; }
static const aidrl_plant_info *info(aidrl_plant *p) { return &p->info; }

static aidrl_status reset(aidrl_plant *p, uint64_t seed, const double *x0, uint32_t nx, double *x,
                          double *y) {
  uint32_t i;
  p->error[0] = '\0';
  if (x0 != NULL && nx != p->n) return fail(p, AIDRL_E_INVALID_ARG, "x0: one temperature per heater");
  for (i = 0; i < p->n; ++i) {
    /* Without x0: a fixed hash of the seed in [20, 80] °C. */
    p->t[i] = x0 != NULL ? x0[i] : AMBIENT + (double)((seed + 37u * i) % 61u);
    x[i] = y[i] = p->t[i];
  }
  p->started = 1;
  return AIDRL_OK;
}

static aidrl_status step(aidrl_plant *p, const double *u, uint32_t nu, double *x, double *y,
                         double *u_applied) {
  uint32_t i;
  p->error[0] = '\0';
  if (!p->started) return fail(p, AIDRL_E_BAD_STATE, "step before the first reset: call reset first");
  if (nu != p->n) return fail(p, AIDRL_E_INVALID_ARG, "u: one power per heater");
  for (i = 0; i < p->n; ++i) {
    const double v = u[i] < kInputMin[i] ? kInputMin[i] : u[i] > kInputMax[i] ? kInputMax[i] : u[i];
    p->t[i] = p->a * p->t[i] + (1.0 - p->a) * (AMBIENT + GAIN * v);
    x[i] = y[i] = p->t[i];
    u_applied[i] = v;
  }
  return AIDRL_OK;
}

static aidrl_status safe_stop(aidrl_plant *p) {
  p->error[0] = '\0';
  return AIDRL_OK;
}

static const aidrl_param_info kOutputs = {sizeof(aidrl_param_info),
                                          AIDRL_PARAM_INT,
                                          "outputs",
                                          1.0,
                                          NULL,
                                          1.0,
                                          (double)MAX_OUTPUTS,
                                          "",
                                          "Number of independent heaters (outputs T1, T2; inputs P1, P2).",
                                          NULL,
                                          0,
                                          0};
static const aidrl_param_info kTau = {sizeof(aidrl_param_info),
                                      AIDRL_PARAM_REAL,
                                      "tau",
                                      10.0,
                                      NULL,
                                      0.1,
                                      1e4,
                                      "s",
                                      "Time constant of each heater.",
                                      NULL,
                                      0,
                                      0};
static const aidrl_param_info *const kParams[] = {&kOutputs, &kTau};

static const aidrl_plant_api kApi = {
    sizeof(aidrl_plant_api), create, destroy, last_error, info, reset, step, safe_stop, NULL};

static const aidrl_plugin_descriptor kDescriptor = {
    sizeof(aidrl_plugin_descriptor),
    AIDRL_ABI_MAJOR,
    AIDRL_ABI_MINOR,
    AIDRL_KIND_PLANT,
    "report_celsius",
    "1.0.0",
    "Independent first-order heaters in °C and % (report tests)",
    2,
    kParams,
    &kApi};

AIDRL_PLUGIN_EXPORT const aidrl_plugin_descriptor *aidrl_plugin_entry_v1(uint32_t host_abi_minor) {
  (void)host_abi_minor;
  return &kDescriptor;
}
