// Small pieces the messages and files depend on: "did you mean" matching,
// value formatting that reads back exactly, atomic writes and the CRC-32.
#include "test_support.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/evaluation.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/manifest.hpp>
#include <aidrl/core/params.hpp>

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

namespace fs = std::filesystem;
using namespace aidrl;
using namespace aidrl_test;

namespace {

ParamValue value_of(int32_t type, double number) {
  ParamValue v;
  v.type = type;
  v.number = number;
  return v;
}

// format_value's text read back by the manifest parser as [evaluation] seed
// (integer) or as a [task] number: what a resolved manifest does.
double read_back_real(const std::string &text) {
  const Manifest m = parse_manifest("[task]\naction_offset = " + text + "\n", ".");
  return m.resolve("task", task_schema(), {}).list("action_offset").at(0);  // one number: a list of one
}

std::string read_back_string(const std::string &text) {
  const Manifest m = parse_manifest("[evaluation]\nepisodes = " + text + "\n", ".");
  return m.resolve("evaluation", evaluation_schema(), {}).text("episodes");
}

}  // namespace

TEST_CASE("edit_distance is the Levenshtein distance", "[params]") {
  CHECK(edit_distance("kitten", "sitting") == 3);
  CHECK(edit_distance("", "abc") == 3);
  CHECK(edit_distance("abc", "") == 3);
  CHECK(edit_distance("kp", "kpp") == 1);
  CHECK(edit_distance("same", "same") == 0);
  CHECK(edit_distance("trainig", "training") == 1);
  CHECK(edit_distance("ab", "ba") == 2);  // no transpositions
}

TEST_CASE("closest_match suggests only close candidates", "[params]") {
  const std::vector<std::string> prior = {"kp", "u0", "clamp"};
  CHECK(closest_match("kpp", prior) == "kp");
  CHECK(closest_match("clmp", prior) == "clamp");
  CHECK(closest_match("xyz", prior).empty());
  CHECK(closest_match("anything", {}).empty());
  CHECK(closest_match("trainig", manifest_sections()) == "training");
  CHECK(closest_match("episode_step", {"episode_steps", "seed"}) == "episode_steps");
  // The allowance grows with the word: a third of its length, at least 2.
  CHECK(closest_match("learning_rat", {"learning_rate", "noise_std"}) == "learning_rate");
  CHECK(closest_match("lr", {"learning_rate"}).empty());
}

TEST_CASE("format_value of a real reads back to the same double", "[params]") {
  const double values[] = {0.1,    1.0 / 3.0, 0.0019,   981.0, -2.5e10, 1e-300,
                           5e-324, DBL_MAX,   -DBL_MIN, 0.0,   -0.0,    123456789.123456789,
                           2.0,    1e21,      3.0e-5};
  for (double x : values) {
    const std::string text = format_value(value_of(AIDRL_PARAM_REAL, x));
    INFO(text);
    CHECK(std::strtod(text.c_str(), nullptr) == x);
    const double back = read_back_real(text);
    CHECK(std::memcmp(&back, &x, sizeof x) == 0);             // bit for bit, the sign of zero too
    CHECK(text.find_first_of(".eEin") != std::string::npos);  // TOML reads it as a real
  }
  CHECK(format_value(value_of(AIDRL_PARAM_REAL, 2.0)) == "2.0");
  CHECK(format_value(value_of(AIDRL_PARAM_REAL, 0.1)) == "0.1");
  CHECK(std::isinf(read_back_real(format_value(value_of(AIDRL_PARAM_REAL, HUGE_VAL)))));
}

TEST_CASE("format_value of integers, booleans, strings and lists is TOML", "[params]") {
  CHECK(format_value(value_of(AIDRL_PARAM_INT, 200)) == "200");
  CHECK(format_value(value_of(AIDRL_PARAM_INT, -3)) == "-3");
  CHECK(format_value(value_of(AIDRL_PARAM_BOOL, 1)) == "true");
  CHECK(format_value(value_of(AIDRL_PARAM_BOOL, 0)) == "false");
  ParamValue list;
  list.type = AIDRL_PARAM_REAL_LIST;
  list.list = {1.5, 2.0, 0.1};
  CHECK(format_value(list) == "[1.5, 2.0, 0.1]");
  list.type = AIDRL_PARAM_INT_LIST;
  list.list = {128, 128};
  CHECK(format_value(list) == "[128, 128]");

  ParamValue s;
  s.type = AIDRL_PARAM_STRING;
  for (const std::string text : {"tanh", "", "a \"quoted\" word", "back\\slash", "C:\\data\\eval.csv"}) {
    s.text = text;
    INFO(format_value(s));
    CHECK(read_back_string(format_value(s)) == text);
  }
}

