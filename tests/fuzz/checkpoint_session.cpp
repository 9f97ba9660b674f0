#include "checkpoint_session.hpp"

namespace aidrl::fuzz {
namespace {

// Fuzzed checkpoints make the trainer warn about other settings on nearly
// every input; those lines would drown libFuzzer's own output.
class DiscardingLogger : public Logger {
 public:
  void log(int, const std::string &, const std::string &) override {}
};

}  // namespace

std::unique_ptr<Session> open_checkpoint_session() {
  static DiscardingLogger logger;
  SessionOptions options;
  options.logger = &logger;
  options.plugin_dirs = {AIDRL_FUZZ_PLUGIN_DIR};
  return std::make_unique<Session>(Manifest::load(AIDRL_FUZZ_SESSION_MANIFEST), options);
}

}  // namespace aidrl::fuzz
