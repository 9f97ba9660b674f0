// `aidrl check` on fixtures broken in exactly one way each: that row FAILs
// with a detail saying what is wrong, no other row FAILs, and every row is
// still reported; the unbroken fixtures pass.
#include "check_cli.hpp"

#include <catch2/catch.hpp>

using Catch::Matchers::Contains;
using check_test::fixture;
using check_test::kRows;
using check_test::run_check;

namespace {

// Every row printed, in order, exactly once.
void require_all_rows(const check_test::CliRun &run) {
  INFO(run.text());
  REQUIRE(run.order == kRows);
}

}  // namespace

TEST_CASE("a conforming plant passes every row that applies to plants", "[check]") {
  const auto run = run_check({fixture("lag")});
  INFO(run.text());
  CHECK(run.exit_code == 0);
  require_all_rows(run);
  for (const char *row : {"exports", "descriptor", "schema", "create", "plant_info", "invalid_arguments",
                          "call_order", "determinism", "nominal_start", "step_budget", "bounds"})
    CHECK(run.results.at(row) == "PASS");
  for (const char *row : {"state_round_trip", "truncated_state", "finite"})
    CHECK(run.results.at(row) == "SKIP");
  CHECK_THAT(run.out, Contains("11 passed, 0 failed, 3 skipped: the plugin conforms"));
}

TEST_CASE("a conforming learner passes every row that applies to learners", "[check]") {
  const auto run = run_check({fixture("linear")});
  INFO(run.text());
  CHECK(run.exit_code == 0);
  require_all_rows(run);
  for (const char *row : {"exports", "descriptor", "schema", "create", "invalid_arguments", "call_order",
                          "determinism", "state_round_trip", "truncated_state", "finite"})
    CHECK(run.results.at(row) == "PASS");
  CHECK_THAT(run.out, Contains("10 passed, 0 failed, 4 skipped"));
}

TEST_CASE("a crash in create fails the create row, names the signal, and the checker goes on", "[check]") {
  const auto run = run_check({fixture("crash_in_create")});
  INFO(run.text());
  CHECK(run.exit_code == 1);
  require_all_rows(run);
  CHECK(run.failed() == std::vector<std::string>{"create"});
  CHECK(run.details.at("create") == "crashed: SIGSEGV in create");
  CHECK(run.results.at("schema") == "PASS");
  CHECK(run.details.at("determinism") == "not run: needs a passing create row");
  CHECK_THAT(run.err, Contains("plugin check failed: 1 of 14 checks FAIL"));
}

TEST_CASE("a function table smaller than ABI 1.0's fails the descriptor row", "[check]") {
  const auto run = run_check({fixture("short_table")});
  INFO(run.text());
  CHECK(run.exit_code == 1);
  require_all_rows(run);
  CHECK(run.failed() == std::vector<std::string>{"descriptor"});
  CHECK_THAT(run.details.at("descriptor"),
             Contains("the plant table's struct_size 64 is smaller than ABI 1.0's 72") &&
                 Contains("sizeof(aidrl_plant_api)"));
  // The host refuses such a plugin; that is the descriptor's finding, not create's.
  CHECK(run.results.at("create") == "SKIP");
  CHECK_THAT(run.details.at("create"), Contains("the host refuses to load the plugin") &&
                                           Contains("see the descriptor and schema rows"));
}

TEST_CASE("a schema default outside its range fails the schema row", "[check]") {
  const auto run = run_check({fixture("default_out_of_range")});
  INFO(run.text());
  CHECK(run.exit_code == 1);
  require_all_rows(run);
  CHECK(run.failed() == std::vector<std::string>{"schema"});
  CHECK(run.details.at("schema") == "parameter 0 'tau': default 5 is outside its range [0.01, 1]");
  CHECK(run.results.at("descriptor") == "PASS");
  CHECK(run.results.at("create") == "SKIP");
}

TEST_CASE("a file flag on a number fails the schema row", "[check]") {
  const auto run = run_check({fixture("path_on_real")});
  INFO(run.text());
  CHECK(run.exit_code == 1);
  CHECK(run.failed() == std::vector<std::string>{"schema"});
  CHECK(run.details.at("schema") == "parameter 0 'tau': AIDRL_PARAM_FLAG_PATH is for STRING parameters only");
}

TEST_CASE("a plant seeded from the clock fails the determinism row", "[check]") {
  const auto run = run_check({fixture("nondeterministic")});
  INFO(run.text());
  CHECK(run.exit_code == 1);
  require_all_rows(run);
  CHECK(run.failed() == std::vector<std::string>{"determinism"});
  CHECK_THAT(run.details.at("determinism"),
             Contains("a second episode with the same seed differs at value") && Contains("no clock"));
  CHECK(run.results.at("bounds") == "PASS");
}

TEST_CASE("a state blob without the generator's state fails the state_round_trip row", "[check]") {
  const auto run = run_check({fixture("lossy_state")});
  INFO(run.text());
  CHECK(run.exit_code == 1);
  require_all_rows(run);
  CHECK(run.failed() == std::vector<std::string>{"state_round_trip"});
  CHECK_THAT(run.details.at("state_round_trip"), Contains("after load_state, action") &&
                                                     Contains("(exploring)") &&
                                                     Contains("generator's state"));
  CHECK(run.results.at("truncated_state") == "PASS");
}

TEST_CASE("an extra exported symbol fails the exports row", "[check]") {
  const auto run = run_check({fixture("extra_export")});
  INFO(run.text());
  CHECK(run.exit_code == 1);
  require_all_rows(run);
  CHECK(run.failed() == std::vector<std::string>{"exports"});
  CHECK_THAT(run.details.at("exports"), Contains("also exports 1 other symbol(s): check_fixture_helper") &&
                                            Contains("aidrl_add_plugin()"));
  CHECK(run.results.at("determinism") == "PASS");
}

TEST_CASE("a step that never returns fails its rows as hung after --timeout, and the checker goes on",
          "[check]") {
  const auto run = run_check({fixture("hang_in_step"), "--timeout", "1"});
  INFO(run.text());
  CHECK(run.exit_code == 1);
  require_all_rows(run);
  // Only the rows that run more than 60 steps in one episode reach the hang.
  CHECK(run.failed() == std::vector<std::string>{"step_budget", "bounds"});
  CHECK(run.details.at("step_budget") == "hung > 1 s in step");
  CHECK(run.details.at("bounds") == "hung > 1 s in step");
}

TEST_CASE("a plugin that ends the process fails the rows that reach that call", "[check]") {
  const auto run = run_check({fixture("exit_in_safe_stop")});
  INFO(run.text());
  CHECK(run.exit_code == 1);
  require_all_rows(run);
  CHECK(run.failed() == std::vector<std::string>{"invalid_arguments", "call_order"});
  CHECK(run.details.at("call_order") ==
        "the process exited with status 3 in safe_stop (a plugin must never end the host's process)");
  CHECK(run.results.at("determinism") == "PASS");
}
