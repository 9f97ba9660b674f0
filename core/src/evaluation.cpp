#include <aidrl/core/errors.hpp>
#include <aidrl/core/evaluation.hpp>

#include "schema_builder.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace aidrl {

const Schema &evaluation_schema() {
  static const Schema schema =
      detail::SchemaBuilder("[evaluation]")
          .text("episodes", "data/double_tank_eval_episodes.csv", nullptr,
                "CSV of the fixed evaluation episodes (set point and initial state), relative to the manifest.")
          .integer("seed", 0, 0, 9.2e18, "", "Base seed of plant noise during evaluation (episode i uses seed + i).")
          .build();
  return schema;
}

static std::vector<std::string> split_csv(const std::string &line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::vector<EvalEpisode> load_eval_episodes(const std::string &path, uint32_t n_output, uint32_t n_state) {
  std::ifstream in(path);
  if (!in)
    throw DataError("evaluation set '" + path + "' cannot be read: " +
                    (std::filesystem::exists(path) ? "permission denied or not a file" : "no such file") +
                    "; set [evaluation] episodes to a CSV with columns episode, set point(s), initial state(s)");
  const std::size_t want = 1 + n_output + n_state;
  std::string line;
  int line_no = 0;
  std::vector<EvalEpisode> out;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells = split_csv(line);
    if (line_no == 1) {
      if (cells.empty() || cells[0] != "episode")
        throw DataError(path + ":1: the header must start with 'episode' (got '" + line + "')");
      if (cells.size() != want)
        throw DataError(path + ":1: the header has " + std::to_string(cells.size()) + " columns, the plant needs " +
                        std::to_string(want) + " (episode, " + std::to_string(n_output) + " set point(s), " +
                        std::to_string(n_state) + " initial state(s))");
      continue;
    }
    if (cells.size() != want)
      throw DataError(path + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                      " columns, expected " + std::to_string(want));
    std::vector<double> v(want);
    for (std::size_t c = 0; c < want; ++c) {
      char *end = nullptr;
      v[c] = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || end == nullptr || *end != '\0' || !std::isfinite(v[c]))
        throw DataError(path + ":" + std::to_string(line_no) + ": column " + std::to_string(c + 1) + ": '" + cells[c] +
                        "' is not a finite number");
    }
    if (!(v[0] >= 0.0 && v[0] <= 2147483647.0) || v[0] != std::floor(v[0]))
      throw DataError(path + ":" + std::to_string(line_no) + ": episode number '" + cells[0] +
                      "' must be a non-negative integer");
    EvalEpisode e;
    e.index = static_cast<int>(v[0]);
    e.setpoint.assign(v.begin() + 1, v.begin() + 1 + n_output);
    e.initial.assign(v.begin() + 1 + n_output, v.end());
    out.push_back(std::move(e));
  }
  if (line_no == 0) throw DataError("evaluation set '" + path + "' is empty");
  if (out.empty()) throw DataError("evaluation set '" + path + "' has a header but no episodes");
  return out;
}

Spread spread_of(const std::vector<double> &values) {
  Spread s;
  if (values.empty()) return s;
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  double sq = 0.0;
  for (double v : values) sq += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(sq / static_cast<double>(values.size()));
  return s;
}

EvalResult evaluate(ClosedLoop &loop, const std::vector<EvalEpisode> &episodes, int steps, uint64_t seed) {
  EvalResult result;
  result.steps_per_episode = steps;
  const uint32_t ny = static_cast<uint32_t>(loop.r().size());
  for (const EvalEpisode &e : episodes) {
    // A real-time device starts from whatever state it is in; only the set
    // points of the evaluation set apply to it.
    const bool given_state = loop.plant().info().simulator;
    loop.start(seed + static_cast<uint64_t>(e.index), given_state ? e.initial.data() : nullptr, e.setpoint.data());
    double ret = 0.0, abs_err = 0.0;
    for (int t = 0; t < steps; ++t) {
      ret += loop.step(false, false, t == steps - 1);
      for (uint32_t j = 0; j < ny; ++j) abs_err += std::fabs(loop.r()[j] - loop.y()[j]);
    }
    result.returns.push_back(ret);
    result.mean_abs_errors.push_back(abs_err / steps);
  }
  result.return_spread = spread_of(result.returns);
  result.abs_error_spread = spread_of(result.mean_abs_errors);
  return result;
}

}  // namespace aidrl
