// Readers for the reference data of docs/canonical-task.md (examples/data/*.csv).
#ifndef AIDRL_TESTS_REFERENCE_DATA_HPP
#define AIDRL_TESTS_REFERENCE_DATA_HPP

#include <map>
#include <string>
#include <vector>

namespace aidrl_test {

/** A CSV file as rows of cells, header included; empty cells stay "".
 *  Throws std::runtime_error if the file cannot be read. */
std::vector<std::vector<std::string>> read_csv(const std::string &path);

/** One row of double_tank_reference_trajectories.csv. */
struct ReferenceRow {
  /** Sample index, 0 for the initial state. */
  int t = 0;
  /** Set point (cm). */
  double setpoint = 0.0;
  /** Upper tank level after the step (cm). */
  double x1 = 0.0;
  /** Lower tank level = output after the step (cm). */
  double x2 = 0.0;
  /** Input applied during the step (V); NaN at t = 0. */
  double u_applied = 0.0;
  /** -|r - y| after the step (cm); NaN at t = 0. */
  double reward = 0.0;
};

/** The reference trajectories by case name ("p_prior", "constant_5V",
 *  "constant_0V"), rows in time order. Throws std::runtime_error if the
 *  file's header or row order is not the expected one. */
std::map<std::string, std::vector<ReferenceRow>> read_reference_trajectories(const std::string &path);

}  // namespace aidrl_test

#endif  // AIDRL_TESTS_REFERENCE_DATA_HPP
