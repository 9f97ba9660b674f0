/* A prior plugin built against the frozen plugin.h of ABI 1.0: what a prior
 * compiled before ABI 1.2 added describe_law looks like to today's host. A
 * P law u = kp * (r - y) + u0 on one loop. Its table ends at get_param, so
 * the host must treat describe_law as absent, never read past struct_size,
 * and refuse to export it with a message that says why. */
#include <aidrl/plugin_v1_0.h>

#include <stdio.h>
#include <stdlib.h>

static const aidrl_param_info p_kp = {sizeof(aidrl_param_info),
                                      AIDRL_PARAM_REAL,
                                      "kp",
                                      2.0,
                                      NULL,
                                      -1e6,
                                      1e6,
                                      "V/cm",
                                      "Proportional gain.",
                                      NULL,
                                      0};
static const aidrl_param_info p_u0 = {sizeof(aidrl_param_info),
                                      AIDRL_PARAM_REAL,
                                      "u0",
                                      5.0,
                                      NULL,
                                      -1e6,
                                      1e6,
                                      "V",
                                      "Input at zero error.",
                                      NULL,
                                      0};
static const aidrl_param_info *const schema[] = {&p_kp, &p_u0};

struct aidrl_prior {
  double kp, u0;
  char error[128];
};

static aidrl_status gain_create(const aidrl_host *host, const aidrl_plant_info *plant, aidrl_prior **out,
                                char *err, uint32_t err_cap) {
  aidrl_prior *p;
  if (plant->n_input != 1 || plant->n_output != 1) {
    snprintf(err, err_cap, "frozen_gain: needs one input and one output");
    return AIDRL_E_INVALID_ARG;
  }
  p = (aidrl_prior *)calloc(1, sizeof *p);
  if (p == NULL) return AIDRL_E_NOMEM;
  if (host->param_real(host->ctx, "kp", &p->kp) != AIDRL_OK ||
      host->param_real(host->ctx, "u0", &p->u0) != AIDRL_OK) {
    free(p);
    snprintf(err, err_cap, "frozen_gain: cannot read kp and u0");
    return AIDRL_E_INVALID_ARG;
  }
  *out = p;
  return AIDRL_OK;
}

static void gain_destroy(aidrl_prior *p) { free(p); }
static const char *gain_last_error(aidrl_prior *p) { return p->error; }
static aidrl_status gain_reset(aidrl_prior *p) {
  (void)p;
  return AIDRL_OK;
}

static aidrl_status gain_compute(aidrl_prior *p, const double *x, uint32_t nx, const double *y, uint32_t ny,
                                 const double *r, uint32_t nr, double *u, uint32_t nu) {
  (void)x;
  (void)nx;
  if (ny != 1 || nr != 1 || nu != 1) {
    snprintf(p->error, sizeof p->error, "frozen_gain: compute: one output and one input expected");
    return AIDRL_E_INVALID_ARG;
  }
  u[0] = p->kp * (r[0] - y[0]) + p->u0;
  return AIDRL_OK;
}

static const aidrl_prior_api api = {sizeof(aidrl_prior_api),
                                    gain_create,
                                    gain_destroy,
                                    gain_last_error,
                                    gain_reset,
                                    gain_compute,
                                    NULL,
                                    NULL};

static const aidrl_plugin_descriptor descriptor = {sizeof(aidrl_plugin_descriptor),
                                                   AIDRL_ABI_MAJOR,
                                                   AIDRL_ABI_MINOR,
                                                   AIDRL_KIND_PRIOR,
                                                   "frozen_gain",
                                                   "1.0.0",
                                                   "P prior built against the frozen ABI 1.0 header",
                                                   sizeof schema / sizeof schema[0],
                                                   schema,
                                                   &api};

const aidrl_plugin_descriptor *aidrl_plugin_entry_v1(uint32_t host_abi_minor) {
  (void)host_abi_minor;
  return &descriptor;
}
