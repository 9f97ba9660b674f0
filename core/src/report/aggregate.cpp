// Merging runs into methods: the across-seed learning curve and the samples
// each method needs to reach a level (the prior's mean |e| per step).
#include <aidrl/core/report.hpp>
#include <cmath>

#include <algorithm>
#include <map>

namespace aidrl {

std::vector<MethodRuns> group_by_method(const std::vector<RunFolder> &runs,
                                        const std::vector<std::string> &order) {
  std::vector<MethodRuns> methods;
  std::map<std::string, std::size_t> index;
  auto slot = [&](const std::string &id, const std::string &label) -> MethodRuns & {
    const auto it = index.find(id);
    if (it != index.end()) return methods[it->second];
    index[id] = methods.size();
    methods.push_back(MethodRuns{id, label, {}, {}});
    return methods.back();
  };
  // The wanted order first (only the ids that have runs), then the rest.
  for (const std::string &id : order)
    for (const RunFolder &r : runs)
      if (r.method == id) {
        slot(id, r.label);
        break;
      }
  for (const RunFolder &r : runs) slot(r.method, r.label).runs.push_back(r);
  for (MethodRuns &m : methods) {
    std::stable_sort(m.runs.begin(), m.runs.end(),
                     [](const RunFolder &a, const RunFolder &b) { return a.seed < b.seed; });
    m.curve = across_seed_curve(m.runs);
  }
  return methods;
}

std::vector<CurvePoint> across_seed_curve(const std::vector<RunFolder> &runs) {
  // steps -> each seed's figures at that step
  std::map<uint64_t, std::pair<std::vector<double>, std::vector<double>>> at;
  for (const RunFolder &r : runs)
    for (const EvaluationRow &e : r.evaluations) {
      at[e.steps].first.push_back(e.mean_return);
      at[e.steps].second.push_back(e.mean_abs_error_cm);
    }
  std::vector<CurvePoint> curve;
  for (const auto &[steps, values] : at) {
    CurvePoint p;
    p.steps = steps;
    p.seeds = values.first.size();
    p.mean_return = spread_of(values.first);
    p.mean_abs_error_cm = spread_of(values.second);
    curve.push_back(p);
  }
  return curve;
}

SamplesToLevel samples_to_level(const MethodRuns &method, double level_cm, bool strict) {
  SamplesToLevel s;
  s.level_cm = level_cm;
  s.strict = strict;
  // "At the level" allows the rounding of an average over seeds: the mean of
  // n copies of the prior's figure may differ from it in the last bit, and a
  // learner that starts as the prior must count as at its level.
  const double tie = 1e-12 * std::fabs(level_cm);
  auto reaches = [&](double abs_error) {
    return strict ? abs_error < level_cm - tie : abs_error <= level_cm + tie;
  };
  for (const CurvePoint &p : method.curve)
    if (reaches(p.mean_abs_error_cm.mean)) {
      s.of_mean = p.steps;
      break;
    }
  double sum = 0.0;
  for (const RunFolder &r : method.runs) {
    std::optional<uint64_t> first;
    for (const EvaluationRow &e : r.evaluations)
      if (reaches(e.mean_abs_error_cm)) {
        first = e.steps;
        break;
      }
    s.per_seed.emplace_back(r.seed, first);
    if (first) {
      ++s.seeds_reached;
      sum += static_cast<double>(*first);
    }
  }
  if (s.seeds_reached > 0) s.mean_over_seeds = sum / static_cast<double>(s.seeds_reached);
  return s;
}

}  // namespace aidrl
