// A checkpoint file's contents and their encoding (checkpoint_format.hpp
// holds the byte-level primitives: magic, version, checksum). The trainer
// decides what goes in; checkpoint_setup.cpp what a learner state means.
#pragma once

#include <aidrl/core/io.hpp>
#include <cstdint>
#include <optional>
#include <string>

namespace aidrl::detail {

/// A stopped run's resume point, in the run folder.
inline constexpr const char *kInterruptedCheckpoint = "interrupted.ckpt";

/// The setup a learner state was trained in. A state used in another setup
/// runs without error and computes nonsense (a residual policy without its
/// prior, another scaling of its observation), so checkpoints record this
/// and every load checks it.
struct SetupRecord {
  std::string learner_plugin, learner_version;
  std::string prior_plugin;  ///< "": a plain learner (no prior)
  std::string plant_plugin;
  uint32_t n_obs = 0, n_action = 0;
  uint64_t meaning_hash = 0;  ///< FNV-1a of meaning
  std::string meaning;        ///< one "[section] key = value" a line; names a difference
};

/// Everything a checkpoint holds, in the order it is stored.
struct CheckpointContents {
  uint32_t version = 0;  ///< as read; a file is always written in the newest version
  std::string learner_name, manifest;
  uint64_t steps = 0, updates = 0;
  double train_seconds = 0;
  uint64_t next_eval = 0, next_checkpoint = 0;
  std::string rng_state, training_log, eval_log, learner_blob;
  std::optional<SetupRecord> setup;  ///< from version 2 on; required to write
};

/// FNV-1a, 64 bits (io.hpp): the checksum of a setup record's meaning.
using ::aidrl::fnv1a64;

/// Writes contents to path atomically, in the newest format version.
void write_checkpoint_file(const std::string &path, const CheckpointContents &contents);

/// Reads and checks a checkpoint file (magic, version, checksum, structure).
/// Throws DataError naming the file, IoError if it cannot be read.
CheckpointContents read_checkpoint_file(const std::string &path);

}  // namespace aidrl::detail
