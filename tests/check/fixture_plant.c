/*
 * A first-order lag plant written against plugin.h alone, correct in every
 * way `aidrl check` looks at, and broken in exactly one of them when built
 * with one of these defines (tests/check/CMakeLists.txt builds each):
 *   CHECK_FIXTURE_CRASH_IN_CREATE     create dereferences NULL
 *   CHECK_FIXTURE_SHORT_TABLE         the plant table's struct_size is below ABI 1.0's
 *   CHECK_FIXTURE_DEFAULT_OUT_OF_RANGE the default of tau lies outside its range
 *   CHECK_FIXTURE_PATH_ON_REAL        tau, a REAL, carries AIDRL_PARAM_FLAG_PATH (for strings only)
 *   CHECK_FIXTURE_NONDETERMINISTIC    the noise is seeded from the clock, not the reset's seed
 *   CHECK_FIXTURE_EXTRA_EXPORT        a helper function is exported too (built without the version script)
 *   CHECK_FIXTURE_HANG_IN_STEP        step never returns after 60 steps of an episode
 *   CHECK_FIXTURE_EXIT_IN_SAFE_STOP   safe_stop ends the process with status 3
 *
 *   x[k+1] = a x[k] + (1 - a) gain u[k] + noise,  a = exp(-sample_time / tau),  y = x
 */
#include <aidrl/plugin.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define SAMPLE_TIME 0.1

struct aidrl_plant {
  const aidrl_host *host;
  double tau, gain, noise_std;
  double x;
  uint64_t rng;
  int started;
  long steps;
  char error[256];
  aidrl_plant_info info;
};

static const double kInputMin[1] = {0.0}, kInputMax[1] = {10.0}, kInputSafe[1] = {0.0};
static const double kStateMin[1] = {0.0}, kStateMax[1] = {10.0};
static const char *const kStateNames[1] = {"level"}, *const kOutputNames[1] = {"level"};
static const char *const kInputNames[1] = {"pump"}, *const kUnits[1] = {"cm"}, *const kInputUnits[1] = {"V"};

