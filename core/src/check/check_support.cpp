#include "check_support.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/sdk/format.hpp>

#include <cstdio>

namespace aidrl::check {

void fail(const std::string &what) { throw Finding(what); }

void expect_status_text(const std::string &call, aidrl_status got, aidrl_status want,
                        const std::string &message) {
  if (got != want)
    fail(call + " returned " + status_name(got) + ", expected " + status_name(want) +
         (message.empty() ? "" : " (last_error: " + message + ")"));
  if (want < 0 && message.empty())
    fail(call + " returned " + status_name(got) +
         " as it should, but last_error() is empty: say what is wrong and how to fix it");
}

void expect_error_text(const std::string &call, aidrl_status got, const std::string &message) {
  if (got >= 0) fail(call + " returned " + status_name(got) + ", expected an error status");
  if (message.empty())
    fail(call + " returned " + status_name(got) +
         " but last_error() is empty: say what is wrong and how to fix it");
}

bool is_snake_case(const char *text) {
  if (text == nullptr || !(*text >= 'a' && *text <= 'z')) return false;
  char previous = '\0';
  for (const char *c = text; *c != '\0'; previous = *c++) {
    const bool ok = (*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') || *c == '_';
    if (!ok || (*c == '_' && previous == '_')) return false;
  }
  return previous != '_';
}

std::unique_ptr<PluginHost> open_host(const Subject &subject, Probe &probe) {
  probe.phase("loading the plugin");
  auto host = std::make_unique<PluginHost>(subject.path);
  for (const auto &[name, text] : subject.overrides) host->set(name, text);
  return host;
}

std::string number(double value) { return aidrl::sdk::format_number(value); }

std::string rounded(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

std::string counted(uint32_t n, const std::string &noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

std::string numbers(const std::vector<double> &values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + number(values[i]);
  return out + "]";
}

}  // namespace aidrl::check
