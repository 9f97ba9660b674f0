// The symbols a shared object exports, read from the file's dynamic symbol
// table (.dynsym) without loading it: no code of the file runs.
#pragma once

#include <string>
#include <vector>

namespace aidrl::check {

/// The names of the symbols the ELF shared object at path defines and
/// exports (global or weak binding, default or protected visibility), in
/// table order. Throws PluginError when the file cannot be read or is not a
/// 64-bit little-endian ELF shared object with a dynamic symbol table.
std::vector<std::string> exported_symbols(const std::string &path);

}  // namespace aidrl::check
