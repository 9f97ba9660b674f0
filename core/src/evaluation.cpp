#include <aidrl/core/errors.hpp>
#include <aidrl/core/evaluation.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/quote.hpp>
#include <aidrl/core/random.hpp>
#include <aidrl/core/stop_request.hpp>
#include <aidrl/core/task.hpp>
#include <aidrl/sdk/format.hpp>

#include "schema_builder.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string_view>

namespace aidrl {

const Schema &evaluation_schema() {
  static const Schema schema =
      detail::SchemaBuilder("[evaluation]")
          .text("episodes", "", nullptr,
                "CSV of the fixed evaluation episodes (set points and initial state), relative to the "
                "manifest; the format is in docs/evaluation-set.md. Empty: a set of `count` episodes drawn "
                "with `draw_seed` from the [task] ranges.")
          .integer("count", 100, 1, 1e6, "episodes",
                   "Episodes of the drawn set (when `episodes` is empty; ignored with a CSV).")
          .integer("draw_seed", 0, 0, 9.2e18, "",
                   "Seed of the drawn set's set points and initial states (when `episodes` is empty; "
                   "ignored with a CSV). Not the plant-noise `seed`.")
          .integer("seed", 0, 0, 9.2e18, "",
                   "Base seed of plant noise during evaluation (episode i uses seed + i).")
          .build();
  return schema;
}

std::vector<std::string> eval_set_columns(const PlantInfo &plant) {
  std::vector<std::string> columns{"episode"};
  for (uint32_t j = 0; j < plant.n_output; ++j) columns.push_back("setpoint_" + plant.output_names.at(j));
  for (uint32_t i = 0; i < plant.n_state; ++i) columns.push_back(plant.state_names.at(i) + "_0");
  return columns;
}

namespace {

std::string joined(const std::vector<std::string> &cells) {
  std::string out;
  for (const std::string &c : cells) out += (out.empty() ? "" : ",") + c;
  return out;
}

std::vector<std::string> split_csv(const std::string &line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// The UTF-8 byte order mark some spreadsheets put before the header.
constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

/// What a plant's evaluation CSV must hold, column by column, and the
/// header names accepted for each.
class EvalSetColumns {
 public:
  explicit EvalSetColumns(const PlantInfo &plant) : plant_(plant), names_(eval_set_columns(plant)) {}

  const std::vector<std::string> &names() const { return names_; }

  /// What column c holds, for messages ("the set point of output x2").
  std::string meaning(std::size_t c) const {
    if (c == 0) return "the episode number";
    if (c <= plant_.n_output) return "the set point of output " + plant_.output_names.at(c - 1);
    return "the initial value of state " + plant_.state_names.at(c - 1 - plant_.n_output);
  }

  /// Whether name is accepted for column c: its name, or its name followed
  /// by "_<unit>" of its signal (earlier versions' header, e.g. "x1_0_cm"), and
  /// for the only output's set point also "setpoint" / "setpoint_<unit>".
  bool accepts(std::size_t c, const std::string &name) const {
    if (name == names_[c]) return true;
    if (c == 0) return false;
    const std::string unit = c <= plant_.n_output ? unit_of(plant_.output_units, c - 1)
                                                  : unit_of(plant_.state_units, c - 1 - plant_.n_output);
    const bool only_setpoint = plant_.n_output == 1 && c == 1;
    if (unit.empty()) return only_setpoint && name == "setpoint";
    const std::string suffix = "_" + unit;
    return name == names_[c] + suffix ||
           (only_setpoint && (name == "setpoint" || name == "setpoint" + suffix));
  }

 private:
  static std::string unit_of(const std::vector<std::string> &units, std::size_t i) {
    return i < units.size() ? units[i] : std::string();
  }

  const PlantInfo &plant_;
  const std::vector<std::string> names_;
};

/// Reads and checks an evaluation CSV; with a plant, also the header's
/// names and that every set point and initial state is one the plant
/// admits (task.hpp).
class EvalSetReader {
 public:
  EvalSetReader(const std::string &path, uint32_t n_output, uint32_t n_state, const PlantInfo *plant)
      : path_(path),
        file_(printable(path, kQuotePathMaxBytes)),
        n_output_(n_output),
        n_state_(n_state),
        plant_(plant) {
    if (plant_ != nullptr) columns_.emplace(*plant_);
  }

  std::vector<EvalEpisode> read() const {
    const FileContents file = read_regular_file(path_, kMaxTextFileBytes);
    if (!file.ok)
      throw DataError("evaluation set " + quoted(path_, kQuotePathMaxBytes) +
                      " cannot be read: " + file.problem +
                      "; set [evaluation] episodes to a CSV of set points and initial states "
                      "(docs/evaluation-set.md), or leave it out to draw a set");
    reject_nul(file.data);
    std::string_view text = file.data;
    if (text.substr(0, kUtf8Bom.size()) == kUtf8Bom) text.remove_prefix(kUtf8Bom.size());
    std::istringstream in{std::string(text)};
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

  // " (the header must be: episode,setpoint_x2,x1_0,x2_0)", or the column
  // count without a plant.
  std::string expected_header() const {
    if (columns_) return "; the header must be: " + joined(columns_->names());
    return " (episode, " + std::to_string(n_output_) + " set point(s), " + std::to_string(n_state_) +
           " initial state(s))";
  }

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
      throw DataError(at_line(1) + ": the header must start with 'episode' (got " + quoted(line) + ")" +
                      (columns_ ? expected_header() : std::string()));
    if (columns_) return check_header_names(cells);
    if (cells.size() != columns())
      throw DataError(at_line(1) + ": the header has " + std::to_string(cells.size()) +
                      " columns, the plant needs " + std::to_string(columns()) + expected_header());
  }

  // Every column by name, in order: the first one that differs is named
  // with what was expected there.
  void check_header_names(const std::vector<std::string> &cells) const {
    const std::vector<std::string> &names = columns_->names();
    for (std::size_t c = 1; c < std::max(cells.size(), names.size()); ++c) {
      const std::string column = at_line(1) + ": column " + std::to_string(c + 1);
      if (c >= cells.size())
        throw DataError(column + " is missing: expected '" + names[c] + "' (" + columns_->meaning(c) + ")" +
                        expected_header());
      if (c >= names.size())
        throw DataError(column + " " + quoted(cells[c]) + " is one too many: the plant has " +
                        std::to_string(n_output_) + " output(s) and " + std::to_string(n_state_) +
                        " state(s)" + expected_header());
      if (!columns_->accepts(c, cells[c]))
        throw DataError(column + " is " + quoted(cells[c]) + ", expected '" + names[c] + "' (" +
                        columns_->meaning(c) + ")" + expected_header());
    }
  }

  // "column 3 (x1_0)": the column's number and, when the header has it, name.
  static std::string column_label(std::size_t c, const std::vector<std::string> &header) {
    return "column " + std::to_string(c + 1) + (c < header.size() ? " (" + printable(header[c]) + ")" : "");
  }

  std::vector<double> numbers(int line_no, const std::vector<std::string> &cells,
                              const std::vector<std::string> &header) const {
    if (cells.size() != columns())
      throw DataError(at_line(line_no) + ": " + std::to_string(cells.size()) + " columns, expected " +
                      std::to_string(columns()) + " (" + printable(joined(header)) + ")");
    std::vector<double> v(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      char *end = nullptr;
      v[c] = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || end == nullptr || *end != '\0' || !std::isfinite(v[c]))
        throw DataError(at_line(line_no) + ": " + column_label(c, header) + ": " + quoted(cells[c]) +
                        " is not a finite number");
    }
    return v;
  }

  EvalEpisode episode(int line_no, const std::vector<std::string> &cells,
                      const std::vector<std::string> &header) const {
    const std::vector<double> v = numbers(line_no, cells, header);
    if (!(v[0] >= 0.0 && v[0] <= 2147483647.0) || v[0] != std::floor(v[0]))
      throw DataError(at_line(line_no) + ": " + column_label(0, header) + ": episode number " +
                      quoted(cells[0]) + " must be a non-negative integer");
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
        throw DataError(at_line(line_no) + ": " + column_label(c, header) + ": " + problem);
    }
  }

