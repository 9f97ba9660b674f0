// build_c_export(): the compile flags, the measured flash and stack of a
// [64, 64] network's export, and each way a build fails.
#include "test_c_support.hpp"

#include <aidrl/core/c_export_build.hpp>
#include <aidrl/core/controller_export.hpp>
#include <aidrl/core/errors.hpp>

#include <support/files.hpp>

#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>

using namespace aidrl;
using namespace c_export_test;
using Catch::Matchers::Contains;

namespace {

void write(const std::string &path, const std::string &text) { std::ofstream(path) << text; }

// Sets CC for a scope.
class CcGuard {
 public:
  explicit CcGuard(const char *value) {
    const char *old = std::getenv("CC");
    had_ = old != nullptr;
    if (had_) old_ = old;
    setenv("CC", value, 1);
  }
  ~CcGuard() { had_ ? setenv("CC", old_.c_str(), 1) : unsetenv("CC"); }

 private:
  bool had_ = false;
  std::string old_;
};

}  // namespace

TEST_CASE("a [64, 64] network's export: flash and stack", "[c_export][measure]") {
  aidrl_test::TempDir dir("c-build-64");
  ControllerModel m = tank_model();
  m.prior = pi_law(AntiWindupScheme::Conditional);
  observe_states_and_setpoint(m, true);
  m.policy = random_policy(4, {64, 64}, 1, LayerActivation::Tanh, LayerActivation::Identity, 11);
  write_c_export(m, dir.path(), "aidrl_controller");
  const CExportBuild b = build_c_export(dir.path(), "aidrl_controller", dir.path());
  const uint64_t weight_bytes = 4 * ((4 * 64 + 64) + (64 * 64 + 64) + (64 + 1));
  std::printf("c export [64, 64]: text %llu bytes (weights %llu), data %llu bytes, stack bound %llu bytes\n",
              static_cast<unsigned long long>(b.text_bytes), static_cast<unsigned long long>(weight_bytes),
              static_cast<unsigned long long>(b.data_bytes), static_cast<unsigned long long>(b.stack_bytes));
  CHECK(b.shared_object == dir.file("aidrl_controller.so"));
  CHECK(b.text_bytes > weight_bytes);
  CHECK(b.text_bytes < weight_bytes + 8192);
  CHECK(b.data_bytes == 0);  // nothing writable: no static that changes
  // At -O3 the compiler keeps part of a 64-wide hidden layer in vector
  // registers, so the frames can be smaller than the two buffers' 512
  // bytes; -fstack-usage gives what they are.
  CHECK(b.stack_bytes >= 64 * 4);
  CHECK(b.stack_bytes < 4096);
  CHECK(b.compiler_output.empty());
  CHECK(max_difference(m, b.shared_object, "aidrl_controller", 1500) < 1e-5);
}

TEST_CASE("no C compiler: the error says how to install one", "[c_export]") {
  aidrl_test::TempDir dir("c-build-nocc");
  ControllerModel m = tank_model();
  write_c_export(m, dir.path(), "aidrl_controller");
  CcGuard cc("/nonexistent/cc");
  CHECK_THROWS_WITH(
      build_c_export(dir.path(), "aidrl_controller", dir.path()),
      Contains("cannot run the C compiler '/nonexistent/cc'") && Contains("apt-get install gcc"));
}

TEST_CASE("a file that does not compile, as C99 or only as C89, fails with the compiler's output",
          "[c_export]") {
  aidrl_test::TempDir dir("c-build-broken");
  write(dir.file("broken.c"), "int broken_step(void) { return undeclared; }\n");
  CHECK_THROWS_WITH(build_c_export(dir.path(), "broken", dir.path()),
                    Contains("as C99 failed") && Contains("undeclared") && Contains("-Werror"));
  write(
      dir.file("modern.c"),
      "int modern_step(int n) {\n  int s = 0; // C99 comment\n  for (int i = 0; i < n; ++i) s += i;\n  return s;\n}\n");
  CHECK_THROWS_WITH(build_c_export(dir.path(), "modern", dir.path()), Contains("as C89 failed"));
}

TEST_CASE("a C file that is not the export named is refused by the stack measurement", "[c_export]") {
  aidrl_test::TempDir dir("c-build-other");
  write(dir.file("other.c"), "int other_function(int n) { return n + 1; }\n");
  CHECK_THROWS_WITH(build_c_export(dir.path(), "other", dir.path()),
                    Contains("lists no function other_step"));
}

TEST_CASE("elf_section_sizes refuses a file that is not an ELF object", "[c_export]") {
  aidrl_test::TempDir dir("c-build-elf");
  write(dir.file("text.o"),
        "not an object file, only text of some length to pass the header size check......");
  CHECK_THROWS_WITH(elf_section_sizes(dir.file("text.o")),
                    Contains("is not an ELF object: no ELF magic number"));
  CHECK_THROWS_AS(elf_section_sizes(dir.file("missing.o")), IoError);
}
