// The result of `aidrl check`: one row per check (PASS, FAIL or SKIP with a
// detail for people), printed as a table or as a JSON document.
#pragma once

#include <string>
#include <vector>

namespace aidrl::check {

/// The outcome of one check.
enum class Result { pass, fail, skip };

/// "PASS", "FAIL", "SKIP".
const char *result_name(Result result);

/// One row of the report.
struct Row {
  std::string check;  ///< the check's name ("descriptor", "determinism")
  Result result = Result::skip;
  std::string detail;  ///< what was found (for a FAIL: what is wrong and how to fix it)
};

/// What was checked and what was found.
struct Report {
  std::string path;       ///< the plugin file
  std::string name;       ///< its descriptor's name ("" if unreadable)
  std::string kind;       ///< "plant", "prior", "learner" ("" if unreadable)
  std::string version;    ///< its descriptor's version ("" if unreadable)
  std::vector<Row> rows;  ///< in the order the checks ran

  /// Whether no row FAILs (SKIP is allowed).
  bool passed() const;
  /// The row called check, or nullptr.
  const Row *find(const std::string &check) const;
};

/// The report as a table for people: a header line, one line per row
/// (a long detail wraps under its row) and a summary line.
std::string format_table(const Report &report);
/// The report as one JSON document: {"plugin": {...}, "passed": bool,
/// "counts": {"pass", "fail", "skip"}, "rows": [{"check", "result", "detail"}]}.
std::string format_json(const Report &report);

}  // namespace aidrl::check