  const std::string &path_;
  const std::string file_;
  const uint32_t n_output_, n_state_;
  const PlantInfo *plant_;
  std::optional<EvalSetColumns> columns_;  // with a plant
};

// The stream of drawn evaluation sets, apart from the training generator's
// (seeded with the training seed itself): "eval_set" in ASCII.
constexpr uint64_t kDrawStream = 0x6576616C5F736574ull;

// Uniform in [lo, hi] from u in [0, 1): one fused multiply-add, which is
// correctly rounded on every machine, where lo + (hi - lo) * u may or may
// not be contracted into one by the compiler and so differ in the last bit.
double uniform_in(double lo, double hi, double u) {
  return std::clamp(std::fma(hi - lo, u, lo), std::min(lo, hi), std::max(lo, hi));
}

}  // namespace

std::vector<EvalEpisode> load_eval_episodes(const std::string &path, uint32_t n_output, uint32_t n_state) {
  return EvalSetReader(path, n_output, n_state, nullptr).read();
}

std::vector<EvalEpisode> load_eval_episodes(const std::string &path, const PlantInfo &plant) {
  return EvalSetReader(path, plant.n_output, plant.n_state, &plant).read();
}

std::vector<EvalEpisode> draw_eval_episodes(const Task &task, const PlantInfo &plant, int count,
                                            uint64_t draw_seed) {
  Random rng(splitmix64(draw_seed ^ kDrawStream));
  std::vector<EvalEpisode> episodes(static_cast<std::size_t>(std::max(count, 0)));
  for (std::size_t e = 0; e < episodes.size(); ++e) {
    EvalEpisode &episode = episodes[e];
    episode.index = static_cast<int>(e);
    for (uint32_t j = 0; j < plant.n_output; ++j)
      episode.setpoint.push_back(uniform_in(task.setpoint_min.at(j), task.setpoint_max.at(j), rng.uniform()));
    for (uint32_t i = 0; i < plant.n_state; ++i)
      episode.initial.push_back(uniform_in(task.initial_min.at(i), task.initial_max.at(i), rng.uniform()));
  }
  return episodes;
}

