/// @file c_export_build.hpp
/// Compiling a C export (controller_export.hpp, write_c_export) with the
/// system's C compiler and measuring what it costs a target: flash (the
/// object's section sizes) and stack (-fstack-usage). Used by
/// `aidrl export --verify` and the tests.
#pragma once

#include <cstdint>
#include <string>

namespace aidrl {

/// A compiled export and its measured costs.
struct CExportBuild {
  std::string shared_object;  ///< <work_dir>/<name>.so
  /// Flash of <name>.o, as binutils' `size` counts it (read from the ELF
  /// section headers here): text = allocated read-only sections (code,
  /// .rodata with the weights, .eh_frame), data = allocated writable ones
  /// with contents (.bss is neither).
  uint64_t text_bytes = 0, data_bytes = 0;
  /// An upper bound of the stack <name>_step needs: its own frame plus the
  /// frames of every function it can call that stayed out of line
  /// (-fstack-usage; static helpers the optimiser inlined are in its frame).
  uint64_t stack_bytes = 0;
  std::string compiler_output;  ///< what the compiler printed (warnings are errors, so usually "")
};

/// Compiles <dir>/<name>.c with the compiler in $CC (its words split on
/// spaces, e.g. "ccache gcc"), else "cc": -std=c99 -O3 -fPIC -Wall -Wextra
/// -pedantic -Werror -fstack-usage to <work_dir>/<name>.o, then -shared to
/// <work_dir>/<name>.so (-lm), and checks that it also compiles as C89
/// (-std=c89 -pedantic -Wall -Wextra -Werror). No shell is involved. Throws
/// Error with the compiler's output when a compile fails, and when no
/// compiler can be run (saying how to install one).
CExportBuild build_c_export(const std::string &dir, const std::string &name, const std::string &work_dir);

/// The same export compiled for this machine's CPU (-O3 -march=native) into
/// <work_dir>/<name>.native.so, for the step time a deployment that
/// compiles for its own target sees; returns its path.
std::string build_c_export_native(const std::string &dir, const std::string &name,
                                  const std::string &work_dir);

/// The allocated section sizes of an ELF object (64-bit little-endian), as
/// `size` reports them. Throws Error naming the file if it is not one.
struct ElfSizes {
  uint64_t text = 0, data = 0, bss = 0;
};
ElfSizes elf_section_sizes(const std::string &path);

}  // namespace aidrl
