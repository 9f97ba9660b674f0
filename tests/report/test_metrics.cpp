// The control metrics against hand computations: a first-order step
// response (no overshoot, known settling time), an underdamped second-order
// response (known overshoot), and a piecewise trajectory whose every figure
// is worked out by hand below.
#include <aidrl/core/metrics.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

using aidrl::InputBounds;
using aidrl::MetricOptions;
using aidrl::Trajectory;
using aidrl::trajectory_metrics;

namespace {

const InputBounds kBounds{0.0, 10.0};

Trajectory from(double ts, double y0, const std::vector<double> &r, const std::vector<double> &u,
                const std::vector<double> &y) {
  Trajectory t;
  t.sample_time_s = ts;
  t.initial_output = y0;
  for (std::size_t k = 0; k < y.size(); ++k) t.add(r[k], u[k], y[k]);
  return t;
}

// y(t) = 1 - exp(-t / tau) sampled at t = (k+1) Ts; u(t) = 2 exp(-t / tau).
Trajectory first_order(double tau, double ts, int periods) {
  Trajectory t;
  t.sample_time_s = ts;
  for (int k = 0; k < periods; ++k) {
    const double time = (k + 1) * ts;
    t.add(1.0, 2.0 * std::exp(-time / tau), 1.0 - std::exp(-time / tau));
  }
  return t;
}

}  // namespace

TEST_CASE("a trajectory's samples are the ends of its periods", "[metrics]") {
  Trajectory t;
  t.sample_time_s = 2.0;
  t.add(1, 5, 0.5);
  t.add(1, 5, 0.7);
  REQUIRE(t.size() == 2);
  CHECK(t.time_s == std::vector<double>{2.0, 4.0});
}

TEST_CASE("first-order step response: no overshoot, 2 % settling at tau ln 50", "[metrics]") {
  const double tau = 10.0, ts = 1.0;
  const int n = 100;
  const auto m = trajectory_metrics(first_order(tau, ts, n), kBounds);
  REQUIRE(m.segments.size() == 1);
  const auto &s = m.segments[0];
  CHECK(s.step_size == 1.0);
  CHECK(s.rated);
  CHECK(s.overshoot == 0.0);
  CHECK(*s.overshoot_pct == 0.0);
  // exp(-t/10) <= 0.02 from t = 10 ln 50 = 39.12 s: the first sample after is at 40 s.
  REQUIRE(s.settling_time_s);
  CHECK(*s.settling_time_s == Approx(40.0).margin(1e-12));
  // IAE = Ts sum_{j=1..100} q^j with q = exp(-Ts/tau), a geometric series.
  const double q = std::exp(-ts / tau);
  const double iae = ts * q * (1 - std::pow(q, n)) / (1 - q);
  CHECK(m.iae == Approx(iae).epsilon(1e-12));
  CHECK(m.mean_abs_error == Approx(iae / (n * ts)).epsilon(1e-12));
  // Steady state: the last 10 periods, j = 91..100.
  CHECK(s.steady_state_error ==
        Approx(std::pow(q, 91) * (1 - std::pow(q, 10)) / (1 - q) / 10).epsilon(1e-12));
  // The input falls monotonically from 2q to 2q^100.
  CHECK(m.input_total_variation == Approx(2 * (q - std::pow(q, n))).epsilon(1e-12));
  CHECK(m.saturation_time_s == 0.0);
  CHECK(m.segments_rated == 1);
  CHECK(m.segments_settled == 1);
  CHECK(*m.settling_time_s_mean == Approx(40.0).margin(1e-12));
}

