/*
 * terminate_me2.fmu: an integrator that asks to end the simulation at
 * t_stop, FMI 2.0 model exchange, the test model for terminateSimulation.
 * Value references are the indices of kReals (terminate_me2.xml).
 *
 *   dx/dt = u
 *
 * via_step = 0: t_stop is announced as a time event, and the event
 * iteration there sets terminateSimulation (fmi2NewDiscreteStates);
 * via_step = 1: the first fmi2CompletedIntegratorStep at t >= t_stop sets
 * it. Either way the framework logs the request as a warning.
 */
#include "fmi2_framework.h"

#include <math.h>

enum { VR_U, VR_X, VR_DER_X, VR_Y, VR_T_STOP, VR_VIA_STEP, N_REALS };

static const fmu_real kReals[N_REALS] = {
    {"u", 0.0, FMU_SET_ALWAYS}, {"x", 0.0, FMU_SET_UNTIL_INIT},      {"der(x)", 0.0, FMU_SET_NEVER},
    {"y", 0.0, FMU_SET_NEVER},  {"t_stop", 3.5, FMU_SET_UNTIL_INIT}, {"via_step", 0.0, FMU_SET_UNTIL_INIT},
};
static const fmi2ValueReference kStates[] = {VR_X};
static const fmi2ValueReference kDerivatives[] = {VR_DER_X};
static const double kNominals[] = {1.0};

static void discrete_states(double r[], double time, fmi2EventInfo *info) {
  if (r[VR_VIA_STEP] != 0.0) return;
  if (time >= r[VR_T_STOP]) {
    info->terminateSimulation = fmi2True;
  } else {
    info->nextEventTimeDefined = fmi2True;
    info->nextEventTime = r[VR_T_STOP];
  }
}

static void completed_step(double r[], double time, fmi2Boolean *enter_event_mode, fmi2Boolean *terminate) {
  (void)enter_event_mode;
  if (r[VR_VIA_STEP] != 0.0 && time >= r[VR_T_STOP]) *terminate = fmi2True;
}

static const fmu_events kEvents = {discrete_states, completed_step};

const fmu_model fmu_the_model = {kReals, N_REALS, kStates, kDerivatives, kNominals, 1, 0, &kEvents};

void fmu_model_compute(double r[]) {
  r[VR_DER_X] = r[VR_U];
  r[VR_Y] = r[VR_X];
}

const char *fmu_model_invalid(const double r[]) {
  if (!(r[VR_T_STOP] > 0.0) || !isfinite(r[VR_T_STOP])) return "parameter t_stop must be a time > 0 s";
  if (r[VR_VIA_STEP] != 0.0 && r[VR_VIA_STEP] != 1.0) return "parameter via_step must be 0 or 1";
  return 0;
}

void fmu_model_event_indicators(const double r[], double z[]) {
  (void)r;
  (void)z; /* no event indicators */
}

int fmu_model_event_update(double r[]) {
  (void)r;
  return 0;
}

void fmu_model_do_step(double r[], double step_size) {
  (void)r;
  (void)step_size; /* model exchange only: Instantiate refuses co-simulation */
}
