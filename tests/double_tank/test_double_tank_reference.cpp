// The model against the reference data of docs/canonical-task.md: episode 0 step by
// step (double_tank_reference_trajectories.csv) and the P prior's mean
// return over the 100 evaluation episodes (double_tank_eval_episodes.csv).
#include "double_tank_model.hpp"
#include "reference_data.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <string>
#include <vector>

using aidrl::double_tank::DoubleTankModel;
using aidrl::double_tank::Levels;
using aidrl::sdk::SeededRandom;
using aidrl_test::read_csv;
using aidrl_test::ReferenceRow;

namespace {

/** Replays one case: u from `law(r, y)`, every row compared to 1e-9. */
template <class Law>
void check_case(const std::vector<ReferenceRow> &rows, Law law) {
  REQUIRE(rows.size() == 201);  // t = 0 .. 200
  const DoubleTankModel model;
  SeededRandom unused(0);
  Levels x{rows[0].x1, rows[0].x2};
  const double r = rows[0].setpoint;
  for (std::size_t t = 1; t < rows.size(); ++t) {
    const auto step = model.step(x, law(r, x.x2), unused);
    x = step.levels;
    INFO("t = " << t);
    REQUIRE(x.x1 == Approx(rows[t].x1).epsilon(0).margin(1e-9));
    REQUIRE(x.x2 == Approx(rows[t].x2).epsilon(0).margin(1e-9));
    REQUIRE(step.u_applied == Approx(rows[t].u_applied).epsilon(0).margin(1e-9));
    REQUIRE(-std::abs(r - x.x2) == Approx(rows[t].reward).epsilon(0).margin(1e-9));
  }
}

}  // namespace

TEST_CASE("the model reproduces the reference trajectories to 1e-9 cm", "[double_tank][reference]") {
  const auto cases = aidrl_test::read_reference_trajectories(AIDRL_REFERENCE_TRAJECTORIES_CSV);
  REQUIRE(cases.size() == 3);
  SECTION("P prior u = 2*(r - y) + 5") {
    REQUIRE(cases.count("p_prior") == 1);
    check_case(cases.at("p_prior"), [](double r, double y) { return 2.0 * (r - y) + 5.0; });
  }
  SECTION("constant 5 V") {
    REQUIRE(cases.count("constant_5V") == 1);
    check_case(cases.at("constant_5V"), [](double, double) { return 5.0; });
  }
  SECTION("constant 0 V") {
    REQUIRE(cases.count("constant_0V") == 1);
    check_case(cases.at("constant_0V"), [](double, double) { return 0.0; });
  }
}

TEST_CASE("the P prior scores the reference figure on the 100 evaluation episodes",
          "[double_tank][reference]") {
  const auto rows = read_csv(AIDRL_EVAL_EPISODES_CSV);
  REQUIRE(rows.size() == 101);
  // The header names the plant's signals (docs/evaluation-set.md).
  REQUIRE(rows[0] == std::vector<std::string>{"episode", "setpoint_x2", "x1_0", "x2_0"});
  const DoubleTankModel model;
  SeededRandom unused(0);
  double total_return = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double r = std::stod(rows[i][1]);
    Levels x{std::stod(rows[i][2]), std::stod(rows[i][3])};
    for (int t = 0; t < 200; ++t) {
      x = model.step(x, 2.0 * (r - x.x2) + 5.0, unused).levels;
      total_return += -std::abs(r - x.x2);
    }
  }
  const double mean_return = total_return / 100.0;
  // docs/canonical-task.md: mean return -371.6515, mean |e| 1.858258 cm per step.
  CHECK(mean_return == Approx(-371.6515).epsilon(0).margin(5e-5));
  CHECK(-mean_return / 200.0 == Approx(1.858258).epsilon(0).margin(5e-7));
}
