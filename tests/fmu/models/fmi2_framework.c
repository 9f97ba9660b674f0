/*
 * The FMI 2.0 functions of the test FMUs over the hooks of
 * fmi2_framework.h. Strict on purpose: a call in the wrong state, an unknown
 * value reference or a Real set when the standard forbids it returns
 * fmi2Error with a logged message naming the call, so that the fmu plugin's
 * tests find its mistakes here rather than in a commercial FMU.
 */
#include "fmi2_framework.h"

#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FMI2_EXPORT __attribute__((visibility("default")))

#ifndef AIDRL_TEST_FMU_GUID
#error "define AIDRL_TEST_FMU_GUID (the GUID of the modelDescription.xml)"
#endif

/* The states of FMI 2.0.4 figures 2 (ME) and 3 (CS); ERROR after an fmi2Error. */
typedef enum { PH_INSTANTIATED, PH_INIT, PH_EVENT, PH_CONTINUOUS, PH_STEP, PH_TERMINATED, PH_ERROR } phase;

static const char *const kPhaseNames[] = {
    "instantiated", "initialization mode", "event mode", "continuous-time mode",
    "step mode",    "terminated",          "error"};

/* The log categories the modelDescription.xml files declare, in this order. */
static const char *const kCategories[] = {"logEvents", "logStatusError", "logCalls"};
#define N_CATEGORIES (sizeof kCategories / sizeof kCategories[0])

typedef struct {
  fmi2CallbackFunctions cb;
  char name[128];
  fmi2Type type;
  int logging_on;
  int category_on[N_CATEGORIES];
  phase ph;
  double time;
  long steps; /* DoSteps done since the last reset: the dostep_error fixture counts them */
  double r[FMU_MAX_REALS];
} instance;

/* Every FMI 2.0 function this file defines, declared through the header's
 * function types so the compiler checks the signatures. */
FMI2_EXPORT fmi2GetTypesPlatformTYPE fmi2GetTypesPlatform;
FMI2_EXPORT fmi2GetVersionTYPE fmi2GetVersion;
FMI2_EXPORT fmi2SetDebugLoggingTYPE fmi2SetDebugLogging;
FMI2_EXPORT fmi2InstantiateTYPE fmi2Instantiate;
FMI2_EXPORT fmi2FreeInstanceTYPE fmi2FreeInstance;
FMI2_EXPORT fmi2SetupExperimentTYPE fmi2SetupExperiment;
FMI2_EXPORT fmi2EnterInitializationModeTYPE fmi2EnterInitializationMode;
FMI2_EXPORT fmi2ExitInitializationModeTYPE fmi2ExitInitializationMode;
FMI2_EXPORT fmi2TerminateTYPE fmi2Terminate;
FMI2_EXPORT fmi2ResetTYPE fmi2Reset;
FMI2_EXPORT fmi2GetRealTYPE fmi2GetReal;
FMI2_EXPORT fmi2SetRealTYPE fmi2SetReal;
FMI2_EXPORT fmi2EnterEventModeTYPE fmi2EnterEventMode;
FMI2_EXPORT fmi2NewDiscreteStatesTYPE fmi2NewDiscreteStates;
FMI2_EXPORT fmi2EnterContinuousTimeModeTYPE fmi2EnterContinuousTimeMode;
FMI2_EXPORT fmi2CompletedIntegratorStepTYPE fmi2CompletedIntegratorStep;
FMI2_EXPORT fmi2SetTimeTYPE fmi2SetTime;
FMI2_EXPORT fmi2SetContinuousStatesTYPE fmi2SetContinuousStates;
FMI2_EXPORT fmi2GetDerivativesTYPE fmi2GetDerivatives;
FMI2_EXPORT fmi2GetEventIndicatorsTYPE fmi2GetEventIndicators;
FMI2_EXPORT fmi2GetContinuousStatesTYPE fmi2GetContinuousStates;
FMI2_EXPORT fmi2GetNominalsOfContinuousStatesTYPE fmi2GetNominalsOfContinuousStates;
#ifndef AIDRL_TEST_FMU_FAULT_NO_DOSTEP
FMI2_EXPORT fmi2DoStepTYPE fmi2DoStep;
#endif
FMI2_EXPORT fmi2CancelStepTYPE fmi2CancelStep;
FMI2_EXPORT fmi2GetBooleanStatusTYPE fmi2GetBooleanStatus;

