#include "linearisation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace quadruple_tank_test {
namespace {

using aidrl::quadruple_tank::Levels;
using aidrl::quadruple_tank::QuadrupleTankModel;
using aidrl::quadruple_tank::Voltages;
using Matrix = std::vector<std::vector<double>>;

/** The determinant by Gaussian elimination with partial pivoting. */
double determinant(Matrix m) {
  const std::size_t n = m.size();
  double det = 1.0;
  for (std::size_t col = 0; col < n; ++col) {
    std::size_t pivot = col;
    for (std::size_t r = col + 1; r < n; ++r)
      if (std::fabs(m[r][col]) > std::fabs(m[pivot][col])) pivot = r;
    if (m[pivot][col] == 0.0) return 0.0;
    if (pivot != col) {
      std::swap(m[pivot], m[col]);
      det = -det;
    }
    det *= m[col][col];
    for (std::size_t r = col + 1; r < n; ++r) {
      const double f = m[r][col] / m[col][col];
      for (std::size_t c = col; c < n; ++c) m[r][c] -= f * m[col][c];
    }
  }
  return det;
}

/** det of the Rosenbrock system matrix [sI - A, -B; C, 0] at real s. */
double system_matrix_determinant(const Linearisation &lin, double s) {
  constexpr std::size_t n = kTankCount, m = kPumpCount;
  Matrix p(n + m, std::vector<double>(n + m, 0.0));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) p[i][j] = (i == j ? s : 0.0) - lin.A[i][j];
    for (std::size_t j = 0; j < m; ++j) p[i][n + j] = -lin.B[i][j];
  }
  p[n][0] = 1.0;      // y1 = h1
  p[n + 1][1] = 1.0;  // y2 = h2
  return determinant(p);
}

}  // namespace

Linearisation linearise(const QuadrupleTankModel &model, const Levels &h0, const Voltages &v0) {
  Linearisation lin;
  for (std::size_t j = 0; j < kTankCount; ++j) {
    const double d = 1e-6 * std::max(1.0, h0[j]);
    Levels up = h0, down = h0;
    up[j] += d;
    down[j] -= d;
    const Levels fu = model.derivative(up, v0), fd = model.derivative(down, v0);
    for (std::size_t i = 0; i < kTankCount; ++i) lin.A[i][j] = (fu[i] - fd[i]) / (2.0 * d);
  }
  for (std::size_t j = 0; j < kPumpCount; ++j) {
    Voltages up = v0, down = v0;
    up[j] += 1e-3;
    down[j] -= 1e-3;
    const Levels fu = model.derivative(h0, up), fd = model.derivative(h0, down);
    for (std::size_t i = 0; i < kTankCount; ++i) lin.B[i][j] = (fu[i] - fd[i]) / 2e-3;
  }
  return lin;
}

std::array<std::complex<double>, 2> transmission_zeros(const Linearisation &lin) {
  const double pm = system_matrix_determinant(lin, -1.0), p0 = system_matrix_determinant(lin, 0.0),
               pp = system_matrix_determinant(lin, 1.0);
  const double c2 = 0.5 * (pp + pm) - p0, c1 = 0.5 * (pp - pm), c0 = p0;
  // A quadratic: its value at s = 2 is the fitted one (no cubic term).
  REQUIRE(system_matrix_determinant(lin, 2.0) == Approx(4.0 * c2 + 2.0 * c1 + c0).epsilon(1e-6));
  REQUIRE(c2 != 0.0);
  const std::complex<double> root = std::sqrt(std::complex<double>(c1 * c1 - 4.0 * c2 * c0));
  return {(-c1 + root) / (2.0 * c2), (-c1 - root) / (2.0 * c2)};
}

std::array<std::array<double, kPumpCount>, 2> static_gain(const Linearisation &lin) {
  // Solve A x = -B column by column (Cramer's rule on 4x4 determinants is
  // plenty for a test), then keep the rows of h1 and h2.
  std::array<std::array<double, kPumpCount>, 2> g{};
  Matrix a(kTankCount, std::vector<double>(kTankCount));
  for (std::size_t i = 0; i < kTankCount; ++i)
    for (std::size_t j = 0; j < kTankCount; ++j) a[i][j] = lin.A[i][j];
  const double det_a = determinant(a);
  for (std::size_t input = 0; input < kPumpCount; ++input)
    for (std::size_t out = 0; out < 2; ++out) {
      Matrix replaced = a;
      for (std::size_t i = 0; i < kTankCount; ++i) replaced[i][out] = -lin.B[i][input];
      g[out][input] = determinant(replaced) / det_a;
    }
  return g;
}

double relative_gain(const std::array<std::array<double, kPumpCount>, 2> &g) {
  return g[0][0] * g[1][1] / (g[0][0] * g[1][1] - g[0][1] * g[1][0]);
}

}  // namespace quadruple_tank_test
