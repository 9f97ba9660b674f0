// The logs the report reads: run folders of an older aidrl (error columns
// and keys carrying the unit) still report, and an evaluations.csv with
// per-output columns gives per-output curves and columns named from the
// plant's outputs. Synthetic folders; no plugin is run.
#include "report_test_support.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/report.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>

using namespace report_test;
using nlohmann::json;

namespace {

aidrl::ReportResult logs_only_report(const std::string &source) {
  aidrl::ReportOptions o;
  o.sources = {source};
  o.plots = false;
  o.closed_loop = false;
  return aidrl::make_report(o);
}

// A run folder of a two-output plant: run.json names the outputs (with
// units) and evaluations.csv has mean_abs_error_<output> columns.
void write_two_output_run(const std::string &dir, uint64_t seed,
                          const std::vector<std::vector<double>> &rows) {
  const json info{{"experiment", "two"},
                  {"method", "RP"},
                  {"label", "RP"},
                  {"seed", seed},
                  {"status", "finished"},
                  {"output_unit", "°C"},
                  {"input_unit", "%"},
                  {"outputs", {{{"name", "T1"}, {"unit", "°C"}}, {{"name", "T2"}, {"unit", "°C"}}}},
                  {"inputs", {{{"name", "P1"}, {"unit", "%"}}, {{"name", "P2"}, {"unit", "%"}}}}};
  write_text(dir + "/run.json", info.dump(2));
  write_text(dir + "/manifest.toml", "[training]\nseed = " + std::to_string(seed) + "\n");
  std::string csv =
      "steps,updates,mean_return,std_return,mean_abs_error,std_abs_error,mean_abs_error_T1,std_abs_error_T1,"
      "mean_abs_error_T2,std_abs_error_T2\n";
  for (const std::vector<double> &r : rows) {  // steps, e1, e2
    const double summed = r[1] + r[2];
    csv += std::to_string(static_cast<uint64_t>(r[0])) + ",0," + std::to_string(-200 * summed) + ",1," +
           std::to_string(summed) + ",0.1," + std::to_string(r[1]) + ",0.01," + std::to_string(r[2]) +
           ",0.02\n";
  }
  write_text(dir + "/evaluations.csv", csv);
}

}  // namespace

TEST_CASE("run folders of an older aidrl, with the unit in their keys, still report", "[merge][legacy]") {
  TempDir tmp;
  write_run(tmp.at("PPO/seed_1"), "PPO", 1, {{0, 9.0}, {1000, 1.5}}, true, "", Keys::legacy);
  write_run(tmp.at("PPO/seed_2"), "PPO", 2, {{0, 8.0}, {1000, 2.5}}, true, "", Keys::legacy);
  write_baseline(tmp.at("baselines/P_prior"), "P_prior", 1.9, Keys::legacy);
  const aidrl::FoundFolders found = aidrl::find_run_folders({tmp.path()});
  CHECK(found.warnings.empty());
  REQUIRE(found.runs.size() == 2);
  CHECK(found.runs[0].evaluations[1].mean_abs_error == 1.5);
  CHECK(found.runs[0].evaluations[1].std_abs_error == 0.005);
  CHECK(found.runs[0].evaluations[1].output_mean_abs_errors.empty());  // "_cm" is no output
  REQUIRE(found.baselines.size() == 1);
  CHECK(found.baselines[0].mean_abs_error == 1.9);
  CHECK(found.baselines[0].std_abs_error == 0.05);

  const aidrl::ReportResult r = logs_only_report(tmp.path());
  const json j = json::parse(r.summary_json);
  CHECK(j["methods"][0]["mean_abs_error"].get<double>() == Approx(2.0));
  CHECK(j["prior_level"]["mean_abs_error"].get<double>() == 1.9);
  CHECK(j["output_unit"] == "");  // an older run.json does not say; nothing is assumed
  // The report itself writes the new names only.
  CHECK(r.summary_json.find("_cm") == std::string::npos);
  const std::string csv = read_text(tmp.at("report/summary.csv"));
  CHECK(csv.rfind("method,label,steps,seeds,mean_return,std_return,mean_abs_error,std_abs_error\n", 0) == 0);
  CHECK(csv.find("PPO,PPO,1000,2,-400,100,2,0.5\n") != std::string::npos);
  CHECK(read_text(tmp.at("report/summary_methods.csv")).find("_cm") == std::string::npos);
}

