// Running `aidrl check` as a user does (the built CLI, a child process) and
// reading its table and its JSON document back.
#ifndef AIDRL_TESTS_CHECK_CHECK_CLI_HPP
#define AIDRL_TESTS_CHECK_CHECK_CLI_HPP

#include <map>
#include <string>
#include <vector>

namespace check_test {

/** The row names of `aidrl check`, in the order it prints them. */
extern const std::vector<std::string> kRows;

/** What one run of the CLI gave. */
struct CliRun {
  int exit_code = -1;  ///< -1 when it did not exit normally
  std::string out, err;
  /** The result of each row of the table ("PASS", "FAIL", "SKIP"), by name. */
  std::map<std::string, std::string> results;
  /** The detail of each row (continuation lines joined with spaces). */
  std::map<std::string, std::string> details;
  /** The rows in the order printed. */
  std::vector<std::string> order;
  /** The names of the rows that FAIL. */
  std::vector<std::string> failed() const;
  /** Everything it printed, for failure output. */
  std::string text() const { return "exit " + std::to_string(exit_code) + "\n" + out + err; }
};

/** Runs `aidrl check` with args (60 s at most), parsing its table. */
CliRun run_check(const std::vector<std::string> &args);

/** A fixture plugin of tests/check by its variant name ("lag", "crash_in_create"). */
std::string fixture(const std::string &variant);

}  // namespace check_test

#endif  // AIDRL_TESTS_CHECK_CHECK_CLI_HPP
