// Running one check in a child process of its own (fork), so that a plugin
// that crashes, calls exit() or hangs is a finding of that check, not the
// end of the checker: the check's row FAILs with "crashed: SIGSEGV in
// create" or "hung > 30 s in step", and the next check runs in a new child.
#pragma once

#include "check_report.hpp"

#include <functional>
#include <map>
#include <string>

namespace aidrl::check {

/// The child's side: tells the parent which plugin call runs now, so that a
/// crash or a hang can name it.
class Probe {
 public:
  explicit Probe(int fd) : fd_(fd) {}
  /// Records that the check now calls call ("create", "step", ...).
  void phase(const std::string &call);
  /// Passes a fact about the plugin to the parent (key "name", "kind", ...).
  void note(const std::string &key, const std::string &value);

 private:
  int fd_;
};

/// What a check does in its child: returns its row's result and detail.
using CheckBody = std::function<Row(Probe &)>;

/// Runs body in a forked child, whose stdout goes to this process's stderr
/// (a plugin's prints must not mix into a JSON report), and returns its row.
/// A check that throws FAILs with the exception's text; a child that dies
/// by a signal, exits without a row or outlives timeout_s (then killed)
/// FAILs with what happened and the last phase it reported. What the child
/// noted goes to *notes (when not NULL).
Row run_isolated(const std::string &check, double timeout_s, const CheckBody &body,
                 std::map<std::string, std::string> *notes = nullptr);

}  // namespace aidrl::check