/* The environment's logger takes a printf format: the text is formatted
 * here, so each '%' in it is doubled to come out as itself. */
static void vlog_message(const fmi2CallbackFunctions *cb, const char *name, fmi2Status status,
                         const char *category, const char *format, va_list args) {
  char text[512], escaped[1024];
  size_t j = 0;
  if (cb == NULL || cb->logger == NULL) return;
  vsnprintf(text, sizeof text, format, args);
  for (size_t i = 0; text[i] != '\0' && j + 2 < sizeof escaped; ++i) {
    if (text[i] == '%') escaped[j++] = '%';
    escaped[j++] = text[i];
  }
  escaped[j] = '\0';
  cb->logger(cb->componentEnvironment, name, status, category, escaped);
}

static void log_to(const fmi2CallbackFunctions *cb, const char *name, fmi2Status status, const char *category,
                   const char *format, ...) {
  va_list args;
  va_start(args, format);
  vlog_message(cb, name, status, category, format, args);
  va_end(args);
}

/* Errors are logged whatever the debug logging says (the environment has
 * to learn why a call failed); the instance then accepts only Reset and
 * FreeInstance, as FMI 2.0.4 2.1.3 says of fmi2Error. */
static fmi2Status fail(instance *in, const char *format, ...) {
  va_list args;
  va_start(args, format);
  vlog_message(&in->cb, in->name, fmi2Error, "logStatusError", format, args);
  va_end(args);
  in->ph = PH_ERROR;
  return fmi2Error;
}

/* Debug messages of one category, only when the environment asked for them. */
static void debug(const instance *in, size_t category, const char *format, ...) {
  va_list args;
  if (!in->logging_on || !in->category_on[category]) return;
  va_start(args, format);
  vlog_message(&in->cb, in->name, fmi2OK, kCategories[category], format, args);
  va_end(args);
}

/* The call is allowed in one of the phases of the mask (1 << phase). */
static int allowed(instance *in, const char *call, unsigned mask) {
  if (mask & (1u << in->ph)) return 1;
  fail(in, "%s is not allowed in %s (FMI 2.0 state machine)", call, kPhaseNames[in->ph]);
  return 0;
}

#define ONLY(in, call, mask)                              \
  do {                                                    \
    if ((in) == NULL) return fmi2Error;                   \
    if (!allowed((in), (call), (mask))) return fmi2Error; \
    debug((in), 2, "%s", (call));                         \
  } while (0)
#define IN(p) (1u << (p))
#define ANY_LIVE \
  (IN(PH_INSTANTIATED) | IN(PH_INIT) | IN(PH_EVENT) | IN(PH_CONTINUOUS) | IN(PH_STEP) | IN(PH_TERMINATED))

static void load_start_values(instance *in) {
  for (size_t i = 0; i < fmu_the_model.n_reals; ++i) in->r[i] = fmu_the_model.reals[i].start;
  in->time = 0.0;
  in->steps = 0;
  fmu_model_compute(in->r);
}

const char *fmi2GetTypesPlatform(void) { return "default"; }

const char *fmi2GetVersion(void) { return "2.0"; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean logging_on, size_t n_categories,
                               const fmi2String categories[]) {
  instance *in = (instance *)c;
  ONLY(in, "fmi2SetDebugLogging", ANY_LIVE | IN(PH_ERROR));
  in->logging_on = logging_on ? 1 : 0;
  /* No categories named: all of them (FMI 2.0.4 2.1.5). */
  for (size_t k = 0; k < N_CATEGORIES; ++k) in->category_on[k] = n_categories == 0;
  for (size_t i = 0; i < n_categories; ++i) {
    size_t k = 0;
    while (k < N_CATEGORIES && strcmp(categories[i], kCategories[k]) != 0) ++k;
    if (k == N_CATEGORIES)
      return fail(
          in,
          "fmi2SetDebugLogging: unknown log category '%s' (this FMU has logEvents, logStatusError, logCalls)",
          categories[i]);
    in->category_on[k] = 1;
  }
  return fmi2OK;
}