TEST_CASE("format_value of a string with control characters is still TOML", "[params]") {
  // A manifest may hold "\n" or "\t" in a string; the resolved manifest of
  // the run folder must parse again.
  ParamValue s;
  s.type = AIDRL_PARAM_STRING;
  for (const std::string text : {"two\nlines", "tab\there", "bell\x07"}) {
    s.text = text;
    INFO(format_value(s));
    std::string back;
    REQUIRE_NOTHROW(back = read_back_string(format_value(s)));
    CHECK(back == text);
  }
}

TEST_CASE("csv_number reads back exactly", "[io]") {
  for (double x : {0.1, 1.0 / 3.0, -371.651506397402, 1e-300, 5e-324, DBL_MAX, 0.0, 42.0}) {
    const std::string text = csv_number(x);
    INFO(text);
    CHECK(std::strtod(text.c_str(), nullptr) == x);
  }
  CHECK(csv_number(42.0) == "42");
  CHECK(csv_number(std::nan("")) == "nan");
}

TEST_CASE("crc32 is the IEEE/zlib CRC-32", "[io]") {
  CHECK(crc32("123456789", 9) == 0xCBF43926u);
  CHECK(crc32("", 0) == 0u);
  CHECK(crc32("a", 1) == 0xE8B7BE43u);
  // Continuing from a previous value equals one pass over the concatenation.
  CHECK(crc32("56789", 5, crc32("1234", 4)) == 0xCBF43926u);
}

TEST_CASE("write_file_atomic replaces a file in one step and leaves no temporary", "[io]") {
  TempDir dir;
  const std::string path = dir.file("out.csv");
  write_file_atomic(path, "old content\n");
  CHECK(read_file(path) == "old content\n");

  std::ifstream reader(path);  // opened before the replacement
  write_file_atomic(path, "new\n");
  CHECK(read_file(path) == "new\n");
  // A reader of the old file still sees the whole old file: the new one was
  // renamed over it, not rewritten in place.
  std::string old_line;
  std::getline(reader, old_line);
  CHECK(old_line == "old content");

  std::vector<std::string> names;
  for (const auto &e : fs::directory_iterator(dir.path())) names.push_back(e.path().filename().string());
  CHECK(names == std::vector<std::string>{"out.csv"});

  // An ordinary file's permissions (mkstemp alone would give 0600).
  const mode_t mask = ::umask(0);
  ::umask(mask);
  struct stat st {};
  REQUIRE(::stat(path.c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == (0666 & ~mask));
}

TEST_CASE("write_file_atomic into a missing folder is an IoError naming the file", "[io]") {
  TempDir dir;
  const std::string path = dir.file("no/such/folder/out.csv");
  REQUIRE_THROWS_AS(write_file_atomic(path, "x"), IoError);
  REQUIRE_THROWS_WITH(write_file_atomic(path, "x"), Catch::Contains(path));
  REQUIRE_THROWS_AS(read_file(dir.file("absent")), IoError);
  REQUIRE_THROWS_WITH(read_file(dir.file("absent")), Catch::Contains("no such file"));
}

TEST_CASE("write_file_atomic writes into a FIFO or device instead of replacing it", "[io]") {
  // Renaming a temporary over /dev/null as root turned it into a regular
  // file. A FIFO takes the same path as a character device; the test never
  // touches /dev/null itself, so a regression cannot break the machine.
  TempDir dir;
  const std::string fifo = dir.file("pipe");
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  REQUIRE(reader >= 0);
  write_file_atomic(fifo, "through the pipe\n");
  char got[64] = {};
  const ssize_t n = ::read(reader, got, sizeof got - 1);
  ::close(reader);
  CHECK(std::string(got, n > 0 ? static_cast<std::size_t>(n) : 0) == "through the pipe\n");
  struct stat st {};
  REQUIRE(::lstat(fifo.c_str(), &st) == 0);
  CHECK(S_ISFIFO(st.st_mode));
  std::vector<std::string> names;
  for (const auto &e : fs::directory_iterator(dir.path())) names.push_back(e.path().filename().string());
  CHECK(names == std::vector<std::string>{"pipe"});  // no temporary left
}

TEST_CASE("write_file_atomic refuses a folder as its target and leaves it as it was", "[io]") {
  TempDir dir;
  make_dirs(dir.file("out.csv"));
  REQUIRE_THROWS_AS(write_file_atomic(dir.file("out.csv"), "x"), IoError);
  REQUIRE_THROWS_WITH(write_file_atomic(dir.file("out.csv"), "x"),
                      Catch::Contains("'" + dir.file("out.csv") + "'") && Catch::Contains("is a directory"));
  CHECK(fs::is_directory(dir.file("out.csv")));
}

TEST_CASE("make_dirs creates parents and fails as IoError on a file in the way", "[io]") {
  TempDir dir;
  make_dirs(dir.file("a/b/c"));
  CHECK(fs::is_directory(dir.file("a/b/c")));
  write_text(dir.file("f"), "");
  REQUIRE_THROWS_AS(make_dirs(dir.file("f/sub")), IoError);
}
