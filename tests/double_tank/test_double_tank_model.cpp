// Tests of DoubleTankModel against theory and hand computations: steady
// state, saturation, non-negative levels, RK4 convergence, process noise and
// the overflow model.
#include "double_tank_model.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <vector>

using aidrl::double_tank::DoubleTankModel;
using aidrl::double_tank::Levels;
using aidrl::double_tank::Parameters;
using aidrl::sdk::SeededRandom;

namespace {

/** Runs n samples with constant input u from x; returns the final levels. */
Levels run_constant(const DoubleTankModel &model, Levels x, double u, int n) {
  SeededRandom unused(0);
  for (int i = 0; i < n; ++i) x = model.step(x, u, unused).levels;
  return x;
}

/** Steady level of a tank whose outflow c*sqrt(2*g*h) equals the pump
 *  inflow k*u: h = (k*u/c)^2 / (2*g) (docs/canonical-task.md). */
double steady_level(double k, double u, double c, double g) {
  const double q = k * u / c;
  return q * q / (2.0 * g);
}

/** A closed loop under the P prior of docs/canonical-task.md, u = 2*(r - y) + 5. */
std::vector<Levels> p_prior_episode(const DoubleTankModel &model, Levels x, double r, int steps) {
  SeededRandom unused(0);
  std::vector<Levels> trajectory{x};
  for (int t = 0; t < steps; ++t) {
    x = model.step(x, 2.0 * (r - x.x2) + 5.0, unused).levels;
    trajectory.push_back(x);
  }
  return trajectory;
}

}  // namespace

TEST_CASE("default parameters are those of docs/canonical-task.md", "[double_tank][model]") {
  const Parameters p;
  CHECK(p.c1 == 0.0019);
  CHECK(p.c2 == 0.0019);
  CHECK(p.g == 981.0);
  CHECK(p.k == 0.12);
  CHECK(p.u_min == 0.0);
  CHECK(p.u_max == 10.0);
  CHECK(p.sample_time == 2.0);
  CHECK(p.substeps == 10);
  CHECK(p.process_noise_std == 0.0);
  CHECK(p.overflow_level == 0.0);
  CHECK(p.level_max_nominal == 10.0);
}

TEST_CASE("constant input reaches the steady state (k*u/c)^2/(2g)", "[double_tank][model]") {
  // Time constants are 75 s (10 cm) to 170 s (51 cm); 4000 samples = 8000 s
  // is more than 45 of them, so what is left is rounding.
  for (const double u : {2.22, 5.0}) {
    SECTION("equal tanks, u = " + std::to_string(u) + " V") {
      const DoubleTankModel model;
      const Levels x = run_constant(model, Levels{0.0, 0.0}, u, 4000);
      const double expected = steady_level(0.12, u, 0.0019, 981.0);
      CHECK(x.x1 == Approx(expected).epsilon(1e-10));
      CHECK(x.x2 == Approx(expected).epsilon(1e-10));
    }
  }
  SECTION("u = 2.22 V holds x2 near 10 cm and u = 5 V near 51 cm (docs/canonical-task.md)") {
    CHECK(steady_level(0.12, 2.22, 0.0019, 981.0) == Approx(10.02).epsilon(0).margin(0.01));
    CHECK(steady_level(0.12, 5.0, 0.0019, 981.0) == Approx(50.83).epsilon(0).margin(0.01));
  }
  SECTION("unequal tanks: x1 follows c1 and x2 follows c2") {
    Parameters p;
    p.c1 = 0.0025;
    p.c2 = 0.0015;
    const DoubleTankModel model(p);
    const Levels x = run_constant(model, Levels{3.0, 1.0}, 3.0, 4000);
    CHECK(x.x1 == Approx(steady_level(0.12, 3.0, 0.0025, 981.0)).epsilon(1e-10));
    CHECK(x.x2 == Approx(steady_level(0.12, 3.0, 0.0015, 981.0)).epsilon(1e-10));
  }
}

