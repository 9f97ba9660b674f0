/* A host built against the frozen plugin.h of ABI 1.0 and nothing else:
 * what a host compiled when 1.0 was released looks like to today's
 * plugins. It dlopens the real double_tank, p_controller, pi_controller and
 * ppo plugins, reads their descriptors and drives each through its table
 * with structs of the 1.0 size (aidrl_host, aidrl_learner_config,
 * aidrl_tuning_plant, aidrl_learner_stats), resolving every parameter to
 * its schema default as the 1.0 host would for an empty manifest section.
 *
 *     aidrl_frozen_host DOUBLE_TANK.so P_CONTROLLER.so PI_CONTROLLER.so PPO.so
 *
 * Prints one line per check that fails (what was expected, what came) and
 * exits 1 if any did, 0 otherwise. */
#define _POSIX_C_SOURCE 200809L

#include <aidrl/plugin_v1_0.h>

#include <dlfcn.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static int failures = 0;

#define EXPECT(condition, ...)                                               \
  do {                                                                       \
    if (!(condition)) {                                                      \
      ++failures;                                                            \
      fprintf(stderr, "FAIL (frozen_host.c:%d) %s: ", __LINE__, #condition); \
      fprintf(stderr, __VA_ARGS__);                                          \
      fputc('\n', stderr);                                                   \
    }                                                                        \
  } while (0)

/* The end of a 1.0 member: the least struct_size that holds it. */
#define END_OF(type, member) (offsetof(type, member) + sizeof(((type *)0)->member))

/* ------------------------------------------------------------ host services */

/* A parameter the scenario sets instead of its default. */
typedef struct override_value {
  const char *name;
  double value;
} override_value;

typedef struct host_context {
  const aidrl_plugin_descriptor *descriptor;
  const override_value *overrides; /* terminated by a NULL name */
} host_context;

static const aidrl_param_info *find_param(const host_context *c, const char *name) {
  uint32_t i;
  for (i = 0; i < c->descriptor->n_params; ++i)
    if (strcmp(c->descriptor->params[i]->name, name) == 0) return c->descriptor->params[i];
  return NULL;
}

static void host_log(void *ctx, int32_t level, const char *message) {
  (void)ctx;
  if (level >= AIDRL_LOG_INFO) printf("  [%s] %s\n", ((host_context *)ctx)->descriptor->name, message);
}

static aidrl_status host_param_real(void *ctx, const char *name, double *value) {
  const host_context *c = (const host_context *)ctx;
  const aidrl_param_info *p = find_param(c, name);
  const override_value *o;
  if (p == NULL) return AIDRL_E_DISCARD;
  if (p->type != AIDRL_PARAM_REAL && p->type != AIDRL_PARAM_INT && p->type != AIDRL_PARAM_BOOL)
    return AIDRL_E_INVALID_ARG;
  for (o = c->overrides; o != NULL && o->name != NULL; ++o)
    if (strcmp(o->name, name) == 0) {
      *value = o->value;
      return AIDRL_OK;
    }
  if (p->flags & AIDRL_PARAM_FLAG_OPTIONAL) return AIDRL_E_DISCARD;
  *value = p->default_value;
  return AIDRL_OK;
}

static aidrl_status host_param_text(void *ctx, const char *name, char *buf, uint32_t cap, uint32_t *needed) {
  const aidrl_param_info *p = find_param((const host_context *)ctx, name);
  size_t n;
  if (p == NULL || p->default_text == NULL) return AIDRL_E_DISCARD;
  if (p->type != AIDRL_PARAM_STRING) return AIDRL_E_INVALID_ARG;
  n = strlen(p->default_text);
  if (needed != NULL) *needed = (uint32_t)n;
  if (buf == NULL || cap <= n) return AIDRL_INCOMPLETE;
  memcpy(buf, p->default_text, n + 1);
  return AIDRL_OK;
}

static aidrl_status host_param_list(void *ctx, const char *name, double *values, uint32_t cap,
                                    uint32_t *count) {
  const aidrl_param_info *p = find_param((const host_context *)ctx, name);
  const char *at;
  uint32_t n = 0;
  if (p == NULL || p->default_text == NULL) return AIDRL_E_DISCARD;
  if (p->type != AIDRL_PARAM_REAL_LIST && p->type != AIDRL_PARAM_INT_LIST) return AIDRL_E_INVALID_ARG;
  for (at = p->default_text; *at != '\0';) {
    char *end = NULL;
    const double v = strtod(at, &end);
    if (end == at) return AIDRL_E_INVALID_ARG;
    if (n < cap && values != NULL) values[n] = v;
    ++n;
    at = *end == ',' ? end + 1 : end;
  }
  if (count != NULL) *count = n;
  return n > cap ? AIDRL_INCOMPLETE : AIDRL_OK;
}

static int64_t host_monotonic_ns(void *ctx) {
  struct timespec t;
  (void)ctx;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (int64_t)t.tv_sec * 1000000000 + t.tv_nsec;
}

static int32_t host_stop_requested(void *ctx) {
  (void)ctx;
  return 0;
}

/* The 1.0 host services: struct_size is this host's sizeof, 64 on LP64. */
static aidrl_host make_host(host_context *c) {
  aidrl_host h;
  memset(&h, 0, sizeof h);
  h.struct_size = sizeof h;
  h.abi_minor = AIDRL_ABI_MINOR;
  h.ctx = c;
  h.log = host_log;
  h.param_real = host_param_real;
  h.param_text = host_param_text;
  h.param_list = host_param_list;
  h.monotonic_ns = host_monotonic_ns;
  h.stop_requested = host_stop_requested;
  return h;
}

/* Checks that a call refused a struct shorter than 1.0 with
 * AIDRL_E_INVALID_ARG and a message containing expected. */
static void expect_refused(const char *what, aidrl_status status, const char *message, const char *expected) {
  EXPECT(status == AIDRL_E_INVALID_ARG, "%s: status %d, expected AIDRL_E_INVALID_ARG", what, (int)status);
  EXPECT(message != NULL && strstr(message, expected) != NULL, "%s: message \"%s\" lacks \"%s\"", what,
         message != NULL ? message : "(null)", expected);
}

/* --------------------------------------------------------------- loading */

static const aidrl_plugin_descriptor *load(const char *path, int32_t kind, const char *name) {
  void *handle = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  aidrl_plugin_entry_fn entry;
  const aidrl_plugin_descriptor *d;
  uint32_t i;
  if (handle == NULL) {
    fprintf(stderr, "FAIL: cannot dlopen %s: %s\n", path, dlerror());
    exit(1);
  }
  *(void **)(&entry) = dlsym(handle, AIDRL_PLUGIN_ENTRY_SYMBOL);
  if (entry == NULL) {
    fprintf(stderr, "FAIL: %s has no %s\n", path, AIDRL_PLUGIN_ENTRY_SYMBOL);
    exit(1);
  }
  d = entry(AIDRL_ABI_MINOR);
  if (d == NULL) {
    fprintf(stderr, "FAIL: %s refused a 1.0 host (its entry returned NULL)\n", path);
    exit(1);
  }
  EXPECT(d->struct_size >= END_OF(aidrl_plugin_descriptor, api), "%s: descriptor struct_size %u", path,
         (unsigned)d->struct_size);
  EXPECT(d->abi_major == 1 && d->kind == kind && strcmp(d->name, name) == 0,
         "%s: abi_major %u, kind %d, name %s", path, (unsigned)d->abi_major, (int)d->kind, d->name);
  for (i = 0; i < d->n_params; ++i)
    EXPECT(d->params[i]->struct_size >= END_OF(aidrl_param_info, flags), "%s: param %u struct_size %u", path,
           (unsigned)i, (unsigned)d->params[i]->struct_size);
  printf("%s: loaded %s %s (ABI %u.%u)\n", name, d->name, d->version, (unsigned)d->abi_major,
         (unsigned)d->abi_minor);
  return d;
}

/* ------------------------------------------------------------------ plant */

typedef struct plant_handle {
  const aidrl_plant_api *api;
  aidrl_plant *inst;
  const aidrl_plant_info *info;
} plant_handle;

static plant_handle make_plant(const aidrl_plugin_descriptor *d, const aidrl_host *host) {
  plant_handle p;
  char err[256] = "";
  p.api = (const aidrl_plant_api *)d->api;
  p.inst = NULL;
  EXPECT(p.api->struct_size >= END_OF(aidrl_plant_api, set_param), "plant api struct_size %u",
         (unsigned)p.api->struct_size);
  { /* A host struct one member short of 1.0 is refused, with its sizes. */
    aidrl_host short_host = *host;
    aidrl_status s;
    char expected[128];
    short_host.struct_size = (uint32_t)(END_OF(aidrl_host, stop_requested) - sizeof(void *));
    snprintf(expected, sizeof expected, "aidrl_host has struct_size %u, below the %u bytes of ABI 1.0",
             (unsigned)short_host.struct_size, (unsigned)END_OF(aidrl_host, stop_requested));
    s = p.api->create(&short_host, &p.inst, err, sizeof err);
    expect_refused("create with a short aidrl_host", s, err, expected);
    EXPECT(p.inst == NULL, "a refused create returned an instance");
  }
  if (p.api->create(host, &p.inst, err, sizeof err) != AIDRL_OK) {
    fprintf(stderr, "FAIL: %s refused the 1.0 aidrl_host (struct_size %u): %s\n", d->name,
            (unsigned)host->struct_size, err);
    exit(1);
  }
  p.info = p.api->info(p.inst);
  EXPECT(p.info != NULL && p.info->struct_size >= END_OF(aidrl_plant_info, input_units), "plant info");
  EXPECT(p.info->n_state == 2 && p.info->n_output == 1 && p.info->n_input == 1, "double_tank sizes %u %u %u",
         (unsigned)p.info->n_state, (unsigned)p.info->n_output, (unsigned)p.info->n_input);
  return p;
}

/* A closed loop of the P prior on the tank from equal levels of 2 cm to a
 * set point of 8 cm: the error must shrink. */
static void run_p_loop(plant_handle *plant, const aidrl_plugin_descriptor *prior_d, const aidrl_host *host) {
  const aidrl_prior_api *api = (const aidrl_prior_api *)prior_d->api;
  aidrl_prior *prior = NULL;
  char err[256] = "";
  const double x0[2] = {2.0, 2.0}, r = 8.0;
  double x[2], y = 0, u = 0, u_applied = 0;
  int t;
  EXPECT(api->struct_size >= END_OF(aidrl_prior_api, get_param), "prior api struct_size");
  if (api->create(host, plant->info, &prior, err, sizeof err) != AIDRL_OK) {
    fprintf(stderr, "FAIL: p_controller refused the 1.0 structs: %s\n", err);
    exit(1);
  }
  EXPECT(plant->api->reset(plant->inst, 7, x0, 2, x, &y) == AIDRL_OK, "reset: %s",
         plant->api->last_error(plant->inst));
  EXPECT(api->reset(prior) == AIDRL_OK, "prior reset");
  for (t = 0; t < 200; ++t) {
    EXPECT(api->compute(prior, x, 2, &y, 1, &r, 1, &u, 1) == AIDRL_OK, "compute at %d", t);
    EXPECT(plant->api->step(plant->inst, &u, 1, x, &y, &u_applied) == AIDRL_OK, "step at %d", t);
  }
  EXPECT(fabs(r - y) < 0.5 * fabs(r - x0[1]), "the P loop did not approach the set point: y = %g", y);
  printf("p_controller: 200 steps from 2 cm to r = 8 cm end at %.4f cm\n", y);
  api->destroy(prior);
}

/* ---------------------------------------------------------------- tuning */

static aidrl_status lent_reset(void *ctx, uint64_t seed, const double *x0, double *x, double *y) {
  plant_handle *p = (plant_handle *)ctx;
  return p->api->reset(p->inst, seed, x0, p->info->n_state, x, y);
}

static aidrl_status lent_step(void *ctx, const double *u, double *x, double *y, double *u_applied) {
  plant_handle *p = (plant_handle *)ctx;
  return p->api->step(p->inst, u, p->info->n_input, x, y, u_applied);
}

/* pi_controller tunes its gains on the tank lent through a 1.0
 * aidrl_tuning_plant (struct_size 72 on LP64). */
static void run_tuning(plant_handle *plant, const aidrl_plugin_descriptor *pi_d, host_context *ctx) {
  static const override_value few_evaluations[] = {{"tune_max_evaluations", 12.0}, {NULL, 0.0}};
  const aidrl_prior_api *api = (const aidrl_prior_api *)pi_d->api;
  const double setpoints[2] = {6.0, 10.0}, initial[4] = {2.0, 2.0, 12.0, 12.0};
  aidrl_host host;
  aidrl_prior *prior = NULL;
  aidrl_tuning_plant tp;
  char err[256] = "", expected[128];
  aidrl_status status;
  double kp = -1.0;
  ctx->overrides = few_evaluations;
  host = make_host(ctx);
  if (api->create(&host, plant->info, &prior, err, sizeof err) != AIDRL_OK) {
    fprintf(stderr, "FAIL: pi_controller refused the 1.0 aidrl_host: %s\n", err);
    exit(1);
  }
  memset(&tp, 0, sizeof tp);
  tp.struct_size = sizeof tp;
  tp.ctx = plant;
  tp.info = plant->info;
  tp.reset = lent_reset;
  tp.step = lent_step;
  tp.n_episodes = 2;
  tp.episode_steps = 60;
  tp.setpoints = setpoints;
  tp.initial_states = initial;
  tp.seed = 3;
  tp.struct_size = (uint32_t)(END_OF(aidrl_tuning_plant, seed) - sizeof(uint64_t));
  snprintf(expected, sizeof expected, "aidrl_tuning_plant has struct_size %u, below the %u bytes of ABI 1.0",
           (unsigned)tp.struct_size, (unsigned)END_OF(aidrl_tuning_plant, seed));
  status = api->tune(prior, &tp); /* before last_error(): argument order is unspecified */
  expect_refused("tune with a short aidrl_tuning_plant", status, api->last_error(prior), expected);
  tp.struct_size = sizeof tp;
  EXPECT(api->tune != NULL && api->tune(prior, &tp) == AIDRL_OK,
         "pi_controller refused the 1.0 aidrl_tuning_plant (struct_size %u): %s", (unsigned)tp.struct_size,
         api->last_error(prior));
  EXPECT(api->get_param != NULL && api->get_param(prior, "kp", &kp) == AIDRL_OK && isfinite(kp),
         "kp after tune");
  printf("pi_controller: tuned on a %u-byte aidrl_tuning_plant, kp = %.4f\n", (unsigned)tp.struct_size, kp);
  api->destroy(prior);
}

/* --------------------------------------------------------------- learner */

static void collect(const aidrl_learner_api *api, aidrl_learner *l, int n) {
  double obs[3] = {0.2, -0.1, 0.5}, action = 0.0;
  int t;
  for (t = 0; t < n; ++t) {
    EXPECT(api->act(l, obs, 3, 1, &action, 1) == AIDRL_OK, "act at %d: %s", t, api->last_error(l));
    obs[0] = 0.9 * obs[0] + 0.1 * action;
    EXPECT(api->observe(l, -fabs(obs[0] - obs[2]), obs, 3, 0, (t + 1) % 50 == 0) == AIDRL_OK, "observe at %d",
           t);
  }
}

/* A later host's larger stats struct: 1.0's members and 16 more bytes. */
typedef struct later_stats {
  aidrl_learner_stats v1_0;
  unsigned char appended[16];
} later_stats;

static void run_learner(const aidrl_plugin_descriptor *d, const aidrl_host *host) {
  const aidrl_learner_api *api = (const aidrl_learner_api *)d->api;
  aidrl_learner_config config;
  aidrl_learner *l = NULL;
  later_stats later;
  aidrl_learner_stats short_stats;
  char err[256] = "", expected[128];
  double obs[3] = {0.2, -0.1, 0.5}, action = 1.0;
  uint64_t size = 0, written = 0;
  unsigned char *blob;
  size_t i;
  EXPECT(api->struct_size >= END_OF(aidrl_learner_api, load_state), "learner api struct_size");
  memset(&config, 0, sizeof config);
  config.struct_size = sizeof config;
  config.n_obs = 3;
  config.n_action = 1;
  config.residual = 1;
  config.seed = 11;
  config.steps_per_update = 200;
  /* One member short of 1.0: refused. Exactly up to the last 1.0 member
   * (no tail padding, as a 32-bit 1.0 host declares): accepted. */
  config.struct_size = (uint32_t)offsetof(aidrl_learner_config, steps_per_update);
  snprintf(expected, sizeof expected,
           "aidrl_learner_config has struct_size %u, below the %u bytes of ABI 1.0",
           (unsigned)config.struct_size, (unsigned)END_OF(aidrl_learner_config, steps_per_update));
  expect_refused("create with a short aidrl_learner_config", api->create(host, &config, &l, err, sizeof err),
                 err, expected);
  EXPECT(l == NULL, "a refused create returned an instance");
  config.struct_size = (uint32_t)END_OF(aidrl_learner_config, steps_per_update);
  EXPECT(api->create(host, &config, &l, err, sizeof err) == AIDRL_OK, "create with struct_size %u: %s",
         (unsigned)config.struct_size, err);
  api->destroy(l);
  l = NULL;
  config.struct_size = sizeof config;
  if (api->create(host, &config, &l, err, sizeof err) != AIDRL_OK) {
    fprintf(stderr, "FAIL: ppo refused the 1.0 aidrl_learner_config (struct_size %u): %s\n",
            (unsigned)config.struct_size, err);
    exit(1);
  }
  EXPECT(api->act(l, obs, 3, 0, &action, 1) == AIDRL_OK && action == 0.0, "residual mean action %g", action);

  /* A host newer than the plugin: struct_size says 40, the plugin fills the
   * 1.0 members and leaves struct_size and the appended bytes alone. */
  collect(api, l, 200);
  memset(&later, 0xA5, sizeof later);
  later.v1_0.struct_size = (uint32_t)sizeof later;
  EXPECT(api->update(l, &later.v1_0) == AIDRL_OK, "update: %s", api->last_error(l));
  EXPECT(later.v1_0.struct_size == sizeof later, "the plugin rewrote the host's stats struct_size %u to %u",
         (unsigned)sizeof later, (unsigned)later.v1_0.struct_size);
  EXPECT(later.v1_0.count == 10 && strcmp(later.v1_0.names[0], "policy_loss") == 0 &&
             later.v1_0.values[8] == 200.0,
         "stats: count %u", (unsigned)later.v1_0.count);
  for (i = 0; i < sizeof later.appended; ++i)
    EXPECT(later.appended[i] == 0xA5, "the plugin wrote byte %u past the 1.0 stats", (unsigned)i);

  /* A host whose struct holds struct_size and count only: nothing more. */
  collect(api, l, 200);
  memset(&short_stats, 0, sizeof short_stats);
  short_stats.struct_size = (uint32_t)END_OF(aidrl_learner_stats, count);
  EXPECT(api->update(l, &short_stats) == AIDRL_OK, "update: %s", api->last_error(l));
  EXPECT(short_stats.struct_size == END_OF(aidrl_learner_stats, count), "struct_size rewritten to %u",
         (unsigned)short_stats.struct_size);
  EXPECT(short_stats.count == 10, "count %u", (unsigned)short_stats.count);
  EXPECT(short_stats.names == NULL && short_stats.values == NULL,
         "the plugin wrote names or values past struct_size %u",
         (unsigned)END_OF(aidrl_learner_stats, count));

  EXPECT(api->state_size(l, &size) == AIDRL_OK && size > 0, "state_size");
  blob = (unsigned char *)malloc((size_t)size);
  EXPECT(blob != NULL && api->save_state(l, blob, size, &written) == AIDRL_OK && written == size,
         "save_state");
  EXPECT(blob != NULL && api->load_state(l, blob, written) == AIDRL_OK, "load_state: %s", api->last_error(l));
  free(blob);
  printf("ppo: created from a %u-byte aidrl_learner_config, 2 updates, state of %llu bytes\n",
         (unsigned)config.struct_size, (unsigned long long)size);
  api->destroy(l);
}

int main(int argc, char **argv) {
  host_context tank_ctx = {NULL, NULL}, p_ctx = {NULL, NULL}, pi_ctx = {NULL, NULL}, ppo_ctx = {NULL, NULL};
  aidrl_host tank_host, p_host, ppo_host;
  plant_handle tank;
  if (argc != 5) {
    fprintf(stderr, "usage: %s DOUBLE_TANK.so P_CONTROLLER.so PI_CONTROLLER.so PPO.so\n", argv[0]);
    return 2;
  }
  tank_ctx.descriptor = load(argv[1], AIDRL_KIND_PLANT, "double_tank");
  p_ctx.descriptor = load(argv[2], AIDRL_KIND_PRIOR, "p_controller");
  pi_ctx.descriptor = load(argv[3], AIDRL_KIND_PRIOR, "pi_controller");
  ppo_ctx.descriptor = load(argv[4], AIDRL_KIND_LEARNER, "ppo");
  tank_host = make_host(&tank_ctx);
  p_host = make_host(&p_ctx);
  ppo_host = make_host(&ppo_ctx);

  tank = make_plant(tank_ctx.descriptor, &tank_host);
  printf("double_tank: created from a %u-byte aidrl_host\n", (unsigned)tank_host.struct_size);
  run_p_loop(&tank, p_ctx.descriptor, &p_host);
  run_tuning(&tank, pi_ctx.descriptor, &pi_ctx);
  run_learner(ppo_ctx.descriptor, &ppo_host);
  tank.api->destroy(tank.inst);

  if (failures != 0) {
    fprintf(stderr, "frozen 1.0 host: %d check(s) failed\n", failures);
    return 1;
  }
  printf("frozen 1.0 host: every plugin accepted the 1.0 structs\n");
  return 0;
}
