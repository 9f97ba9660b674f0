// Runs saved inputs through a fuzz target without libFuzzer, so the seed
// corpus and every kept crash input are regression tests in any build:
//
//   fuzz_<target>_replay <file or folder>...
//
// A folder contributes its regular files, in name order. Fails when no
// input was found: a corpus that went missing must not pass.
#include "fuzz_target.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

namespace fs = std::filesystem;

// Targets without one-time setup do not define it.
extern "C" int LLVMFuzzerInitialize(int *argc, char ***argv) __attribute__((weak));

static std::vector<fs::path> inputs_in(const fs::path &arg) {
  std::vector<fs::path> files;
  if (fs::is_directory(arg)) {
    for (const fs::directory_entry &e : fs::directory_iterator(arg))
      if (e.is_regular_file()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
  } else if (fs::is_regular_file(arg)) {
    files.push_back(arg);
  } else {
    std::cerr << "replay: '" << arg.string() << "' is neither a file nor a folder\n";
    std::exit(2);
  }
  return files;
}

int main(int argc, char **argv) {
  if (LLVMFuzzerInitialize != nullptr) LLVMFuzzerInitialize(&argc, &argv);
  std::size_t replayed = 0;
  for (int i = 1; i < argc; ++i) {
    for (const fs::path &file : inputs_in(argv[i])) {
      std::ifstream in(file, std::ios::binary);
      if (!in) {
        std::cerr << "replay: cannot read " << file.string() << "\n";
        return 2;
      }
      const std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
      std::cout << "replay: " << file.string() << " (" << bytes.size() << " bytes)" << std::endl;
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size());
      ++replayed;
    }
  }
  if (replayed == 0) {
    std::cerr << "replay: no input files in the arguments; give the corpus folders\n";
    return 2;
  }
  std::cout << "replay: " << replayed << " inputs, no finding" << std::endl;
  return 0;
}