TEST_CASE("the input is saturated to [u_min, u_max] and the applied input reported", "[double_tank][model]") {
  const DoubleTankModel model;
  SeededRandom unused(0);
  const Levels x0{4.0, 3.0};
  const auto below = model.step(x0, -3.0, unused);
  CHECK(below.u_applied == 0.0);
  CHECK(below.levels.x1 == model.step(x0, 0.0, unused).levels.x1);
  const auto above = model.step(x0, 14.0, unused);
  CHECK(above.u_applied == 10.0);
  CHECK(above.levels.x1 == model.step(x0, 10.0, unused).levels.x1);
  const auto inside = model.step(x0, 3.5, unused);
  CHECK(inside.u_applied == 3.5);

  Parameters p;
  p.u_min = 1.0;
  p.u_max = 6.0;
  p.safe_input = 1.0;
  const DoubleTankModel narrow(p);
  CHECK(narrow.saturate(0.5) == 1.0);
  CHECK(narrow.saturate(7.0) == 6.0);
  CHECK(narrow.saturate(2.5) == 2.5);
}

TEST_CASE("levels never become negative", "[double_tank][model]") {
  const DoubleTankModel model;
  SeededRandom unused(0);
  SECTION("empty tanks with the pump off stay exactly empty") {
    Levels x{0.0, 0.0};
    for (int t = 0; t < 50; ++t) {
      x = model.step(x, 0.0, unused).levels;
      REQUIRE(x.x1 == 0.0);
      REQUIRE(x.x2 == 0.0);
    }
  }
  SECTION("a nearly empty tank drains to zero without going below it") {
    // 0.001 cm empties in about 0.75 s: the RK4 stages overshoot below zero
    // within the first sample unless clamped.
    Levels x{0.001, 0.001};
    for (int t = 0; t < 50; ++t) {
      x = model.step(x, 0.0, unused).levels;
      REQUIRE(x.x1 >= 0.0);
      REQUIRE(x.x2 >= 0.0);
      REQUIRE(std::isfinite(x.x1));
      REQUIRE(std::isfinite(x.x2));
    }
    CHECK(x.x1 < 1e-6);
    CHECK(x.x2 < 1e-6);
  }
  SECTION("the derivative treats a negative level as empty") {
    const Levels d = model.derivative(Levels{-1.0, -2.0}, 0.0);
    CHECK(d.x1 == 0.0);
    CHECK(d.x2 == 0.0);
  }
}

TEST_CASE("RK4 with 10 substeps agrees with a much finer integration", "[double_tank][model]") {
  Parameters fine_p;
  fine_p.substeps = 2000;
  const DoubleTankModel coarse;
  const DoubleTankModel fine(fine_p);
  const auto largest_difference = [&](Levels x0, double r) {
    const auto a = p_prior_episode(coarse, x0, r, 200);
    const auto b = p_prior_episode(fine, x0, r, 200);
    double worst = 0.0;
    for (std::size_t t = 0; t < a.size(); ++t)
      worst = std::max({worst, std::abs(a[t].x1 - b[t].x1), std::abs(a[t].x2 - b[t].x2)});
    return worst;
  };
  SECTION("episodes away from empty tanks: 1e-4 cm over 200 samples") {
    // The reference episode (set point 3.797369 cm), one that starts high
    // and sinks, and one that rises to 9 cm.
    const struct {
      Levels x0;
      double r;
    } episodes[] = {{{8.276772, 0.767284}, 3.797369}, {{9.5, 9.0}, 1.0}, {{2.0, 1.0}, 9.0}};
    for (const auto &e : episodes) {
      const double worst = largest_difference(e.x0, e.r);
      INFO("r = " << e.r << " cm, largest difference " << worst << " cm");
      CHECK(worst < 1e-4);
    }
  }
  SECTION("from empty tanks RK4 loses accuracy, but stays within 1e-3 cm") {
    // sqrt(level) has an unbounded derivative at 0, so RK4's error constant
    // blows up while a tank fills from empty; measured 2.1e-4 cm.
    const double worst = largest_difference(Levels{0.0, 0.0}, 9.0);
    INFO("largest difference " << worst << " cm");
    CHECK(worst < 1e-3);
  }
}

