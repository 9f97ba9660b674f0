// Fuzz target: the checkpoint reader, through the two public ways a
// checkpoint is loaded into a session: load_learner_from_checkpoint
// (evaluate/simulate --checkpoint) and Trainer::resume (train --resume).
// The session (checkpoint_session.toml) is opened once.
//
// The input is a whole checkpoint file. Its trailing CRC-32 is recomputed
// before the file is written: otherwise nearly every mutation would stop
// at the checksum test and the parser behind it would never be reached.
#include "checkpoint_session.hpp"
#include "fuzz_target.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/trainer.hpp>

#include <cstring>
#include <string>

namespace {

std::unique_ptr<aidrl::Session> &session() {
  static std::unique_ptr<aidrl::Session> s;
  return s;
}

// The magic (8 bytes), the version (4) and the checksum (4) at least.
constexpr std::size_t kSmallestSealable = 16;

void seal(std::string &bytes) {
  if (bytes.size() < kSmallestSealable) return;
  const std::uint32_t crc = aidrl::crc32(bytes.data(), bytes.size() - 4);
  std::memcpy(&bytes[bytes.size() - 4], &crc, 4);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int *, char ***) {
  session() = aidrl::fuzz::open_checkpoint_session();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
  static aidrl::fuzz::ScratchFile file("checkpoint");
  std::string bytes(reinterpret_cast<const char *>(data), size);
  seal(bytes);
  file.write(bytes.data(), bytes.size());
  try {
    aidrl::load_learner_from_checkpoint(*session(), file.path());
  } catch (const aidrl::Error &) {
    // a reported error is the right answer to a bad checkpoint
  }
  try {
    aidrl::Trainer trainer(*session(), "");
    trainer.resume(file.path());
  } catch (const aidrl::Error &) {
  }
  return 0;
}
