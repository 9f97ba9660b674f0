/*
 * double_tank_cs3.fmu: the double tank as an FMI 3.0 co-simulation FMU.
 * The same physics as the FMI 2.0 ones (double_tank_physics.c) behind the
 * FMI 3.0 interface (FMI 3.0.1 2.3 and 4): value references as in
 * double_tank_cs3.xml, 0 being the independent variable time.
 * Strict like fmi2_framework.c: a call in the wrong state, an unknown value
 * reference or a forbidden set returns fmi3Error with a logged reason.
 */
#include "aidrl_fmi3.h"
#include "double_tank_physics.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FMI3_EXPORT __attribute__((visibility("default")))

#ifndef AIDRL_TEST_FMU_GUID
#error "define AIDRL_TEST_FMU_GUID (the instantiationToken of the modelDescription.xml)"
#endif

enum { VR_TIME, VR_U, VR_X1, VR_X2, VR_Y, VR_C1, VR_C2, VR_G, VR_K, N_VARS };
static const char *const kNames[N_VARS] = {"time", "u", "x1", "x2", "y", "c1", "c2", "g", "k"};
static const double kStart[N_VARS] = {0.0,           0.0,           0.0,          0.0,         0.0,
                                      DT_DEFAULT_C1, DT_DEFAULT_C2, DT_DEFAULT_G, DT_DEFAULT_K};

typedef enum { PH_INSTANTIATED, PH_INIT, PH_STEP, PH_TERMINATED, PH_ERROR } phase;
static const char *const kPhaseNames[] = {"instantiated", "initialization mode", "step mode", "terminated",
                                          "error"};

typedef struct {
  fmi3InstanceEnvironment env;
  fmi3LogMessageCallback log;
  phase ph;
  double v[N_VARS]; /* by value reference; v[VR_TIME] is the FMU's time */
} instance;

FMI3_EXPORT fmi3GetVersionTYPE fmi3GetVersion;
FMI3_EXPORT fmi3InstantiateCoSimulationTYPE fmi3InstantiateCoSimulation;
FMI3_EXPORT fmi3FreeInstanceTYPE fmi3FreeInstance;
FMI3_EXPORT fmi3EnterInitializationModeTYPE fmi3EnterInitializationMode;
FMI3_EXPORT fmi3ExitInitializationModeTYPE fmi3ExitInitializationMode;
FMI3_EXPORT fmi3TerminateTYPE fmi3Terminate;
FMI3_EXPORT fmi3ResetTYPE fmi3Reset;
FMI3_EXPORT fmi3GetFloat64TYPE fmi3GetFloat64;
FMI3_EXPORT fmi3SetFloat64TYPE fmi3SetFloat64;
FMI3_EXPORT fmi3DoStepTYPE fmi3DoStep;

/* FMI 3.0 messages are plain text (no printf format, unlike FMI 2.0). */
static void log_to(fmi3LogMessageCallback log, fmi3InstanceEnvironment env, fmi3Status status,
                   const char *category, const char *text) {
  if (log != NULL) log(env, status, category, text);
}

static fmi3Status fail(instance *in, const char *text) {
  log_to(in->log, in->env, fmi3Error, "logStatusError", text);
  in->ph = PH_ERROR;
  return fmi3Error;
}

static int allowed(instance *in, const char *call, unsigned mask) {
  char text[200];
  if (mask & (1u << in->ph)) return 1;
  snprintf(text, sizeof text, "%s is not allowed in %s (FMI 3.0 state machine)", call, kPhaseNames[in->ph]);
  fail(in, text);
  return 0;
}

#define IN(p) (1u << (p))
#define ONLY(in, call, mask)                              \
  do {                                                    \
    if ((in) == NULL) return fmi3Error;                   \
    if (!allowed((in), (call), (mask))) return fmi3Error; \
  } while (0)

static void load_start_values(instance *in) { memcpy(in->v, kStart, sizeof kStart); }

static void compute(instance *in) { in->v[VR_Y] = in->v[VR_X2]; }

const char *fmi3GetVersion(void) { return "3.0"; }