TEST_CASE("underdamped second-order response: overshoot exp(-pi zeta / sqrt(1 - zeta^2)), up and down",
          "[metrics]") {
  // Peak time 10 s falls on a sample (Ts = 0.5 s), so the sampled peak is the true one.
  const double zeta = 0.5, tp = 10.0, ts = 0.5;
  const double wd = M_PI / tp, wn = wd / std::sqrt(1 - zeta * zeta);
  auto unit_step = [&](double t) {
    return 1 - std::exp(-zeta * wn * t) *
                   (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
  };
  Trajectory t;
  t.sample_time_s = ts;
  for (int k = 0; k < 400; ++k) t.add(2.0, 5.0, 2.0 * unit_step((k + 1) * ts));        // 0 -> 2
  for (int k = 0; k < 400; ++k) t.add(0.5, 3.0, 2.0 - 1.5 * unit_step((k + 1) * ts));  // 2 -> 0.5
  const auto m = trajectory_metrics(t, kBounds);
  REQUIRE(m.segments.size() == 2);
  const double os = std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta));  // 0.16303
  CHECK(m.segments[0].step_size == 2.0);
  CHECK(m.segments[0].overshoot == Approx(2.0 * os).epsilon(1e-12));
  CHECK(*m.segments[0].overshoot_pct == Approx(100 * os).epsilon(1e-12));
  CHECK(m.segments[1].step_size == -1.5);
  CHECK(m.segments[1].start_time_s == Approx(200.0));
  CHECK(m.segments[1].overshoot == Approx(1.5 * os).epsilon(1e-12));
  CHECK(*m.segments[1].overshoot_pct == Approx(100 * os).epsilon(1e-12));
  CHECK(*m.overshoot_pct_max == Approx(100 * os).epsilon(1e-12));
  // The input steps once, by 2 V, between the segments.
  CHECK(m.input_total_variation == Approx(2.0));
  CHECK(m.segments[1].input_total_variation == Approx(2.0));
  // Settled: every sample from the settling time on is inside the 2 % band,
  // the one before is not, and it happens after the peak.
  for (const auto &s : m.segments) {
    REQUIRE(s.settling_time_s);
    CHECK(*s.settling_time_s > tp);
    const double band = 0.02 * std::fabs(s.step_size);
    const auto from = s.first + static_cast<std::size_t>(std::lround(*s.settling_time_s / ts)) - 1;
    CHECK(std::fabs(t.setpoint[from - 1] - t.output[from - 1]) > band);
    for (std::size_t k = from; k < s.first + s.periods; ++k)
      CHECK(std::fabs(t.setpoint[k] - t.output[k]) <= band);
  }
}

TEST_CASE("piecewise trajectory: IAE, steady-state error, settling, total variation and saturation by hand",
          "[metrics]") {
  // Segment A: 0 -> 4 cm over 10 periods of 2 s; segment B: 4 -> 1 cm over 20.
  std::vector<double> r(10, 4.0), y{1, 2, 3, 3.9, 4.3, 4.1, 4.05, 3.95, 4.02, 3.9},
      u{10, 10, 10, 7, 3, 4, 4, 4, 4, 4};
  r.insert(r.end(), 20, 1.0);
  const std::vector<double> yb{3.5, 2.5, 1.8, 1.3, 1.1, 0.95, 0.97, 1.03, 1.01, 1,
                               1,   1,   1,   1,   1,   1,    1,    1,    1.02, 0.98};
  y.insert(y.end(), yb.begin(), yb.end());
  const std::vector<double> ub{0, 0, 0, 1, 2};
  u.insert(u.end(), ub.begin(), ub.end());
  u.insert(u.end(), 15, 1.5);
  const auto m = trajectory_metrics(from(2.0, 0.0, r, u, y), kBounds);
  REQUIRE(m.segments.size() == 2);
  const auto &a = m.segments[0], &b = m.segments[1];

  // A: |e| = 3, 2, 1, .1, .3, .1, .05, .05, .02, .1 (sum 6.72).
  CHECK(a.first == 0);
  CHECK(a.periods == 10);
  CHECK(a.iae == Approx(2 * 6.72).margin(1e-12));
  CHECK(a.overshoot == Approx(0.3).margin(1e-12));
  CHECK(*a.overshoot_pct == Approx(7.5).margin(1e-10));
  CHECK(a.steady_state_error == Approx(0.1).margin(1e-12));  // the last period (10 % of 10)
  CHECK_FALSE(a.settling_time_s);                            // ends at 0.1 cm, outside 0.02 * 4 = 0.08
  CHECK(a.input_total_variation == Approx(3 + 4 + 1));       // 10,10,10,7,3,4,...
  CHECK(a.saturation_time_s == 6.0);                         // three periods at 10 V

  // B: |e| = 2.5, 1.5, .8, .3, .1, .05, .03, .03, .01, 0 x 9, .02, .02 (sum 5.36).
  CHECK(b.first == 10);
  CHECK(b.start_time_s == 20.0);
  CHECK(b.step_size == -3.0);
  CHECK(b.iae == Approx(2 * 5.36).margin(1e-12));
  CHECK(b.overshoot == Approx(0.05).margin(1e-12));  // down to 0.95
  CHECK(*b.overshoot_pct == Approx(100 * 0.05 / 3).margin(1e-10));
  CHECK(b.steady_state_error == Approx(0.02).margin(1e-12));  // the last 2 periods
  // Band 0.06 cm: the last sample outside is the 5th (|e| = 0.1), so it is
  // settled from the 6th, which ends 6 * 2 s = 12 s after the step.
  REQUIRE(b.settling_time_s);
  CHECK(*b.settling_time_s == Approx(12.0).margin(1e-12));
  CHECK(b.input_total_variation == Approx(4 + 1 + 1 + 0.5));  // 4 -> 0 at the step, then 0,0,0,1,2,1.5...
  CHECK(b.saturation_time_s == 6.0);                          // three periods at 0 V

  CHECK(m.iae == Approx(24.16).margin(1e-12));
  CHECK(m.duration_s == 60.0);
  CHECK(m.mean_abs_error == Approx(24.16 / 60).margin(1e-12));
  CHECK(m.steady_state_error_mean == Approx(0.06).margin(1e-12));
  CHECK(m.input_total_variation == Approx(14.5));
  CHECK(m.saturation_time_s == 12.0);
  CHECK(m.saturation_fraction == Approx(0.2));
  CHECK(m.segments_rated == 2);
  CHECK(m.segments_settled == 1);
  CHECK(*m.settling_time_s_mean == Approx(12.0));
  CHECK(*m.overshoot_pct_mean == Approx((7.5 + 100 * 0.05 / 3) / 2));
}

