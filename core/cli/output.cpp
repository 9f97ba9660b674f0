#include "output.hpp"

#include <cstdio>

namespace aidrl::cli {

nlohmann::json eval_json(const EvalResult &e) {
  return {{"episodes", e.returns.size()},
          {"steps_per_episode", e.steps_per_episode},
          {"mean_return", e.return_spread.mean},
          {"std_return", e.return_spread.std},
          {"mean_abs_error_cm", e.abs_error_spread.mean},
          {"std_abs_error_cm", e.abs_error_spread.std}};
}

std::string eval_text(const EvalResult &e) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "mean return %.4f (std %.4f), mean |e| %.6f cm per step (std %.6f) over %zu episodes",
                e.return_spread.mean, e.return_spread.std, e.abs_error_spread.mean, e.abs_error_spread.std,
                e.returns.size());
  return buf;
}

void print_json(const nlohmann::json &j) { std::printf("%s\n", j.dump(2).c_str()); }

}  // namespace aidrl::cli
