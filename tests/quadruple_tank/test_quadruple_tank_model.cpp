// The quadruple-tank model against the paper (K. H. Johansson, IEEE TCST
// 8(3), 2000): steady states and time constants at both operating points,
// the sign of the transmission zero and the RGA from the linearisation,
// then the numerics (RK4 against a much finer integration), saturation,
// clamping and overflow, noise by seed, and the parameter checks.
#include "linearisation.hpp"
#include "quadruple_tank_model.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

using aidrl::quadruple_tank::kMinimumPhase;
using aidrl::quadruple_tank::kNonMinimumPhase;
using aidrl::quadruple_tank::Levels;
using aidrl::quadruple_tank::OperatingPoint;
using aidrl::quadruple_tank::Parameters;
using aidrl::quadruple_tank::QuadrupleTankModel;
using aidrl::quadruple_tank::SeededRandom;
using aidrl::quadruple_tank::Voltages;
using quadruple_tank_test::linearise;

namespace {

Parameters parameters_of(const OperatingPoint &s) {
  Parameters p;
  p.k1 = s.k1;
  p.k2 = s.k2;
  p.gamma1 = s.gamma1;
  p.gamma2 = s.gamma2;
  return p;
}

/** The paper's time constants (s), P- and P+, h1..h4. */
struct PaperFigures {
  const OperatingPoint &setting;
  std::array<double, 4> time_constants;
};
const PaperFigures kPaper[] = {{kMinimumPhase, {62, 90, 23, 30}}, {kNonMinimumPhase, {63, 91, 39, 56}}};

/** n samples of constant input v from h, without noise. */
Levels run(const QuadrupleTankModel &model, Levels h, const Voltages &v, int n) {
  SeededRandom unused(0);
  for (int i = 0; i < n; ++i) h = model.step(h, v, unused).levels;
  return h;
}

std::string validation_error(const Parameters &p) {
  try {
    QuadrupleTankModel m(p);
  } catch (const std::invalid_argument &e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("quadruple_tank: the steady state at the paper's voltages is the paper's operating point",
          "[quadruple_tank][paper]") {
  for (const PaperFigures &paper : kPaper) {
    const OperatingPoint &s = paper.setting;
    INFO("setting " << s.name);
    const QuadrupleTankModel model(parameters_of(s));
    const Levels h = model.steady_state(s.v0);
    // An equilibrium of the equations ...
    const Levels rate = model.derivative(h, s.v0);
    for (double r : rate) CHECK(std::fabs(r) < 1e-12);
    // ... that the simulation settles at (50 min, over 30 time constants of tank 3) ...
    const Levels settled = run(model, Levels{0, 0, 0, 0}, s.v0, 600);
    for (std::size_t i = 0; i < 4; ++i) CHECK(settled[i] == Approx(h[i]).epsilon(0).margin(1e-3));
    // ... and within 0.2 cm of the paper's Table II levels: the paper rounds
    // to 0.1 cm and measured its levels on the rig, so its h0 is not the
    // exact equilibrium of its own parameters (h3 of P- is 1.63, not 1.8).
    for (std::size_t i = 0; i < 4; ++i) CHECK(h[i] == Approx(s.h0[i]).epsilon(0).margin(0.2));
  }
}

TEST_CASE("quadruple_tank: the time constants are the paper's", "[quadruple_tank][paper]") {
  for (const PaperFigures &paper : kPaper) {
    const OperatingPoint &s = paper.setting;
    INFO("setting " << s.name);
    const QuadrupleTankModel model(parameters_of(s));
    // At the paper's levels and at the model's own equilibrium, each T_i is
    // the paper's to within 1 s (its figures are rounded to 1 s).
    const auto at_paper = model.time_constants(s.h0);
    const auto at_rest = model.time_constants(model.steady_state(s.v0));
    for (std::size_t i = 0; i < 4; ++i) {
      INFO("T" << i + 1);
      CHECK(at_paper[i] == Approx(paper.time_constants[i]).epsilon(0).margin(1.0));
      CHECK(at_rest[i] == Approx(paper.time_constants[i]).epsilon(0).margin(1.0));
    }
  }
  // The slowest of them, by hand: T2 = 32/0.057 sqrt(2 13.0 / 981) at P+.
  const QuadrupleTankModel model(parameters_of(kNonMinimumPhase));
  CHECK(model.time_constants(kNonMinimumPhase.h0)[1] == Approx(32.0 / 0.057 * std::sqrt(26.0 / 981.0)));
}

TEST_CASE("quadruple_tank: the linearised zero is in the left half plane iff gamma1 + gamma2 > 1",
          "[quadruple_tank][paper]") {
  for (const PaperFigures &paper : kPaper) {
    const OperatingPoint &s = paper.setting;
    INFO("setting " << s.name);
    const QuadrupleTankModel model(parameters_of(s));
    const Levels h = model.steady_state(s.v0);
    const auto zeros = quadruple_tank_test::transmission_zeros(linearise(model, h, s.v0));
    const auto t = model.time_constants(h);
    const double coupling = (1 - s.gamma1) * (1 - s.gamma2) / (s.gamma1 * s.gamma2);
    for (const auto &z : zeros) {
      CHECK(z.imag() == 0.0);
      // The paper's zero condition (its eq. for det G(s) = 0).
      CHECK((1 + z.real() * t[2]) * (1 + z.real() * t[3]) == Approx(coupling).epsilon(1e-6));
    }
    const double largest = std::max(zeros[0].real(), zeros[1].real());
    const double other = std::min(zeros[0].real(), zeros[1].real());
    CHECK(other < 0.0);
    if (s.gamma1 + s.gamma2 > 1.0)
      CHECK(largest < 0.0);
    else
      CHECK(largest == Approx(0.01276).epsilon(0).margin(1e-4));  // 1/78 s: slower than every T_i
  }
  SECTION("the zero crosses the origin at gamma1 + gamma2 = 1") {
    for (const double gamma : {0.45, 0.5, 0.55}) {
      Parameters p = parameters_of(kMinimumPhase);
      p.gamma1 = p.gamma2 = gamma;
      const QuadrupleTankModel model(p);
      const Voltages v{3.0, 3.0};
      const auto zeros = quadruple_tank_test::transmission_zeros(linearise(model, model.steady_state(v), v));
      const double largest = std::max(zeros[0].real(), zeros[1].real());
      INFO("gamma1 = gamma2 = " << gamma << ", zero " << largest);
      if (gamma < 0.5) CHECK(largest > 1e-4);
      if (gamma == 0.5) CHECK(std::fabs(largest) < 1e-7);
      if (gamma > 0.5) CHECK(largest < -1e-4);
    }
  }
}

TEST_CASE(
    "quadruple_tank: the relative gain of the diagonal pairing is gamma1 gamma2 / (gamma1 + gamma2 - 1)",
    "[quadruple_tank][paper]") {
  for (const OperatingPoint *s : {&kMinimumPhase, &kNonMinimumPhase}) {
    const QuadrupleTankModel model(parameters_of(*s));
    const Levels h = model.steady_state(s->v0);
    const double lambda =
        quadruple_tank_test::relative_gain(quadruple_tank_test::static_gain(linearise(model, h, s->v0)));
    INFO("setting " << s->name);
    CHECK(lambda == Approx(s->gamma1 * s->gamma2 / (s->gamma1 + s->gamma2 - 1.0)).epsilon(1e-6));
  }
  // P-: 1.4, pair v1-h1 and v2-h2. P+: -0.64, so the diagonal pairing has a
  // negative relative gain and the examples pair v1-h2 and v2-h1 (1.64).
  const QuadrupleTankModel plus(parameters_of(kNonMinimumPhase));
  const auto g = quadruple_tank_test::static_gain(
      linearise(plus, plus.steady_state(kNonMinimumPhase.v0), kNonMinimumPhase.v0));
  CHECK(quadruple_tank_test::relative_gain(g) == Approx(-0.6357).epsilon(0).margin(1e-3));
}

TEST_CASE("quadruple_tank: RK4 with 10 substeps matches a 100 times finer integration",
          "[quadruple_tank][numerics]") {
  Parameters coarse = parameters_of(kNonMinimumPhase);
  Parameters fine = coarse;
  fine.substeps = 1000;
  const QuadrupleTankModel a(coarse), b(fine);
  Levels ha{5.0, 7.0, 3.0, 2.0}, hb = ha;
  SeededRandom unused(0);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {  // 1000 s, the inputs switching every 50 s
    const Voltages v = (k / 10) % 2 == 0 ? Voltages{5.0, 1.5} : Voltages{1.0, 6.0};
    ha = a.step(ha, v, unused).levels;
    hb = b.step(hb, v, unused).levels;
    for (std::size_t i = 0; i < 4; ++i) worst = std::max(worst, std::fabs(ha[i] - hb[i]));
  }
  INFO("largest difference " << worst << " cm");
  CHECK(worst < 1e-6);
  CHECK(ha[0] != hb[0]);  // they are different integrations, not the same one
}

TEST_CASE("quadruple_tank: inputs saturate to [u_min, u_max]", "[quadruple_tank]") {
  const QuadrupleTankModel model;
  SeededRandom unused(0);
  const Levels h{10, 10, 5, 5};
  const auto over = model.step(h, Voltages{-3.0, 14.0}, unused);
  CHECK(over.u_applied[0] == 0.0);
  CHECK(over.u_applied[1] == 10.0);
  const auto at_limits = model.step(h, Voltages{0.0, 10.0}, unused);
  CHECK(over.levels == at_limits.levels);
  const auto inside = model.step(h, Voltages{2.5, 7.5}, unused);
  CHECK(inside.u_applied[0] == 2.5);
  CHECK(inside.u_applied[1] == 7.5);
}

TEST_CASE("quadruple_tank: levels are clamped at 0 and spill at the overflow level", "[quadruple_tank]") {
  SeededRandom unused(0);
  SECTION("draining tanks end empty, never below") {
    const QuadrupleTankModel model;
    const Levels h = run(model, Levels{0.5, 0.2, 0.1, 0.05}, Voltages{0.0, 0.0}, 60);
    for (double level : h) CHECK(level == 0.0);
  }
  SECTION("full pumps fill every tank to 20 cm and no higher") {
    const QuadrupleTankModel model;
    const Levels h = run(model, Levels{0, 0, 0, 0}, Voltages{10.0, 10.0}, 400);
    // At 10 V the equilibria lie far above the tanks (h1 136 cm, h3 47 cm at P-'s split).
    CHECK(model.steady_state(Voltages{10.0, 10.0})[0] > 100.0);
    CHECK(h[0] == 20.0);
    CHECK(h[1] == 20.0);
  }
  SECTION("an upper tank's spill goes to the tank below by overflow_to_lower") {
    Parameters p;
    p.overflow_to_lower = 0.25;
    const QuadrupleTankModel model(p);
    const Levels c = model.constrain(Levels{5.0, 6.0, 24.0, 21.0});
    CHECK(c == Levels{5.0 + 0.25 * 4.0, 6.0 + 0.25 * 1.0, 20.0, 20.0});
    CHECK(model.constrain(Levels{19.5, 3.0, 22.0, -1.0}) == Levels{20.0, 3.0, 20.0, 0.0});
  }
  SECTION("overflow_level 0 turns the overflow model off") {
    Parameters p;
    p.overflow_level = 0.0;
    const QuadrupleTankModel model(p);
    const Levels h = run(model, Levels{0, 0, 0, 0}, Voltages{10.0, 10.0}, 400);
    CHECK(h[0] > 40.0);
    CHECK(model.constrain(Levels{30.0, -2.0, 25.0, 0.0}) == Levels{30.0, 0.0, 25.0, 0.0});
  }
}

TEST_CASE("quadruple_tank: noise is drawn from the seed and only when asked for", "[quadruple_tank]") {
  Parameters p;
  p.process_noise_std = 0.05;
  p.measurement_noise_std = 0.1;
  const QuadrupleTankModel model(p);
  const auto trajectory = [&](uint64_t seed) {
    SeededRandom random(seed);
    Levels h = model.draw_initial_levels(random);
    std::vector<double> out(h.begin(), h.end());
    for (int k = 0; k < 20; ++k) {
      h = model.step(h, Voltages{3.0, 3.0}, random).levels;
      const auto y = model.measure(h, random);
      out.insert(out.end(), h.begin(), h.end());
      out.insert(out.end(), y.begin(), y.end());
    }
    return out;
  };
  CHECK(trajectory(7) == trajectory(7));
  CHECK(trajectory(7) != trajectory(8));
  SeededRandom random(3);
  const Levels h{10, 11, 2, 3};
  const auto y = model.measure(h, random);
  CHECK(y[0] != h[0]);
  CHECK(std::fabs(y[0] - h[0]) < 1.0);  // 10 standard deviations

  const QuadrupleTankModel quiet;  // both std 0: the generator is not touched
  SeededRandom a(5), b(5);
  CHECK(quiet.measure(h, a) == std::array<double, 2>{10, 11});
  quiet.step(h, Voltages{1, 1}, a);
  CHECK(a.normal() == b.normal());
}

TEST_CASE("quadruple_tank: parameters the model cannot use are refused naming the key", "[quadruple_tank]") {
  Parameters p;
  CHECK(validation_error(p) == "(accepted)");
  p.gamma1 = 1.5;
  CHECK(validation_error(p) == "gamma1 must be in [0, 1], got 1.5");
  p = Parameters{};
  p.A[2] = 0.0;
  CHECK(validation_error(p) == "cross_section3 must be > 0 cm^2, got 0");
  p = Parameters{};
  p.a[3] = -0.1;
  CHECK(validation_error(p) == "a4 must be >= 0 cm^2, got -0.1");
  p = Parameters{};
  p.k2 = std::nan("");
  CHECK(validation_error(p) == "k2 must be finite, got nan cm^3/(V*s)");
  p = Parameters{};
  p.u_min = 10.0;
  CHECK(validation_error(p) == "u_min (10 V) must be below u_max (10 V)");
  p = Parameters{};
  p.safe_input = 11.0;
  CHECK(validation_error(p) == "safe_input (11 V) must lie in [u_min, u_max] = [0, 10] V");
  p = Parameters{};
  p.level_max_nominal = 25.0;
  CHECK(validation_error(p) ==
        "level_max_nominal (25 cm) exceeds overflow_level (20 cm); lower it or raise overflow_level");
  p = Parameters{};
  p.output_min_nominal = 16.0;
  CHECK(validation_error(p) ==
        "the output range [output_min_nominal, output_max_nominal] = [16, 16] cm must be "
        "a non-empty part of the level range [0, 20] cm");
  p = Parameters{};
  p.output_max_nominal = 21.0;
  CHECK(validation_error(p) ==
        "the output range [output_min_nominal, output_max_nominal] = [8, 21] cm must be "
        "a non-empty part of the level range [0, 20] cm");
  p = Parameters{};
  p.substeps = 0;
  CHECK(validation_error(p) == "substeps must be >= 1, got 0");
  p = Parameters{};
  p.measurement_noise_std = -1.0;
  CHECK(validation_error(p) == "measurement_noise_std must be >= 0 cm, got -1");
}
