/*
 * time_event_me2.fmu: an integrator whose rate switches at a time event,
 * FMI 2.0 model exchange, the test model for time events. Value references
 * are the indices of kReals (time_event_me2.xml).
 *
 *   dx/dt = u + a,   a = 1 before t_e, -1 from t_e on
 *
 * The switch is announced through fmi2EventInfo.nextEventTime (no event
 * indicator: only a time event can catch it). RK4 integrates a constant
 * rate exactly, so with u held constant x(t) = x0 + u*t + min(t, t_e) -
 * max(t - t_e, 0) to rounding when the integrator stops at t_e; one that
 * steps over t_e misses the switch by the rest of that substep.
 *
 * The same model, broken on purpose, tests the plugin's caps on event
 * iterations (tests/fmu/CMakeLists.txt):
 * AIDRL_TEST_FMU_FAULT_ENDLESS_EVENTS: every fmi2NewDiscreteStates asks for
 *   another (newDiscreteStatesNeeded): endless_events_me2.fmu;
 * AIDRL_TEST_FMU_FAULT_STALE_TIME_EVENT: every fmi2NewDiscreteStates
 *   announces the current time as the next time event: stale_time_event_me2.fmu.
 */
#include "fmi2_framework.h"

#include <math.h>

enum { VR_U, VR_X, VR_DER_X, VR_Y, VR_A, VR_T_E, N_REALS };

static const fmu_real kReals[N_REALS] = {
    {"u", 0.0, FMU_SET_ALWAYS}, {"x", 0.0, FMU_SET_UNTIL_INIT}, {"der(x)", 0.0, FMU_SET_NEVER},
    {"y", 0.0, FMU_SET_NEVER},  {"a", 1.0, FMU_SET_NEVER},      {"t_e", 3.3, FMU_SET_UNTIL_INIT},
};
static const fmi2ValueReference kStates[] = {VR_X};
static const fmi2ValueReference kDerivatives[] = {VR_DER_X};
static const double kNominals[] = {1.0};

/* Before t_e: announce it; at t_e (the integrator stopped there): switch. */
static void discrete_states(double r[], double time, fmi2EventInfo *info) {
  if (time >= r[VR_T_E]) {
    r[VR_A] = -1.0;
  } else {
    info->nextEventTimeDefined = fmi2True;
    info->nextEventTime = r[VR_T_E];
  }
#ifdef AIDRL_TEST_FMU_FAULT_ENDLESS_EVENTS
  info->newDiscreteStatesNeeded = fmi2True;
#endif
#ifdef AIDRL_TEST_FMU_FAULT_STALE_TIME_EVENT
  info->nextEventTimeDefined = fmi2True;
  info->nextEventTime = time;
#endif
}

static const fmu_events kEvents = {discrete_states, NULL};

const fmu_model fmu_the_model = {kReals, N_REALS, kStates, kDerivatives, kNominals, 1, 0, &kEvents};

void fmu_model_compute(double r[]) {
  r[VR_DER_X] = r[VR_U] + r[VR_A];
  r[VR_Y] = r[VR_X];
}

const char *fmu_model_invalid(const double r[]) {
  if (!(r[VR_T_E] > 0.0) || !isfinite(r[VR_T_E])) return "parameter t_e must be a time > 0 s";
  return 0;
}

void fmu_model_event_indicators(const double r[], double z[]) {
  (void)r;
  (void)z; /* no event indicators: the switch is a time event */
}

int fmu_model_event_update(double r[]) {
  (void)r; /* the switch needs the time: discrete_states() makes it */
  return 0;
}

void fmu_model_do_step(double r[], double step_size) {
  (void)r;
  (void)step_size; /* model exchange only: Instantiate refuses co-simulation */
}
