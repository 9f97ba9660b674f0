/**
 * @file state_blob.hpp
 * Byte-level writing and bounds-checked reading of a learner plugin's state
 * blob, shared by every learner so that each checks its blobs the same way.
 *
 * A blob is: the learner's 8-byte magic (e.g. "AIDRLPPO"), uint32 format
 * version, uint32 zero, uint64 total length, the body, and a CRC-32 of
 * everything before it. Numbers are in the machine's byte order (a blob
 * moves between runs of the same build, not between platforms).
 */
#ifndef AIDRL_LEARNER_STATE_STATE_BLOB_HPP
#define AIDRL_LEARNER_STATE_STATE_BLOB_HPP

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace aidrl::learner_state {

/** Which learner's blob this is: its magic, the one format version this
 *  build writes and reads, and its name in messages ("PPO"). */
struct StateFormat {
  char magic[8];        ///< first 8 bytes of every blob
  uint32_t version;     ///< format version written and read
  const char *learner;  ///< "not a <learner> learner state"
};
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
BlobReader open_state_blob(const StateFormat &format, const void *blob, std::size_t len);

/** Writes the header for a blob of total_len bytes. */
void write_state_header(BlobWriter &w, const StateFormat &format, std::size_t total_len);

/** Appends the CRC-32 of the first w.size() bytes of out. */
void write_state_trailer(BlobWriter &w, const uint8_t *out);

/** The first "key=value" field where two canonical config texts
 *  ("key=value;key=value") differ, as "saved X, this learner Y"; "" when
 *  they are equal. For the message of a state saved with other settings. */
std::string first_difference(const std::string &saved, const std::string &ours);

}  // namespace aidrl::learner_state

#endif  // AIDRL_LEARNER_STATE_STATE_BLOB_HPP
