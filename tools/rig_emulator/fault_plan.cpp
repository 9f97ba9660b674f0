/**
 * @file fault_plan.cpp
 * Parsing of fault specs.
 */
#include "fault_plan.hpp"

#include "rig_protocol.hpp"

#include <vector>

namespace aidrl::serial_rig::emulator {

bool FaultPlan::take(int &counter) noexcept {
  if (counter <= 0) return false;
  --counter;
  return true;
}

bool FaultPlan::countdown(int &after) noexcept {
  if (after < 0) return false;
  if (after == 0) {
    after = -1;
    return true;
  }
  --after;
  return false;
}

std::string FaultPlan::apply(std::string_view spec) {
  const std::vector<std::string> t = split_tokens(spec);
  if (t.empty()) return "empty fault spec";
  const std::string &what = t[0];
  std::int64_t a = 0;
  std::int64_t b = 0;
  auto arg = [&](std::size_t i, std::int64_t &out, std::int64_t lo) {
    return i < t.size() && parse_integer(t[i], out) && out >= lo && out <= 1'000'000;
  };
  auto count = [&](int &counter) -> std::string {
    if (t.size() != 2 || !arg(1, a, 0)) return "usage: " + what + " N (N >= 0)";
    counter = static_cast<int>(a);
    return "";
  };
  if (what == "clear") {
    *this = FaultPlan{};
    return "";
  }
  if (what == "drop") return count(drop);
  if (what == "corrupt") return count(corrupt);
  if (what == "split") return count(split);
  if (what == "wrongseq") return count(wrong_seq);
  if (what == "stale") return count(stale);
  if (what == "garbage") return count(garbage);
  if (what == "badcrc") return count(bad_crc);
  if (what == "exit") return count(exit_after);
  if (what == "delay") {
    if ((t.size() != 2 && t.size() != 3) || !arg(1, a, 0) || (t.size() == 3 && !arg(2, b, 0)))
      return "usage: delay MS [N]";
    delay_ms = a;
    delay = t.size() == 3 ? static_cast<int>(b) : 1;
    return "";
  }
  if (what == "forge") {
    if (t.size() < 3 || !arg(2, a, 0))
      return "usage: forge CMD N [BODY...] (e.g. forge GET 1 1e300 -1e300 0020)";
    forge_command = t[1];
    forge = static_cast<int>(a);
    forge_body.clear();
    for (std::size_t i = 3; i < t.size(); ++i) forge_body += (i > 3 ? " " : "") + t[i];
    return "";
  }
  if (what == "hangup") {
    if (t.size() != 3 || !arg(1, a, 0) || !arg(2, b, -1))
      return "usage: hangup N MS (MS = -1: the line never returns)";
    hangup_after = static_cast<int>(a);
    hangup_ms = b;
    return "";
  }
  return "unknown fault '" + what +
         "' (drop, delay, corrupt, split, wrongseq, stale, garbage, badcrc, forge, hangup, exit, clear)";
}

}  // namespace aidrl::serial_rig::emulator