/* The interfaces this binary offers: the ones its modelDescription declares. */
static int offers(fmi2Type type) {
#ifdef AIDRL_TEST_FMU_CS
  if (type == fmi2CoSimulation) return 1;
#endif
#ifdef AIDRL_TEST_FMU_ME
  if (type == fmi2ModelExchange) return 1;
#endif
  return 0;
}

/* Why an fmi2Instantiate call cannot be served, or NULL. */
static const char *refusal(fmi2String name, fmi2Type type, fmi2String guid,
                           const fmi2CallbackFunctions *functions) {
  if (functions == NULL) return "fmi2Instantiate: the callback functions are NULL";
  if (name == NULL || name[0] == '\0') return "fmi2Instantiate: the instance name is empty";
  if (guid == NULL || strcmp(guid, AIDRL_TEST_FMU_GUID) != 0)
    return "fmi2Instantiate: the GUID does not match this binary's " AIDRL_TEST_FMU_GUID
           ": the modelDescription.xml belongs to another build of the model";
  if (!offers(type))
    return type == fmi2CoSimulation ? "fmi2Instantiate: this FMU offers no co-simulation"
                                    : "fmi2Instantiate: this FMU offers no model exchange";
  if (fmu_the_model.n_reals > FMU_MAX_REALS) return "fmi2Instantiate: the model has too many Reals";
  return NULL;
}

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String resource_location,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible,
                              fmi2Boolean logging_on) {
  const char *why = refusal(name, type, guid, functions);
  instance *in;
  (void)resource_location; /* the test models have no resources */
  (void)visible;
#ifdef AIDRL_TEST_FMU_FAULT_INSTANTIATE
  if (why == NULL) why = "fmi2Instantiate: this fixture always fails to instantiate (instantiate_fails.fmu)";
#endif
  if (why != NULL) {
    log_to(functions, name ? name : "?", fmi2Error, "logStatusError", "%s", why);
    return NULL;
  }
  in = functions->allocateMemory && functions->freeMemory
           ? (instance *)functions->allocateMemory(1, sizeof *in)
           : (instance *)calloc(1, sizeof *in);
  if (in == NULL) {
    log_to(functions, name, fmi2Fatal, "logStatusError", "fmi2Instantiate: out of memory");
    return NULL;
  }
  memset(in, 0, sizeof *in);
  in->cb = *functions;
  snprintf(in->name, sizeof in->name, "%s", name);
  in->type = type;
  in->logging_on = logging_on ? 1 : 0;
  for (size_t k = 0; k < N_CATEGORIES; ++k) in->category_on[k] = 1;
  in->ph = PH_INSTANTIATED;
  load_start_values(in);
  debug(in, 2, "fmi2Instantiate");
  return in;
}

void fmi2FreeInstance(fmi2Component c) {
  instance *in = (instance *)c;
  fmi2CallbackFreeMemory release;
  if (in == NULL) return;
  release = in->cb.freeMemory;
  if (release != NULL && in->cb.allocateMemory != NULL) /* allocated by the environment */
    release(in);
  else
    free(in);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tolerance_defined, fmi2Real tolerance,
                               fmi2Real start_time, fmi2Boolean stop_time_defined, fmi2Real stop_time) {
  instance *in = (instance *)c;
  (void)tolerance_defined;
  (void)tolerance;
  ONLY(in, "fmi2SetupExperiment", IN(PH_INSTANTIATED));
  if (stop_time_defined && stop_time < start_time)
    return fail(in, "fmi2SetupExperiment: stop time %g is before start time %g", stop_time, start_time);
  in->time = start_time;
  return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  instance *in = (instance *)c;
  ONLY(in, "fmi2EnterInitializationMode", IN(PH_INSTANTIATED));
  in->ph = PH_INIT;
  return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  instance *in = (instance *)c;
  const char *why;
  ONLY(in, "fmi2ExitInitializationMode", IN(PH_INIT));
  why = fmu_model_invalid(in->r);
  if (why != NULL) return fail(in, "fmi2ExitInitializationMode: %s", why);
  fmu_model_compute(in->r);
  /* ME starts in event mode, where the environment runs the first event iteration. */
  in->ph = in->type == fmi2ModelExchange ? PH_EVENT : PH_STEP;
  return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) {
  instance *in = (instance *)c;
  ONLY(in, "fmi2Terminate", IN(PH_EVENT) | IN(PH_CONTINUOUS) | IN(PH_STEP));
  in->ph = PH_TERMINATED;
  return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
  instance *in = (instance *)c;
  ONLY(in, "fmi2Reset", ANY_LIVE | IN(PH_ERROR));
  in->ph = PH_INSTANTIATED;
  load_start_values(in);
  return fmi2OK;
}

