/*
 * A small FMI 2.0 implementation shared by the test FMUs: the instance, its
 * state machine (FMI 2.0.4 figures 2 and 3), logging through the
 * environment's callback, and value-reference checks live here once; each
 * model file (double_tank_fmi2.c, overflow_tank_fmi2.c, time_event_fmi2.c,
 * step_event_fmi2.c, terminate_fmi2.c) supplies its variables and
 * equations through the hooks below. Each FMU's binary is
 * this file plus one model file, so the hooks are plain global names
 * (hidden: only the fmi2* functions are exported).
 *
 * Every Real variable lives in r[vr]: value references are the indices
 * 0 .. n_reals-1 of the model's table, in the order of its modelDescription.
 *
 * Compile definitions: AIDRL_TEST_FMU_GUID (the GUID the XML carries),
 * AIDRL_TEST_FMU_CS / AIDRL_TEST_FMU_ME (the interfaces the XML declares;
 * Instantiate refuses the other), and at most one fault of the broken
 * fixtures: AIDRL_TEST_FMU_FAULT_INSTANTIATE, _DOSTEP_ERROR, _DOSTEP_CRASH,
 * _NO_DOSTEP (see fmi2_framework.c); time_event_fmi2.c has two of its own
 * (_ENDLESS_EVENTS, _STALE_TIME_EVENT).
 */
#ifndef AIDRL_TEST_FMU_FMI2_FRAMEWORK_H
#define AIDRL_TEST_FMU_FMI2_FRAMEWORK_H

#include "aidrl_fmi2.h"

#include <stddef.h>

/** When a Real may be set (FMI 2.0.4 table 2.2.7, reduced to what the models declare). */
typedef enum {
  FMU_SET_NEVER,      /* outputs, derivatives: calculated */
  FMU_SET_UNTIL_INIT, /* parameters, states with initial="exact": until ExitInitializationMode */
  FMU_SET_ALWAYS      /* inputs */
} fmu_settable;

/** One Real variable of a model's table. */
typedef struct {
  const char *name;
  double start;
  fmu_settable settable;
} fmu_real;

/** ME: the events a model raises itself, beyond state events: time events,
 *  step events and requests to terminate. A NULL member raises none. */
typedef struct {
  /** In fmi2NewDiscreteStates at `time`, after fmu_model_event_update, with
   *  info cleared to "settled, no time event": may ask for another
   *  iteration, announce the next time event or ask to terminate. */
  void (*discrete_states)(double r[], double time, fmi2EventInfo *info);
  /** In fmi2CompletedIntegratorStep at `time` (both outputs cleared): may
   *  ask for event mode (a step event) or to terminate. */
  void (*completed_step)(double r[], double time, fmi2Boolean *enter_event_mode, fmi2Boolean *terminate);
} fmu_events;

/** What a model declares; the model file defines `fmu_the_model`. */
typedef struct {
  const fmu_real *reals;
  size_t n_reals;
  /* ME: the continuous states, their derivatives and nominals, in state order. */
  const fmi2ValueReference *state_vr;
  const fmi2ValueReference *derivative_vr;
  const double *nominal;
  size_t n_states;
  size_t n_event_indicators;
  const fmu_events *events; /* NULL: only state events */
} fmu_model;

/** The model of this binary (in the model file). */
extern const fmu_model fmu_the_model;

/** Recomputes the calculated variables (outputs, derivatives) of r from the
 *  states, inputs and parameters. */
void fmu_model_compute(double r[]);
/** Why the parameters in r cannot describe the model, or NULL if they can
 *  (checked in ExitInitializationMode). */
const char *fmu_model_invalid(const double r[]);
/** ME: the event indicators at r (fmu_the_model.n_event_indicators of them). */
void fmu_model_event_indicators(const double r[], double z[]);
/** ME: the event iteration at an event; returns 1 if it changed a continuous state. */
int fmu_model_event_update(double r[]);
/** CS: advances r over step_size seconds with the model's own integrator. */
void fmu_model_do_step(double r[], double step_size);

/** Most Reals any test model has: the instance holds them inline. */
#define FMU_MAX_REALS 16

#endif /* AIDRL_TEST_FMU_FMI2_FRAMEWORK_H */
