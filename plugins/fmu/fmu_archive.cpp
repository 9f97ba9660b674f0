/**
 * @file fmu_archive.cpp
 * Hashing, the cache folder's checks and the libzip unpacking of an .fmu.
 */
#include "fmu_archive.hpp"

#include <aidrl/sdk/error.hpp>

#include <zip.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

namespace fs = std::filesystem;
using aidrl::sdk::Error;

namespace aidrl::fmu {
namespace {

/** Largest total of unpacked bytes accepted (a zip bomb stops here). */
constexpr uint64_t kMaxUnpackedBytes = uint64_t{4} << 30;

std::string errno_text() { return std::strerror(errno); }

struct ZipCloser {
  void operator()(zip_t *z) const { zip_discard(z); }
};
using ZipHandle = std::unique_ptr<zip_t, ZipCloser>;
struct ZipFileCloser {
  void operator()(zip_file_t *f) const { zip_fclose(f); }
};

ZipHandle open_zip(const std::string &archive) {
  int code = 0;
  zip_t *z = zip_open(archive.c_str(), ZIP_RDONLY, &code);
  if (z != nullptr) return ZipHandle(z);
  zip_error_t error;
  zip_error_init_with_code(&error, code);
  const std::string why = zip_error_strerror(&error);
  zip_error_fini(&error);
  throw Error(AIDRL_E_FORMAT, "cannot open the FMU '" + archive + "' as a zip archive: " + why +
                                  "; an .fmu is a zip file (re-export it, or check the path)");
}

/** Up to five entry names, for "found: ..." in messages. */
std::string some_entries(zip_t *z) {
  std::string list;
  const zip_int64_t n = zip_get_num_entries(z, 0);
  for (zip_int64_t i = 0; i < n && i < 5; ++i) {
    const char *name = zip_get_name(z, static_cast<zip_uint64_t>(i), 0);
    list += (i == 0 ? "" : ", ") + std::string(name != nullptr ? name : "?");
  }
  if (n > 5) list += ", ...";
  return n == 0 ? "nothing" : list;
}

void require_model_description(zip_t *z, const std::string &archive) {
  if (zip_name_locate(z, "modelDescription.xml", 0) >= 0) return;
  throw Error(AIDRL_E_FORMAT,
              "the FMU '" + archive +
                  "' has no modelDescription.xml at its top level (found: " + some_entries(z) +
                  "); an FMU is a zip archive with modelDescription.xml at its root: re-export it");
}

void write_entry(zip_t *z, zip_uint64_t index, const fs::path &target, uint64_t &total,
                 const std::string &archive) {
  std::unique_ptr<zip_file_t, ZipFileCloser> in(zip_fopen_index(z, index, 0));
  if (!in)
    throw Error(AIDRL_E_FORMAT,
                "cannot read '" + target.filename().string() + "' in '" + archive + "': " + zip_strerror(z));
  std::ofstream out(target, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(AIDRL_E_IO, "cannot write '" + target.string() + "': " + errno_text());
  std::vector<char> buf(1 << 16);
  for (;;) {
    const zip_int64_t got = zip_fread(in.get(), buf.data(), buf.size());
    if (got < 0) throw Error(AIDRL_E_FORMAT, "'" + archive + "' is corrupt: " + zip_file_strerror(in.get()));
    if (got == 0) break;
    total += static_cast<uint64_t>(got);
    if (total > kMaxUnpackedBytes)
      throw Error(AIDRL_E_FORMAT, "'" + archive + "' unpacks to more than 4 GiB; refused (not an FMU?)");
    out.write(buf.data(), got);
  }
  if (!out.flush()) throw Error(AIDRL_E_IO, "cannot write '" + target.string() + "': " + errno_text());
}

/** Unpacks every entry of z below folder (which exists, empty). */
void unpack_into(zip_t *z, const fs::path &folder, const std::string &archive) {
  uint64_t total = 0;
  const zip_int64_t n = zip_get_num_entries(z, 0);
  for (zip_int64_t i = 0; i < n; ++i) {
    const auto index = static_cast<zip_uint64_t>(i);
    const char *raw = zip_get_name(z, index, 0);
    const std::string name = raw != nullptr ? raw : "";
    if (!safe_entry_name(name))
      throw Error(AIDRL_E_FORMAT,
                  "the FMU '" + archive + "' has an entry named '" + name +
                      "', which would be written outside its folder (absolute, '..' or '\\'); "
                      "refused: the archive is broken or malicious");
    const fs::path target = folder / name;
    if (name.back() == '/') {
      fs::create_directories(target);
      continue;
    }
    fs::create_directories(target.parent_path());
    write_entry(z, index, target, total, archive);
  }
}

}  // namespace

std::string archive_hash(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(AIDRL_E_IO, "cannot read the FMU '" + path + "': " + errno_text() + "; check 'path'");
  uint64_t h = 14695981039346656037ull;
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buf[static_cast<std::size_t>(i)]);
      h *= 1099511628211ull;
    }
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

std::string default_cache_dir() {
  const char *xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg != nullptr && *xdg == '/') return std::string(xdg) + "/aidrl/fmu";
  const char *home = std::getenv("HOME");
  if (home == nullptr || *home != '/')
    throw Error(AIDRL_E_IO,
                "neither XDG_CACHE_HOME nor HOME is set to an absolute folder, so the FMU cache has "
                "no place; set cache_dir in [plant]");
  return std::string(home) + "/.cache/aidrl/fmu";
}

