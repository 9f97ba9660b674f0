#include "episodes.hpp"

#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace pi_test {

std::vector<Episode> read_eval_episodes(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  std::getline(in, line);
  // The header names the double tank's signals (setpoint_x2,x1_0,x2_0; the
  // unit-suffixed names of older files are accepted too).
  if (line.rfind("episode,setpoint_x2,x1_0,x2_0", 0) != 0 &&
      line.rfind("episode,setpoint_cm,x1_0_cm,x2_0_cm", 0) != 0)
    throw std::runtime_error(path + ": unexpected header '" + line + "'");
  std::vector<Episode> episodes;
  while (std::getline(in, line)) {
    if (line.empty() || line == "\r") continue;
    std::istringstream row(line);
    long index = -1;
    char c1 = 0, c2 = 0, c3 = 0;
    Episode e;
    if (!(row >> index >> c1 >> e.setpoint >> c2 >> e.x1 >> c3 >> e.x2) || c1 != ',' || c2 != ',' ||
        c3 != ',')
      throw std::runtime_error(path + ": malformed row '" + line + "'");
    if (index != static_cast<long>(episodes.size()))
      throw std::runtime_error(path + ": episode " + std::to_string(index) + " out of order");
    episodes.push_back(e);
  }
  return episodes;
}

std::vector<Episode> draw_episodes(uint32_t n, uint64_t seed) {
  std::mt19937_64 engine(seed);
  const auto uniform10 = [&engine] { return 10.0 * static_cast<double>(engine() >> 11) * 0x1.0p-53; };
  std::vector<Episode> episodes(n);
  for (Episode &e : episodes) {
    e.setpoint = uniform10();
    e.x1 = uniform10();
    e.x2 = uniform10();
  }
  return episodes;
}

}  // namespace pi_test
