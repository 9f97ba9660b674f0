#include "state_blob.hpp"

#include <aidrl/sdk/error.hpp>

#include "crc32.hpp"

namespace aidrl::ppo {
namespace {

[[noreturn]] void malformed(const std::string &what) { throw sdk::Error(AIDRL_E_FORMAT, what); }

}  // namespace

void BlobReader::check(std::size_t count, std::size_t size) const {
  if (size != 0 && count > remaining() / size)
    malformed("the state is truncated: a field runs past the end of the blob");
}

void BlobReader::bytes(void *out, std::size_t n) {
  check(n, 1);
  if (n > 0) std::memcpy(out, p_ + pos_, n);
  pos_ += n;
}

std::string BlobReader::text() {
  const auto n = value<uint32_t>();
  check(n, 1);
  std::string s(reinterpret_cast<const char *>(p_ + pos_), n);
  pos_ += n;
  return s;
}

BlobReader open_state_blob(const void *blob, std::size_t len) {
  const auto *p = static_cast<const uint8_t *>(blob);
  if (len < kStateHeaderBytes + kStateTrailerBytes)
    malformed("the state is truncated: " + std::to_string(len) + " bytes is shorter than any PPO state");
  if (std::memcmp(p, kStateMagic, sizeof kStateMagic) != 0) malformed("not a PPO learner state (bad magic)");
  uint32_t version = 0;
  std::memcpy(&version, p + 8, sizeof version);
  if (version != kStateFormatVersion)
    throw sdk::Error(AIDRL_E_VERSION, "the state has format version " + std::to_string(version) +
                                          ", this build reads version " +
                                          std::to_string(kStateFormatVersion) +
                                          "; load it with the build that saved it");
  uint64_t total = 0;
  std::memcpy(&total, p + 16, sizeof total);
  if (total != len)
    malformed("the state has length " + std::to_string(len) + " bytes, its header says " +
              std::to_string(total) + " (truncated or padded)");
  uint32_t stored = 0;
  std::memcpy(&stored, p + len - kStateTrailerBytes, sizeof stored);
  if (crc32(p, len - kStateTrailerBytes) != stored) malformed("checksum mismatch: the state is corrupt");
  return BlobReader(p + kStateHeaderBytes, len - kStateHeaderBytes - kStateTrailerBytes);
}

void write_state_header(BlobWriter &w, std::size_t total_len) {
  w.bytes(kStateMagic, sizeof kStateMagic);
  w.value(kStateFormatVersion);
  w.value(uint32_t{0});
  w.value(static_cast<uint64_t>(total_len));
}

void write_state_trailer(BlobWriter &w, const uint8_t *out) {
  const uint32_t crc = out != nullptr ? crc32(out, w.size()) : 0u;
  w.value(crc);
}

}  // namespace aidrl::ppo
