// Writes the checkpoint fuzz target's seed: the session of
// checkpoint_session.toml trained for two updates (so the logs and the
// learner's optimiser state are filled in), saved as any run saves it.
// Generated at test time so that it always has the current format.
//
//   fuzz_checkpoint_seed <output.ckpt>
#include "checkpoint_session.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/trainer.hpp>

#include <filesystem>
#include <iostream>

int main(int argc, char **argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_checkpoint_seed <output.ckpt>\n";
    return 2;
  }
  try {
    const std::filesystem::path out(argv[1]);
    if (out.has_parent_path()) aidrl::make_dirs(out.parent_path().string());
    std::unique_ptr<aidrl::Session> session = aidrl::fuzz::open_checkpoint_session();
    aidrl::Trainer trainer(*session, "");
    trainer.set_total_steps(2 * trainer.steps_per_update());
    const aidrl::TrainOutcome outcome = trainer.run();
    if (!outcome.completed) {
      std::cerr << "fuzz_checkpoint_seed: training stopped before 2 updates\n";
      return 1;
    }
    trainer.save_checkpoint(out.string());
    std::cout << "wrote " << out.string() << " after " << outcome.progress.steps << " steps\n";
  } catch (const aidrl::Error &e) {
    std::cerr << "fuzz_checkpoint_seed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
