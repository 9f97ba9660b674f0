// The figures of a run with several outputs and inputs against hand
// computations: each output measured with its own set point, options and
// paired input (input i for output i), and the plant's figures summed.
#include <aidrl/core/metrics.hpp>

#include <catch2/catch.hpp>

#include <stdexcept>
#include <vector>

using aidrl::InputBounds;
using aidrl::MetricOptions;
using aidrl::multi_trajectory_metrics;
using aidrl::MultiTrajectory;

namespace {

// rows[k] = {r_0.., u_0.., y_0..} of period k.
MultiTrajectory run(std::size_t n_output, std::size_t n_input, const std::vector<double> &initial,
                    const std::vector<std::vector<double>> &rows) {
  MultiTrajectory t(n_output, n_input, 1.0);
  t.initial_output = initial;
  for (const std::vector<double> &row : rows)
    t.add(row.data(), row.data() + n_output, row.data() + n_output + n_input);
  return t;
}

// Two outputs, three inputs, 4 periods of 1 s.
//   output 0: from 0 to r = 2: y = 1, 2.5, 2, 2.1   |e| = 1, .5, 0, .1
//   output 1: from 1 to r = 0 (2 periods), then 3:  y = .5, 0 | 2, 3   |e| = .5, 0 | 1, 0
//   inputs in [0, 10]: u0 = 10, 5, 5, 5; u1 = 0, 0, 4, 4; u2 = 3, 6, 6, 10
MultiTrajectory two_by_three() {
  return run(2, 3, {0.0, 1.0},
             {{2, 0, 10, 0, 3, 1.0, 0.5},
              {2, 0, 5, 0, 6, 2.5, 0.0},
              {2, 3, 5, 4, 6, 2.0, 2.0},
              {2, 3, 5, 4, 10, 2.1, 3.0}});
}

const std::vector<InputBounds> kThreeInputs(3, InputBounds{0.0, 10.0});

}  // namespace

TEST_CASE("several outputs: each output's figures with its set point, options and input", "[metrics]") {
  std::vector<MetricOptions> options(2);
  options[1].min_step = 2.0;  // output 1's first step (-1) is too small for relative figures
  const auto m = multi_trajectory_metrics(two_by_three(), kThreeInputs, options);
  REQUIRE(m.outputs.size() == 2);
  const auto &a = m.outputs[0], &b = m.outputs[1];

  CHECK(a.iae == Approx(1.6).margin(1e-12));
  CHECK(a.mean_abs_error == Approx(0.4).margin(1e-12));
  CHECK(a.steady_state_error_mean == Approx(0.1).margin(1e-12));
  CHECK(*a.overshoot_pct_max == Approx(25.0).margin(1e-10));  // 2.5 on a step of 2
  CHECK(a.input_total_variation == Approx(5.0));              // u0: 10 -> 5
  CHECK(a.saturation_time_s == 1.0);                          // u0 = 10 in period 0

  REQUIRE(b.segments.size() == 2);
  CHECK(b.segments[0].step_size == -1.0);
  CHECK(b.segments[1].step_size == 3.0);
  CHECK(b.iae == Approx(1.5).margin(1e-12));
  CHECK(b.steady_state_error_mean == 0.0);
  CHECK(b.segments_rated == 1);  // min_step 2 of its own options
  CHECK_FALSE(b.segments[0].rated);
  REQUIRE(b.segments[1].settling_time_s);
  CHECK(*b.segments[1].settling_time_s == Approx(2.0));  // from 2 s, in the band at the sample at 4 s
  CHECK(b.input_total_variation == Approx(4.0));         // u1: 0 -> 4
  CHECK(b.saturation_time_s == 2.0);                     // u1 = 0 in periods 0 and 1
}

TEST_CASE("several outputs: the plant's figures are summed over outputs and inputs", "[metrics]") {
  const auto m = multi_trajectory_metrics(two_by_three(), kThreeInputs, std::vector<MetricOptions>(2));
  const auto &s = m.summed;
  CHECK(s.duration_s == 4.0);
  CHECK(s.iae == Approx(1.6 + 1.5).margin(1e-12));
  CHECK(s.mean_abs_error == Approx(0.4 + 0.375).margin(1e-12));
  CHECK(s.steady_state_error_mean == Approx(0.1).margin(1e-12));
  // Every input, u2 (no output of its own) too: 5 + 4 + (3 + 4).
  CHECK(s.input_total_variation == Approx(16.0));
  // Periods with any input at a bound: 0 (u0, u1), 1 (u1), 3 (u2).
  CHECK(s.saturation_time_s == 3.0);
  CHECK(s.saturation_fraction == Approx(0.75));
  // Relative figures are per output only.
  CHECK(s.segments.empty());
  CHECK(s.segments_rated == 0);
  CHECK_FALSE(s.overshoot_pct_mean);
  CHECK_FALSE(s.settling_time_s_mean);
}

