/*
 * A linear-Gaussian learner written against plugin.h alone, correct in
 * every way `aidrl check` looks at; built with CHECK_FIXTURE_LOSSY_STATE its
 * state blob leaves out the generator's state, so a loaded learner explores
 * differently from the one that saved it.
 *
 *   action = w . obs + b (+ sigma * noise when exploring); update moves w and b
 *   along reward * (action - mean) * obs, averaged over the observed steps.
 */
#include <aidrl/plugin.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_OBS 16
#define BLOB_MAGIC 0x534C4B43u /* "CKLS" */
#define BLOB_VERSION 1u

struct aidrl_learner {
  uint32_t n_obs;
  double sigma;
  uint64_t rng;
  double w[MAX_OBS], b;
  double pending_obs[MAX_OBS], pending_delta; /* the open transition */
  int open;
  double grad_w[MAX_OBS], grad_b;
  uint32_t n_steps;
  double mean_reward, reported; /* the sum since the last update; the mean it reported */
  char error[256];
};

/* The blob: magic, version, n_obs, the generator, the weights and what was
 * gathered since the last update. */
typedef struct {
  uint32_t magic, version, n_obs, n_steps;
  uint64_t rng;
  double w[MAX_OBS], b, grad_w[MAX_OBS], grad_b, mean_reward;
} blob_v1;

static const char *const kStatNames[1] = {"mean_reward"};

