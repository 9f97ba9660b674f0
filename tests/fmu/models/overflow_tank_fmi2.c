/*
 * overflow_tank_me2.fmu: one tank with a rim, FMI 2.0 model exchange, the
 * test model for state events. Value references are the indices of kReals
 * (overflow_tank_me2.xml).
 *
 *   normal mode:    dh/dt = q_in - c*sqrt(max(h, 0)),   event indicator h - rim
 *   overflow mode:  dh/dt = min(q_in - c*sqrt(h), 0),   event indicator q_in - c*sqrt(h)
 *
 * The event iteration switches to overflow mode when the level has reached
 * the rim (and puts it exactly on the rim), and back when the net inflow
 * turns negative. With the default c = 0 the level rises linearly,
 * h(t) = h0 + q_in*t, so the crossing time is exactly t* = (rim - h0)/q_in,
 * and an RK4 integrator reproduces the line to rounding: whatever error a
 * test sees in the located event is the event location's own. For c > 0,
 * s = sqrt(h) gives the closed form of tests/fmu/test_fmus.hpp
 * (overflow_crossing_time).
 */
#include "fmi2_framework.h"

#include <math.h>

enum { VR_Q_IN, VR_H, VR_DER_H, VR_Y, VR_RIM, VR_C, VR_OVERFLOWING, N_REALS };

static const fmu_real kReals[N_REALS] = {
    {"q_in", 0.7, FMU_SET_ALWAYS},       {"h", 2.0, FMU_SET_UNTIL_INIT},   {"der(h)", 0.0, FMU_SET_NEVER},
    {"y", 2.0, FMU_SET_NEVER},           {"rim", 8.0, FMU_SET_UNTIL_INIT}, {"c", 0.0, FMU_SET_UNTIL_INIT},
    {"overflowing", 0.0, FMU_SET_NEVER},
};
static const fmi2ValueReference kStates[] = {VR_H};
static const fmi2ValueReference kDerivatives[] = {VR_DER_H};
static const double kNominals[] = {5.0};

const fmu_model fmu_the_model = {kReals, N_REALS, kStates, kDerivatives, kNominals, 1, 1, NULL};

static double net_inflow(const double r[]) {
  return r[VR_Q_IN] - r[VR_C] * sqrt(r[VR_H] > 0.0 ? r[VR_H] : 0.0);
}

void fmu_model_compute(double r[]) {
  const double net = net_inflow(r);
  r[VR_DER_H] = r[VR_OVERFLOWING] != 0.0 && net > 0.0 ? 0.0 : net;
  r[VR_Y] = r[VR_H];
}

const char *fmu_model_invalid(const double r[]) {
  if (!(r[VR_RIM] > 0.0)) return "parameter rim must be > 0 cm";
  if (!(r[VR_C] >= 0.0)) return "parameter c must be >= 0";
  if (!(r[VR_H] >= 0.0)) return "the level h must be >= 0 cm";
  return 0;
}

void fmu_model_event_indicators(const double r[], double z[]) {
  z[0] = r[VR_OVERFLOWING] != 0.0 ? net_inflow(r) : r[VR_H] - r[VR_RIM];
}

/* Called at the event, i.e. just after the indicator changed sign. */
int fmu_model_event_update(double r[]) {
  if (r[VR_OVERFLOWING] == 0.0 && r[VR_H] >= r[VR_RIM]) {
    const int changed = r[VR_H] != r[VR_RIM];
    r[VR_OVERFLOWING] = 1.0;
    r[VR_H] = r[VR_RIM]; /* what rose past the rim has spilled */
    return changed;
  }
  if (r[VR_OVERFLOWING] != 0.0 && net_inflow(r) < 0.0) r[VR_OVERFLOWING] = 0.0;
  return 0;
}

void fmu_model_do_step(double r[], double step_size) {
  (void)r;
  (void)step_size; /* model exchange only: Instantiate refuses co-simulation */
}
