#include "elf_symbols.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>

#include <elf.h>

#include <cstring>

namespace aidrl::check {

namespace {

// Plugins are a few MB; a bound keeps a wrong file from filling memory.
constexpr std::size_t kMaxElfBytes = std::size_t{512} << 20;

// A bounds-checked view of the file's bytes.
class Bytes {
 public:
  Bytes(const std::string &path, std::string data) : path_(path), data_(std::move(data)) {}
  template <class T>
  T at(std::size_t offset) const {
    if (offset > data_.size() || data_.size() - offset < sizeof(T))
      fail("is truncated (a table runs past its end)");
    T value;
    std::memcpy(&value, data_.data() + offset, sizeof(T));
    return value;
  }
  // The NUL-terminated string at offset in the string table [base, base + size).
  std::string text(std::size_t base, std::size_t size, std::size_t offset) const {
    if (base > data_.size() || size > data_.size() - base || offset >= size)
      fail("has a symbol name outside its string table");
    const char *start = data_.data() + base + offset;
    const void *nul = std::memchr(start, '\0', size - offset);
    if (nul == nullptr) fail("has an unterminated symbol name");
    return std::string(start, static_cast<const char *>(nul));
  }
  [[noreturn]] void fail(const std::string &what) const {
    throw PluginError("'" + path_ + "' is not an aidrl plugin: the file " + what);
  }
  std::size_t size() const { return data_.size(); }
  const std::string &data() const { return data_; }

 private:
  std::string path_;
  std::string data_;
};

Bytes read_elf(const std::string &path) {
  const FileContents file = read_regular_file(path, kMaxElfBytes);
  if (!file.ok) throw PluginError("cannot check '" + path + "': " + file.problem);
  Bytes bytes(path, file.data);
  if (bytes.size() < EI_NIDENT || std::memcmp(bytes.data().data(), ELFMAG, SELFMAG) != 0)
    bytes.fail("is not an ELF shared object (no ELF magic number)");
  if (bytes.data()[EI_CLASS] != ELFCLASS64 || bytes.data()[EI_DATA] != ELFDATA2LSB)
    bytes.fail("is not a 64-bit little-endian ELF object, as plugins for this host are");
  if (bytes.at<Elf64_Ehdr>(0).e_type != ET_DYN) bytes.fail("is an ELF object but not a shared object");
  return bytes;
}

// Whether a .dynsym entry is something the object offers to others.
bool is_export(const Elf64_Sym &sym) {
  if (sym.st_shndx == SHN_UNDEF) return false;  // imported, not exported
  const unsigned bind = ELF64_ST_BIND(sym.st_info);
  if (bind != STB_GLOBAL && bind != STB_WEAK && bind != STB_GNU_UNIQUE) return false;
  const unsigned visibility = ELF64_ST_VISIBILITY(sym.st_other);
  if (visibility != STV_DEFAULT && visibility != STV_PROTECTED) return false;
  // A named version node of a version script is an absolute symbol of value 0.
  return !(sym.st_shndx == SHN_ABS && sym.st_value == 0);
}

}  // namespace

std::vector<std::string> exported_symbols(const std::string &path) {
  const Bytes bytes = read_elf(path);
  const auto header = bytes.at<Elf64_Ehdr>(0);
  if (header.e_shoff == 0 || header.e_shentsize != sizeof(Elf64_Shdr))
    bytes.fail("has no section headers, so its dynamic symbol table cannot be read");
  for (std::size_t i = 0; i < header.e_shnum; ++i) {
    const auto section = bytes.at<Elf64_Shdr>(header.e_shoff + i * sizeof(Elf64_Shdr));
    if (section.sh_type != SHT_DYNSYM) continue;
    if (section.sh_link >= header.e_shnum || section.sh_entsize != sizeof(Elf64_Sym))
      bytes.fail("has a malformed dynamic symbol table");
    const auto strings = bytes.at<Elf64_Shdr>(header.e_shoff + section.sh_link * sizeof(Elf64_Shdr));
    std::vector<std::string> names;
    for (std::size_t k = 0; k < section.sh_size / sizeof(Elf64_Sym); ++k) {
      const auto sym = bytes.at<Elf64_Sym>(section.sh_offset + k * sizeof(Elf64_Sym));
      if (is_export(sym)) names.push_back(bytes.text(strings.sh_offset, strings.sh_size, sym.st_name));
    }
    return names;
  }
  bytes.fail("has no dynamic symbol table (.dynsym): it exports nothing");
}

}  // namespace aidrl::check
