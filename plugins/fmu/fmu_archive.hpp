/**
 * @file fmu_archive.hpp
 * An .fmu archive unpacked once into a per-user cache, keyed by the hash
 * of its bytes: <cache>/<fnv1a64 hex>/. The FMU's shared library is later
 * dlopen'ed from there, so the cache folder must belong to the user and be
 * writable by nobody else; entries that would land outside the folder
 * (absolute names, "..": zip slip) are refused.
 */
#ifndef AIDRL_FMU_FMU_ARCHIVE_HPP
#define AIDRL_FMU_FMU_ARCHIVE_HPP

#include <cstdint>
#include <functional>
#include <string>

namespace aidrl::fmu {

/** An archive's unpacked folder and whether this call unpacked it. */
struct UnpackedFmu {
  std::string folder;   ///< absolute, no trailing '/'
  bool reused = false;  ///< true: it was in the cache already
};

/** FNV-1a (64 bit) of a file's bytes as 16 lower-case hex digits. Throws
 *  aidrl::sdk::Error (AIDRL_E_IO) when it cannot be read. */
std::string archive_hash(const std::string &path);

/** The cache folder when the manifest names none:
 *  ${XDG_CACHE_HOME:-$HOME/.cache}/aidrl/fmu. */
std::string default_cache_dir();

/** Creates folder (and its parents) 0700 if missing, then refuses it unless
 *  it is a folder owned by this user and not writable by group or others. */
void check_cache_folder(const std::string &folder);

/** Unpacks archive into cache_dir/<hash>/ (unless there already), through
 *  a temporary folder renamed into place so that no reader sees a half
 *  unpacked FMU. Throws aidrl::sdk::Error naming the archive and what to
 *  do. */
UnpackedFmu unpack_fmu(const std::string &archive, const std::string &cache_dir);

/** Whether an archive entry's name stays inside the folder it is unpacked
 *  into: relative, no "." or ".." component, no backslash, no NUL. */
bool safe_entry_name(const std::string &name);

}  // namespace aidrl::fmu

#endif  // AIDRL_FMU_FMU_ARCHIVE_HPP
