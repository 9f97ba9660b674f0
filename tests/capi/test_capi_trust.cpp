// The C API opens sessions under the same plugin trust rules as the CLI
// (issue 10, findings 2 and 3): a manifest's folder is not searched unless
// its [plugins] path names it, and a plugin name is an identifier. The
// planted fixture is an aidrl_double_tank.so whose constructor writes the
// file named by AIDRL_TEST_MARKER.
#include "support.hpp"

#include <aidrl/aidrl.h>

#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;
using capi_test::errmsg;
using capi_test::TempDir;
using Catch::Contains;

namespace {

// A folder others can write, holding the planted plugin, as a shared
// scratch folder might.
struct PlantedFolder {
  TempDir dir, elsewhere;
  std::string marker = elsewhere.file("marker");
  PlantedFolder() {
    fs::copy_file(AIDRL_TEST_PLANTED_PLUGIN, dir.file("aidrl_double_tank.so"));
    REQUIRE(::chmod(dir.path().c_str(), 0777) == 0);
    REQUIRE(::setenv("AIDRL_TEST_MARKER", marker.c_str(), 1) == 0);
  }
  ~PlantedFolder() { ::unsetenv("AIDRL_TEST_MARKER"); }
};

}  // namespace

TEST_CASE("aidrl_open_text does not load a plugin planted in base_dir, it uses the built-in one",
          "[capi][trust]") {
  PlantedFolder w;
  uint64_t h = 0;
  const int32_t st = aidrl_open_text("[plant]\nplugin = \"double_tank\"\n", w.dir.path().c_str(), &h);
  INFO(errmsg(0));
  REQUIRE(st == AIDRL_OK);
  CHECK_FALSE(fs::exists(w.marker));
  CHECK(aidrl_close(h) == AIDRL_OK);
}

TEST_CASE("aidrl_open_text honours [plugins] path, and refuses the planted folder it names",
          "[capi][trust]") {
  PlantedFolder w;
  uint64_t h = 0;
  const int32_t st = aidrl_open_text("[plugins]\npath = [\".\"]\n\n[plant]\nplugin = \"double_tank\"\n",
                                     w.dir.path().c_str(), &h);
  CHECK(st == AIDRL_E_IO);
  CHECK(h == 0);
  CHECK_THAT(errmsg(0),
             Contains("refusing to load " + w.dir.file("aidrl_double_tank.so") + ": the folder " +
                      w.dir.path() + " is writable by others (mode 0777); chmod o-w " + w.dir.path()));
  CHECK_FALSE(fs::exists(w.marker));
}

TEST_CASE("aidrl_open_text refuses a plugin name that is not an identifier", "[capi][trust]") {
  uint64_t h = 0;
  const int32_t st = aidrl_open_text("[plant]\nplugin = \"../double_tank\"\n", "", &h);
  CHECK(st == AIDRL_E_IO);
  CHECK_THAT(errmsg(0), Contains("plugin name '../double_tank' is not an identifier"));
}
