/*
 * The double tank of libs/double_tank_model in C99, for the test FMUs. The
 * FMUs must reproduce aidrl::double_tank::DoubleTankModel to the last bit
 * (tests/fmu/test_fmu_models.cpp compares them over 100 steps), so every
 * expression here keeps the C++ model's operations in the C++ model's order:
 *
 *     dx1/dt = -c1*sqrt(2*g*max(x1,0)) + k*u
 *     dx2/dt =  c1*sqrt(2*g*max(x1,0)) - c2*sqrt(2*g*max(x2,0))
 *
 * One sample: classic RK4 over `substeps` equal substeps, levels clamped at
 * 0 after each (the overflow model and the noise of the C++ model are off in
 * the test FMUs: c.f. FMU_COMMON's "no noise, no overflow").
 */
#ifndef AIDRL_TEST_FMU_DOUBLE_TANK_PHYSICS_H
#define AIDRL_TEST_FMU_DOUBLE_TANK_PHYSICS_H

#ifdef __cplusplus
extern "C" {
#endif

/** The coefficients, named as the FMU variables (and the C++ Parameters). */
typedef struct {
  double c1; /* outlet area over cross-section, upper tank (1) */
  double c2; /* outlet area over cross-section, lower tank (1) */
  double g;  /* gravitational acceleration (cm/s^2) */
  double k;  /* pump constant over cross-section (cm/(V*s)) */
} dt_coefficients;

/** The defaults of docs/canonical-task.md. */
#define DT_DEFAULT_C1 0.0019
#define DT_DEFAULT_C2 0.0019
#define DT_DEFAULT_G 981.0
#define DT_DEFAULT_K 0.12
/** RK4 substeps per communication step, as DoubleTankModel's default. */
#define DT_SUBSTEPS 10

/** dx/dt at levels x[2] for pump voltage u (not saturated here). */
void dt_derivative(const dt_coefficients *p, const double x[2], double u, double dx[2]);

/** Integrates x[2] in place over step_size seconds with input u: RK4 over
 *  `substeps` substeps, each followed by a clamp of both levels at 0. */
void dt_integrate(const dt_coefficients *p, double x[2], double u, double step_size, int substeps);

#ifdef __cplusplus
}
#endif

#endif /* AIDRL_TEST_FMU_DOUBLE_TANK_PHYSICS_H */
