// Merging runs into methods: the across-seed learning curve and the samples
// each method needs to reach a level (the prior's mean |e| per step).
#include <aidrl/core/report.hpp>
#include <aidrl/core/units.hpp>

#include <algorithm>
#include <cmath>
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

std::string common_unit(const std::vector<SignalLabel> &signals) {
  std::vector<std::string> units;
  for (const SignalLabel &s : signals) units.push_back(s.unit);
  return common_unit(units);
}

namespace {

// Each seed's figures at one evaluation step.
struct AtStep {
  std::vector<double> returns, abs_errors;
  std::vector<std::vector<double>> output_abs_errors;  ///< [seed][output]
};

// Across seeds of each output's figure, when every seed has the same outputs.
std::vector<Spread> per_output_spreads(const std::vector<std::vector<double>> &per_seed, std::size_t seeds) {
  if (per_seed.size() != seeds || per_seed.empty() || per_seed.front().empty()) return {};
  std::vector<Spread> out;
  for (std::size_t i = 0; i < per_seed.front().size(); ++i) {
    std::vector<double> values;
    for (const std::vector<double> &seed : per_seed) {
      if (seed.size() != per_seed.front().size()) return {};
      values.push_back(seed[i]);
    }
    out.push_back(spread_of(values));
  }
  return out;
}

}  // namespace

std::vector<CurvePoint> across_seed_curve(const std::vector<RunFolder> &runs) {
  std::map<uint64_t, AtStep> at;
  for (const RunFolder &r : runs)
    for (const EvaluationRow &e : r.evaluations) {
      AtStep &a = at[e.steps];
      a.returns.push_back(e.mean_return);
      a.abs_errors.push_back(e.mean_abs_error);
      if (!e.output_mean_abs_errors.empty()) a.output_abs_errors.push_back(e.output_mean_abs_errors);
    }
  std::vector<CurvePoint> curve;
  for (const auto &[steps, values] : at) {
    CurvePoint p;
    p.steps = steps;
    p.seeds = values.returns.size();
    p.mean_return = spread_of(values.returns);
    p.mean_abs_error = spread_of(values.abs_errors);
    p.output_mean_abs_errors = per_output_spreads(values.output_abs_errors, p.seeds);
    curve.push_back(p);
  }
  return curve;
}

SamplesToLevel samples_to_level(const MethodRuns &method, double level, bool strict) {
  SamplesToLevel s;
  s.level = level;
  s.strict = strict;
  // "At the level" allows the rounding of an average over seeds: the mean of
  // n copies of the prior's figure may differ from it in the last bit, and a
  // learner that starts as the prior must count as at its level.
  const double tie = 1e-12 * std::fabs(level);
  auto reaches = [&](double abs_error) {
    return strict ? abs_error < level - tie : abs_error <= level + tie;
  };
  for (const CurvePoint &p : method.curve)
    if (reaches(p.mean_abs_error.mean)) {
      s.of_mean = p.steps;
      break;
    }
  double sum = 0.0;
  for (const RunFolder &r : method.runs) {
    std::optional<uint64_t> first;
    for (const EvaluationRow &e : r.evaluations)
      if (reaches(e.mean_abs_error)) {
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
