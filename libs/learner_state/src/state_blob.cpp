#include "learner_state/state_blob.hpp"

#include <aidrl/sdk/error.hpp>

#include <algorithm>

#include "learner_state/crc32.hpp"

namespace aidrl::learner_state {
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

BlobReader open_state_blob(const StateFormat &format, const void *blob, std::size_t len) {
  const auto *p = static_cast<const uint8_t *>(blob);
  if (len < kStateHeaderBytes + kStateTrailerBytes)
    malformed("the state is truncated: " + std::to_string(len) + " bytes is shorter than any " +
              format.learner + " state");
  if (std::memcmp(p, format.magic, sizeof format.magic) != 0)
    malformed(std::string("not a ") + format.learner + " learner state (bad magic)");
  uint32_t version = 0;
  std::memcpy(&version, p + 8, sizeof version);
  if (version != format.version)
    throw sdk::Error(AIDRL_E_VERSION, "the state has format version " + std::to_string(version) +
                                          ", this build reads version " + std::to_string(format.version) +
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

void write_state_header(BlobWriter &w, const StateFormat &format, std::size_t total_len) {
  w.bytes(format.magic, sizeof format.magic);
  w.value(format.version);
  w.value(uint32_t{0});
  w.value(static_cast<uint64_t>(total_len));
}

std::string first_difference(const std::string &saved, const std::string &ours) {
  std::size_t a = 0, b = 0;
  while (a < saved.size() || b < ours.size()) {
    // Past the end of the shorter text its fields read as empty.
    a = std::min(a, saved.size());
    b = std::min(b, ours.size());
    const std::size_t ea = std::min(saved.find(';', a), saved.size());
    const std::size_t eb = std::min(ours.find(';', b), ours.size());
    const std::string fa = saved.substr(a, ea - a), fb = ours.substr(b, eb - b);
    if (fa != fb)
      return "saved " + (fa.empty() ? "(nothing)" : fa) + ", this learner " + (fb.empty() ? "(nothing)" : fb);
    a = ea + 1;
    b = eb + 1;
  }
  return "";
}

void write_state_trailer(BlobWriter &w, const uint8_t *out) {
  const uint32_t crc = out != nullptr ? crc32(out, w.size()) : 0u;
  w.value(crc);
}

}  // namespace aidrl::learner_state
