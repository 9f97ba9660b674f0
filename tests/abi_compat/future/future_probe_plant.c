/* A plant plugin built against the generated future 1.3 header, in which
 * aidrl_host and aidrl_plant_info have a member future_member appended and
 * aidrl_plant_api a function future_function: what a plugin compiled after
 * 1.3 is released looks like to today's 1.2 host. It reads the host's
 * future_member only under AIDRL_STRUCT_HAS() and logs what it found, so a
 * test can see that the host's struct (struct_size 64 on LP64, unchanged
 * since 1.0) is accepted and the member treated as absent; in the other
 * direction it hands the host an info struct and a function table 8 bytes
 * larger than the host's own sizeof, as a 1.3 plugin would, with the 1.2
 * member state_start (x = 3 cm) before the appended one. The plant is a
 * fixed first-order lag,
 *
 *     x+ = 0.5 x + 0.5 u,   y = x,   u in [0, 10] V. */
#include <aidrl/plugin.h>

#include <stdio.h>
#include <stdlib.h>

/* What a 1.3 plugin assumes when a host does not know future_member. */
#define FUTURE_MEMBER_ABSENT 0u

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
                                      0,
                                      0};
static const aidrl_param_info *const schema[] = {&p_ts};

static const double u_min[1] = {0.0}, u_max[1] = {10.0}, u_safe[1] = {0.0};
static const double x_min[1] = {0.0}, x_max[1] = {10.0}, x_start[1] = {3.0};
static const char *const x_names[1] = {"x"}, *const y_names[1] = {"y"}, *const u_names[1] = {"u"};
static const char *const cm[1] = {"cm"}, *const volt[1] = {"V"};

struct aidrl_plant {
  aidrl_plant_info info;
  double x;
  char error[128];
};

static void log_what_the_host_offers(const aidrl_host *host) {
  char line[160];
  if (AIDRL_STRUCT_HAS(host, aidrl_host, future_member))
    snprintf(line, sizeof line, "future_probe: host struct_size %u, abi_minor %u: future_member = %llu",
             (unsigned)host->struct_size, (unsigned)host->abi_minor, (unsigned long long)host->future_member);
  else
    snprintf(line, sizeof line, "future_probe: host struct_size %u, abi_minor %u: future_member absent (%u)",
             (unsigned)host->struct_size, (unsigned)host->abi_minor, FUTURE_MEMBER_ABSENT);
  if (host->log != NULL) host->log(host->ctx, AIDRL_LOG_INFO, line);
}

static aidrl_status probe_create(const aidrl_host *host, aidrl_plant **out, char *err, uint32_t err_cap) {
  double ts = 0;
  aidrl_plant *p;
  if (out == NULL) return AIDRL_E_INVALID_ARG;
  *out = NULL;
  /* The 1.0 size, not sizeof: sizeof(aidrl_host) is 8 bytes larger here. */
  if (host == NULL || host->struct_size < AIDRL_HOST_SIZE_V1_0) {
    if (err != NULL && err_cap > 0)
      snprintf(err, err_cap, "future_probe: the host struct is smaller than ABI 1.0's");
    return AIDRL_E_INVALID_ARG;
  }
  if (host->param_real(host->ctx, "sample_time", &ts) != AIDRL_OK) {
    if (err != NULL && err_cap > 0) snprintf(err, err_cap, "future_probe: cannot read sample_time");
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
  p->info.state_start = x_start; /* ABI 1.1: the host reads it (its struct covers it) */
  p->info.future_member = 11u;   /* a 1.2 host does not know it and never reads it */
  log_what_the_host_offers(host);
  *out = p;
  return AIDRL_OK;
}

static void probe_destroy(aidrl_plant *p) { free(p); }
static const char *probe_last_error(aidrl_plant *p) { return p->error; }
static const aidrl_plant_info *probe_info(aidrl_plant *p) { return &p->info; }

static aidrl_status probe_reset(aidrl_plant *p, uint64_t seed, const double *x0, uint32_t nx, double *x,
                                double *y) {
  p->error[0] = '\0';
  if (x0 != NULL && nx != 1) {
    snprintf(p->error, sizeof p->error, "future_probe: reset: nx = %u, expected 1", (unsigned)nx);
    return AIDRL_E_INVALID_ARG;
  }
  p->x = x0 != NULL ? x0[0] : (double)(seed % 1001u) / 100.0;
  *x = *y = p->x;
  return AIDRL_OK;
}

/* The appended 1.3 function: a 1.2 host never calls it. */
static aidrl_status probe_future_function(aidrl_plant *p) {
  snprintf(p->error, sizeof p->error, "future_probe: future_function called by a host that cannot know it");
  return AIDRL_E_INTERNAL;
}

static aidrl_status probe_step(aidrl_plant *p, const double *u, uint32_t nu, double *x, double *y,
                               double *u_applied) {
  double v;
  if (nu != 1) {
    snprintf(p->error, sizeof p->error, "future_probe: step: nu = %u, expected 1", (unsigned)nu);
    return AIDRL_E_INVALID_ARG;
  }
  v = u[0] < u_min[0] ? u_min[0] : (u[0] > u_max[0] ? u_max[0] : u[0]);
  p->x = 0.5 * p->x + 0.5 * v;
  *x = *y = p->x;
  *u_applied = v;
  return AIDRL_OK;
}

static const aidrl_plant_api api = {sizeof(aidrl_plant_api),
                                    probe_create,
                                    probe_destroy,
                                    probe_last_error,
                                    probe_info,
                                    probe_reset,
                                    probe_step,
                                    NULL,
                                    NULL,
                                    probe_future_function};

static const aidrl_plugin_descriptor descriptor = {sizeof(aidrl_plugin_descriptor),
                                                   AIDRL_ABI_MAJOR,
                                                   AIDRL_ABI_MINOR,
                                                   AIDRL_KIND_PLANT,
                                                   "future_probe",
                                                   "1.3.0",
                                                   "First-order lag built against a future ABI 1.3 header",
                                                   sizeof schema / sizeof schema[0],
                                                   schema,
                                                   &api};

const aidrl_plugin_descriptor *aidrl_plugin_entry_v1(uint32_t host_abi_minor) {
  (void)host_abi_minor;
  return &descriptor;
}
