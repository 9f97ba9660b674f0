/// @file c_build.cpp
/// build_c_export(): the C export compiled by the system's compiler, run
/// with posix_spawnp (no shell, so no quoting of paths), and its flash and
/// stack read from the object's ELF section headers and -fstack-usage.
#include <aidrl/core/c_export_build.hpp>
#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>

#include <elf.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

extern char **environ;

namespace aidrl {

namespace {

struct RunResult {
  int status = -1;  ///< exit code, -1 when it did not exit normally
  std::string output;
};

std::string joined(const std::vector<std::string> &argv) {
  std::string s;
  for (const std::string &a : argv) s += (s.empty() ? "" : " ") + a;
  return s;
}

// argv[0] found on PATH, stdin from /dev/null, stdout and stderr together.
RunResult run_program(const std::vector<std::string> &argv) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw IoError(std::string("cannot create a pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
  std::vector<char *> args;
  for (const std::string &a : argv) args.push_back(const_cast<char *>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int e = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (e != 0) {
    close(fds[0]);
    throw Error("cannot run the C compiler '" + argv[0] + "': " + std::strerror(e) +
                "; install one (apt-get install gcc) or name it in the environment variable CC");
  }
  RunResult r;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    r.output.append(buf, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::vector<std::string> compiler_words() {
  const char *cc = std::getenv("CC");
  std::vector<std::string> words;
  std::istringstream in(cc != nullptr ? cc : "");
  for (std::string w; in >> w;) words.push_back(w);
  if (words.empty()) words.push_back("cc");
  return words;
}

// Runs the compiler with args; throws Error with its output on failure.
std::string compile(const std::vector<std::string> &args, const std::string &what) {
  std::vector<std::string> argv = compiler_words();
  argv.insert(argv.end(), args.begin(), args.end());
  const RunResult r = run_program(argv);
  if (r.status != 0)
    throw Error(what + " failed (exit " + std::to_string(r.status) + ") with `" + joined(argv) + "`:\n" +
                r.output);
  return r.output;
}

// Function name -> frame bytes, from a -fstack-usage file
// ("file.c:12:6:name_step\t48\tstatic").
std::vector<std::pair<std::string, uint64_t>> stack_frames(const std::string &su_path) {
  std::vector<std::pair<std::string, uint64_t>> frames;
  std::istringstream in(read_file(su_path, kMaxTextFileBytes));
  for (std::string line; std::getline(in, line);) {
    const std::size_t tab = line.find('\t'), colon = line.rfind(':', tab);
    if (tab == std::string::npos || colon == std::string::npos) continue;
    frames.emplace_back(line.substr(colon + 1, tab - colon - 1),
                        std::strtoull(line.c_str() + tab + 1, nullptr, 10));
  }
  return frames;
}

// name_step's frame plus every other out-of-line function except the
// interface functions name_step never calls.
uint64_t step_stack_bound(const std::string &su_path, const std::string &name) {
  const std::vector<std::string> outside = {name + "_init", name + "_reset", name + "_state_size",
                                            name + "_dimensions", name + "_metadata"};
  uint64_t total = 0;
  bool found = false;
  for (const auto &[function, bytes] : stack_frames(su_path)) {
    if (function == name + "_step") found = true;
    bool skip = false;
    for (const std::string &o : outside) skip |= function == o;
    if (!skip) total += bytes;
  }
  if (!found)
    throw Error("'" + su_path + "' (the compiler's -fstack-usage) lists no function " + name +
                "_step: is the file a C export named '" + name + "'?");
  return total;
}

}  // namespace

ElfSizes elf_section_sizes(const std::string &path) {
  const std::string data = read_file(path, kMaxDataFileBytes);
  auto bad = [&](const std::string &why) { return Error("'" + path + "' is not an ELF object: " + why); };
  if (data.size() < sizeof(Elf64_Ehdr) || std::memcmp(data.data(), ELFMAG, SELFMAG) != 0)
    throw bad("no ELF magic number");
  if (data[EI_CLASS] != ELFCLASS64 || data[EI_DATA] != ELFDATA2LSB)
    throw bad("only 64-bit little-endian objects (this host's) are read");
  Elf64_Ehdr h;
  std::memcpy(&h, data.data(), sizeof h);
  if (h.e_shentsize != sizeof(Elf64_Shdr) || h.e_shoff > data.size() ||
      (data.size() - h.e_shoff) / sizeof(Elf64_Shdr) < h.e_shnum)
    throw bad("its section headers run past its end");
  ElfSizes sizes;
  for (std::size_t i = 0; i < h.e_shnum; ++i) {
    Elf64_Shdr s;
    std::memcpy(&s, data.data() + h.e_shoff + i * sizeof s, sizeof s);
    if (!(s.sh_flags & SHF_ALLOC)) continue;
    if (!(s.sh_flags & SHF_WRITE))
      sizes.text += s.sh_size;
    else if (s.sh_type == SHT_NOBITS)
      sizes.bss += s.sh_size;
    else
      sizes.data += s.sh_size;
  }
  return sizes;
}

CExportBuild build_c_export(const std::string &dir, const std::string &name, const std::string &work_dir) {
  const std::string source = dir + "/" + name + ".c", object = work_dir + "/" + name + ".o";
  CExportBuild b;
  b.shared_object = work_dir + "/" + name + ".so";
  b.compiler_output = compile({"-std=c99", "-O3", "-fPIC", "-Wall", "-Wextra", "-pedantic", "-Werror",
                               "-fstack-usage", "-c", source, "-o", object},
                              "compiling the C export '" + source + "' as C99");
  const std::string c89_object = work_dir + "/" + name + ".c89.o";
  b.compiler_output +=
      compile({"-std=c89", "-pedantic", "-Wall", "-Wextra", "-Werror", "-c", source, "-o", c89_object},
              "compiling the C export '" + source + "' as C89");
  std::remove(c89_object.c_str());
  b.compiler_output +=
      compile({"-shared", "-o", b.shared_object, object, "-lm"}, "linking the C export '" + object + "'");
  const ElfSizes sizes = elf_section_sizes(object);
  b.text_bytes = sizes.text;
  b.data_bytes = sizes.data;
  b.stack_bytes = step_stack_bound(work_dir + "/" + name + ".su", name);
  return b;
}

std::string build_c_export_native(const std::string &dir, const std::string &name,
                                  const std::string &work_dir) {
  const std::string source = dir + "/" + name + ".c", library = work_dir + "/" + name + ".native.so";
  compile({"-std=c99", "-O3", "-march=native", "-fPIC", "-shared", "-o", library, source, "-lm"},
          "compiling the C export '" + source + "' for this CPU");
  return library;
}

}  // namespace aidrl
