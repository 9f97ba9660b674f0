/*
 * The double-tank equations and the RK4 sample of double_tank_physics.h,
 * line for line as libs/double_tank_model/double_tank_model.cpp computes
 * them (same operand order, so the same rounding).
 */
#include "double_tank_physics.h"

#include <math.h>

static double max0(double v) { return v > 0.0 ? v : 0.0; }

void dt_derivative(const dt_coefficients *p, const double x[2], double u, double dx[2]) {
  const double outflow_upper = p->c1 * sqrt(2.0 * p->g * max0(x[0]));
  const double outflow_lower = p->c2 * sqrt(2.0 * p->g * max0(x[1]));
  dx[0] = -outflow_upper + p->k * u;
  dx[1] = outflow_upper - outflow_lower;
}

/* x + h*d: one RK4 stage's argument. */
static void advance(const double x[2], double h, const double d[2], double out[2]) {
  out[0] = x[0] + h * d[0];
  out[1] = x[1] + h * d[1];
}

void dt_integrate(const dt_coefficients *p, double x[2], double u, double step_size, int substeps) {
  const double h = step_size / (double)substeps;
  double k1[2], k2[2], k3[2], k4[2], stage[2];
  for (int i = 0; i < substeps; ++i) {
    dt_derivative(p, x, u, k1);
    advance(x, 0.5 * h, k1, stage);
    dt_derivative(p, stage, u, k2);
    advance(x, 0.5 * h, k2, stage);
    dt_derivative(p, stage, u, k3);
    advance(x, h, k3, stage);
    dt_derivative(p, stage, u, k4);
    x[0] += h / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]);
    x[1] += h / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]);
    /* The clamp after every substep keeps the next stages on physical levels. */
    x[0] = max0(x[0]);
    x[1] = max0(x[1]);
  }
}