TEST_CASE("process noise is reproducible for a seed and differs across seeds", "[double_tank][model]") {
  Parameters p;
  p.process_noise_std = 0.05;
  const DoubleTankModel noisy(p);
  const auto run = [&](std::uint64_t seed) {
    SeededRandom random(seed);
    std::vector<Levels> xs;
    Levels x{5.0, 5.0};
    for (int t = 0; t < 100; ++t) xs.push_back(x = noisy.step(x, 3.0, random).levels);
    return xs;
  };
  const auto a = run(7), b = run(7), c = run(8);
  int differing = 0;
  for (std::size_t t = 0; t < a.size(); ++t) {
    REQUIRE(a[t].x1 == b[t].x1);  // bit for bit
    REQUIRE(a[t].x2 == b[t].x2);
    differing += a[t].x2 != c[t].x2;
  }
  CHECK(differing == 100);

  SECTION("the noise is N(0, sigma) on each level, once per sample") {
    // The deviation from the noise-free step is exactly sigma times the
    // generator's normal draws, x1 first.
    const DoubleTankModel clean;
    SeededRandom random(11), reference(11), unused(0);
    const Levels x0{5.0, 5.0};
    const Levels with_noise = noisy.step(x0, 3.0, random).levels;
    const Levels without = clean.step(x0, 3.0, unused).levels;
    const double n1 = reference.normal(), n2 = reference.normal();
    CHECK(with_noise.x1 - without.x1 == Approx(0.05 * n1).epsilon(0).margin(1e-12));
    CHECK(with_noise.x2 - without.x2 == Approx(0.05 * n2).epsilon(0).margin(1e-12));
  }
  SECTION("the generator's normal draws have mean 0 and variance 1") {
    SeededRandom random(3);
    double sum = 0.0, sum_sq = 0.0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
      const double z = random.normal();
      sum += z;
      sum_sq += z * z;
    }
    // Standard errors: 1/sqrt(n) = 0.0022 for the mean, sqrt(2/n) = 0.0032
    // for the variance; 5 of them.
    CHECK(std::abs(sum / n) < 0.012);
    CHECK(std::abs(sum_sq / n - 1.0) < 0.016);
  }
  SECTION("noise never makes a level negative") {
    Parameters loud = p;
    loud.process_noise_std = 2.0;
    const DoubleTankModel model(loud);
    SeededRandom random(5);
    Levels x{0.1, 0.1};
    for (int t = 0; t < 500; ++t) {
      x = model.step(x, 0.0, random).levels;
      REQUIRE(x.x1 >= 0.0);
      REQUIRE(x.x2 >= 0.0);
    }
  }
}