static uint64_t splitmix64(uint64_t *state) {
  uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

static double noise(uint64_t *state) { return (double)(splitmix64(state) >> 11) * 0x1.0p-52 - 1.0; }

static aidrl_status fail(aidrl_learner *l, aidrl_status status, const char *message) {
  snprintf(l->error, sizeof l->error, "%s", message);
  return status;
}

static aidrl_status create(const aidrl_host *host, const aidrl_learner_config *config, aidrl_learner **out,
                           char *err, uint32_t err_cap) {
  if (host == NULL || config == NULL || out == NULL) return AIDRL_E_INVALID_ARG;
  *out = NULL;
  if (config->n_obs == 0 || config->n_obs > MAX_OBS || config->n_action != 1) {
    snprintf(err, err_cap, "this learner takes 1 to %d observations and exactly 1 action", MAX_OBS);
    return AIDRL_E_INVALID_ARG;
  }
  aidrl_learner *l = calloc(1, sizeof *l);
  if (l == NULL) return AIDRL_E_NOMEM;
  if (host->param_real(host->ctx, "sigma", &l->sigma) != AIDRL_OK) {
    free(l);
    snprintf(err, err_cap, "the host gives no value for sigma");
    return AIDRL_E_INVALID_ARG;
  }
  l->n_obs = config->n_obs;
  l->rng = config->seed;
  *out = l;
  return AIDRL_OK;
}

static void destroy(aidrl_learner *l) { free(l); }
static const char *last_error(aidrl_learner *l) { return l->error; }

static aidrl_status act(aidrl_learner *l, const double *obs, uint32_t no, int32_t explore, double *action,
                        uint32_t na) {
  l->error[0] = '\0';
  if (obs == NULL || action == NULL) return fail(l, AIDRL_E_INVALID_ARG, "obs and action must not be NULL");
  if (no != l->n_obs || na != 1) return fail(l, AIDRL_E_INVALID_ARG, "obs or action has the wrong length");
  double mean = l->b;
  for (uint32_t i = 0; i < no; ++i) mean += l->w[i] * obs[i];
  if (!explore) {
    action[0] = mean;
    return AIDRL_OK;
  }
  const double delta = l->sigma * noise(&l->rng);
  action[0] = mean + delta;
  memcpy(l->pending_obs, obs, no * sizeof *obs);
  l->pending_delta = delta;
  l->open = 1;
  return AIDRL_OK;
}

static aidrl_status observe(aidrl_learner *l, double reward, const double *next_obs, uint32_t no,
                            int32_t terminated, int32_t truncated) {
  (void)terminated;
  (void)truncated;
  l->error[0] = '\0';
  if (!l->open)
    return fail(l, AIDRL_E_BAD_STATE, "observe without an open transition: act with explore first");
  if (next_obs == NULL) return fail(l, AIDRL_E_INVALID_ARG, "next_obs is NULL");
  if (no != l->n_obs) return fail(l, AIDRL_E_INVALID_ARG, "next_obs has the wrong length");
  for (uint32_t i = 0; i < l->n_obs; ++i) l->grad_w[i] += reward * l->pending_delta * l->pending_obs[i];
  l->grad_b += reward * l->pending_delta;
  l->mean_reward += reward;
  l->n_steps++;
  l->open = 0;
  return AIDRL_OK;
}

static aidrl_status update(aidrl_learner *l, aidrl_learner_stats *stats) {
  l->error[0] = '\0';
  const double n = l->n_steps > 0 ? (double)l->n_steps : 1.0;
  for (uint32_t i = 0; i < l->n_obs; ++i) l->w[i] += 0.01 * l->grad_w[i] / n, l->grad_w[i] = 0.0;
  l->b += 0.01 * l->grad_b / n;
  l->grad_b = 0.0;
  l->reported = l->mean_reward / n;
  l->mean_reward = 0.0;
  if (stats != NULL && AIDRL_STRUCT_HAS(stats, aidrl_learner_stats, values)) {
    stats->count = 1;
    stats->names = kStatNames;
    stats->values = &l->reported;
  }
  l->n_steps = 0;
  l->open = 0;
  return AIDRL_OK;
}

static aidrl_status state_size(aidrl_learner *l, uint64_t *bytes) {
  l->error[0] = '\0';
  if (bytes == NULL) return fail(l, AIDRL_E_INVALID_ARG, "bytes is NULL");
  *bytes = sizeof(blob_v1);
  return AIDRL_OK;
}

static aidrl_status save_state(aidrl_learner *l, void *buf, uint64_t cap, uint64_t *written) {
  l->error[0] = '\0';
  if (buf == NULL || written == NULL) return fail(l, AIDRL_E_INVALID_ARG, "buf and written must not be NULL");
  if (cap < sizeof(blob_v1)) return fail(l, AIDRL_E_INVALID_ARG, "cap is below state_size()");
  blob_v1 blob;
  memset(&blob, 0, sizeof blob);
  blob.magic = BLOB_MAGIC;
  blob.version = BLOB_VERSION;
  blob.n_obs = l->n_obs;
  blob.n_steps = l->n_steps;
#ifndef CHECK_FIXTURE_LOSSY_STATE
  blob.rng = l->rng;
#endif
  memcpy(blob.w, l->w, sizeof blob.w);
  blob.b = l->b;
  memcpy(blob.grad_w, l->grad_w, sizeof blob.grad_w);
  blob.grad_b = l->grad_b;
  blob.mean_reward = l->mean_reward;
  memcpy(buf, &blob, sizeof blob);
  *written = sizeof blob;
  return AIDRL_OK;
}

static aidrl_status load_state(aidrl_learner *l, const void *buf, uint64_t len) {
  l->error[0] = '\0';
  if (buf == NULL) return fail(l, AIDRL_E_INVALID_ARG, "buf is NULL");
  blob_v1 blob;
  if (len != sizeof blob) return fail(l, AIDRL_E_FORMAT, "the state has the wrong length");
  memcpy(&blob, buf, sizeof blob);
  if (blob.magic != BLOB_MAGIC) return fail(l, AIDRL_E_FORMAT, "not a state of this learner");
  if (blob.version != BLOB_VERSION) return fail(l, AIDRL_E_VERSION, "a state of another format version");
  if (blob.n_obs != l->n_obs) return fail(l, AIDRL_E_FORMAT, "a state for another number of observations");
#ifndef CHECK_FIXTURE_LOSSY_STATE
  l->rng = blob.rng;
#endif
  memcpy(l->w, blob.w, sizeof blob.w);
  l->b = blob.b;
  memcpy(l->grad_w, blob.grad_w, sizeof blob.grad_w);
  l->grad_b = blob.grad_b;
  l->mean_reward = blob.mean_reward;
  l->n_steps = blob.n_steps;
  l->open = 0;
  return AIDRL_OK;
}

static const aidrl_param_info kSigma = {sizeof(aidrl_param_info),
                                        AIDRL_PARAM_REAL,
                                        "sigma",
                                        0.3,
                                        NULL,
                                        0.0,
                                        10.0,
                                        "",
                                        "Exploration noise amplitude.",
                                        NULL,
                                        0,
                                        0};
static const aidrl_param_info *const kParams[] = {&kSigma};

static const aidrl_learner_api kApi = {sizeof(aidrl_learner_api),
                                       create,
                                       destroy,
                                       last_error,
                                       act,
                                       observe,
                                       update,
                                       state_size,
                                       save_state,
                                       load_state,
                                       NULL};

static const aidrl_plugin_descriptor kDescriptor = {sizeof(aidrl_plugin_descriptor),
                                                    AIDRL_ABI_MAJOR,
                                                    AIDRL_ABI_MINOR,
                                                    AIDRL_KIND_LEARNER,
                                                    "check_linear",
                                                    "1.0.0",
                                                    "A linear-Gaussian learner for the checker's tests",
                                                    1,
                                                    kParams,
                                                    &kApi};

AIDRL_PLUGIN_EXPORT const aidrl_plugin_descriptor *aidrl_plugin_entry_v1(uint32_t host_abi_minor) {
  (void)host_abi_minor;
  return &kDescriptor;
}
