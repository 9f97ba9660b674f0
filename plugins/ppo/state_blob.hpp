/**
 * @file state_blob.hpp
 * Byte-level writing and bounds-checked reading of the learner's state blob.
 *
 * A blob is: 8-byte magic "AIDRLPPO", uint32 format version, uint32 zero,
 * uint64 total length, the body, and a CRC-32 of everything before it.
 * Numbers are in the machine's byte order (a blob moves between runs of
 * the same build, not between platforms).
 */
#ifndef AIDRL_PPO_STATE_BLOB_HPP
#define AIDRL_PPO_STATE_BLOB_HPP

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace aidrl::ppo {

/** The blob's magic bytes. */
constexpr char kStateMagic[8] = {'A', 'I', 'D', 'R', 'L', 'P', 'P', 'O'};
/** The format version this build writes and reads. */
constexpr uint32_t kStateFormatVersion = 1;
/** Bytes before the body: magic, version, reserved, total length. */
constexpr std::size_t kStateHeaderBytes = 24;
/** Bytes after the body: the CRC-32. */
constexpr std::size_t kStateTrailerBytes = 4;

/** Appends raw values to a buffer, or only counts them (out == NULL). */
class BlobWriter {
 public:
  /** Writes to out (which must be large enough) or counts if NULL. */
  explicit BlobWriter(uint8_t *out = nullptr) : out_(out) {}
  /** n raw bytes. */
  void bytes(const void *p, std::size_t n) {
    if (out_ != nullptr && n > 0) std::memcpy(out_ + size_, p, n);
    size_ += n;
  }
  /** One trivially copyable value. */
  template <class T>
  void value(const T &v) {
    bytes(&v, sizeof v);
  }
  /** n values. */
  template <class T>
  void values(const T *p, std::size_t n) {
    bytes(p, n * sizeof(T));
  }
  /** A uint32 length and the characters. */
  void text(const std::string &s) {
    value(static_cast<uint32_t>(s.size()));
    bytes(s.data(), s.size());
  }
  /** Bytes written (or counted) so far. */
  std::size_t size() const { return size_; }

 private:
  uint8_t *out_;
  std::size_t size_ = 0;
};

/** Reads values back; every read past the end throws
 *  aidrl::sdk::Error(AIDRL_E_FORMAT). */
class BlobReader {
 public:
  /** Reads n bytes at p. */
  BlobReader(const uint8_t *p, std::size_t n) : p_(p), n_(n) {}
  /** n raw bytes into out. */
  void bytes(void *out, std::size_t n);
  /** One value. */
  template <class T>
  T value() {
    T v;
    bytes(&v, sizeof v);
    return v;
  }
  /** count values into a vector, after checking that they fit. */
  template <class T>
  std::vector<T> values(std::size_t count) {
    check(count, sizeof(T));
    std::vector<T> v(count);
    bytes(v.data(), count * sizeof(T));
    return v;
  }
  /** A string written by BlobWriter::text(). */
  std::string text();
  /** Bytes not read yet. */
  std::size_t remaining() const { return n_ - pos_; }

 private:
  void check(std::size_t count, std::size_t size) const;
  const uint8_t *p_;
  std::size_t n_, pos_ = 0;
};

/** Checks magic, version, length and checksum of a whole blob and returns a
 *  reader over its body. Throws Error with AIDRL_E_FORMAT (malformed,
 *  truncated, corrupt) or AIDRL_E_VERSION (another format version). */
BlobReader open_state_blob(const void *blob, std::size_t len);

/** Writes the header for a blob of total_len bytes. */
void write_state_header(BlobWriter &w, std::size_t total_len);

/** Appends the CRC-32 of the first w.size() bytes of out. */
void write_state_trailer(BlobWriter &w, const uint8_t *out);

}  // namespace aidrl::ppo

#endif  // AIDRL_PPO_STATE_BLOB_HPP
