// The training progress display: a bar redrawn in place on a terminal,
// plain log lines (one per evaluation) when stderr is not a terminal.
#pragma once

#include <aidrl/core/components.hpp>
#include <aidrl/core/trainer.hpp>

#include <chrono>
#include <string>

namespace aidrl::cli {

/// Shows progress on stderr.
class ProgressDisplay : public TrainObserver {
 public:
  /// quiet: print nothing (for --json runs the text goes to stderr anyway).
  /// plant: whose output unit the evaluation figures are printed in.
  ProgressDisplay(bool quiet, const PlantInfo &plant);
  ~ProgressDisplay() override;
  void on_update(const TrainProgress &p, const LearnerStats &s) override;
  void on_evaluation(const TrainProgress &p, const EvalResult &e) override;
  /// Ends the bar's line.
  void finish();

 private:
  void draw(const TrainProgress &p);
  bool quiet_, tty_;
  std::string error_unit_;  ///< unit_suffix() of the outputs' unit, printed after mean |e|
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace aidrl::cli