std::string eval_set_csv(const std::vector<EvalEpisode> &episodes, const PlantInfo &plant) {
  std::string csv = joined(eval_set_columns(plant)) + "\n";
  for (const EvalEpisode &e : episodes) {
    csv += std::to_string(e.index);
    for (double r : e.setpoint) csv += "," + sdk::format_number(r);
    for (double x : e.initial) csv += "," + sdk::format_number(x);
    csv += "\n";
  }
  return csv;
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

namespace {

// Runs one episode; adds each output's sum of |r_i - y_i| over the steps to
// abs_error_sums (n_output) and returns the episode's return.
double run_episode(ClosedLoop &loop, const EvalEpisode &e, int steps, uint64_t seed, const StopFlag *stop,
                   std::vector<double> &abs_error_sums) {
  // A real-time device starts from whatever state it is in; only the set
  // points of the evaluation set apply to it.
  const bool given_state = loop.plant().info().simulator;
  loop.start(seed + static_cast<uint64_t>(e.index), given_state ? e.initial.data() : nullptr,
             e.setpoint.data());
  double ret = 0.0;
  for (int t = 0; t < steps; ++t) {
    if (stop_requested(stop))
      throw StopRequested("stopped on request during evaluation episode " + std::to_string(e.index) +
                          " at sample " + std::to_string(t) + " of " + std::to_string(steps));
    ret += loop.step(false, false, t == steps - 1);
    for (std::size_t j = 0; j < abs_error_sums.size(); ++j)
      abs_error_sums[j] += std::fabs(loop.r()[j] - loop.y()[j]);
  }
  return ret;
}

}  // namespace

EvalResult evaluate(ClosedLoop &loop, const std::vector<EvalEpisode> &episodes, int steps, uint64_t seed,
                    const StopFlag *stop) {
  EvalResult result;
  result.steps_per_episode = steps;
  const std::size_t ny = loop.r().size();
  result.output_abs_errors.assign(ny, {});
  for (const EvalEpisode &e : episodes) {
    std::vector<double> abs_error_sums(ny, 0.0);
    result.returns.push_back(run_episode(loop, e, steps, seed, stop, abs_error_sums));
    // mean |e| sums over the outputs (one output: exactly the old figure).
    double summed = 0.0;
    for (std::size_t j = 0; j < ny; ++j) {
      summed += abs_error_sums[j];
      result.output_abs_errors[j].push_back(abs_error_sums[j] / steps);
    }
    result.mean_abs_errors.push_back(summed / steps);
  }
  result.return_spread = spread_of(result.returns);
  result.abs_error_spread = spread_of(result.mean_abs_errors);
  for (const std::vector<double> &per_episode : result.output_abs_errors)
    result.output_abs_error_spread.push_back(spread_of(per_episode));
  return result;
}

}  // namespace aidrl
