#include <aidrl/core/errors.hpp>
#include <aidrl/core/evaluation.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/quote.hpp>
#include <aidrl/core/stop_request.hpp>
#include <aidrl/core/task.hpp>

#include "schema_builder.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace aidrl {

const Schema &evaluation_schema() {
  static const Schema schema =
      detail::SchemaBuilder("[evaluation]")
          .text(
              "episodes", "data/double_tank_eval_episodes.csv", nullptr,
              "CSV of the fixed evaluation episodes (set point and initial state), relative to the manifest.")
          .integer("seed", 0, 0, 9.2e18, "",
                   "Base seed of plant noise during evaluation (episode i uses seed + i).")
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

namespace {

/// Reads and checks an evaluation CSV; with a plant, also that every set
/// point and initial state is one the plant admits (task.hpp).
class EvalSetReader {
 public:
  EvalSetReader(const std::string &path, uint32_t n_output, uint32_t n_state, const PlantInfo *plant)
      : path_(path),
        file_(printable(path, kQuotePathMaxBytes)),
        n_output_(n_output),
        n_state_(n_state),
        plant_(plant) {}

  std::vector<EvalEpisode> read() const {
    const FileContents file = read_regular_file(path_, kMaxTextFileBytes);
    if (!file.ok)
      throw DataError(
          "evaluation set " + quoted(path_, kQuotePathMaxBytes) + " cannot be read: " + file.problem +
          "; set [evaluation] episodes to a CSV with columns episode, set point(s), initial state(s)");
    reject_nul(file.data);
    std::istringstream in(file.data);
    std::string line;
    int line_no = 0;
    std::vector<EvalEpisode> out;
    std::vector<std::string> header;
    while (std::getline(in, line)) {
      ++line_no;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty()) continue;
      std::vector<std::string> cells = split_csv(line);
      if (line_no == 1) {
        check_header(line, cells);
        header = std::move(cells);
        continue;
      }
      out.push_back(episode(line_no, cells, header));
    }
    const std::string set = "evaluation set " + quoted(path_, kQuotePathMaxBytes);
    if (line_no == 0) throw DataError(set + " is empty");
    if (out.empty()) throw DataError(set + " has a header but no episodes");
    return out;
  }

 private:
  std::size_t columns() const { return 1 + n_output_ + n_state_; }

  std::string at_line(int line_no) const { return file_ + ":" + std::to_string(line_no); }

  // strtod() would stop at a NUL and read "1\0" + "9" as 1, silently.
  void reject_nul(const std::string &data) const {
    const std::size_t nul = data.find('\0');
    if (nul == std::string::npos) return;
    const std::size_t line_start = data.rfind('\n', nul);
    const std::size_t column = nul - (line_start == std::string::npos ? 0 : line_start + 1) + 1;
    const auto line_no = 1 + std::count(data.begin(), data.begin() + static_cast<std::ptrdiff_t>(nul), '\n');
    throw DataError(at_line(static_cast<int>(line_no)) + ":" + std::to_string(column) +
                    ": NUL byte: an evaluation set is CSV text, and this file holds binary data");
  }

  void check_header(const std::string &line, const std::vector<std::string> &cells) const {
    if (cells.empty() || cells[0] != "episode")
      throw DataError(at_line(1) + ": the header must start with 'episode' (got " + quoted(line) + ")");
    if (cells.size() != columns())
      throw DataError(at_line(1) + ": the header has " + std::to_string(cells.size()) +
                      " columns, the plant needs " + std::to_string(columns()) + " (episode, " +
                      std::to_string(n_output_) + " set point(s), " + std::to_string(n_state_) +
                      " initial state(s))");
  }

  EvalEpisode episode(int line_no, const std::vector<std::string> &cells,
                      const std::vector<std::string> &header) const {
    const std::size_t want = columns();
    if (cells.size() != want)
      throw DataError(at_line(line_no) + ": " + std::to_string(cells.size()) + " columns, expected " +
                      std::to_string(want));
    std::vector<double> v(want);
    for (std::size_t c = 0; c < want; ++c) {
      char *end = nullptr;
      v[c] = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || end == nullptr || *end != '\0' || !std::isfinite(v[c]))
        throw DataError(at_line(line_no) + ": column " + std::to_string(c + 1) + ": " + quoted(cells[c]) +
                        " is not a finite number");
    }
    if (!(v[0] >= 0.0 && v[0] <= 2147483647.0) || v[0] != std::floor(v[0]))
      throw DataError(at_line(line_no) + ": episode number " + quoted(cells[0]) +
                      " must be a non-negative integer");
    if (plant_ != nullptr) check_ranges(line_no, v, header);
    EvalEpisode e;
    e.index = static_cast<int>(v[0]);
    e.setpoint.assign(v.begin() + 1, v.begin() + 1 + n_output_);
    e.initial.assign(v.begin() + 1 + n_output_, v.end());
    return e;
  }

  void check_ranges(int line_no, const std::vector<double> &v, const std::vector<std::string> &header) const {
    for (std::size_t c = 1; c < v.size(); ++c) {
      const bool is_setpoint = c <= n_output_;
      const auto index = static_cast<uint32_t>(is_setpoint ? c - 1 : c - 1 - n_output_);
      const std::string problem =
          is_setpoint ? setpoint_problem(*plant_, index, v[c]) : initial_state_problem(*plant_, index, v[c]);
      if (!problem.empty())
        throw DataError(at_line(line_no) + ": column " + std::to_string(c + 1) +
                        (c < header.size() ? " (" + printable(header[c]) + ")" : std::string()) + ": " +
                        problem);
    }
  }

  const std::string &path_;
  const std::string file_;
  const uint32_t n_output_, n_state_;
  const PlantInfo *plant_;
};

}  // namespace

std::vector<EvalEpisode> load_eval_episodes(const std::string &path, uint32_t n_output, uint32_t n_state) {
  return EvalSetReader(path, n_output, n_state, nullptr).read();
}

std::vector<EvalEpisode> load_eval_episodes(const std::string &path, const PlantInfo &plant) {
  return EvalSetReader(path, plant.n_output, plant.n_state, &plant).read();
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

EvalResult evaluate(ClosedLoop &loop, const std::vector<EvalEpisode> &episodes, int steps, uint64_t seed,
                    const StopFlag *stop) {
  EvalResult result;
  result.steps_per_episode = steps;
  const uint32_t ny = static_cast<uint32_t>(loop.r().size());
  for (const EvalEpisode &e : episodes) {
    // A real-time device starts from whatever state it is in; only the set
    // points of the evaluation set apply to it.
    const bool given_state = loop.plant().info().simulator;
    loop.start(seed + static_cast<uint64_t>(e.index), given_state ? e.initial.data() : nullptr,
               e.setpoint.data());
    double ret = 0.0, abs_err = 0.0;
    for (int t = 0; t < steps; ++t) {
      if (stop_requested(stop))
        throw StopRequested("stopped on request during evaluation episode " + std::to_string(e.index) +
                            " at sample " + std::to_string(t) + " of " + std::to_string(steps));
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