/* An unknown value reference names the call and the valid range. */
static int known(instance *in, const char *call, fmi2ValueReference vr) {
  if (vr < fmu_the_model.n_reals) return 1;
  fail(in, "%s: unknown value reference %u (this FMU's Reals are 0 to %u)", call, vr,
       (unsigned)fmu_the_model.n_reals - 1u);
  return 0;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
  instance *in = (instance *)c;
  ONLY(in, "fmi2GetReal", ANY_LIVE);
  if (nvr > 0 && (vr == NULL || value == NULL)) return fail(in, "fmi2GetReal: vr or value is NULL");
  fmu_model_compute(in->r);
  for (size_t i = 0; i < nvr; ++i) {
    if (!known(in, "fmi2GetReal", vr[i])) return fmi2Error;
    value[i] = in->r[vr[i]];
  }
  return fmi2OK;
}

/* Whether variable vr may be set now: inputs always (but not once terminated),
 * parameters and exact-start states until initialisation ends. */
static int settable_now(const instance *in, fmi2ValueReference vr) {
  const fmu_settable s = fmu_the_model.reals[vr].settable;
  const int before_init_end = in->ph == PH_INSTANTIATED || in->ph == PH_INIT;
  if (s == FMU_SET_ALWAYS) return in->ph != PH_TERMINATED;
  return s == FMU_SET_UNTIL_INIT && before_init_end;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
  instance *in = (instance *)c;
  ONLY(in, "fmi2SetReal", ANY_LIVE);
  if (nvr > 0 && (vr == NULL || value == NULL)) return fail(in, "fmi2SetReal: vr or value is NULL");
  for (size_t i = 0; i < nvr; ++i) {
    if (!known(in, "fmi2SetReal", vr[i])) return fmi2Error;
    if (!settable_now(in, vr[i]))
      return fail(in, "fmi2SetReal: '%s' (vr %u) cannot be set in %s", fmu_the_model.reals[vr[i]].name, vr[i],
                  kPhaseNames[in->ph]);
    if (!isfinite(value[i]))
      return fail(in, "fmi2SetReal: '%s' (vr %u) set to a non-finite value", fmu_the_model.reals[vr[i]].name,
                  vr[i]);
    in->r[vr[i]] = value[i];
  }
  return fmi2OK;
}

/* ---- Model exchange (FMI 2.0.4 chapter 3) ---- */

#define ME_ONLY(in, call, mask)                                                                          \
  do {                                                                                                   \
    ONLY((in), (call), (mask));                                                                          \
    if ((in)->type != fmi2ModelExchange) return fail((in), "%s: not a model-exchange instance", (call)); \
  } while (0)

/* A request to terminate is logged as a warning, whatever the debug logging
 * says: the environment has to tell its user why the simulation ended. */
static void asks_to_terminate(const instance *in, const char *call) {
  log_to(&in->cb, in->name, fmi2Warning, "logEvents",
         "%s: the model asks to terminate the simulation at t = %.17g", call, in->time);
}

