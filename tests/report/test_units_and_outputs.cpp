// Reports of plants that are not the double tank, trained and reported end
// to end with the real P prior and PPO on the test plant celsius_plant.c:
// one heater in °C and % shows its units in every file and never a double
// tank's (cm, V); two heaters give per-output figures whose sums are the
// summed ones, and per-output figures that a hand computation from the
// tracking data reproduces.
#include "report_test_support.hpp"

#include <aidrl/core/experiment.hpp>
#include <aidrl/core/report.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>

using namespace report_test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

class NullLogger : public aidrl::Logger {
 public:
  void log(int, const std::string &, const std::string &) override {}
};

const std::string kFixtureDir = AIDRL_REPORT_FIXTURE_DIR;

// A P prior (3 %/°C around 50 %) on `outputs` heaters; with learner, ResidualPPO.
std::string manifest(int outputs, bool learner) {
  std::string m = "[plugins]\npath = [\"" + kFixtureDir +
                  "\"]\n\n[plant]\nplugin = \"report_celsius\"\noutputs = " + std::to_string(outputs) +
                  "\n\n[prior]\nplugin = \"p_controller\"\nkp = 3.0\nu0 = 50.0\n\n";
  if (learner) m += "[learner]\nplugin = \"ppo\"\n\n[training]\nepisodes_per_update = 2\n\n";
  return m + "[task]\nepisode_steps = 40\n\n[evaluation]\ncount = 4\n";
}

// Trains ResidualPPO (1 seed, 160 samples) beside the P prior baseline and
// reports it; returns the report.
aidrl::ReportResult train_and_report(const TempDir &tmp, int outputs) {
  write_text(tmp.at("p.toml"), manifest(outputs, false));
  write_text(tmp.at("rp.toml"), manifest(outputs, true));
  write_text(tmp.at("exp.toml"),
             "[experiment]\nname = \"heaters\"\nseeds = [1]\ntotal_steps = 160\neval_every = 80\n\n"
             "[[baseline]]\nname = \"P\"\nmanifest = \"" +
                 tmp.at("p.toml") + "\"\n\n[[method]]\nname = \"RP\"\nmanifest = \"" + tmp.at("rp.toml") +
                 "\"\n");
  NullLogger quiet;
  aidrl::ExperimentOptions eo;
  eo.out_dir = tmp.at("out");
  eo.jobs = 1;
  eo.logger = &quiet;
  const aidrl::ExperimentOutcome run =
      aidrl::run_experiment(aidrl::ExperimentSpec::load(tmp.at("exp.toml")), eo);
  for (const std::string &f : run.failures) UNSCOPED_INFO(f);
  REQUIRE(run.failures.empty());
  aidrl::ReportOptions o;
  o.sources = {tmp.at("out")};
  o.out_dir = tmp.at("report");
  o.logger = &quiet;
  o.plugin_dirs = {kFixtureDir};
  o.plots = !aidrl::find_program("gnuplot").empty();
  aidrl::ReportResult r = aidrl::make_report(o);
  for (const std::string &w : r.data.warnings) UNSCOPED_INFO(w);
  CHECK(r.data.warnings.empty());
  return r;
}

// Every text file under dir, by path relative to it.
std::vector<std::pair<std::string, std::string>> text_files(const std::string &dir) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto &e : fs::recursive_directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() &&
        (ext == ".json" || ext == ".csv" || ext == ".md" || ext == ".gp" || ext == ".svg"))
      out.emplace_back(fs::relative(e.path(), dir).string(), read_text(e.path().string()));
  }
  return out;
}

