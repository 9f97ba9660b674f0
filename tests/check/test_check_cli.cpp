// The command line of `aidrl check`: the JSON document, and the clear
// errors when there is nothing to check.
#include "check_cli.hpp"

#include "support/files.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>

using Catch::Matchers::Contains;
using check_test::fixture;
using check_test::run_check;

TEST_CASE("with --json it prints one document with the rows of the table", "[check]") {
  const auto table = run_check({fixture("nondeterministic")});
  const auto json = run_check({fixture("nondeterministic"), "--json"});
  INFO(json.text());
  CHECK(json.exit_code == 1);
  const nlohmann::json doc = nlohmann::json::parse(json.out);  // the whole of stdout
  CHECK(doc.at("passed") == false);
  CHECK(doc.at("plugin").at("name") == "check_lag");
  CHECK(doc.at("plugin").at("kind") == "plant");
  CHECK(doc.at("plugin").at("version") == "1.0.0");
  CHECK(doc.at("plugin").at("path") == fixture("nondeterministic"));
  CHECK(doc.at("counts").at("fail") == 1);
  REQUIRE(doc.at("rows").size() == check_test::kRows.size());
  for (std::size_t i = 0; i < check_test::kRows.size(); ++i) {
    const auto &row = doc.at("rows").at(i);
    const std::string name = row.at("check");
    CHECK(name == check_test::kRows[i]);
    CHECK(row.at("result") == table.results.at(name));
  }
  CHECK_THAT(doc.at("rows").at(7).at("detail").get<std::string>(),
             Contains("a second episode with the same seed"));
}

TEST_CASE("a missing file is an error, not a table", "[check]") {
  const auto run = run_check({"/nonexistent/aidrl_nothing.so"});
  INFO(run.text());
  CHECK(run.exit_code == 1);
  CHECK(run.out.empty());
  CHECK_THAT(run.err, Contains("cannot check '/nonexistent/aidrl_nothing.so'") && Contains("no such file"));
}

TEST_CASE("a shared object without the entry symbol is not a plugin", "[check]") {
  const std::string path = std::string(AIDRL_TEST_FIXTURE_DIR) + "/aidrl_not_a_plugin.so";
  const auto run = run_check({path});
  INFO(run.text());
  CHECK(run.exit_code == 1);
  CHECK(run.out.empty());
  CHECK_THAT(run.err,
             Contains("'" + path + "' is not an aidrl plugin: it exports no aidrl_plugin_entry_v1 symbol"));
}

TEST_CASE("a file that is not ELF is not a plugin", "[check]") {
  aidrl_test::TempDir dir("check-text");
  const std::string path = dir.file("aidrl_text.so");
  std::ofstream(path) << "not a shared object\n";
  const auto run = run_check({path});
  INFO(run.text());
  CHECK(run.exit_code == 1);
  CHECK_THAT(run.err,
             Contains("is not an aidrl plugin: the file is not an ELF shared object (no ELF magic number)"));
}

TEST_CASE("a name not on the search path lists the folders searched", "[check]") {
  const auto run = run_check({"no_such_plugin", "--plugin-path", AIDRL_CHECK_FIXTURE_DIR});
  INFO(run.text());
  CHECK(run.exit_code == 1);
  CHECK_THAT(run.err, Contains("plugin 'no_such_plugin' not found") && Contains(AIDRL_CHECK_FIXTURE_DIR));
}

TEST_CASE("values given with --set are validated against the schema as a manifest would be", "[check]") {
  SECTION("an unknown name") {
    const auto run = run_check({fixture("lag"), "--set", "taux=0.2"});
    INFO(run.text());
    CHECK(run.exit_code == 1);
    CHECK(run.failed() == std::vector<std::string>{"create"});
    CHECK_THAT(run.details.at("create"), Contains("unknown key 'taux'") && Contains("did you mean 'tau'?"));
  }
  SECTION("a value out of range") {
    const auto run = run_check({fixture("lag"), "--set", "tau=3"});
    INFO(run.text());
    CHECK_THAT(run.details.at("create"), Contains("tau: value 3.0 is out of range [0.01, 1] s"));
  }
  SECTION("a value create refuses") {
    const auto run = run_check({fixture("lag"), "--set", "refuse_create=true"});
    INFO(run.text());
    CHECK(
        run.details.at("create") ==
        "create failed with AIDRL_E_INVALID_ARG (invalid argument): refuse_create is true; set it to false");
  }
  SECTION("a valid value") {
    const auto run = run_check({fixture("lag"), "--set", "tau=0.2", "--seed", "9"});
    INFO(run.text());
    CHECK(run.exit_code == 0);
    CHECK_THAT(run.details.at("create"), Contains("and 1 --set"));
  }
  SECTION("no '='") {
    const auto run = run_check({fixture("lag"), "--set", "tau"});
    CHECK(run.exit_code == 1);
    CHECK_THAT(run.err, Contains("--set 'tau': expected name=value"));
  }
}
