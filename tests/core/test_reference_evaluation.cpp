// The figure every other result is compared with: the P prior alone on the
// fixed evaluation set (docs/canonical-task.md: mean return -371.6515, mean |e| 1.858258 cm
// per step), through a Session over the shipped example manifest, and the
// core's closed loop against the step-by-step reference trajectory.
#include "test_support.hpp"

#include <aidrl/core/session.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

using namespace aidrl;
using namespace aidrl_test;

TEST_CASE("P prior on examples/p_prior.toml gives the docs/canonical-task.md reference figure",
          "[reference]") {
  CapturingLogger log;
  SessionOptions options;
  options.logger = &log;
  Session s(Manifest::load(source_dir() + "/examples/p_prior.toml"), options);
  REQUIRE(s.learner() == nullptr);
  REQUIRE(s.prior() != nullptr);
  const EvalResult r = s.evaluate();
  REQUIRE(r.returns.size() == 100);
  CHECK(r.steps_per_episode == 200);
  CHECK(r.return_spread.mean == Approx(-371.6515).margin(0.01));
  CHECK(r.abs_error_spread.mean == Approx(1.858258).margin(1e-5));
  // One output and the abs_error reward: mean |e| per step is -return / T.
  for (std::size_t i = 0; i < r.returns.size(); ++i)
    CHECK(r.mean_abs_errors[i] == Approx(-r.returns[i] / 200.0).epsilon(1e-12));
  // One output: its own figures are the summed ones, exactly.
  REQUIRE(r.output_abs_errors.size() == 1);
  CHECK(r.output_abs_errors[0] == r.mean_abs_errors);
  REQUIRE(r.output_abs_error_spread.size() == 1);
  CHECK(r.output_abs_error_spread[0].mean == r.abs_error_spread.mean);
  CHECK(r.output_abs_error_spread[0].std == r.abs_error_spread.std);
  CHECK(log.messages(AIDRL_LOG_WARNING).empty());
}

TEST_CASE("examples/p_prior.toml names the shipped evaluation set, whose header has the plant's names",
          "[reference]") {
  // The figure above is the shipped CSV's: [evaluation] episodes must name
  // it, since without it a set is drawn.
  const Manifest m = Manifest::load(source_dir() + "/examples/p_prior.toml");
  const ParamSet evaluation = m.resolve("evaluation", evaluation_schema(), {});
  CHECK(evaluation.text("episodes") == "data/double_tank_eval_episodes.csv");
  CHECK(lines_of(read_text(eval_episodes_csv())).at(0) == "episode,setpoint_x2,x1_0,x2_0");
}

TEST_CASE("the closed loop reproduces the reference trajectory of episode 0 under the P prior",
          "[reference]") {
  CapturingLogger log;
  SessionOptions options;
  options.logger = &log;
  Session s(Manifest::load(source_dir() + "/examples/p_prior.toml"), options);
  const EvalEpisode &e0 = s.eval_episodes().at(0);
  REQUIRE(e0.index == 0);

  // case,t,setpoint_cm,x1_cm,x2_cm,u_applied_V,reward
  std::vector<std::vector<double>> rows;
  for (const std::string &line :
       lines_of(read_text(source_dir() + "/examples/data/double_tank_reference_trajectories.csv"))) {
    if (line.rfind("p_prior,", 0) != 0) continue;
    std::vector<double> v;
    std::istringstream in(line.substr(8));
    for (std::string cell; std::getline(in, cell, ',');) v.push_back(cell.empty() ? NAN : std::stod(cell));
    rows.push_back(v);
  }
  REQUIRE(rows.size() == 201);

  ClosedLoop &loop = s.loop();
  loop.start(0, e0.initial.data(), e0.setpoint.data());
  CHECK(loop.x()[0] == Approx(rows[0][2]).margin(1e-9));
  CHECK(loop.x()[1] == Approx(rows[0][3]).margin(1e-9));
  for (std::size_t t = 1; t < rows.size(); ++t) {
    const double reward = loop.step(false, false, t == rows.size() - 1);
    INFO("step " << t);
    REQUIRE(loop.x()[0] == Approx(rows[t][2]).margin(1e-9));
    REQUIRE(loop.x()[1] == Approx(rows[t][3]).margin(1e-9));
    REQUIRE(loop.u_applied()[0] == Approx(rows[t][4]).margin(1e-9));
    REQUIRE(reward == Approx(rows[t][5]).margin(1e-9));
  }
}
