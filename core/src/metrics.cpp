#include <aidrl/core/metrics.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace aidrl {

namespace {

void check(const Trajectory &t, const InputBounds &b) {
  const std::size_t n = t.output.size();
  if (n == 0) throw std::invalid_argument("trajectory metrics: the trajectory is empty");
  const bool has_input = !t.input.empty();
  if (t.time_s.size() != n || t.setpoint.size() != n || (has_input && t.input.size() != n))
    throw std::invalid_argument("trajectory metrics: time (" + std::to_string(t.time_s.size()) +
                                "), set point (" + std::to_string(t.setpoint.size()) + "), output (" +
                                std::to_string(n) + ") and input (" + std::to_string(t.input.size()) +
                                ") must have one value per period each (the input may be empty)");
  if (!(t.sample_time_s > 0.0))
    throw std::invalid_argument("trajectory metrics: the sample time must be positive");
  if (has_input && !(b.max > b.min))
    throw std::invalid_argument("trajectory metrics: the input bounds must have max > min");
}

// How many of a segment's last periods count as its steady state: the
// fraction rounded to the nearest period, at least one.
std::size_t tail_periods(std::size_t periods, double fraction) {
  const auto n = static_cast<std::size_t>(std::llround(fraction * static_cast<double>(periods)));
  return std::clamp<std::size_t>(n, 1, periods);
}

void fill_segment(const Trajectory &t, const InputBounds &b, const MetricOptions &o, SegmentMetrics &s) {
  const std::size_t end = s.first + s.periods;
  const double ts = t.sample_time_s;
  const double direction = s.step_size > 0 ? 1.0 : (s.step_size < 0 ? -1.0 : 0.0);
  const double tolerance = o.saturation_tolerance * (b.max - b.min);
  const bool has_input = !t.input.empty();
  double sum_abs = 0.0;
  std::size_t saturated = 0;
  for (std::size_t k = s.first; k < end; ++k) {
    const double e = t.setpoint[k] - t.output[k];
    sum_abs += std::fabs(e);
    s.overshoot = std::max(s.overshoot, direction * (t.output[k] - s.setpoint));
    if (!has_input) continue;
    if (k > 0) s.input_total_variation += std::fabs(t.input[k] - t.input[k - 1]);
    if (t.input[k] <= b.min + tolerance || t.input[k] >= b.max - tolerance) ++saturated;
  }
  s.iae = ts * sum_abs;
  s.mean_abs_error = sum_abs / static_cast<double>(s.periods);
  s.saturation_time_s = ts * static_cast<double>(saturated);

  const std::size_t tail = tail_periods(s.periods, o.steady_state_fraction);
  double tail_abs = 0.0;
  for (std::size_t k = end - tail; k < end; ++k) tail_abs += std::fabs(t.setpoint[k] - t.output[k]);
  s.steady_state_error = tail_abs / static_cast<double>(tail);

  const double size = std::fabs(s.step_size);
  s.rated = size > 0.0 && size >= o.min_step;
  if (!s.rated) return;
  s.overshoot_pct = 100.0 * s.overshoot / size;
  // Settled from the first sample after the last one outside the band; a
  // segment that ends outside the band never settled.
  const double band = o.settling_band * size;
  std::size_t settled_from = s.first;
  for (std::size_t k = end; k-- > s.first;) {
    if (std::fabs(t.setpoint[k] - t.output[k]) > band) {
      settled_from = k + 1;
      break;
    }
  }
  if (settled_from < end) s.settling_time_s = t.time_s[settled_from] - s.start_time_s;
}

std::optional<double> mean_of(const std::vector<double> &v) {
  if (v.empty()) return std::nullopt;
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

}  // namespace

std::vector<SegmentMetrics> split_segments(const Trajectory &t) {
  std::vector<SegmentMetrics> out;
  const std::size_t n = t.setpoint.size();
  double previous = t.initial_output;
  for (std::size_t k = 0; k < n;) {
    SegmentMetrics s;
    s.first = k;
    s.setpoint = t.setpoint[k];
    s.step_size = s.setpoint - previous;
    s.start_time_s = static_cast<double>(k) * t.sample_time_s;
    if (k < t.time_s.size()) s.start_time_s = t.time_s[k] - t.sample_time_s;
    while (k < n && t.setpoint[k] == s.setpoint) ++k;
    s.periods = k - s.first;
    previous = s.setpoint;
    out.push_back(s);
  }
  return out;
}

TrajectoryMetrics trajectory_metrics(const Trajectory &t, const InputBounds &bounds,
                                     const MetricOptions &options) {
  check(t, bounds);
  TrajectoryMetrics m;
  m.has_input = !t.input.empty();
  m.segments = split_segments(t);
  std::vector<double> overshoots, settling;
  double tail_sum = 0.0;
  std::size_t periods = 0;
  for (SegmentMetrics &s : m.segments) {
    fill_segment(t, bounds, options, s);
    m.iae += s.iae;
    m.input_total_variation += s.input_total_variation;
    m.saturation_time_s += s.saturation_time_s;
    tail_sum += s.steady_state_error;
    periods += s.periods;
    if (s.rated) {
      ++m.segments_rated;
      overshoots.push_back(*s.overshoot_pct);
      if (s.settling_time_s) {
        ++m.segments_settled;
        settling.push_back(*s.settling_time_s);
      }
    }
  }
  m.duration_s = static_cast<double>(periods) * t.sample_time_s;
  m.mean_abs_error = m.iae / m.duration_s;
  m.saturation_fraction = m.saturation_time_s / m.duration_s;
  m.steady_state_error_mean = tail_sum / static_cast<double>(m.segments.size());
  m.overshoot_pct_mean = mean_of(overshoots);
  m.settling_time_s_mean = mean_of(settling);
  if (!overshoots.empty()) m.overshoot_pct_max = *std::max_element(overshoots.begin(), overshoots.end());
  if (!settling.empty()) m.settling_time_s_max = *std::max_element(settling.begin(), settling.end());
  return m;
}

EpisodeSetMetrics average_over_episodes(const std::vector<TrajectoryMetrics> &episodes) {
  EpisodeSetMetrics a;
  a.episodes = episodes.size();
  if (episodes.empty()) return a;
  std::vector<double> overshoots, settling;
  for (const TrajectoryMetrics &m : episodes) {
    a.has_input = a.has_input && m.has_input;
    a.iae += m.iae;
    a.mean_abs_error += m.mean_abs_error;
    a.steady_state_error += m.steady_state_error_mean;
    a.input_total_variation += m.input_total_variation;
    a.saturation_time_s += m.saturation_time_s;
    a.saturation_fraction += m.saturation_fraction;
    a.segments += m.segments.size();
    for (const SegmentMetrics &s : m.segments) {
      if (!s.rated) continue;
      ++a.segments_rated;
      overshoots.push_back(*s.overshoot_pct);
      if (s.settling_time_s) settling.push_back(*s.settling_time_s);
    }
  }
  const auto n = static_cast<double>(episodes.size());
  a.iae /= n;
  a.mean_abs_error /= n;
  a.steady_state_error /= n;
  a.input_total_variation /= n;
  a.saturation_time_s /= n;
  a.saturation_fraction /= n;
  a.segments_settled = settling.size();
  a.overshoot_pct_mean = mean_of(overshoots);
  a.settling_time_s_mean = mean_of(settling);
  a.settled_fraction = a.segments_rated
                           ? static_cast<double>(a.segments_settled) / static_cast<double>(a.segments_rated)
                           : 0.0;
  return a;
}

Trajectory MultiTrajectory::loop(std::size_t i) const {
  if (i >= output.size())
    throw std::out_of_range("trajectory metrics: output " + std::to_string(i) + " of a run with " +
                            std::to_string(output.size()) + " outputs");
  Trajectory t;
  t.sample_time_s = sample_time_s;
  t.initial_output = i < initial_output.size() ? initial_output[i] : 0.0;
  t.time_s = time_s;
  t.setpoint = setpoint[i];
  t.output = output[i];
  if (i < input.size()) t.input = input[i];
  return t;
}

namespace {

void check_sizes(const MultiTrajectory &t, const std::vector<InputBounds> &bounds,
                 const std::vector<MetricOptions> &options) {
  if (t.n_output() == 0) throw std::invalid_argument("trajectory metrics: the run has no output");
  if (t.setpoint.size() != t.n_output() || t.initial_output.size() != t.n_output())
    throw std::invalid_argument("trajectory metrics: " + std::to_string(t.setpoint.size()) +
                                " set points and " + std::to_string(t.initial_output.size()) +
                                " initial outputs for " + std::to_string(t.n_output()) + " outputs");
  if (bounds.size() != t.n_input())
    throw std::invalid_argument("trajectory metrics: " + std::to_string(bounds.size()) +
                                " input bounds for " + std::to_string(t.n_input()) + " inputs");
  if (options.size() != t.n_output())
    throw std::invalid_argument("trajectory metrics: " + std::to_string(options.size()) +
                                " metric options for " + std::to_string(t.n_output()) + " outputs");
  for (std::size_t j = 0; j < t.n_input(); ++j)
    if (t.input[j].size() != t.size())
      throw std::invalid_argument("trajectory metrics: input " + std::to_string(j) + " has " +
                                  std::to_string(t.input[j].size()) + " values for " +
                                  std::to_string(t.size()) + " periods");
}

// Total variation of every input, and the periods with any input at a
// bound: the plant's input figures, beyond the loops' pairing.
void add_plant_input_figures(const MultiTrajectory &t, const std::vector<InputBounds> &bounds,
                             double tolerance_fraction, TrajectoryMetrics &m) {
  std::size_t saturated = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    bool any = false;
    for (std::size_t j = 0; j < t.n_input(); ++j) {
      const double u = t.input[j][k], tolerance = tolerance_fraction * (bounds[j].max - bounds[j].min);
      if (k > 0) m.input_total_variation += std::fabs(u - t.input[j][k - 1]);
      any = any || u <= bounds[j].min + tolerance || u >= bounds[j].max - tolerance;
    }
    saturated += any ? 1 : 0;
  }
  m.has_input = t.n_input() > 0;
  m.saturation_time_s = t.sample_time_s * static_cast<double>(saturated);
  m.saturation_fraction = m.saturation_time_s / m.duration_s;
}

// The summed figures of several loops (see MultiTrajectoryMetrics).
TrajectoryMetrics summed_over_outputs(const MultiTrajectory &t, const std::vector<TrajectoryMetrics> &loops,
                                      const std::vector<InputBounds> &bounds, double tolerance_fraction) {
  TrajectoryMetrics m;
  m.duration_s = loops.front().duration_s;
  for (const TrajectoryMetrics &l : loops) {
    m.iae += l.iae;
    m.mean_abs_error += l.mean_abs_error;
    m.steady_state_error_mean += l.steady_state_error_mean;
  }
  add_plant_input_figures(t, bounds, tolerance_fraction, m);
  return m;
}

}  // namespace

