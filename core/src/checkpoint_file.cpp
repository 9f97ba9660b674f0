#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/trainer.hpp>

#include "checkpoint_file.hpp"
#include "checkpoint_format.hpp"

#include <filesystem>

namespace fs = std::filesystem;

namespace aidrl {

namespace detail {

namespace {

void write_setup_record(ByteWriter &w, const SetupRecord &r) {
  w.str(r.learner_plugin);
  w.str(r.learner_version);
  w.str(r.prior_plugin);
  w.str(r.plant_plugin);
  w.u32(r.n_obs);
  w.u32(r.n_action);
  w.u64(r.meaning_hash);
  w.str(r.meaning);
}

SetupRecord read_setup_record(ByteReader &in) {
  SetupRecord r;
  r.learner_plugin = in.str();
  r.learner_version = in.str();
  r.prior_plugin = in.str();
  r.plant_plugin = in.str();
  r.n_obs = in.u32();
  r.n_action = in.u32();
  r.meaning_hash = in.u64();
  r.meaning = in.str();
  if (fnv1a64(r.meaning) != r.meaning_hash) in.corrupt("setup record");
  return r;
}

}  // namespace

void write_checkpoint_file(const std::string &path, const CheckpointContents &c) {
  ByteWriter w;
  w.raw(kCheckpointMagic, sizeof kCheckpointMagic);
  w.u32(kCheckpointVersion);
  w.str(c.learner_name);
  w.str(c.manifest);
  w.u64(c.steps);
  w.u64(c.updates);
  w.f64(c.train_seconds);
  w.u64(c.next_eval);
  w.u64(c.next_checkpoint);
  w.str(c.rng_state);
  w.str(c.training_log);
  w.str(c.eval_log);
  w.str(c.learner_blob);
  write_setup_record(w, c.setup.value());
  write_file_atomic(path, w.finish());
}

CheckpointContents read_checkpoint_file(const std::string &path) {
  const std::string data = read_file(path);
  CheckpointContents c;
  const std::string payload = checked_payload(data, path, &c.version);
  ByteReader r(payload, path);
  c.learner_name = r.str();
  c.manifest = r.str();
  c.steps = r.u64();
  c.updates = r.u64();
  c.train_seconds = r.f64();
  c.next_eval = r.u64();
  c.next_checkpoint = r.u64();
  c.rng_state = r.str();
  c.training_log = r.str();
  c.eval_log = r.str();
  c.learner_blob = r.str();
  if (c.version >= 2) c.setup = read_setup_record(r);
  r.expect_end();
  return c;
}

}  // namespace detail

std::string find_latest_checkpoint(const std::string &dir) {
  const fs::path latest = fs::path(dir) / "checkpoints" / "latest.ckpt";
  std::error_code ec;
  if (fs::is_regular_file(latest, ec)) return latest.string();
  std::string best;
  for (fs::directory_iterator it(fs::path(dir) / "checkpoints", ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    // Step files carry zero-padded step counts, so the names sort by steps.
    if (name.rfind("step_", 0) == 0 && it->path().extension() == ".ckpt" &&
        (best.empty() || name > fs::path(best).filename().string()))
      best = it->path().string();
  }
  // A stopped run's resume point, unless a later run from it got further.
  const fs::path interrupted = fs::path(dir) / detail::kInterruptedCheckpoint;
  if (!fs::is_regular_file(interrupted, ec)) return best;
  if (best.empty()) return interrupted.string();
  try {
    return detail::read_checkpoint_file(interrupted.string()).steps >=
                   detail::read_checkpoint_file(best).steps
               ? interrupted.string()
               : best;
  } catch (const Error &) {
    return interrupted.string();  // damaged: resuming from it says so
  }
}

}  // namespace aidrl