fmi3Instance fmi3InstantiateCoSimulation(fmi3String instance_name, fmi3String token, fmi3String resource_path,
                                         fmi3Boolean visible, fmi3Boolean logging_on,
                                         fmi3Boolean event_mode_used, fmi3Boolean early_return_allowed,
                                         const fmi3ValueReference required_intermediate_variables[],
                                         size_t n_required_intermediate_variables,
                                         fmi3InstanceEnvironment env, fmi3LogMessageCallback log,
                                         fmi3IntermediateUpdateCallback update) {
  instance *in;
  (void)resource_path, (void)visible, (void)logging_on, (void)early_return_allowed;
  (void)required_intermediate_variables, (void)n_required_intermediate_variables, (void)update;
  if (instance_name == NULL || instance_name[0] == '\0') {
    log_to(log, env, fmi3Error, "logStatusError", "fmi3InstantiateCoSimulation: the instance name is empty");
    return NULL;
  }
  if (token == NULL || strcmp(token, AIDRL_TEST_FMU_GUID) != 0) {
    log_to(
        log, env, fmi3Error, "logStatusError",
        "fmi3InstantiateCoSimulation: the instantiation token does not match this binary's " AIDRL_TEST_FMU_GUID);
    return NULL;
  }
  if (event_mode_used) {
    log_to(log, env, fmi3Error, "logStatusError",
           "fmi3InstantiateCoSimulation: this FMU has no event mode (hasEventMode is false)");
    return NULL;
  }
  in = (instance *)calloc(1, sizeof *in);
  if (in == NULL) return NULL;
  in->env = env;
  in->log = log;
  in->ph = PH_INSTANTIATED;
  load_start_values(in);
  return in;
}

void fmi3FreeInstance(fmi3Instance instance_) { free(instance_); }

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance_, fmi3Boolean tolerance_defined,
                                       fmi3Float64 tolerance, fmi3Float64 start_time,
                                       fmi3Boolean stop_time_defined, fmi3Float64 stop_time) {
  instance *in = (instance *)instance_;
  (void)tolerance_defined, (void)tolerance;
  ONLY(in, "fmi3EnterInitializationMode", IN(PH_INSTANTIATED));
  if (stop_time_defined && stop_time < start_time)
    return fail(in, "fmi3EnterInitializationMode: the stop time is before the start time");
  in->v[VR_TIME] = start_time;
  in->ph = PH_INIT;
  return fmi3OK;
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance_) {
  instance *in = (instance *)instance_;
  ONLY(in, "fmi3ExitInitializationMode", IN(PH_INIT));
  if (!(in->v[VR_C1] >= 0.0 && in->v[VR_C1] <= 1.0 && in->v[VR_C2] >= 0.0 && in->v[VR_C2] <= 1.0))
    return fail(in, "fmi3ExitInitializationMode: parameters c1 and c2 must lie in [0, 1]");
  if (!(in->v[VR_G] >= 0.0 && in->v[VR_K] >= 0.0))
    return fail(in, "fmi3ExitInitializationMode: parameters g and k must be >= 0");
  if (!(in->v[VR_X1] >= 0.0 && in->v[VR_X2] >= 0.0))
    return fail(in, "fmi3ExitInitializationMode: the levels x1 and x2 must be >= 0 cm");
  compute(in);
  in->ph = PH_STEP;
  return fmi3OK;
}

fmi3Status fmi3Terminate(fmi3Instance instance_) {
  instance *in = (instance *)instance_;
  ONLY(in, "fmi3Terminate", IN(PH_STEP));
  in->ph = PH_TERMINATED;
  return fmi3OK;
}

fmi3Status fmi3Reset(fmi3Instance instance_) {
  instance *in = (instance *)instance_;
  ONLY(in, "fmi3Reset", IN(PH_INSTANTIATED) | IN(PH_INIT) | IN(PH_STEP) | IN(PH_TERMINATED) | IN(PH_ERROR));
  load_start_values(in);
  in->ph = PH_INSTANTIATED;
  return fmi3OK;
}

