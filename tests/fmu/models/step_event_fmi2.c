/*
 * step_event_me2.fmu: an integrator that switches its mode at a step event,
 * FMI 2.0 model exchange, the test model for fmi2CompletedIntegratorStep.
 * Value references are the indices of kReals (step_event_me2.xml).
 *
 *   dx/dt = u + 1 + mode
 *
 * Every fmi2CompletedIntegratorStep counts one step (the output `steps`);
 * at the n-th it asks for event mode (enterEventMode), where the event
 * iteration sets mode from 0 to 1. Nothing else calls event mode, so mode
 * becomes 1 only if the environment honours the step event, and x tells
 * at which step it did: with u = 0 and the n-th step ending at t_n,
 * x(t) = x0 + t + max(t - t_n, 0).
 */
#include "fmi2_framework.h"

#include <math.h>

enum { VR_U, VR_X, VR_DER_X, VR_Y, VR_MODE, VR_STEPS, VR_N, N_REALS };

static const fmu_real kReals[N_REALS] = {
    {"u", 0.0, FMU_SET_ALWAYS},      {"x", 0.0, FMU_SET_UNTIL_INIT}, {"der(x)", 0.0, FMU_SET_NEVER},
    {"y", 0.0, FMU_SET_NEVER},       {"mode", 0.0, FMU_SET_NEVER},   {"steps", 0.0, FMU_SET_NEVER},
    {"n", 25.0, FMU_SET_UNTIL_INIT},
};
static const fmi2ValueReference kStates[] = {VR_X};
static const fmi2ValueReference kDerivatives[] = {VR_DER_X};
static const double kNominals[] = {1.0};

static void completed_step(double r[], double time, fmi2Boolean *enter_event_mode, fmi2Boolean *terminate) {
  (void)time;
  (void)terminate;
  r[VR_STEPS] += 1.0;
  if (r[VR_STEPS] == r[VR_N]) *enter_event_mode = fmi2True;
}

static const fmu_events kEvents = {NULL, completed_step};

const fmu_model fmu_the_model = {kReals, N_REALS, kStates, kDerivatives, kNominals, 1, 0, &kEvents};

void fmu_model_compute(double r[]) {
  r[VR_DER_X] = r[VR_U] + 1.0 + r[VR_MODE];
  r[VR_Y] = r[VR_X];
}

const char *fmu_model_invalid(const double r[]) {
  if (!(r[VR_N] >= 1.0) || r[VR_N] != floor(r[VR_N])) return "parameter n must be a whole number >= 1";
  return 0;
}

void fmu_model_event_indicators(const double r[], double z[]) {
  (void)r;
  (void)z; /* no event indicators: the switch is a step event */
}

int fmu_model_event_update(double r[]) {
  if (r[VR_MODE] == 0.0 && r[VR_STEPS] >= r[VR_N]) r[VR_MODE] = 1.0;
  return 0;
}

void fmu_model_do_step(double r[], double step_size) {
  (void)r;
  (void)step_size; /* model exchange only: Instantiate refuses co-simulation */
}
