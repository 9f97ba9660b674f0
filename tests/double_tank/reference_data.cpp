#include "reference_data.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace aidrl_test {

std::vector<std::vector<std::string>> read_csv(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream fields(line);
    std::string cell;
    while (std::getline(fields, cell, ',')) cells.push_back(cell);
    if (line.back() == ',') cells.emplace_back();  // getline drops a trailing empty cell
    rows.push_back(cells);
  }
  return rows;
}

std::map<std::string, std::vector<ReferenceRow>> read_reference_trajectories(const std::string &path) {
  const auto rows = read_csv(path);
  const std::vector<std::string> header{"case",  "t",           "setpoint_cm", "x1_cm",
                                        "x2_cm", "u_applied_V", "reward"};
  if (rows.empty() || rows[0] != header) throw std::runtime_error(path + ": unexpected header");
  std::map<std::string, std::vector<ReferenceRow>> cases;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto &c = rows[i];
    if (c.size() != header.size())
      throw std::runtime_error(path + ": row " + std::to_string(i) + " has " + std::to_string(c.size()) +
                               " cells");
    ReferenceRow r;
    r.t = std::stoi(c[1]);
    r.setpoint = std::stod(c[2]);
    r.x1 = std::stod(c[3]);
    r.x2 = std::stod(c[4]);
    r.u_applied = c[5].empty() ? std::nan("") : std::stod(c[5]);
    r.reward = c[6].empty() ? std::nan("") : std::stod(c[6]);
    auto &rows_of_case = cases[c[0]];
    if (r.t != static_cast<int>(rows_of_case.size()))
      throw std::runtime_error(path + ": case " + c[0] + " is not in time order at row " + std::to_string(i));
    rows_of_case.push_back(r);
  }
  return cases;
}

}  // namespace aidrl_test