TEST_CASE("steps smaller than min_step get no relative figures", "[metrics]") {
  // From 0 to 0.5 cm, overshooting to 0.6: 0.1 cm of overshoot is measured,
  // but neither 20 % nor a settling time is given below a 1 cm step.
  const auto t = from(2.0, 0.0, {0.5, 0.5, 0.5}, {1, 1, 1}, {0.3, 0.6, 0.5});
  MetricOptions o;
  o.min_step = 1.0;
  const auto m = trajectory_metrics(t, kBounds, o);
  CHECK_FALSE(m.segments[0].rated);
  CHECK(m.segments[0].overshoot == Approx(0.1));
  CHECK_FALSE(m.segments[0].overshoot_pct);
  CHECK_FALSE(m.segments[0].settling_time_s);
  CHECK(m.segments_rated == 0);
  CHECK_FALSE(m.overshoot_pct_mean);
  // Without the threshold it is rated: 20 %, settled at the last sample (6 s).
  const auto rated = trajectory_metrics(t, kBounds);
  CHECK(*rated.segments[0].overshoot_pct == Approx(20.0));
  CHECK(*rated.segments[0].settling_time_s == Approx(6.0));
  // A set point equal to the initial output is no step at all.
  CHECK_FALSE(trajectory_metrics(from(2.0, 0.5, {0.5}, {1}, {0.5}), kBounds).segments[0].rated);
}

TEST_CASE("metrics refuse malformed trajectories", "[metrics]") {
  Trajectory t = from(2.0, 0.0, {1, 1}, {1, 1}, {0.5, 0.8});
  t.input.pop_back();
  CHECK_THROWS_AS(trajectory_metrics(t, kBounds), std::invalid_argument);
  CHECK_THROWS_AS(trajectory_metrics(Trajectory{}, kBounds), std::invalid_argument);
  Trajectory no_time = from(2.0, 0.0, {1}, {1}, {0.5});
  no_time.sample_time_s = 0.0;
  CHECK_THROWS_AS(trajectory_metrics(no_time, kBounds), std::invalid_argument);
  CHECK_THROWS_AS(trajectory_metrics(from(2.0, 0.0, {1}, {1}, {0.5}), InputBounds{1.0, 1.0}),
                  std::invalid_argument);
}

TEST_CASE("evaluation-set averages pool relative figures over the episodes that have them", "[metrics]") {
  const auto settled = trajectory_metrics(first_order(10.0, 1.0, 100), kBounds);  // settles at 40 s
  const auto unsettled =
      trajectory_metrics(from(1.0, 0.0, {2, 2}, {10, 10}, {1.0, 2.5}), kBounds);  // ends 25 % over
  const auto a = aidrl::average_over_episodes({settled, unsettled});
  CHECK(a.episodes == 2);
  CHECK(a.segments == 2);
  CHECK(a.segments_rated == 2);
  CHECK(a.segments_settled == 1);
  CHECK(a.settled_fraction == 0.5);
  CHECK(*a.settling_time_s_mean == Approx(40.0));
  CHECK(*a.overshoot_pct_mean == Approx((0.0 + 25.0) / 2));
  CHECK(a.iae == Approx((settled.iae + (1.0 + 0.5)) / 2));
  CHECK(a.saturation_time_s == Approx((0.0 + 2.0) / 2));
  CHECK(a.saturation_fraction == Approx((0.0 + 1.0) / 2));
  CHECK(a.input_total_variation == Approx(settled.input_total_variation / 2));
  CHECK(aidrl::average_over_episodes({}).episodes == 0);
}
