/// @file metrics.hpp
/// Control-engineering figures of a closed-loop run, the ones a reader looks
/// for next to the RL return: IAE, overshoot, settling time, steady-state
/// error, input total variation and time at saturation. Pure functions over
/// a sampled single-output, single-input trajectory; no plugin, no session.
///
/// A trajectory is cut into segments where the set point is constant. Each
/// segment is one set-point step: from the previous set point (the first
/// segment: from the initial output) to the new one.
///
/// A plant with several outputs and inputs is measured loop by loop
/// (MultiTrajectory): output i against set point i, with input i for the
/// input figures, and the plant's figures summed over the loops.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace aidrl {

/// A sampled closed-loop run, in the convention of the reward: sample k is
/// the k-th sample period, [k*Ts, (k+1)*Ts). It holds the set point in force
/// over that period, the input applied over it (zero-order hold, after
/// saturation) and the output measured at its end. So |setpoint[k] -
/// output[k]| is exactly the k-th step's |e| that the reward and the
/// evaluation's "mean |e| per step" count, and IAE = Ts * sum |e|.
struct Trajectory {
  double sample_time_s = 0.0;    ///< Ts
  double initial_output = 0.0;   ///< the output at time 0, before the first period
  std::vector<double> time_s;    ///< end of each period: (k+1)*Ts from the start
  std::vector<double> setpoint;  ///< set point in force over period k
  std::vector<double> output;    ///< output measured at time_s[k]
  std::vector<double> input;     ///< input applied over period k; empty: no input (no input figures)

  /// Appends one period.
  void add(double r, double u, double y) {
    time_s.push_back(static_cast<double>(time_s.size() + 1) * sample_time_s);
    setpoint.push_back(r);
    input.push_back(u);
    output.push_back(y);
  }
  /// Number of periods.
  std::size_t size() const { return output.size(); }
};

/// The input's saturation limits (the plant's declared input bounds).
struct InputBounds {
  double min = 0.0;
  double max = 0.0;
};

/// The conventions behind the figures; the defaults are the report's.
struct MetricOptions {
  /// Settling band, as a fraction of the step size (0.02: the 2 % band).
  double settling_band = 0.02;
  /// Steady-state error is the mean |e| over this tail fraction of a segment.
  double steady_state_fraction = 0.10;
  /// Steps smaller than this (output units) get no relative figures
  /// (overshoot in %, settling time): 2 % of a tiny step is a band below
  /// the sensor's resolution, and 1 mm of overshoot on a 1 mm step is 100 %.
  double min_step = 0.0;
  /// An input within this fraction of the input range from a bound counts
  /// as saturated (the plant reports the clamped value, so this only absorbs
  /// rounding).
  double saturation_tolerance = 1e-9;
};

/// The figures of one segment (one set-point step).
struct SegmentMetrics {
  std::size_t first = 0;      ///< index of its first period
  std::size_t periods = 0;    ///< its length
  double start_time_s = 0.0;  ///< when its set point took effect (first * Ts)
  double setpoint = 0.0;      ///< its set point
  double step_size = 0.0;     ///< set point minus the previous one (first segment: minus the initial output)
  double iae = 0.0;           ///< Ts * sum |e| (output units * s)
  double mean_abs_error = 0.0;  ///< mean |e| per period
  /// Whether the relative figures are defined (|step_size| >= min_step and > 0).
  bool rated = false;
  /// Largest excursion beyond the set point in the step's direction (output
  /// units, >= 0); measured whether rated or not.
  double overshoot = 0.0;
  /// overshoot / |step_size| in % (rated segments only).
  std::optional<double> overshoot_pct;
  /// Time from the step until the output enters the band |e| <= settling_band
  /// * |step_size| and stays there to the segment's end; empty when it is
  /// outside at the segment's last sample ("not settled") or not rated.
  std::optional<double> settling_time_s;
  double steady_state_error = 0.0;  ///< mean |e| over the tail of the segment
  /// Sum of |u[k] - u[k-1]| over the segment's periods, including the change
  /// into its first period, so the segments' values add up to the run's.
  double input_total_variation = 0.0;
  double saturation_time_s = 0.0;  ///< time with the input at a bound
};

/// The figures of a whole trajectory.
struct TrajectoryMetrics {
  std::vector<SegmentMetrics> segments;
  /// Whether the trajectory had an input: without one, the input figures
  /// (total variation, saturation) are zero and mean nothing.
  bool has_input = true;
  double duration_s = 0.0;                     ///< periods * Ts
  double iae = 0.0;                            ///< Ts * sum |e| over the run
  double mean_abs_error = 0.0;                 ///< mean |e| per period over the run
  std::size_t segments_rated = 0;              ///< segments with relative figures
  std::size_t segments_settled = 0;            ///< rated segments that settled
  std::optional<double> overshoot_pct_mean;    ///< over rated segments
  std::optional<double> overshoot_pct_max;     ///< over rated segments
  std::optional<double> settling_time_s_mean;  ///< over settled segments
  std::optional<double> settling_time_s_max;   ///< over settled segments
  double steady_state_error_mean = 0.0;        ///< over all segments
  double input_total_variation = 0.0;          ///< sum |du| over the run
  double saturation_time_s = 0.0;              ///< time with the input at a bound
  double saturation_fraction = 0.0;            ///< saturation_time_s / duration_s
};