/* Scalars only: one value per value reference. */
static fmi3Status check_access(instance *in, const char *call, const fmi3ValueReference vr[], size_t nvr,
                               const void *values, size_t n_values) {
  char text[200];
  if (n_values != nvr || (nvr > 0 && (vr == NULL || values == NULL))) {
    snprintf(text, sizeof text, "%s: %zu values for %zu value references (all variables are scalars)", call,
             n_values, nvr);
    return fail(in, text);
  }
  for (size_t i = 0; i < nvr; ++i)
    if (vr[i] >= N_VARS) {
      snprintf(text, sizeof text, "%s: unknown value reference %u (this FMU's are 0 to %d)", call,
               (unsigned)vr[i], N_VARS - 1);
      return fail(in, text);
    }
  return fmi3OK;
}

fmi3Status fmi3GetFloat64(fmi3Instance instance_, const fmi3ValueReference vr[], size_t nvr,
                          fmi3Float64 values[], size_t n_values) {
  instance *in = (instance *)instance_;
  ONLY(in, "fmi3GetFloat64", IN(PH_INIT) | IN(PH_STEP) | IN(PH_TERMINATED) | IN(PH_ERROR));
  if (check_access(in, "fmi3GetFloat64", vr, nvr, values, n_values) != fmi3OK) return fmi3Error;
  compute(in);
  for (size_t i = 0; i < nvr; ++i) values[i] = in->v[vr[i]];
  return fmi3OK;
}

/* u (input) always; parameters and the exact-start levels until initialisation ends. */
static int settable_now(const instance *in, fmi3ValueReference vr) {
  if (vr == VR_U) return in->ph != PH_TERMINATED && in->ph != PH_ERROR;
  if (vr == VR_TIME || vr == VR_Y) return 0;
  return in->ph == PH_INSTANTIATED || in->ph == PH_INIT;
}

fmi3Status fmi3SetFloat64(fmi3Instance instance_, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Float64 values[], size_t n_values) {
  instance *in = (instance *)instance_;
  char text[200];
  ONLY(in, "fmi3SetFloat64", IN(PH_INSTANTIATED) | IN(PH_INIT) | IN(PH_STEP));
  if (check_access(in, "fmi3SetFloat64", vr, nvr, values, n_values) != fmi3OK) return fmi3Error;
  for (size_t i = 0; i < nvr; ++i) {
    if (!settable_now(in, vr[i]) || !isfinite(values[i])) {
      snprintf(text, sizeof text, "fmi3SetFloat64: '%s' (vr %u) cannot be set to %g in %s", kNames[vr[i]],
               (unsigned)vr[i], values[i], kPhaseNames[in->ph]);
      return fail(in, text);
    }
    in->v[vr[i]] = values[i];
  }
  return fmi3OK;
}

fmi3Status fmi3DoStep(fmi3Instance instance_, fmi3Float64 current_communication_point,
                      fmi3Float64 communication_step_size, fmi3Boolean no_set_fmu_state_prior,
                      fmi3Boolean *event_handling_needed, fmi3Boolean *terminate_simulation,
                      fmi3Boolean *early_return, fmi3Float64 *last_successful_time) {
  instance *in = (instance *)instance_;
  dt_coefficients p;
  double x[2];
  (void)no_set_fmu_state_prior;
  ONLY(in, "fmi3DoStep", IN(PH_STEP));
  if (!event_handling_needed || !terminate_simulation || !early_return || !last_successful_time)
    return fail(in, "fmi3DoStep: an output pointer is NULL");
  if (!(communication_step_size > 0.0) || !isfinite(communication_step_size))
    return fail(in, "fmi3DoStep: the communication step size is not positive");
  if (fabs(current_communication_point - in->v[VR_TIME]) > 1e-9 * (fabs(in->v[VR_TIME]) + 1.0))
    return fail(in, "fmi3DoStep: the communication point is not the FMU's time");
  p.c1 = in->v[VR_C1], p.c2 = in->v[VR_C2], p.g = in->v[VR_G], p.k = in->v[VR_K];
  x[0] = in->v[VR_X1], x[1] = in->v[VR_X2];
  dt_integrate(&p, x, in->v[VR_U], communication_step_size, DT_SUBSTEPS);
  in->v[VR_X1] = x[0], in->v[VR_X2] = x[1];
  in->v[VR_TIME] = current_communication_point + communication_step_size;
  compute(in);
  *event_handling_needed = false, *terminate_simulation = false, *early_return = false;
  *last_successful_time = in->v[VR_TIME];
  return fmi3OK;
}
