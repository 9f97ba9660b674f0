#include "check_report.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstddef>

namespace aidrl::check {

const char *result_name(Result result) {
  switch (result) {
    case Result::pass: return "PASS";
    case Result::fail: return "FAIL";
    default: return "SKIP";
  }
}

bool Report::passed() const {
  return std::none_of(rows.begin(), rows.end(), [](const Row &r) { return r.result == Result::fail; });
}

const Row *Report::find(const std::string &check) const {
  for (const Row &r : rows)
    if (r.check == check) return &r;
  return nullptr;
}

namespace {

std::size_t count(const Report &report, Result result) {
  return static_cast<std::size_t>(std::count_if(report.rows.begin(), report.rows.end(),
                                                [&](const Row &r) { return r.result == result; }));
}

// detail cut into lines of at most width characters, at spaces where it
// can be (and at its own newlines).
std::vector<std::string> wrap(const std::string &detail, std::size_t width) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t start = 0;
  while (start <= detail.size()) {
    std::size_t end = detail.find('\n', start);
    if (end == std::string::npos) end = detail.size();
    std::string rest = detail.substr(start, end - start);
    while (rest.size() > width) {
      std::size_t cut = rest.rfind(' ', width);
      if (cut == std::string::npos || cut == 0) cut = width;
      lines.push_back(rest.substr(0, cut));
      rest.erase(0, rest[cut] == ' ' ? cut + 1 : cut);
    }
    lines.push_back(rest);
    start = end + 1;
  }
  return lines;
}

}  // namespace

std::string format_table(const Report &report) {
  std::size_t name_width = 5;
  for (const Row &r : report.rows) name_width = std::max(name_width, r.check.size());
  const std::size_t detail_width = 78;
  std::string out = "aidrl check " + report.path;
  if (!report.name.empty()) out += "  (" + report.kind + " '" + report.name + "' " + report.version + ")";
  out += "\n\n" + std::string("check") + std::string(name_width - 5 + 2, ' ') + "result  detail\n";
  for (const Row &r : report.rows) {
    const std::vector<std::string> lines = wrap(r.detail, detail_width);
    out += r.check + std::string(name_width - r.check.size() + 2, ' ') + result_name(r.result) + "    " +
           lines[0] + "\n";
    for (std::size_t i = 1; i < lines.size(); ++i)
      out += std::string(name_width + 2 + 8, ' ') + lines[i] + "\n";
  }
  out += "\n" + std::to_string(count(report, Result::pass)) + " passed, " +
         std::to_string(count(report, Result::fail)) + " failed, " +
         std::to_string(count(report, Result::skip)) +
         " skipped: " + (report.passed() ? "the plugin conforms" : "the plugin does NOT conform") + "\n";
  return out;
}

std::string format_json(const Report &report) {
  nlohmann::json rows = nlohmann::json::array();
  for (const Row &r : report.rows)
    rows.push_back({{"check", r.check}, {"result", result_name(r.result)}, {"detail", r.detail}});
  const nlohmann::json doc = {
      {"plugin",
       {{"path", report.path}, {"name", report.name}, {"kind", report.kind}, {"version", report.version}}},
      {"passed", report.passed()},
      {"counts",
       {{"pass", count(report, Result::pass)},
        {"fail", count(report, Result::fail)},
        {"skip", count(report, Result::skip)}}},
      {"rows", rows}};
  // Replace, not throw, on invalid UTF-8 a plugin may have put in its text.
  return doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace aidrl::check
