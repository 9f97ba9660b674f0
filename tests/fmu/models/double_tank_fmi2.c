/*
 * The double tank as an FMI 2.0 model (double_tank_cs2.fmu, double_tank_me2.fmu
 * and the broken fixtures built from it), over fmi2_framework.h. The value
 * references are the indices of kReals and match double_tank_cs2.xml and
 * double_tank_me2.xml.
 *
 * CS: one communication step is DoubleTankModel::integrate_sample (RK4, 10
 * substeps over the step, levels clamped at 0 after each substep).
 * ME: the environment integrates the derivatives; sqrt(max(x, 0)) keeps a
 * level that dips below 0 inside an RK4 stage from producing NaN, but
 * nothing clamps the states themselves (that would be a state change the
 * environment does not see); on the evaluation set neither tank empties
 * within a step, so the two agree to the integrator's accuracy.
 */
#include "double_tank_physics.h"
#include "fmi2_framework.h"

enum { VR_U, VR_X1, VR_X2, VR_Y, VR_C1, VR_C2, VR_G, VR_K, VR_DER_X1, VR_DER_X2, N_REALS };

static const fmu_real kReals[N_REALS] = {
    {"u", 0.0, FMU_SET_ALWAYS},
    {"x1", 0.0, FMU_SET_UNTIL_INIT},
    {"x2", 0.0, FMU_SET_UNTIL_INIT},
    {"y", 0.0, FMU_SET_NEVER},
    {"c1", DT_DEFAULT_C1, FMU_SET_UNTIL_INIT},
    {"c2", DT_DEFAULT_C2, FMU_SET_UNTIL_INIT},
    {"g", DT_DEFAULT_G, FMU_SET_UNTIL_INIT},
    {"k", DT_DEFAULT_K, FMU_SET_UNTIL_INIT},
    {"der(x1)", 0.0, FMU_SET_NEVER},
    {"der(x2)", 0.0, FMU_SET_NEVER},
};
static const fmi2ValueReference kStates[] = {VR_X1, VR_X2};
static const fmi2ValueReference kDerivatives[] = {VR_DER_X1, VR_DER_X2};
static const double kNominals[] = {5.0, 5.0};

const fmu_model fmu_the_model = {kReals, N_REALS, kStates, kDerivatives, kNominals, 2, 0, NULL};

static dt_coefficients coefficients(const double r[]) {
  dt_coefficients p;
  p.c1 = r[VR_C1];
  p.c2 = r[VR_C2];
  p.g = r[VR_G];
  p.k = r[VR_K];
  return p;
}

/* u is used as given: saturating it to [0, 10] V is the environment's job
 * (the XML's min/max), as DoubleTankModel::integrate_sample takes u_applied. */
void fmu_model_compute(double r[]) {
  const dt_coefficients p = coefficients(r);
  const double x[2] = {r[VR_X1], r[VR_X2]};
  double dx[2];
  dt_derivative(&p, x, r[VR_U], dx);
  r[VR_DER_X1] = dx[0];
  r[VR_DER_X2] = dx[1];
  r[VR_Y] = r[VR_X2];
}

const char *fmu_model_invalid(const double r[]) {
  if (!(r[VR_C1] >= 0.0 && r[VR_C1] <= 1.0)) return "parameter c1 must lie in [0, 1]";
  if (!(r[VR_C2] >= 0.0 && r[VR_C2] <= 1.0)) return "parameter c2 must lie in [0, 1]";
  if (!(r[VR_G] >= 0.0)) return "parameter g must be >= 0 cm/s2";
  if (!(r[VR_K] >= 0.0)) return "parameter k must be >= 0 cm/(V.s)";
  if (!(r[VR_X1] >= 0.0) || !(r[VR_X2] >= 0.0)) return "the levels x1 and x2 must be >= 0 cm";
  return 0;
}

void fmu_model_event_indicators(const double r[], double z[]) {
  (void)r;
  (void)z;
}

int fmu_model_event_update(double r[]) {
  (void)r;
  return 0;
}

void fmu_model_do_step(double r[], double step_size) {
  const dt_coefficients p = coefficients(r);
  double x[2] = {r[VR_X1], r[VR_X2]};
  dt_integrate(&p, x, r[VR_U], step_size, DT_SUBSTEPS);
  r[VR_X1] = x[0];
  r[VR_X2] = x[1];
}