std::vector<std::vector<double>> numbers_of(const std::string &csv) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) row.push_back(std::stod(c));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST_CASE("a plant in °C: its report shows °C and %, and no cm or V anywhere", "[end-to-end][units]") {
  TempDir tmp;
  const aidrl::ReportResult r = train_and_report(tmp, 1);
  const json j = json::parse(r.summary_json);
  CHECK(j["output_unit"] == "°C");
  CHECK(j["input_unit"] == "%");
  CHECK(j["outputs"] == json::array({{{"name", "T1"}, {"unit", "°C"}}}));
  CHECK(j["methods"][0]["tracking"]["output_unit"] == "°C");
  CHECK(j["baselines"][0]["evaluation_set"]["input_unit"] == "%");
  CHECK(j["metric_conventions"]["inputs"][0] ==
        json({{"name", "P1"}, {"unit", "%"}, {"min", 0.0}, {"max", 100.0}}));
  // 10 % of the set-point range, the plant's [20, 80] °C.
  CHECK(j["metric_conventions"]["min_step_for_relative_figures"].get<double>() == Approx(6.0));

  // The tracking run: the default set points at fractions of [20, 80] °C,
  // from the plant's start state (ambient), not from zero.
  const json &plan = j["tracking_run"];
  REQUIRE(plan["setpoints"].size() == 5);
  CHECK(plan["setpoints"][0][0].get<double>() == Approx(32.0));
  CHECK(plan["setpoints"][2][0].get<double>() == Approx(74.0));
  CHECK(plan["steps_each"] == 40);
  CHECK(plan["start_state"] == json::array({20.0}));
  const std::string start = plan["start_description"].get<std::string>();
  CHECK(start == "the plant's nominal start state (T1 = 20 °C)");
  REQUIRE(r.data.baselines[0].closed_loop);
  CHECK(r.data.baselines[0].closed_loop->tracking.initial_output == std::vector<double>{20.0});

  const std::string md = read_text(tmp.at("report/report.md"));
  CHECK(md.find("Mean \\|e\\| per step (°C)") != std::string::npos);
  CHECK(md.find("Input TV (%)") != std::string::npos);
  CHECK(md.find("IAE (°C·s)") != std::string::npos);
  CHECK(md.find("samples each, from " + start) != std::string::npos);
  CHECK(md.find("0 and 100 %") != std::string::npos);
  const std::string segments = read_text(tmp.at("report/tracking_segments.csv"));
  CHECK(segments.find("\nP,P,T1,1,0,32,") != std::string::npos);
  const std::string script = read_text(tmp.at("report/plots.gp"));
  CHECK(script.find("'output T1 (°C)'") != std::string::npos);
  CHECK(script.find("'input P1 (%)'") != std::string::npos);
  CHECK(script.find("mean |e| per step (°C, log scale)") != std::string::npos);
  // In a gnuplot single-quoted title an apostrophe is doubled.
  std::string quoted_start;
  for (char c : start) quoted_start += c == '\'' ? std::string("''") : std::string(1, c);
  CHECK(script.find("from " + quoted_start) != std::string::npos);
  CHECK(read_text(tmp.at("report/plot_data/tracking_baseline_P.csv"))
            .rfind("# time_s,setpoint_T1,T1,P1_applied:", 0) == 0);

  // No double-tank unit in any text the host wrote: the report's files and the
  // run folders' logs (run.json, baseline.json, evaluations.csv).
  std::size_t checked = 0;
  for (const std::string &dir : {tmp.at("report"), tmp.at("out")})
    for (const auto &[name, text] : text_files(dir)) {
      if (name.find("manifest") != std::string::npos) continue;  // the test's own text
      INFO(name);
      CHECK(text.find("cm") == std::string::npos);
      CHECK(text.find(" V") == std::string::npos);
      ++checked;
    }
  CHECK(checked >= 10);
  const json run_info = json::parse(read_text(tmp.at("out/RP/seed_1/run.json")));
  CHECK(run_info["output_unit"] == "°C");
  CHECK(run_info["input_unit"] == "%");
  CHECK(run_info["inputs"] == json::array({{{"name", "P1"}, {"unit", "%"}}}));
}

