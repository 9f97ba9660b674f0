/// @file protobuf_writer.cpp
/// The wire format of protobuf_writer.hpp.
#include "protobuf_writer.hpp"

#include <cstring>

namespace aidrl {

namespace {

// Wire types of the protobuf encoding.
constexpr uint32_t kWireVarint = 0;
constexpr uint32_t kWireLengthDelimited = 2;

}  // namespace

void ProtoWriter::raw_varint(uint64_t v) {
  while (v >= 0x80) {
    out_.push_back(static_cast<char>((v & 0x7F) | 0x80));
    v >>= 7;
  }
  out_.push_back(static_cast<char>(v));
}

void ProtoWriter::tag(uint32_t field, uint32_t wire_type) { raw_varint((uint64_t{field} << 3) | wire_type); }

void ProtoWriter::varint(uint32_t field, int64_t value) {
  tag(field, kWireVarint);
  raw_varint(static_cast<uint64_t>(value));
}

void ProtoWriter::bytes(uint32_t field, const std::string &value) {
  tag(field, kWireLengthDelimited);
  raw_varint(value.size());
  out_ += value;
}

void ProtoWriter::message(uint32_t field, const ProtoWriter &sub) { bytes(field, sub.out_); }

void ProtoWriter::packed_floats(uint32_t field, const std::vector<float> &values) {
  std::string body;
  body.reserve(values.size() * 4);
  for (float f : values) {
    uint32_t bits = 0;
    std::memcpy(&bits, &f, sizeof bits);
    // Little-endian whatever the host's order: the wire format says so.
    for (int b = 0; b < 4; ++b) body.push_back(static_cast<char>((bits >> (8 * b)) & 0xFF));
  }
  bytes(field, body);
}

void ProtoWriter::packed_int64s(uint32_t field, const std::vector<int64_t> &values) {
  ProtoWriter body;
  for (int64_t v : values) body.raw_varint(static_cast<uint64_t>(v));
  bytes(field, body.out_);
}

void ProtoWriter::repeated_int64s(uint32_t field, const std::vector<int64_t> &values) {
  for (int64_t v : values) varint(field, v);
}

}  // namespace aidrl
