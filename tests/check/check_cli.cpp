#include "check_cli.hpp"

#include "support/child_process.hpp"
#include "support/files.hpp"

#include <sstream>
#include <stdexcept>

namespace check_test {

const std::vector<std::string> kRows = {
    "exports",    "descriptor",  "schema",           "create",          "plant_info",    "invalid_arguments",
    "call_order", "determinism", "state_round_trip", "truncated_state", "nominal_start", "step_budget",
    "bounds",     "finite"};

std::vector<std::string> CliRun::failed() const {
  std::vector<std::string> names;
  for (const std::string &row : order)
    if (results.at(row) == "FAIL") names.push_back(row);
  return names;
}

namespace {

// A table line is "<check> <RESULT> <detail>"; a line that starts with
// spaces continues the previous row's detail.
void parse_table(CliRun &run) {
  std::istringstream in(run.out);
  std::string last;
  for (std::string line; std::getline(in, line);) {
    if (!last.empty() && line.rfind("      ", 0) == 0) {
      run.details[last] += " " + line.substr(line.find_first_not_of(' '));
      continue;
    }
    std::istringstream words(line);
    std::string name, result;
    words >> name >> result;
    if (result != "PASS" && result != "FAIL" && result != "SKIP") {
      last.clear();
      continue;
    }
    std::string detail;
    std::getline(words, detail);
    run.results[name] = result;
    run.details[name] = detail.substr(
        detail.find_first_not_of(' ') == std::string::npos ? detail.size() : detail.find_first_not_of(' '));
    run.order.push_back(name);
    last = name;
  }
}

}  // namespace

CliRun run_check(const std::vector<std::string> &args) {
  aidrl_test::TempDir dir("check");
  std::vector<std::string> argv = {"check"};
  argv.insert(argv.end(), args.begin(), args.end());
  aidrl_test::ChildProcess child(AIDRL_TEST_CLI, argv, dir.file("out"), dir.file("err"));
  const auto status = child.wait_for(120.0);
  CliRun run;
  if (!status) {
    child.kill();
    run.err = "aidrl check did not end within 120 s";
    return run;
  }
  run.exit_code = status->exited ? status->code : -1;
  run.out = aidrl_test::read_text(dir.file("out"));
  run.err = aidrl_test::read_text(dir.file("err"));
  parse_table(run);
  return run;
}

std::string fixture(const std::string &variant) {
  return std::string(AIDRL_CHECK_FIXTURE_DIR) + "/aidrl_check_" + variant + ".so";
}

}  // namespace check_test