void check_cache_folder(const std::string &folder) {
  std::error_code ec;
  if (!fs::exists(folder, ec)) {
    fs::create_directories(folder, ec);
    if (ec) throw Error(AIDRL_E_IO, "cannot create the FMU cache folder '" + folder + "': " + ec.message());
    ::chmod(folder.c_str(), 0700);
  }
  struct stat st;
  if (::stat(folder.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw Error(AIDRL_E_IO,
                "the FMU cache '" + folder + "' is not a folder; set cache_dir to a folder of yours");
  if (st.st_uid != ::geteuid())
    throw Error(AIDRL_E_IO,
                "the FMU cache '" + folder +
                    "' belongs to another user; the shared libraries in it would run in this process: "
                    "set cache_dir to a folder of your own");
  if ((st.st_mode & (S_IWGRP | S_IWOTH)) != 0)
    throw Error(AIDRL_E_IO,
                "the FMU cache '" + folder +
                    "' is writable by group or others, who could replace the shared libraries loaded "
                    "from it: run chmod go-w '" +
                    folder + "', or set cache_dir elsewhere");
}

bool safe_entry_name(const std::string &name) {
  if (name.empty() || name.front() == '/' || name.find('\\') != std::string::npos ||
      name.find('\0') != std::string::npos)
    return false;
  std::size_t start = 0;
  while (start <= name.size()) {
    std::size_t end = name.find('/', start);
    if (end == std::string::npos) end = name.size();
    const std::string part = name.substr(start, end - start);
    if (part == ".." || part == ".") return false;
    if (part.empty() && end != name.size()) return false;  // "a//b"
    start = end + 1;
  }
  return true;
}

UnpackedFmu unpack_fmu(const std::string &archive, const std::string &cache_dir) {
  const std::string hash = archive_hash(archive);
  check_cache_folder(cache_dir);
  const fs::path folder = fs::path(cache_dir) / hash;
  std::error_code ec;
  if (fs::is_directory(folder, ec)) {
    check_cache_folder(folder.string());
    if (!fs::exists(folder / "modelDescription.xml"))
      throw Error(AIDRL_E_IO, "the cached FMU '" + folder.string() +
                                  "' has no modelDescription.xml (changed by hand?); remove that folder");
    return {folder.string(), true};
  }
  const ZipHandle zip = open_zip(archive);
  require_model_description(zip.get(), archive);
  std::string temp = (fs::path(cache_dir) / (".unpack-" + hash + "-XXXXXX")).string();
  if (::mkdtemp(&temp[0]) == nullptr)
    throw Error(AIDRL_E_IO, "cannot create a folder in the FMU cache '" + cache_dir + "': " + errno_text());
  try {
    unpack_into(zip.get(), temp, archive);
  } catch (...) {
    fs::remove_all(temp, ec);
    throw;
  }
  if (::rename(temp.c_str(), folder.c_str()) != 0) {
    const int why = errno;
    fs::remove_all(temp, ec);
    // Another process unpacked the same archive first: use its copy.
    if ((why == EEXIST || why == ENOTEMPTY) && fs::is_directory(folder, ec)) return {folder.string(), true};
    throw Error(AIDRL_E_IO,
                "cannot move the unpacked FMU into '" + folder.string() + "': " + std::strerror(why));
  }
  return {folder.string(), false};
}

}  // namespace aidrl::fmu