MultiTrajectoryMetrics multi_trajectory_metrics(const MultiTrajectory &t,
                                                const std::vector<InputBounds> &bounds,
                                                const std::vector<MetricOptions> &options) {
  check_sizes(t, bounds, options);
  MultiTrajectoryMetrics m;
  for (std::size_t i = 0; i < t.n_output(); ++i)
    m.outputs.push_back(
        trajectory_metrics(t.loop(i), i < bounds.size() ? bounds[i] : InputBounds{}, options[i]));
  // One loop: the plant's figures are the loop's, bit for bit.
  if (t.n_output() == 1 && t.n_input() == 1)
    m.summed = m.outputs.front();
  else
    m.summed = summed_over_outputs(t, m.outputs, bounds, options.front().saturation_tolerance);
  return m;
}

MultiEpisodeSetMetrics average_over_episodes_by_output(const std::vector<MultiTrajectoryMetrics> &episodes) {
  MultiEpisodeSetMetrics a;
  if (episodes.empty()) return a;
  const std::size_t n_output = episodes.front().outputs.size();
  std::vector<std::vector<TrajectoryMetrics>> per_output(n_output);
  std::vector<TrajectoryMetrics> summed;
  for (const MultiTrajectoryMetrics &e : episodes) {
    if (e.outputs.size() != n_output)
      throw std::invalid_argument("trajectory metrics: episodes with " + std::to_string(n_output) + " and " +
                                  std::to_string(e.outputs.size()) + " outputs");
    for (std::size_t i = 0; i < n_output; ++i) per_output[i].push_back(e.outputs[i]);
    summed.push_back(e.summed);
  }
  for (const std::vector<TrajectoryMetrics> &o : per_output) a.outputs.push_back(average_over_episodes(o));
  a.summed = average_over_episodes(summed);
  return a;
}

}  // namespace aidrl