TEST_CASE("the overflow model caps the levels and moves the configured fraction down",
          "[double_tank][model]") {
  SECTION("hand computation: closed outlets, full pump for one sample") {
    // With c1 = c2 = 0 the levels change only by the pump, k*u*Ts = 2.4 cm
    // per sample, so the spill is known in closed form.
    Parameters p;
    p.c1 = 0.0;
    p.c2 = 0.0;
    p.overflow_level = 20.0;
    p.overflow_to_lower = 0.3;
    const DoubleTankModel model(p);
    SeededRandom unused(0);
    // x1 would reach 19.5 + 2.4 = 21.9 cm: 1.9 cm spill, 0.3*1.9 = 0.57 cm
    // of it into the lower tank, 1.33 cm lost.
    const Levels a = model.step(Levels{19.5, 5.0}, 10.0, unused).levels;
    CHECK(a.x1 == Approx(20.0).epsilon(0).margin(1e-12));
    CHECK(a.x2 == Approx(5.57).epsilon(0).margin(1e-12));
    // The lower tank receives 0.57 cm from 19.8 cm and is capped at 20 cm.
    const Levels b = model.step(Levels{19.5, 19.8}, 10.0, unused).levels;
    CHECK(b.x1 == Approx(20.0).epsilon(0).margin(1e-12));
    CHECK(b.x2 == Approx(20.0).epsilon(0).margin(1e-12));
    // Without overflow the same step just fills.
    Parameters open = p;
    open.overflow_level = 0.0;
    const Levels c = DoubleTankModel(open).step(Levels{19.5, 5.0}, 10.0, unused).levels;
    CHECK(c.x1 == Approx(21.9).epsilon(0).margin(1e-12));
    CHECK(c.x2 == Approx(5.0).epsilon(0).margin(1e-12));
  }
  SECTION("constrain: upper-tank spill falls partly into the lower tank") {
    Parameters p;
    p.overflow_level = 30.0;
    p.overflow_to_lower = 0.5;
    const DoubleTankModel model(p);
    const Levels x = model.constrain(Levels{34.0, 10.0});
    CHECK(x.x1 == 30.0);
    CHECK(x.x2 == 12.0);
    const Levels y = model.constrain(Levels{31.0, 29.8});
    CHECK(y.x1 == 30.0);
    CHECK(y.x2 == 30.0);
  }
  SECTION("full pump for a long run stays at or below the overflow level") {
    Parameters p;
    p.overflow_level = 30.0;  // below the 10 V steady state of 203 cm
    p.process_noise_std = 0.5;
    const DoubleTankModel model(p);
    SeededRandom random(1);
    Levels x{0.0, 0.0};
    for (int t = 0; t < 1000; ++t) {
      x = model.step(x, 10.0, random).levels;
      REQUIRE(x.x1 <= 30.0);
      REQUIRE(x.x2 <= 30.0);
    }
    CHECK(x.x1 == Approx(30.0).epsilon(0).margin(1.0));
  }
}

TEST_CASE("initial levels are drawn uniformly in the nominal range", "[double_tank][model]") {
  const DoubleTankModel model;
  SeededRandom a(42), b(42);
  double lowest = 1e9, highest = -1e9;
  for (int i = 0; i < 2000; ++i) {
    const Levels x = model.draw_initial_levels(a);
    const Levels y = model.draw_initial_levels(b);
    REQUIRE(x.x1 == y.x1);
    REQUIRE(x.x2 == y.x2);
    lowest = std::min({lowest, x.x1, x.x2});
    highest = std::max({highest, x.x1, x.x2});
  }
  CHECK(lowest >= 0.0);
  CHECK(lowest < 0.05);
  CHECK(highest < 10.0);
  CHECK(highest > 9.95);
}

TEST_CASE("invalid parameters are rejected with a message naming the key", "[double_tank][model]") {
  const auto message_of = [](Parameters p) {
    try {
      DoubleTankModel model(p);
    } catch (const std::invalid_argument &e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  Parameters p;
  p.u_min = 5.0;
  p.u_max = 1.0;
  CHECK_THAT(message_of(p), Catch::Contains("u_min (5 V) must be below u_max (1 V)"));
  p = Parameters{};
  p.substeps = 0;
  CHECK_THAT(message_of(p), Catch::Contains("substeps"));
  p = Parameters{};
  p.c1 = std::nan("");
  CHECK_THAT(message_of(p), Catch::Contains("c1 must be finite"));
  p = Parameters{};
  p.safe_input = 12.0;
  CHECK_THAT(message_of(p), Catch::Contains("safe_input"));
  p = Parameters{};
  p.overflow_level = 5.0;
  CHECK_THAT(message_of(p), Catch::Contains("level_max_nominal (10 cm) exceeds overflow_level"));
  p = Parameters{};
  p.k = -0.1;
  CHECK_THAT(message_of(p), Catch::Contains("k must be >= 0"));
  CHECK(message_of(Parameters{}) == "(accepted)");
}