static uint64_t splitmix64(uint64_t *state) {
  uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/* Uniform in [-1, 1). */
static double noise(uint64_t *state) { return (double)(splitmix64(state) >> 11) * 0x1.0p-52 - 1.0; }

static aidrl_status fail(aidrl_plant *p, aidrl_status status, const char *message) {
  snprintf(p->error, sizeof p->error, "%s", message);
  return status;
}

static aidrl_status read_real(const aidrl_host *host, const char *name, double *value, char *err,
                              uint32_t cap) {
  if (host->param_real(host->ctx, name, value) == AIDRL_OK) return AIDRL_OK;
  snprintf(err, cap, "the host gives no value for %s", name);
  return AIDRL_E_INVALID_ARG;
}

static void fill_info(aidrl_plant *p) {
  aidrl_plant_info *i = &p->info;
  i->struct_size = sizeof *i;
  i->flags = AIDRL_PLANT_FLAG_SIMULATOR;
  i->n_state = i->n_output = i->n_input = 1;
  i->sample_time_s = SAMPLE_TIME;
  i->input_min = kInputMin;
  i->input_max = kInputMax;
  i->input_safe = kInputSafe;
  i->state_min = i->output_min = kStateMin;
  i->state_max = i->output_max = kStateMax;
  i->state_names = kStateNames;
  i->output_names = kOutputNames;
  i->input_names = kInputNames;
  i->state_units = i->output_units = kUnits;
  i->input_units = kInputUnits;
}

#ifdef CHECK_FIXTURE_CRASH_IN_CREATE
/* A store through NULL: SIGSEGV. Not instrumented, so that a sanitizer
 * build crashes by the signal too instead of reporting the store. */
__attribute__((no_sanitize("address", "undefined"))) static void crash(void) {
  volatile int *volatile nowhere = NULL;
  *nowhere = 1;
}
#endif

static aidrl_status create(const aidrl_host *host, aidrl_plant **out, char *err, uint32_t err_cap) {
  double refuse = 0.0;
#ifdef CHECK_FIXTURE_CRASH_IN_CREATE
  crash();
#endif
  if (host == NULL || out == NULL) return AIDRL_E_INVALID_ARG;
  *out = NULL;
  aidrl_plant *p = calloc(1, sizeof *p);
  if (p == NULL) return AIDRL_E_NOMEM;
  p->host = host;
  aidrl_status s = read_real(host, "tau", &p->tau, err, err_cap);
  if (s == AIDRL_OK) s = read_real(host, "gain", &p->gain, err, err_cap);
  if (s == AIDRL_OK) s = read_real(host, "noise_std", &p->noise_std, err, err_cap);
  if (s == AIDRL_OK) s = read_real(host, "refuse_create", &refuse, err, err_cap);
  if (s == AIDRL_OK && refuse != 0.0) {
    snprintf(err, err_cap, "refuse_create is true; set it to false");
    s = AIDRL_E_INVALID_ARG;
  }
  if (s != AIDRL_OK) {
    free(p);
    return s;
  }
  fill_info(p);
  host->log(host->ctx, AIDRL_LOG_INFO, "lag fixture created");
  *out = p;
  return AIDRL_OK;
}

static void destroy(aidrl_plant *p) { free(p); }
static const char *last_error(aidrl_plant *p) { return p->error; }
static const aidrl_plant_info *info(aidrl_plant *p) { return &p->info; }

static aidrl_status reset(aidrl_plant *p, uint64_t seed, const double *x0, uint32_t nx, double *x,
                          double *y) {
  p->error[0] = '\0';
  if (x == NULL || y == NULL) return fail(p, AIDRL_E_INVALID_ARG, x == NULL ? "x is NULL" : "y is NULL");
  if (x0 != NULL && nx != 1) return fail(p, AIDRL_E_INVALID_ARG, "x0: length must be 1 (n_state)");
  if (p->host->stop_requested(p->host->ctx)) return fail(p, AIDRL_E_DISCARD, "a stop was requested");
  p->rng = seed;
#ifdef CHECK_FIXTURE_NONDETERMINISTIC
  struct timespec now;
  clock_gettime(CLOCK_MONOTONIC, &now);
  p->rng ^= (uint64_t)now.tv_nsec;
#endif
  p->x = x0 != NULL ? x0[0] : kStateMin[0] + (kStateMax[0] - kStateMin[0]) * 0.5 * (noise(&p->rng) + 1.0);
  p->started = 1;
  p->steps = 0;
  x[0] = y[0] = p->x;
  return AIDRL_OK;
}

static aidrl_status step(aidrl_plant *p, const double *u, uint32_t nu, double *x, double *y,
                         double *u_applied) {
  p->error[0] = '\0';
  if (!p->started) return fail(p, AIDRL_E_BAD_STATE, "step before the first reset: call reset first");
  if (u == NULL || x == NULL || y == NULL || u_applied == NULL)
    return fail(p, AIDRL_E_INVALID_ARG, "u, x, y and u_applied must not be NULL");
  if (nu != 1) return fail(p, AIDRL_E_INVALID_ARG, "u: length must be 1 (n_input)");
#ifdef CHECK_FIXTURE_HANG_IN_STEP
  if (++p->steps > 60)
    for (;;) pause();
#endif
  const double v = u[0] < kInputMin[0] ? kInputMin[0] : u[0] > kInputMax[0] ? kInputMax[0] : u[0];
  const double a = exp(-SAMPLE_TIME / p->tau);
  p->x = a * p->x + (1.0 - a) * p->gain * v + p->noise_std * noise(&p->rng);
  x[0] = y[0] = p->x;
  u_applied[0] = v;
  return AIDRL_OK;
}

static aidrl_status safe_stop(aidrl_plant *p) {
#ifdef CHECK_FIXTURE_EXIT_IN_SAFE_STOP
  _exit(3);
#endif
  p->error[0] = '\0';
  return AIDRL_OK;
}

static const aidrl_param_info kTau = {sizeof(aidrl_param_info),
                                      AIDRL_PARAM_REAL,
                                      "tau",
#ifdef CHECK_FIXTURE_DEFAULT_OUT_OF_RANGE
                                      5.0,
#else
                                      0.5,
#endif
                                      NULL,
                                      0.01,
                                      1.0,
                                      "s",
                                      "Time constant of the lag.",
                                      NULL,
#ifdef CHECK_FIXTURE_PATH_ON_REAL
                                      AIDRL_PARAM_FLAG_PATH,
#else
                                      0,
#endif
                                      0};
static const aidrl_param_info kGain = {sizeof(aidrl_param_info),
                                       AIDRL_PARAM_REAL,
                                       "gain",
                                       1.0,
                                       NULL,
                                       0.0,
                                       1.0,
                                       "cm/V",
                                       "Level per volt at equilibrium.",
                                       NULL,
                                       0,
                                       0};
static const aidrl_param_info kNoise = {sizeof(aidrl_param_info),
                                        AIDRL_PARAM_REAL,
                                        "noise_std",
                                        0.01,
                                        NULL,
                                        0.0,
                                        1.0,
                                        "cm",
                                        "Amplitude of the uniform noise added per step.",
                                        NULL,
                                        0,
                                        0};
static const aidrl_param_info kRefuse = {sizeof(aidrl_param_info),
                                         AIDRL_PARAM_BOOL,
                                         "refuse_create",
                                         0.0,
                                         NULL,
                                         0.0,
                                         1.0,
                                         "",
                                         "Makes create fail (to test a host).",
                                         NULL,
                                         0,
                                         0};
static const aidrl_param_info *const kParams[] = {&kTau, &kGain, &kNoise, &kRefuse};

static const aidrl_plant_api kApi = {
#ifdef CHECK_FIXTURE_SHORT_TABLE
    (uint32_t)(AIDRL_PLANT_API_SIZE_V1_0 -
               sizeof(void *)), /* as if built against a header without set_param */
#else
    sizeof(aidrl_plant_api),
#endif
    create,
    destroy,
    last_error,
    info,
    reset,
    step,
    safe_stop,
    NULL};

static const aidrl_plugin_descriptor kDescriptor = {sizeof(aidrl_plugin_descriptor),
                                                    AIDRL_ABI_MAJOR,
                                                    AIDRL_ABI_MINOR,
                                                    AIDRL_KIND_PLANT,
                                                    "check_lag",
                                                    "1.0.0",
                                                    "A first-order lag for the checker's tests",
                                                    4,
                                                    kParams,
                                                    &kApi};

#ifdef CHECK_FIXTURE_EXTRA_EXPORT
int check_fixture_helper(void) { return 42; }
#endif

AIDRL_PLUGIN_EXPORT const aidrl_plugin_descriptor *aidrl_plugin_entry_v1(uint32_t host_abi_minor) {
  (void)host_abi_minor;
  return &kDescriptor;
}
