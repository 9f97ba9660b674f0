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
  if (t.time_s.size() != n || t.setpoint.size() != n || t.input.size() != n)
    throw std::invalid_argument("trajectory metrics: time (" + std::to_string(t.time_s.size()) +
                                "), set point (" + std::to_string(t.setpoint.size()) + "), output (" +
                                std::to_string(n) + ") and input (" + std::to_string(t.input.size()) +
                                ") must have one value per period each");
  if (!(t.sample_time_s > 0.0))
    throw std::invalid_argument("trajectory metrics: the sample time must be positive");
  if (!(b.max > b.min))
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
  double sum_abs = 0.0;
  std::size_t saturated = 0;
  for (std::size_t k = s.first; k < end; ++k) {
    const double e = t.setpoint[k] - t.output[k];
    sum_abs += std::fabs(e);
    s.overshoot = std::max(s.overshoot, direction * (t.output[k] - s.setpoint));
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

}  // namespace aidrl