TEST_CASE("an output without an input of its index has no input figures", "[metrics]") {
  // Output 1 pairs with no input; u0 = 10, 4 counts for output 0 and the sum.
  const auto t = run(2, 1, {0.0, 0.0}, {{1, 1, 10, 0.5, 0.2}, {1, 1, 4, 1.0, 0.6}});
  const auto m = multi_trajectory_metrics(t, {InputBounds{0.0, 10.0}}, std::vector<MetricOptions>(2));
  CHECK(m.outputs[0].has_input);
  CHECK(m.outputs[0].input_total_variation == Approx(6.0));
  CHECK_FALSE(m.outputs[1].has_input);
  CHECK(m.outputs[1].input_total_variation == 0.0);
  CHECK(m.outputs[1].saturation_time_s == 0.0);
  CHECK(m.outputs[1].iae == Approx(0.8 + 0.4).margin(1e-12));
  CHECK(m.summed.iae == Approx(0.5 + 1.2).margin(1e-12));
  CHECK(m.summed.input_total_variation == Approx(6.0));
  CHECK(m.summed.saturation_time_s == 1.0);
}

TEST_CASE("one output and one input: the summed figures are the loop's", "[metrics]") {
  const auto t = run(1, 1, {0.0}, {{2, 10, 1.0}, {2, 3, 2.4}, {2, 3, 2.0}});
  const auto m = multi_trajectory_metrics(t, {InputBounds{0.0, 10.0}}, {MetricOptions{}});
  const auto single = aidrl::trajectory_metrics(t.loop(0), InputBounds{0.0, 10.0});
  CHECK(m.summed.iae == single.iae);
  CHECK(m.summed.mean_abs_error == single.mean_abs_error);
  REQUIRE(m.summed.overshoot_pct_mean);
  CHECK(*m.summed.overshoot_pct_mean == Approx(20.0));
  CHECK(m.summed.segments.size() == 1);
  CHECK(m.summed.input_total_variation == 7.0);
}

TEST_CASE("evaluation sets with several outputs average output by output and summed", "[metrics]") {
  const std::vector<MetricOptions> options(2);
  const auto first = multi_trajectory_metrics(two_by_three(), kThreeInputs, options);
  const auto second = multi_trajectory_metrics(run(2, 3, {0.0, 0.0}, {{1, 1, 5, 5, 5, 0.0, 2.0}}),
                                               kThreeInputs, options);  // |e| = 1 and 1
  const auto a =
      aidrl::average_over_episodes_by_output(std::vector<aidrl::MultiTrajectoryMetrics>{first, second});
  REQUIRE(a.outputs.size() == 2);
  CHECK(a.outputs[0].episodes == 2);
  CHECK(a.outputs[0].iae == Approx((1.6 + 1.0) / 2).margin(1e-12));
  CHECK(a.outputs[1].iae == Approx((1.5 + 1.0) / 2).margin(1e-12));
  CHECK(a.summed.iae == Approx((3.1 + 2.0) / 2).margin(1e-12));
  CHECK(a.summed.mean_abs_error == Approx((0.775 + 2.0) / 2).margin(1e-12));
  CHECK(a.outputs[0].segments_rated == 2);
  CHECK(a.summed.segments_rated == 0);
  CHECK_FALSE(a.summed.overshoot_pct_mean);

  auto one_output = first;
  one_output.outputs.pop_back();
  CHECK_THROWS_WITH(
      aidrl::average_over_episodes_by_output(std::vector<aidrl::MultiTrajectoryMetrics>{first, one_output}),
      Catch::Contains("episodes with 2 and 1 outputs"));
}

TEST_CASE("several outputs: sizes that do not match the run are refused", "[metrics]") {
  const MultiTrajectory t = two_by_three();
  CHECK_THROWS_WITH(multi_trajectory_metrics(t, {InputBounds{0, 10}}, std::vector<MetricOptions>(2)),
                    Catch::Contains("1 input bounds for 3 inputs"));
  CHECK_THROWS_WITH(multi_trajectory_metrics(t, kThreeInputs, std::vector<MetricOptions>(1)),
                    Catch::Contains("1 metric options for 2 outputs"));
  MultiTrajectory short_input = t;
  short_input.input[2].pop_back();
  CHECK_THROWS_WITH(multi_trajectory_metrics(short_input, kThreeInputs, std::vector<MetricOptions>(2)),
                    Catch::Contains("input 2 has 3 values for 4 periods"));
  CHECK_THROWS_AS(t.loop(2), std::out_of_range);
  CHECK_THROWS_WITH(multi_trajectory_metrics(MultiTrajectory{}, {}, {}), Catch::Contains("no output"));
}

TEST_CASE("a single-loop trajectory without an input has no input figures", "[metrics]") {
  aidrl::Trajectory t = two_by_three().loop(0);
  t.input.clear();
  const auto m = aidrl::trajectory_metrics(t, InputBounds{});  // bounds unused without an input
  CHECK_FALSE(m.has_input);
  CHECK(m.iae == Approx(1.6).margin(1e-12));
  CHECK(m.input_total_variation == 0.0);
  CHECK(m.saturation_time_s == 0.0);
}