fmi2Status fmi2EnterEventMode(fmi2Component c) {
  instance *in = (instance *)c;
  ME_ONLY(in, "fmi2EnterEventMode", IN(PH_EVENT) | IN(PH_CONTINUOUS));
  in->ph = PH_EVENT;
  return fmi2OK;
}

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *event_info) {
  instance *in = (instance *)c;
  int changed;
  ME_ONLY(in, "fmi2NewDiscreteStates", IN(PH_EVENT));
  if (event_info == NULL) return fail(in, "fmi2NewDiscreteStates: event_info is NULL");
  changed = fmu_model_event_update(in->r);
  fmu_model_compute(in->r);
  if (changed) debug(in, 0, "event at t = %.17g: continuous states changed", in->time);
  event_info->newDiscreteStatesNeeded = fmi2False;
  event_info->terminateSimulation = fmi2False;
  event_info->nominalsOfContinuousStatesChanged = fmi2False;
  event_info->valuesOfContinuousStatesChanged = changed ? fmi2True : fmi2False;
  event_info->nextEventTimeDefined = fmi2False;
  event_info->nextEventTime = 0.0;
  if (fmu_the_model.events != NULL && fmu_the_model.events->discrete_states != NULL) {
    fmu_the_model.events->discrete_states(in->r, in->time, event_info);
    fmu_model_compute(in->r);
  }
  if (event_info->terminateSimulation) asks_to_terminate(in, "fmi2NewDiscreteStates");
  return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) {
  instance *in = (instance *)c;
  ME_ONLY(in, "fmi2EnterContinuousTimeMode", IN(PH_EVENT));
  in->ph = PH_CONTINUOUS;
  return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean no_set_fmu_state_prior,
                                       fmi2Boolean *enter_event_mode, fmi2Boolean *terminate_simulation) {
  instance *in = (instance *)c;
  (void)no_set_fmu_state_prior;
  ME_ONLY(in, "fmi2CompletedIntegratorStep", IN(PH_CONTINUOUS));
  if (enter_event_mode == NULL || terminate_simulation == NULL)
    return fail(in, "fmi2CompletedIntegratorStep: an output pointer is NULL");
  *enter_event_mode = fmi2False;
  *terminate_simulation = fmi2False;
  if (fmu_the_model.events != NULL && fmu_the_model.events->completed_step != NULL) {
    fmu_the_model.events->completed_step(in->r, in->time, enter_event_mode, terminate_simulation);
    fmu_model_compute(in->r);
  }
  if (*terminate_simulation) asks_to_terminate(in, "fmi2CompletedIntegratorStep");
  return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time) {
  instance *in = (instance *)c;
  ME_ONLY(in, "fmi2SetTime", IN(PH_EVENT) | IN(PH_CONTINUOUS));
  if (!isfinite(time)) return fail(in, "fmi2SetTime: non-finite time");
  in->time = time;
  return fmi2OK;
}

/* The ME vector calls must pass exactly the model's count. */
static int count_is(instance *in, const char *call, size_t n, size_t expected, const void *p) {
  if (n == expected && (n == 0 || p != NULL)) return 1;
  fail(in, "%s: %zu values passed, this FMU has %zu (or the array is NULL)", call, n, expected);
  return 0;
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
  instance *in = (instance *)c;
  ME_ONLY(in, "fmi2SetContinuousStates", IN(PH_CONTINUOUS));
  if (!count_is(in, "fmi2SetContinuousStates", nx, fmu_the_model.n_states, x)) return fmi2Error;
  for (size_t i = 0; i < nx; ++i) {
    if (!isfinite(x[i])) return fail(in, "fmi2SetContinuousStates: state %zu is not finite", i);
    in->r[fmu_the_model.state_vr[i]] = x[i];
  }
  return fmi2OK;
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
  instance *in = (instance *)c;
  ME_ONLY(in, "fmi2GetContinuousStates", ANY_LIVE);
  if (!count_is(in, "fmi2GetContinuousStates", nx, fmu_the_model.n_states, x)) return fmi2Error;
  for (size_t i = 0; i < nx; ++i) x[i] = in->r[fmu_the_model.state_vr[i]];
  return fmi2OK;
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx) {
  instance *in = (instance *)c;
  ME_ONLY(in, "fmi2GetDerivatives", ANY_LIVE);
  if (!count_is(in, "fmi2GetDerivatives", nx, fmu_the_model.n_states, derivatives)) return fmi2Error;
  fmu_model_compute(in->r);
  for (size_t i = 0; i < nx; ++i) derivatives[i] = in->r[fmu_the_model.derivative_vr[i]];
  return fmi2OK;
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real indicators[], size_t ni) {
  instance *in = (instance *)c;
  ME_ONLY(in, "fmi2GetEventIndicators", ANY_LIVE);
  if (!count_is(in, "fmi2GetEventIndicators", ni, fmu_the_model.n_event_indicators, indicators))
    return fmi2Error;
  if (ni > 0) fmu_model_event_indicators(in->r, indicators);
  return fmi2OK;
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x_nominal[], size_t nx) {
  instance *in = (instance *)c;
  ME_ONLY(in, "fmi2GetNominalsOfContinuousStates", ANY_LIVE);
  if (!count_is(in, "fmi2GetNominalsOfContinuousStates", nx, fmu_the_model.n_states, x_nominal))
    return fmi2Error;
  for (size_t i = 0; i < nx; ++i) x_nominal[i] = fmu_the_model.nominal[i];
  return fmi2OK;
}

