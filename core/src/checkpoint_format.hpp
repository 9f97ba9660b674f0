// The checkpoint file: a small tagged binary format with a version and a
// CRC-32 over everything before it. Little-endian, as every machine aidrl
// targets; a file from a machine of the other byte order fails the magic.
#pragma once

#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace aidrl::detail {

inline constexpr char kCheckpointMagic[8] = {'A', 'I', 'D', 'R', 'L', 'C', 'K', '\0'};
// Version 2 appends the learner's setup record (what the state means);
// version 1 files, which lack it, are still read.
inline constexpr uint32_t kCheckpointVersion = 2;
inline constexpr uint32_t kOldestCheckpointVersion = 1;

class ByteWriter {
 public:
  void u32(uint32_t v) { raw(&v, sizeof v); }
  void u64(uint64_t v) { raw(&v, sizeof v); }
  void f64(double v) { raw(&v, sizeof v); }
  void str(const std::string &s) {
    u64(s.size());
    raw(s.data(), s.size());
  }
  void raw(const void *p, std::size_t n) { out_.append(static_cast<const char *>(p), n); }
  std::string finish() {
    const uint32_t crc = crc32(out_.data(), out_.size());
    u32(crc);
    return out_;
  }

 private:
  std::string out_;
};

class ByteReader {
 public:
  ByteReader(const std::string &data, std::string path) : data_(data), path_(std::move(path)) {}
  uint32_t u32() { return pod<uint32_t>(); }
  uint64_t u64() { return pod<uint64_t>(); }
  double f64() { return pod<double>(); }
  std::string str() {
    const uint64_t n = u64();
    need(n);
    std::string s = data_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  void expect_end() const {
    if (pos_ != data_.size()) corrupt("trailing bytes");
  }
  [[noreturn]] void corrupt(const std::string &what) const {
    throw DataError("checkpoint '" + path_ + "' is corrupt (" + what +
                    "); use another checkpoint or retrain");
  }

 private:
  template <class T>
  T pod() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  void need(uint64_t n) const {
    if (n > data_.size() - pos_) corrupt("truncated");
  }
  const std::string &data_;
  std::string path_;
  std::size_t pos_ = 0;
};

// Why data too short or without the magic is no checkpoint, for the message.
inline std::string not_a_checkpoint_reason(const std::string &data) {
  if (data.empty()) return "the file is empty";
  if (data.size() >= sizeof kCheckpointMagic &&
      std::memcmp(data.data(), kCheckpointMagic, sizeof kCheckpointMagic) == 0)
    return "it is truncated";
  return "it does not begin with the checkpoint signature AIDRLCK";
}

// Checks magic, version and checksum; returns the payload after the version
// without the checksum, and the version in *version_out.
inline std::string checked_payload(const std::string &data, const std::string &path, uint32_t *version_out) {
  if (data.size() < sizeof kCheckpointMagic + 8 ||
      std::memcmp(data.data(), kCheckpointMagic, sizeof kCheckpointMagic) != 0)
    throw DataError("'" + path + "' is not an aidrl checkpoint (" + not_a_checkpoint_reason(data) +
                    "); name a .ckpt file of a run folder (final.ckpt, checkpoints/latest.ckpt)");
  uint32_t version = 0;
  std::memcpy(&version, data.data() + sizeof kCheckpointMagic, sizeof version);
  if (version < kOldestCheckpointVersion || version > kCheckpointVersion)
    throw DataError("checkpoint '" + path + "' has format version " + std::to_string(version) +
                    ", this aidrl reads " + std::to_string(kOldestCheckpointVersion) + " to " +
                    std::to_string(kCheckpointVersion));
  uint32_t stored = 0;
  std::memcpy(&stored, data.data() + data.size() - 4, 4);
  if (crc32(data.data(), data.size() - 4) != stored)
    throw DataError("checkpoint '" + path +
                    "' is corrupt (checksum mismatch); use another checkpoint or retrain");
  *version_out = version;
  return data.substr(sizeof kCheckpointMagic + 4, data.size() - sizeof kCheckpointMagic - 8);
}

}  // namespace aidrl::detail
