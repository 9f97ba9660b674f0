/**
 * @file crc32.hpp
 * CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320), the checksum of
 * zlib and PNG: crc32("123456789") = 0xCBF43926.
 */
#ifndef AIDRL_LEARNER_STATE_CRC32_HPP
#define AIDRL_LEARNER_STATE_CRC32_HPP

#include <array>
#include <cstddef>
#include <cstdint>

namespace aidrl::learner_state {

namespace detail {
constexpr std::array<uint32_t, 256> make_crc32_table() {
  std::array<uint32_t, 256> table{};
  for (uint32_t i = 0; i < 256; ++i) {
    uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}
constexpr std::array<uint32_t, 256> kCrc32Table = make_crc32_table();
}  // namespace detail

/** CRC-32 of n bytes at data. */
inline uint32_t crc32(const void *data, std::size_t n) {
  const auto *p = static_cast<const uint8_t *>(data);
  uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) c = detail::kCrc32Table[(c ^ p[i]) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

}  // namespace aidrl::learner_state

#endif  // AIDRL_LEARNER_STATE_CRC32_HPP
