// What every fuzz target here shares: the libFuzzer entry points and a
// scratch file for readers that only take a path.
//
// A target is one translation unit defining LLVMFuzzerTestOneInput (and, if
// it needs one-time setup, LLVMFuzzerInitialize). It is linked either with
// libFuzzer (clang, AIDRL_FUZZ=ON) to search for inputs, or with
// replay_main.cpp to run the saved corpus in any build.
//
// The contract each target checks: a reader given any bytes either returns
// a well-formed value or throws one of the core's documented error classes
// (aidrl::Error). Any other exception escapes the entry point, which
// terminates the process, and libFuzzer records the input as a crash; so do
// the sanitizers' reports and the targets' own invariant checks (FUZZ_CHECK).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size);
extern "C" int LLVMFuzzerInitialize(int *argc, char ***argv);

namespace aidrl::fuzz {

// Aborts with the failed condition: an invariant the reader promises does
// not hold for this input (libFuzzer saves it as crash-<sha1>).
#define FUZZ_CHECK(cond)                                                                     \
  do {                                                                                       \
    if (!(cond)) {                                                                           \
      std::fprintf(stderr, "%s:%d: fuzz invariant failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                          \
    }                                                                                        \
  } while (0)

// One regular file, private to this process, rewritten with each input and
// removed at exit. The readers under test take a path and refuse anything
// but a regular file, so a memfd or a pipe would not do.
class ScratchFile {
 public:
  // The file is named after the target ("aidrl-fuzz-<tag>-XXXXXX" in
  // $TMPDIR or /tmp).
  explicit ScratchFile(const char *tag);
  ~ScratchFile();
  ScratchFile(const ScratchFile &) = delete;
  ScratchFile &operator=(const ScratchFile &) = delete;

  // Replaces the file's contents with bytes; aborts if it cannot.
  void write(const void *bytes, std::size_t size);
  const std::string &path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace aidrl::fuzz