/* ---- Co-simulation (FMI 2.0.4 chapter 4) ---- */

#define CS_ONLY(in, call, mask)                                                                        \
  do {                                                                                                 \
    ONLY((in), (call), (mask));                                                                        \
    if ((in)->type != fmi2CoSimulation) return fail((in), "%s: not a co-simulation instance", (call)); \
  } while (0)

#ifdef AIDRL_TEST_FMU_FAULT_DOSTEP_CRASH
/* A genuine invalid write (not raise()): the host's guard must cope with a
 * real fault in the FMU's code. Both volatiles are needed: the pointer's
 * keeps the compiler from proving the address null, the target's from
 * dropping the store as dead. Not instrumented by UBSan, which would stop
 * the process at the null store before the fault the test is about. */
#if defined(__GNUC__)
__attribute__((no_sanitize("undefined")))
#endif
static void
crash(void) {
  volatile int *volatile nowhere = NULL;
  *nowhere = 42;
}
#endif

#ifndef AIDRL_TEST_FMU_FAULT_NO_DOSTEP
fmi2Status fmi2DoStep(fmi2Component c, fmi2Real current_communication_point, fmi2Real communication_step_size,
                      fmi2Boolean no_set_fmu_state_prior) {
  instance *in = (instance *)c;
  const double slack = 1e-9 * (fabs(in ? in->time : 0.0) + 1.0);
  (void)no_set_fmu_state_prior;
  CS_ONLY(in, "fmi2DoStep", IN(PH_STEP));
  if (!(communication_step_size > 0.0) || !isfinite(communication_step_size))
    return fail(in, "fmi2DoStep: communication step size %g is not positive", communication_step_size);
  if (fabs(current_communication_point - in->time) > slack)
    return fail(in, "fmi2DoStep: communication point %.17g is not the FMU's time %.17g",
                current_communication_point, in->time);
#ifdef AIDRL_TEST_FMU_FAULT_DOSTEP_CRASH
  crash();
#endif
#ifdef AIDRL_TEST_FMU_FAULT_DOSTEP_ERROR
  if (in->steps >= 3)
    return fail(in, "fmi2DoStep: the solver failed at t = %g (dostep_error.fmu fails after 3 steps)",
                in->time);
#endif
  fmu_model_do_step(in->r, communication_step_size);
  fmu_model_compute(in->r);
  in->time = current_communication_point + communication_step_size;
  ++in->steps;
  return fmi2OK;
}
#endif

fmi2Status fmi2CancelStep(fmi2Component c) {
  instance *in = (instance *)c;
  CS_ONLY(in, "fmi2CancelStep", IN(PH_STEP));
  /* DoStep never returns fmi2Pending here, so there is nothing to cancel. */
  return fail(in, "fmi2CancelStep: no asynchronous step is running (this FMU's fmi2DoStep is synchronous)");
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Boolean *value) {
  instance *in = (instance *)c;
  CS_ONLY(in, "fmi2GetBooleanStatus", IN(PH_STEP) | IN(PH_TERMINATED) | IN(PH_ERROR));
  if (value == NULL) return fail(in, "fmi2GetBooleanStatus: value is NULL");
  if (kind != fmi2Terminated) return fmi2Discard; /* only fmi2Terminated is defined for Booleans */
  *value = fmi2False;
  return fmi2OK;
}