/// Splits a trajectory where the set point changes: [first, first+periods)
/// ranges, in order. Exact comparison: a set point is a value held, not a
/// measured signal.
std::vector<SegmentMetrics> split_segments(const Trajectory &t);

/// Every figure of a trajectory. Throws std::invalid_argument when the
/// vectors differ in length (an empty input is allowed: no input figures),
/// Ts <= 0, the trajectory is empty, or it has an input and bounds with
/// max <= min.
TrajectoryMetrics trajectory_metrics(const Trajectory &t, const InputBounds &bounds,
                                     const MetricOptions &options = {});

/// The figures of a set of episodes (the evaluation set: one segment per
/// episode), averaged over the episodes. Relative figures average over the
/// episodes where they are defined, and the counts say how many those were.
struct EpisodeSetMetrics {
  std::size_t episodes = 0;
  bool has_input = true;                       ///< the episodes had an input (input figures mean something)
  double iae = 0.0;                            ///< mean over episodes
  double mean_abs_error = 0.0;                 ///< mean over episodes
  std::size_t segments = 0;                    ///< segments over all episodes
  std::size_t segments_rated = 0;              ///< with relative figures
  std::size_t segments_settled = 0;            ///< rated and settled
  std::optional<double> overshoot_pct_mean;    ///< over rated segments
  std::optional<double> settling_time_s_mean;  ///< over settled segments
  double settled_fraction = 0.0;               ///< settled / rated (0 if none rated)
  double steady_state_error = 0.0;             ///< mean over episodes
  double input_total_variation = 0.0;          ///< mean over episodes
  double saturation_time_s = 0.0;              ///< mean over episodes
  double saturation_fraction = 0.0;            ///< mean over episodes
};

/// Averages per-episode figures; relative figures are pooled over all the
/// episodes' rated (settled) segments.
EpisodeSetMetrics average_over_episodes(const std::vector<TrajectoryMetrics> &episodes);

// ------------------------------------------------------------ several outputs

/// A sampled closed-loop run of a plant with several outputs and inputs, in
/// the convention of Trajectory. The figures pair output i with set point i
/// and, for the input figures, with input i when i < n_input: the pairing of
/// decentralised loops (input i drives output i), the only one the figures
/// can assume without a model. An output without an input of that index
/// gets no input figures; an input without an output of its index counts in
/// the summed figures only.
struct MultiTrajectory {
  double sample_time_s = 0.0;
  std::vector<double> initial_output;         ///< [output]: at time 0
  std::vector<double> time_s;                 ///< end of each period: (k+1)*Ts
  std::vector<std::vector<double>> setpoint;  ///< [output][period]
  std::vector<std::vector<double>> output;    ///< [output][period]
  std::vector<std::vector<double>> input;     ///< [input][period]: applied

  MultiTrajectory() = default;
  /// An empty run of a plant with these sizes.
  MultiTrajectory(std::size_t n_output, std::size_t n_input, double ts)
      : sample_time_s(ts),
        initial_output(n_output, 0.0),
        setpoint(n_output),
        output(n_output),
        input(n_input) {}

  /// Appends one period: r and y have n_output() values, u n_input().
  void add(const double *r, const double *u, const double *y) {
    time_s.push_back(static_cast<double>(time_s.size() + 1) * sample_time_s);
    for (std::size_t i = 0; i < output.size(); ++i) {
      setpoint[i].push_back(r[i]);
      output[i].push_back(y[i]);
    }
    for (std::size_t j = 0; j < input.size(); ++j) input[j].push_back(u[j]);
  }
  std::size_t n_output() const { return output.size(); }
  std::size_t n_input() const { return input.size(); }
  /// Number of periods.
  std::size_t size() const { return time_s.size(); }
  /// The single-loop view of output i: its set point and output, input i
  /// when there is one (else no input). Throws std::out_of_range.
  Trajectory loop(std::size_t i) const;
};

/// The figures of a run with several outputs.
struct MultiTrajectoryMetrics {
  /// [output]: the figures of loop(i), each with its output's options.
  std::vector<TrajectoryMetrics> outputs;
  /// The plant's figures. One output and one input: equal to outputs[0].
  /// Otherwise IAE, mean |e| and steady-state error are sums over the
  /// outputs (in the outputs' unit when they share one), input total
  /// variation the sum over every input, saturation the time with any input
  /// at a bound; the relative figures (overshoot, settling) exist per output
  /// only, so summed has no segments, no rated segments and empty means.
  TrajectoryMetrics summed;
};

/// Every figure of a run with several outputs: bounds has one entry per
/// input, options one per output (e.g. min_step from each output's range).
/// Throws std::invalid_argument as trajectory_metrics does, and when the
/// sizes of bounds or options do not match the run's.
MultiTrajectoryMetrics multi_trajectory_metrics(const MultiTrajectory &t,
                                                const std::vector<InputBounds> &bounds,
                                                const std::vector<MetricOptions> &options);

/// The figures of an evaluation set with several outputs.
struct MultiEpisodeSetMetrics {
  std::vector<EpisodeSetMetrics> outputs;  ///< [output]: average_over_episodes of each output's figures
  EpisodeSetMetrics summed;                ///< average_over_episodes of the summed figures
};

/// Averages per-episode figures output by output and summed. Throws
/// std::invalid_argument when the episodes differ in their number of outputs.
MultiEpisodeSetMetrics average_over_episodes_by_output(const std::vector<MultiTrajectoryMetrics> &episodes);

}  // namespace aidrl
