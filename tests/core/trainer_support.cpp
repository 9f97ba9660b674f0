#include "trainer_support.hpp"

#include <aidrl/core/io.hpp>

#include <catch2/catch.hpp>

namespace aidrl_test {

TrainingSetup::TrainingSetup(const TempDir &dir, const std::string &manifest_text,
                             const aidrl::StopFlag *stop) {
  write_small_eval_set(dir.path());
  aidrl::SessionOptions options = fixture_options(&log);
  options.stop = stop;
  session = std::make_unique<aidrl::Session>(parse_manifest(manifest_text, dir.path()), options);
}

void RecordingObserver::on_update(const aidrl::TrainProgress &p, const aidrl::LearnerStats &s) {
  update_steps.push_back(p.steps);
  last_stats = s;
  if (stop_flag != nullptr && p.updates >= stop_after_updates) stop_flag->store(true);
}

void RecordingObserver::on_evaluation(const aidrl::TrainProgress &p, const aidrl::EvalResult &) {
  eval_steps.push_back(p.steps);
}

void RecordingObserver::on_checkpoint(const aidrl::TrainProgress &, const std::string &path) {
  checkpoints.push_back(path);
}

double stat(const aidrl::LearnerStats &s, const std::string &name) {
  for (std::size_t i = 0; i < s.names.size(); ++i)
    if (s.names[i] == name) return s.values[i];
  FAIL("the learner reported no statistic '" << name << "'");
  return 0.0;
}

std::string file_bytes(const std::string &path) { return aidrl::read_file(path); }

}  // namespace aidrl_test
