// Helpers of the trainer tests: a training session in a scratch folder, an
// observer that records what the trainer reports, and statistics by name.
#pragma once

#include "test_support.hpp"

#include <aidrl/core/trainer.hpp>

#include <memory>
#include <string>
#include <vector>

namespace aidrl_test {

/// A training manifest (see training_manifest()) and its session, in dir.
struct TrainingSetup {
  TrainingSetup(const TempDir &dir, const std::string &manifest_text, const aidrl::StopFlag *stop = nullptr);
  CapturingLogger log;
  std::unique_ptr<aidrl::Session> session;
};

/// Records every event; can request a stop after a given update.
class RecordingObserver : public aidrl::TrainObserver {
 public:
  void on_update(const aidrl::TrainProgress &p, const aidrl::LearnerStats &s) override;
  void on_evaluation(const aidrl::TrainProgress &p, const aidrl::EvalResult &e) override;
  void on_checkpoint(const aidrl::TrainProgress &p, const std::string &path) override;

  std::vector<uint64_t> update_steps, eval_steps;
  std::vector<std::string> checkpoints;
  aidrl::LearnerStats last_stats;
  /// When set, *stop_flag becomes true once this many updates are done.
  aidrl::StopFlag *stop_flag = nullptr;
  uint64_t stop_after_updates = 0;
};

/// The statistic called name; fails the test if absent.
double stat(const aidrl::LearnerStats &s, const std::string &name);

/// A file's bytes as a string.
std::string file_bytes(const std::string &path);

}  // namespace aidrl_test
