#include "emulator_process.hpp"

#include "rig_protocol.hpp"

#include <optional>
#include <stdexcept>

namespace rig_test {
namespace {

aidrl_test::SpawnOptions emulator_options(const std::vector<std::string> &args,
                                          const std::string &stderr_path) {
  aidrl_test::SpawnOptions o;
  o.program = AIDRL_RIG_EMULATOR;
  o.args = {"--control"};
  o.args.insert(o.args.end(), args.begin(), args.end());
  o.in = aidrl_test::Stream::pipe();
  o.out = aidrl_test::Stream::pipe();
  if (!stderr_path.empty()) o.err = aidrl_test::Stream::file(stderr_path);
  o.grace_s = 3.0;  // the end of its stdin ends it, with the pump off
  return o;
}

}  // namespace

EmulatorProcess::EmulatorProcess(const std::vector<std::string> &args, const std::string &stderr_path)
    : child_(emulator_options(args, stderr_path)) {
  device_ = child_.read_line(5.0).value_or("");
  if (device_.empty()) throw std::runtime_error("the emulator printed no device path");
  // One control round-trip: the emulator is now inside its poll loop, so a
  // start-up delay (exec, loading) cannot eat into a driver's reply timeout.
  state();
}

std::string EmulatorProcess::command(const std::string &line) {
  child_.write(line + "\n");
  const std::optional<std::string> reply = child_.read_line(3.0);
  if (!reply || reply->empty()) throw std::runtime_error("no answer from the emulator to '" + line + "'");
  return *reply;
}

std::map<std::string, double> EmulatorProcess::state() {
  const std::string reply = command("state");
  if (reply.rfind("state ", 0) != 0) throw std::runtime_error("unexpected answer to state: " + reply);
  return parse_key_values(reply);
}

void EmulatorProcess::fault(const std::string &spec) {
  const std::string reply = command("fault " + spec);
  if (reply != "ok") throw std::runtime_error("fault '" + spec + "' refused: " + reply);
}

std::string EmulatorProcess::quit() {
  try {
    child_.write("quit\n");
  } catch (const std::runtime_error &) {
    return "";  // it has already gone
  }
  return wait_exit(3000);
}

std::string EmulatorProcess::wait_exit(int timeout_ms) {
  const double end = aidrl_test::now_s() + timeout_ms / 1000.0;
  for (;;) {
    const std::optional<std::string> line = child_.read_line(end - aidrl_test::now_s());
    if (!line) return "";
    if (line->rfind("exit ", 0) == 0) {
      child_.wait_for(end - aidrl_test::now_s());
      return *line;
    }
  }
}

std::map<std::string, double> parse_key_values(const std::string &line) {
  std::map<std::string, double> out;
  for (const std::string &word : aidrl::serial_rig::split_tokens(line)) {
    const std::size_t eq = word.find('=');
    if (eq == std::string::npos) continue;
    double v = 0.0;
    if (aidrl::serial_rig::parse_real(word.substr(eq + 1), v)) out[word.substr(0, eq)] = v;
  }
  return out;
}

}  // namespace rig_test