TEST_CASE("a plant with two outputs: per-output figures, and summed ones equal to their sums",
          "[end-to-end][outputs]") {
  TempDir tmp;
  const aidrl::ReportResult r = train_and_report(tmp, 2);
  const json j = json::parse(r.summary_json);
  CHECK(j["outputs"].size() == 2);
  const json &b = j["baselines"][0];

  // The tracking run, summed and per output.
  const json &t = b["tracking"];
  REQUIRE(t["outputs"].size() == 2);
  const json &t1 = t["outputs"][0], &t2 = t["outputs"][1];
  CHECK(t1["name"] == "T1");
  CHECK(t1["unit"] == "°C");
  CHECK(t2["input"] == "P2");
  CHECK(t2["input_unit"] == "%");
  CHECK(t["iae"].get<double>() == Approx(t1["iae"].get<double>() + t2["iae"].get<double>()).epsilon(1e-12));
  CHECK(t["mean_abs_error"].get<double>() ==
        Approx(t1["mean_abs_error"].get<double>() + t2["mean_abs_error"].get<double>()).epsilon(1e-12));
  CHECK(
      t["steady_state_error"].get<double>() ==
      Approx(t1["steady_state_error"].get<double>() + t2["steady_state_error"].get<double>()).epsilon(1e-12));
  CHECK(t["input_total_variation"].get<double>() ==
        Approx(t1["input_total_variation"].get<double>() + t2["input_total_variation"].get<double>())
            .epsilon(1e-12));
  CHECK(t["overshoot_pct_mean"].is_null());  // per output only
  CHECK(t1["overshoot_pct_mean"].is_number());
  CHECK(t["segments"].empty());
  CHECK(t1["segments"].size() == 5);

  // Output by output, IAE by hand from the tracking data: row k holds the set
  // points from k*Ts on and the outputs measured at k*Ts (Ts = 1 s).
  const auto rows = numbers_of(read_text(tmp.at("report/plot_data/tracking_baseline_P.csv")));
  REQUIRE(rows.size() == 201);
  for (std::size_t i = 0; i < 2; ++i) {
    double iae = 0.0;
    for (std::size_t k = 1; k < rows.size(); ++k) iae += std::fabs(rows[k - 1][1 + i] - rows[k][3 + i]);
    CHECK(t["outputs"][i]["iae"].get<double>() == Approx(iae).epsilon(1e-9));
  }

  // The evaluation set: one seed, so each figure's mean is that seed's.
  const json &e = b["evaluation_set"];
  REQUIRE(e["outputs"].size() == 2);
  for (const char *figure :
       {"mean_iae", "mean_abs_error", "mean_steady_state_error", "mean_input_total_variation"})
    CHECK(
        e[figure].get<double>() ==
        Approx(e["outputs"][0][figure].get<double>() + e["outputs"][1][figure].get<double>()).epsilon(1e-12));
  CHECK(e["mean_overshoot_pct"].is_null());
  // The report's recomputed evaluation is baseline.json's, and its outputs add up.
  const json baseline = json::parse(read_text(tmp.at("out/baselines/P/baseline.json")));
  CHECK(e["mean_abs_error"].get<double>() == Approx(baseline["mean_abs_error"].get<double>()).epsilon(1e-12));
  REQUIRE(baseline["outputs"].size() == 2);
  CHECK(baseline["mean_abs_error"].get<double>() ==
        Approx(baseline["outputs"][0]["mean_abs_error"].get<double>() +
               baseline["outputs"][1]["mean_abs_error"].get<double>())
            .epsilon(1e-12));

  // The training log's per-output columns, and the tables named from the plant.
  const std::string evaluations = read_text(tmp.at("out/RP/seed_1/evaluations.csv"));
  CHECK(
      evaluations.rfind("steps,updates,mean_return,std_return,mean_abs_error,std_abs_error,mean_abs_error_T1,"
                        "std_abs_error_T1,mean_abs_error_T2,std_abs_error_T2\n",
                        0) == 0);
  for (const std::vector<double> &row : numbers_of(evaluations.substr(evaluations.find('\n') + 1)))
    CHECK(row[4] == Approx(row[6] + row[8]).epsilon(1e-12));
  const json &m = j["methods"][0];
  REQUIRE(m["outputs"].size() == 2);
  CHECK(m["mean_abs_error"].get<double>() == Approx(m["outputs"][0]["mean_abs_error"].get<double>() +
                                                    m["outputs"][1]["mean_abs_error"].get<double>())
                                                 .epsilon(1e-12));
  CHECK(read_text(tmp.at("report/summary.csv")).find(",mean_abs_error_T2,std_abs_error_T2\n") !=
        std::string::npos);
  const std::string methods = read_text(tmp.at("report/summary_methods.csv"));
  CHECK(methods.find(",tracking_iae_T2,") != std::string::npos);
  CHECK(methods.find(",evaluation_mean_abs_error_T1,") != std::string::npos);
  const std::string md = read_text(tmp.at("report/report.md"));
  CHECK(md.find("| P (baseline), summed |") != std::string::npos);
  CHECK(md.find("| P (baseline), T2 |") != std::string::npos);
  CHECK(md.find("Output T2:") != std::string::npos);
  CHECK(read_text(tmp.at("report/plots.gp")).find("'outputs T1, T2 (°C)'") != std::string::npos);
}

TEST_CASE("controllers whose manifests plan other tracking runs are reported with a warning", "[units]") {
  TempDir tmp;
  write_run(tmp.at("RP/seed_1"), "RP", 1, {{0, 9.0}}, false);  // no final.ckpt: logs only
  const std::string base = manifest(1, false);
  for (const auto &[id, tracking] : {std::pair<std::string, std::string>{"A", "setpoints = [30, 50]\n"},
                                     std::pair<std::string, std::string>{"B", "setpoints = [60]\n"}}) {
    write_baseline(tmp.at("baselines/" + id), id, 1.0);
    write_text(tmp.at("baselines/" + id + "/manifest.toml"),
               base + "\n[tracking]\n" + tracking + "steps_each = 10\n");
  }
  aidrl::ReportOptions o;
  o.sources = {tmp.path()};
  o.plots = false;
  o.plugin_dirs = {kFixtureDir};
  const aidrl::ReportResult r = aidrl::make_report(o);
  REQUIRE(r.data.baselines[1].closed_loop);
  CHECK(r.data.tracking.setpoints == std::vector<std::vector<double>>{{30.0}, {50.0}});  // the first's
  CHECK(r.data.baselines[1].closed_loop->tracking_plan.setpoints == std::vector<std::vector<double>>{{60.0}});
  CHECK(r.data.baselines[1].closed_loop->tracking.size() == 10);
  std::size_t warned = 0;
  for (const std::string &w : r.data.warnings)
    warned +=
        w.rfind("B: its manifest's [tracking] plan differs from the first controller's", 0) == 0 ? 1 : 0;
  CHECK(warned == 1);
}
