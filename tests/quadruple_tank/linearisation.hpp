// The linearisation of the quadruple-tank model at an equilibrium, drawn
// from the model's own derivative() by central differences (no formula of
// the paper is used), and what the tests read from it: the transmission
// zeros and the relative gain array.
#pragma once

#include "quadruple_tank_model.hpp"

#include <array>
#include <complex>

namespace quadruple_tank_test {

using aidrl::quadruple_tank::kPumpCount;
using aidrl::quadruple_tank::kTankCount;

/** dx/dt = A x + B u, y = C x with C picking h1, h2. */
struct Linearisation {
  std::array<std::array<double, kTankCount>, kTankCount> A{};
  std::array<std::array<double, kPumpCount>, kTankCount> B{};
};

Linearisation linearise(const aidrl::quadruple_tank::QuadrupleTankModel &model,
                        const aidrl::quadruple_tank::Levels &h0, const aidrl::quadruple_tank::Voltages &v0);

/** The two transmission zeros: the roots of det [sI - A, -B; C, 0], a
 *  quadratic in s (checked at a fourth point). */
std::array<std::complex<double>, 2> transmission_zeros(const Linearisation &lin);

/** The static gain G(0) = C (-A)^-1 B, [output][input]. */
std::array<std::array<double, kPumpCount>, 2> static_gain(const Linearisation &lin);

/** lambda_11 of the relative gain array of G(0): G11 G22 / (G11 G22 - G12 G21). */
double relative_gain(const std::array<std::array<double, kPumpCount>, 2> &g);

}  // namespace quadruple_tank_test
