/// @file protobuf_writer.hpp
/// A protocol buffers wire-format encoder for the few message shapes the
/// ONNX export writes (varints, length-delimited fields, packed repeated
/// numbers). Written by hand because Debian has no C++ ONNX writer library,
/// and libprotobuf would need protoc and onnx.proto at build time for about
/// ten messages; the encoding itself is a page
/// (https://protobuf.dev/programming-guides/encoding/).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace aidrl {

/// One message being encoded; fields are appended in the order called.
/// A nested message is encoded on its own ProtoWriter and added whole, its
/// length known.
class ProtoWriter {
 public:
  /// A varint field (int32, int64, uint64, enum, bool); negative values
  /// take ten bytes, as protobuf encodes them.
  void varint(uint32_t field, int64_t value);
  /// A string or bytes field.
  void bytes(uint32_t field, const std::string &value);
  /// A nested message field.
  void message(uint32_t field, const ProtoWriter &sub);
  /// A repeated float field in packed form (little-endian fixed32).
  void packed_floats(uint32_t field, const std::vector<float> &values);
  /// A repeated int64 field in packed form.
  void packed_int64s(uint32_t field, const std::vector<int64_t> &values);
  /// A repeated int64 field unpacked (one varint field per value), as
  /// proto2 declares repeated numbers without [packed = true].
  void repeated_int64s(uint32_t field, const std::vector<int64_t> &values);

  /// Another message's fields appended to this one's (protobuf merges a
  /// concatenation: repeated fields keep their order).
  void append(const ProtoWriter &other) { out_ += other.out_; }

  const std::string &data() const { return out_; }

 private:
  void tag(uint32_t field, uint32_t wire_type);
  void raw_varint(uint64_t v);
  std::string out_;
};

}  // namespace aidrl