TEST_CASE("an evaluations.csv without the error column names what it expects", "[merge][legacy]") {
  TempDir tmp;
  write_text(tmp.at("e.csv"), "steps,updates,mean_return,std_return,abs_error\n0,0,-1,0,1\n");
  CHECK_THROWS_WITH(aidrl::read_evaluations_csv(tmp.at("e.csv")),
                    Catch::Contains("e.csv:1: no column 'mean_abs_error'") &&
                        Catch::Contains("mean_abs_error_<output>") && Catch::Contains("mean_abs_error_cm"));
  write_text(
      tmp.at("f.csv"),
      "steps,updates,mean_return,std_return,mean_abs_error,std_abs_error,mean_abs_error_h1\n0,0,-1,0,1,0,x\n");
  CHECK_THROWS_WITH(aidrl::read_evaluations_csv(tmp.at("f.csv")),
                    Catch::Contains("f.csv:2: 'x' is not a number"));
  write_text(tmp.at("g/baseline.json"), "{\"name\": \"p\", \"mean_return\": -1}");
  CHECK_THROWS_WITH(aidrl::read_baseline_folder(tmp.at("g")),
                    Catch::Contains("needs mean_return and mean_abs_error"));
}

TEST_CASE("per-output columns of evaluations.csv give per-output curves and columns", "[merge][outputs]") {
  TempDir tmp;
  write_two_output_run(tmp.at("RP/seed_1"), 1, {{0, 1.0, 2.0}, {1000, 0.5, 1.0}});
  write_two_output_run(tmp.at("RP/seed_2"), 2, {{0, 3.0, 2.0}, {1000, 1.5, 0.0}});
  const aidrl::EvaluationLog log = aidrl::read_evaluation_log(tmp.at("RP/seed_1/evaluations.csv"));
  CHECK(log.output_names == std::vector<std::string>{"T1", "T2"});
  REQUIRE(log.rows.size() == 2);
  CHECK(log.rows[1].output_mean_abs_errors == std::vector<double>{0.5, 1.0});

  const aidrl::ReportResult r = logs_only_report(tmp.path());
  REQUIRE(r.data.methods.size() == 1);
  const aidrl::CurvePoint &last = r.data.methods[0].final;
  CHECK(last.mean_abs_error.mean == Approx((1.5 + 1.5) / 2));
  REQUIRE(last.output_mean_abs_errors.size() == 2);
  CHECK(last.output_mean_abs_errors[0].mean == Approx((0.5 + 1.5) / 2));
  CHECK(last.output_mean_abs_errors[0].std == Approx(0.5));
  CHECK(last.output_mean_abs_errors[1].mean == Approx((1.0 + 0.0) / 2));
  // The summed figure is the sum of the outputs' (each seed's rows add up).
  CHECK(last.mean_abs_error.mean ==
        Approx(last.output_mean_abs_errors[0].mean + last.output_mean_abs_errors[1].mean));

  const json j = json::parse(r.summary_json);
  CHECK(j["output_unit"] == "°C");
  CHECK(j["input_unit"] == "%");
  const json &m = j["methods"][0];
  CHECK(m["output_unit"] == "°C");
  REQUIRE(m["outputs"].size() == 2);
  CHECK(m["outputs"][1]["name"] == "T2");
  CHECK(m["outputs"][1]["unit"] == "°C");
  CHECK(m["outputs"][1]["mean_abs_error"].get<double>() == Approx(0.5));
  CHECK(m["curve"][0]["outputs"][0]["mean_abs_error"].get<double>() == Approx(2.0));

  const std::string csv = read_text(tmp.at("report/summary.csv"));
  CHECK(csv.rfind("method,label,steps,seeds,mean_return,std_return,mean_abs_error,std_abs_error,"
                  "mean_abs_error_T1,std_abs_error_T1,mean_abs_error_T2,std_abs_error_T2\n",
                  0) == 0);
  CHECK(csv.find("RP,RP,1000,2,-300,0,1.5,0,1,0.5,0.5,0.5\n") != std::string::npos);
  const std::string methods = read_text(tmp.at("report/summary_methods.csv"));
  CHECK(methods.find(",mean_abs_error_T1,std_abs_error_T1,tracking_iae_T1,") != std::string::npos);
  const std::string md = read_text(tmp.at("report/report.md"));
  CHECK(md.find("Mean \\|e\\| per step, summed over the outputs (°C)") != std::string::npos);
  CHECK(md.find("Mean \\|e\\| of T2 (°C)") != std::string::npos);
}

TEST_CASE("the unit of summed figures: the signals' common one, mixed, or unknown", "[merge][outputs]") {
  CHECK(aidrl::common_unit({{"T1", "°C"}, {"T2", "°C"}}) == "°C");
  CHECK(aidrl::common_unit({{"T", "°C"}, {"w", "rad/s"}}) == "mixed");
  CHECK(aidrl::common_unit({}).empty());
}
