// A tiny experiment (ResidualPPO, 2 seeds x 2000 steps, the P prior as
// baseline) trained with the real plugins, then reported: the files exist,
// summary.json's figures are the evaluations.csv values, and the report's
// own closed-loop evaluation reproduces each run's last evaluation.
#include "report_test_support.hpp"

#include <aidrl/core/experiment.hpp>
#include <aidrl/core/report.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

using namespace report_test;
using nlohmann::json;

namespace {

// Quiet: the experiment's log lines are not the test's business.
class NullLogger : public aidrl::Logger {
 public:
  void log(int, const std::string &, const std::string &) override {}
};

struct Row {
  uint64_t steps;
  double mean_return, mean_abs_error;
};

// evaluations.csv read independently of the report's reader.
std::vector<Row> rows_of(const std::string &path) {
  std::istringstream in(read_text(path));
  std::string line;
  std::getline(in, line);
  REQUIRE(line == "steps,updates,mean_return,std_return,mean_abs_error,std_abs_error");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) c.push_back(cell);
    REQUIRE(c.size() == 6);
    rows.push_back({std::stoull(c[0]), std::stod(c[2]), std::stod(c[4])});
  }
  return rows;
}

}  // namespace

TEST_CASE("a tiny experiment reported end to end", "[end-to-end]") {
  TempDir tmp;
  const std::string examples = source_dir() + "/examples";
  write_text(tmp.at("tiny.toml"),
             "[experiment]\nname = \"tiny\"\nseeds = [1, 2]\ntotal_steps = 5000\neval_every = 2500\n"
             "tracking_setpoints = [3, 7]\ntracking_steps_each = 100\n\n"
             "[[baseline]]\nname = \"P prior\"\nmanifest = \"" +
                 examples +
                 "/p_prior.toml\"\n\n"
                 "[[method]]\nname = \"ResidualPPO\"\nmanifest = \"" +
                 examples + "/residual_ppo.toml\"\n");
  NullLogger quiet;
  aidrl::ExperimentOptions eo;
  eo.out_dir = tmp.at("out");
  eo.jobs = 2;
  eo.logger = &quiet;
  const aidrl::ExperimentOutcome run =
      aidrl::run_experiment(aidrl::ExperimentSpec::load(tmp.at("tiny.toml")), eo);
  REQUIRE(run.failures.empty());

  aidrl::ReportOptions o;
  o.sources = {tmp.at("out")};
  o.out_dir = tmp.at("report");
  o.logger = &quiet;
  o.plots = !aidrl::find_program("gnuplot").empty();  // installed here; skip rendering where it is not
  if (!o.plots) WARN("gnuplot is not installed: plots not rendered");
  const aidrl::ReportResult r = aidrl::make_report(o);
  CHECK(r.data.warnings.empty());  // among them: the re-run evaluation differing from the logs
  for (const std::string &w : r.data.warnings) UNSCOPED_INFO(w);

  std::vector<std::string> files{"summary.csv", "summary_methods.csv", "tracking_segments.csv",
                                 "summary.json", "report.md"};
  if (o.plots)
    for (const char *p :
         {"learning_curve_abs_error", "learning_curve_return", "tracking_output", "tracking_input"})
      for (const char *ext : {".png", ".svg"}) files.push_back(std::string(p) + ext);
  for (const std::string &f : files) {
    INFO(f);
    CHECK(exists(tmp.at("report/" + f)));
  }
  if (o.plots) {
    // Each PNG is a real image of the size the script asks for (IHDR width
    // and height, big-endian, after the 8-byte signature and chunk header),
    // and carries more than a blank canvas would compress to.
    const std::pair<const char *, std::pair<uint32_t, uint32_t>> sizes[] = {
        {"learning_curve_abs_error", {1000, 600}},
        {"learning_curve_return", {1000, 600}},
        {"tracking_output", {1000, 550}},
        {"tracking_input", {1000, 550}}};
    for (const auto &[name, wh] : sizes) {
      INFO(name);
      const std::string png = read_text(tmp.at(std::string("report/") + name + ".png"));
      REQUIRE(png.size() > 24);
      CHECK(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
      CHECK(png.compare(12, 4, "IHDR") == 0);
      auto be32 = [&](std::size_t at) {
        return (uint32_t(uint8_t(png[at])) << 24) | (uint32_t(uint8_t(png[at + 1])) << 16) |
               (uint32_t(uint8_t(png[at + 2])) << 8) | uint32_t(uint8_t(png[at + 3]));
      };
      CHECK(be32(16) == wh.first);
      CHECK(be32(20) == wh.second);
      CHECK(png.size() > 10000);
      const std::string svg = read_text(tmp.at(std::string("report/") + name + ".svg"));
      CHECK(svg.find("<svg") != std::string::npos);
      CHECK(svg.find("width=\"" + std::to_string(wh.first)) != std::string::npos);
    }
  }

  const json j = json::parse(read_text(tmp.at("report/summary.json")));
  CHECK(j["experiment"] == "tiny");
  REQUIRE(j["methods"].size() == 1);
  const json &m = j["methods"][0];
  CHECK(m["method"] == "ResidualPPO");
  CHECK(m["seeds"] == json::array({1, 2}));

  // The curve: at each step, the mean and population std of the two seeds' rows.
  const std::vector<Row> s1 = rows_of(tmp.at("out/ResidualPPO/seed_1/evaluations.csv"));
  const std::vector<Row> s2 = rows_of(tmp.at("out/ResidualPPO/seed_2/evaluations.csv"));
  REQUIRE(s1.size() == 3);
  REQUIRE(s2.size() == 3);
  REQUIRE(m["curve"].size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    const json &p = m["curve"][i];
    CHECK(p["steps"] == s1[i].steps);
    CHECK(p["seeds"] == 2);
    CHECK(p["mean_abs_error"].get<double>() == Approx((s1[i].mean_abs_error + s2[i].mean_abs_error) / 2));
    CHECK(p["std_abs_error"].get<double>() ==
          Approx(std::fabs(s1[i].mean_abs_error - s2[i].mean_abs_error) / 2));
    CHECK(p["mean_return"].get<double>() == Approx((s1[i].mean_return + s2[i].mean_return) / 2));
    CHECK(p["std_return"].get<double>() == Approx(std::fabs(s1[i].mean_return - s2[i].mean_return) / 2));
  }
  CHECK(m["final_steps"] == 5000);
  CHECK(m["mean_abs_error"] == m["curve"][2]["mean_abs_error"]);
  CHECK(m["std_return"] == m["curve"][2]["std_return"]);

  // The prior's level is the baseline's, and ResidualPPO starts exactly on it.
  const json baseline = json::parse(read_text(tmp.at("out/baselines/P_prior/baseline.json")));
  CHECK(j["prior_level"]["mean_abs_error"] == baseline["mean_abs_error"]);
  CHECK(s1[0].mean_abs_error == Approx(baseline["mean_abs_error"].get<double>()).epsilon(1e-12));
  CHECK(m["samples_to_prior_level"]["steps_of_mean_curve"] == 0);
  for (std::size_t seed = 1; seed <= 2; ++seed) {
    const std::vector<Row> &rows = seed == 1 ? s1 : s2;
    json expected = nullptr;  // first step strictly below the baseline
    for (const Row &row : rows)
      if (row.mean_abs_error < baseline["mean_abs_error"].get<double>()) {
        expected = row.steps;
        break;
      }
    CHECK(m["samples_to_beat_prior"]["per_seed"][std::to_string(seed)] == expected);
  }

  // Closed-loop figures: the evaluation set's mean |e| recomputed from the
  // report's own trajectories is the logs' final figure.
  REQUIRE(m["evaluation_set"].is_object());
  CHECK(m["evaluation_set"]["episodes"] == 100);
  CHECK(m["evaluation_set"]["mean_abs_error"].get<double>() ==
        Approx(m["mean_abs_error"].get<double>()).epsilon(1e-12));
  CHECK(m["evaluation_set"]["std_abs_error"].get<double>() ==
        Approx(m["std_abs_error"].get<double>()).epsilon(1e-9).margin(1e-12));
  CHECK(m["evaluation_set"]["seeds"] == json::array({1, 2}));
  // The tracking run: 2 segments of 100 periods of 2 s, from seed 1's policy.
  const json &tracking = m["tracking"];
  CHECK(tracking["seed"] == 1);
  CHECK(tracking["duration_s"] == 400.0);
  REQUIRE(tracking["segments"].size() == 2);
  CHECK(tracking["segments"][0]["step_size"] == 3.0);
  CHECK(tracking["segments"][1]["step_size"] == 4.0);
  CHECK(tracking["segments"][1]["start_time_s"] == 200.0);
  const json &b = j["baselines"][0];
  CHECK(b["evaluation_set"]["mean_abs_error"].get<double>() ==
        Approx(baseline["mean_abs_error"].get<double>()).epsilon(1e-12));

  // The command line prints the same object with --json (from the logs alone, quickly).
  int status = -1;
  const std::string out =
      run_command(cli_path() + " report '" + tmp.at("out") + "' --out '" + tmp.at("report2") +
                      "' --json --no-plots --no-closed-loop 2>/dev/null",
                  status);
  REQUIRE(status == 0);
  const json cli = json::parse(out);
  CHECK(cli["methods"][0]["mean_abs_error"] == m["mean_abs_error"]);
  CHECK(cli["methods"][0]["std_abs_error"] == m["std_abs_error"]);
  CHECK(cli["baselines"][0]["mean_return"] == baseline["mean_return"]);

  // Units from the plant (the double tank: cm and V), beside the figures and
  // in run.json; the tracking run starts from the plant's nominal start state.
  CHECK(j["output_unit"] == "cm");
  CHECK(j["input_unit"] == "V");
  CHECK(m["tracking"]["output_unit"] == "cm");
  CHECK(m["evaluation_set"]["input_unit"] == "V");
  CHECK(j["outputs"] == json::array({{{"name", "x2"}, {"unit", "cm"}}}));
  const json run_info = json::parse(read_text(tmp.at("out/ResidualPPO/seed_1/run.json")));
  CHECK(run_info["status"] == "finished");
  CHECK(run_info["output_unit"] == "cm");
  CHECK(run_info["input_unit"] == "V");
  CHECK(run_info["outputs"] == json::array({{{"name", "x2"}, {"unit", "cm"}}}));
  CHECK(run_info["inputs"][0]["unit"] == "V");
  CHECK(baseline["output_unit"] == "cm");
  const std::string start = j["tracking_run"]["start_description"].get<std::string>();
  CHECK_FALSE(start.empty());
  CHECK(j["tracking_run"]["setpoints"] == json::array({{3.0}, {7.0}}));
  const std::string md = read_text(tmp.at("report/report.md"));
  CHECK(md.find("samples each, from " + start) != std::string::npos);
  CHECK(md.find("empty tanks") == std::string::npos);
  CHECK(md.find("Mean \\|e\\| per step (cm)") != std::string::npos);
  CHECK(read_text(tmp.at("report/tracking_segments.csv"))
            .rfind("controller,label,output,segment,start_time_s,setpoint,step_size,iae,mean_abs_error,",
                   0) == 0);
}
