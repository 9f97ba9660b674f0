/// @file io.hpp
/// File output that never leaves a half-written file behind, and the
/// checksum used by every aidrl binary file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace aidrl {

/// Writes data to path atomically: a temporary file in the same folder,
/// flushed to disk, then renamed over path. Throws IoError.
void write_file_atomic(const std::string &path, const std::string &data);

/// Reads a whole file. Throws IoError.
std::string read_file(const std::string &path);

/// CRC-32 (IEEE 802.3, as zlib) of a byte range, continuing from crc.
uint32_t crc32(const void *data, std::size_t size, uint32_t crc = 0);

/// Creates a folder and its parents; throws IoError.
void make_dirs(const std::string &path);

/// Formats a double for CSV: shortest text that reads back exactly.
std::string csv_number(double x);

}  // namespace aidrl
