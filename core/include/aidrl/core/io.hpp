/// @file io.hpp
/// File output that never leaves a half-written file behind, and the
/// checksum used by every aidrl binary file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace aidrl {

/// Writes data to path atomically: a temporary file in the same folder,
/// flushed to disk, then renamed over path. Throws IoError. An existing
/// character device or FIFO (/dev/null, /dev/stdout, a pipe) is written
/// into instead: renaming over it would replace the device; a folder or
/// another special file is refused.
/// The temporary file is named ".<file name>.tmp.XXXXXX" (six letters or
/// digits); a process killed during the write leaves it behind.
void write_file_atomic(const std::string &path, const std::string &data);

/// Whether a file name is one of write_file_atomic's temporary names.
bool is_atomic_write_temp_name(const std::string &file_name);

/// Removes the temporary files that interrupted atomic writes left directly
/// in folder (not below it), and returns how many. Only safe while no other
/// process writes the folder, i.e. while holding its RunLock. Throws IoError.
std::size_t remove_interrupted_writes(const std::string &folder);

/// The bound on a text input a person writes (a manifest, an evaluation
/// CSV): far above any real one, low enough that a wrong path cannot make a
/// reader allocate without limit.
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{64} << 20;
/// The bound on a data file aidrl writes and reads back (a checkpoint of a
/// large network, a run's logs).
inline constexpr std::size_t kMaxDataFileBytes = std::size_t{1} << 30;

/// A whole file, or why it could not be read.
struct FileContents {
  bool ok = false;      ///< read completely
  std::string data;     ///< the bytes, when ok
  std::string problem;  ///< when not ok: "no such file", "is a FIFO, not a regular file", ...
};

/// Reads the regular file at path, of at most max_bytes, without blocking on
/// anything else: a FIFO, a device (/dev/zero, a terminal), a socket or a
/// folder is refused before a byte is read (the open is non-blocking, so a
/// FIFO without a writer cannot hang it), and so is a larger file. Never
/// throws for a file that cannot be read: it says why in problem, worded to
/// follow the path ("'x': is a FIFO, not a regular file").
FileContents read_regular_file(const std::string &path, std::size_t max_bytes);

/// read_regular_file(), throwing IoError "cannot read 'path': problem".
std::string read_file(const std::string &path, std::size_t max_bytes = kMaxDataFileBytes);

/// CRC-32 (IEEE 802.3, as zlib) of a byte range, continuing from crc.
uint32_t crc32(const void *data, std::size_t size, uint32_t crc = 0);

/// FNV-1a, 64 bits, of text: a short fingerprint (a manifest's in an
/// export, a setup record's in a checkpoint), not a cryptographic hash.
uint64_t fnv1a64(const std::string &text);

/// Creates a folder and its parents; throws IoError.
void make_dirs(const std::string &path);

/// Formats a double for CSV: shortest text that reads back exactly.
std::string csv_number(double x);

}  // namespace aidrl
