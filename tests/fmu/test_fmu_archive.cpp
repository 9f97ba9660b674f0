// The archive cache: unpacked once per archive hash and reused (the second
// open unpacks nothing), atomic, refused when others can write to it or it
// belongs to another user, and zip-slip entries refused.
#include "test_fmu_support.hpp"

#include "fmu_archive.hpp"

#include <aidrl/sdk/error.hpp>

#include <catch2/catch.hpp>
#include <zip.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

namespace fs = std::filesystem;
using aidrl::fmu::unpack_fmu;
using Catch::Matchers::Contains;

namespace {

/** A zip at path with the given entries (name, content). */
void write_zip(const std::string &path, const std::vector<std::pair<std::string, std::string>> &entries) {
  int error = 0;
  zip_t *z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
  REQUIRE(z != nullptr);
  for (const auto &[name, content] : entries) {
    zip_source_t *src = zip_source_buffer(z, content.data(), content.size(), 0);
    REQUIRE(src != nullptr);
    REQUIRE(zip_file_add(z, name.c_str(), src, ZIP_FL_ENC_UTF_8) >= 0);
  }
  REQUIRE(zip_close(z) == 0);
}

std::string error_of(const std::function<void()> &f) {
  try {
    f();
  } catch (const aidrl::sdk::Error &e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("an archive is unpacked once into <cache>/<hash> and then reused", "[fmu][cache]") {
  aidrl_test::TempDir cache("fmu-cache");
  const std::string archive = fmu_test::fmu("double_tank_cs2");
  const auto first = unpack_fmu(archive, cache.path());
  CHECK_FALSE(first.reused);
  CHECK(first.folder == cache.path() + "/" + aidrl::fmu::archive_hash(archive));
  CHECK(fs::exists(first.folder + "/modelDescription.xml"));
  CHECK(fs::exists(first.folder + "/binaries/linux64/double_tank_cs2.so"));
  struct stat st;
  REQUIRE(::stat(first.folder.c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0700);
  const auto written = fs::last_write_time(first.folder + "/modelDescription.xml");
  const auto second = unpack_fmu(archive, cache.path());
  CHECK(second.reused);
  CHECK(second.folder == first.folder);
  CHECK(fs::last_write_time(second.folder + "/modelDescription.xml") == written);
  // No temporary folder is left behind.
  int entries = 0;
  for (const auto &e : fs::directory_iterator(cache.path()))
    entries += e.path().filename().string()[0] != '.';
  CHECK(entries == 1);
}

TEST_CASE("the plugin logs whether it unpacked or reused the archive", "[fmu][cache]") {
  fmu_test::FmuHost f("double_tank_cs2");
  {
    fmu_test::Plant first(f.host);
    REQUIRE(first.ok());
  }
  CHECK(f.host.log().contains("unpacked '" + fmu_test::fmu("double_tank_cs2") + "'"));
  f.host.log().clear();
  fmu_test::Plant second(f.host);
  REQUIRE(second.ok());
  CHECK(f.host.log().contains("using the cached FMU"));
  CHECK_FALSE(f.host.log().contains("unpacked '"));
}

TEST_CASE("a cache folder others can write to, or of another user, is refused", "[fmu][cache]") {
  aidrl_test::TempDir cache("fmu-cache");
  const std::string archive = fmu_test::fmu("double_tank_cs2");
  REQUIRE(::chmod(cache.path().c_str(), 0777) == 0);
  CHECK_THAT(error_of([&] { unpack_fmu(archive, cache.path()); }),
             Contains("is writable by group or others") && Contains("chmod go-w"));
  REQUIRE(::chmod(cache.path().c_str(), 0700) == 0);
  const auto unpacked = unpack_fmu(archive, cache.path());
  // The archive's own folder is checked too when it is reused.
  REQUIRE(::chmod(unpacked.folder.c_str(), 0775) == 0);
  CHECK_THAT(error_of([&] { unpack_fmu(archive, cache.path()); }),
             Contains("is writable by group or others"));
  REQUIRE(::chmod(unpacked.folder.c_str(), 0700) == 0);
  if (::geteuid() == 0) {  // only root can give a folder away
    REQUIRE(::chown(cache.path().c_str(), 65534, 65534) == 0);
    CHECK_THAT(error_of([&] { unpack_fmu(archive, cache.path()); }), Contains("belongs to another user"));
    REQUIRE(::chown(cache.path().c_str(), 0, 0) == 0);
  }
  // Through the plugin: the error reaches create's message.
  fmu_test::FmuHost f("double_tank_cs2");
  REQUIRE(::chmod(f.cache.path().c_str(), 0757) == 0);
  fmu_test::Plant p(f.host);
  REQUIRE_FALSE(p.ok());
  CHECK_THAT(p.create_error(), Contains("writable by group or others"));
}

TEST_CASE("entries that would leave the folder are refused (zip slip)", "[fmu][cache]") {
  using aidrl::fmu::safe_entry_name;
  CHECK(safe_entry_name("modelDescription.xml"));
  CHECK(safe_entry_name("binaries/linux64/x.so"));
  CHECK(safe_entry_name("resources/"));
  CHECK_FALSE(safe_entry_name("../evil.so"));
  CHECK_FALSE(safe_entry_name("binaries/../../evil.so"));
  CHECK_FALSE(safe_entry_name("/etc/passwd"));
  CHECK_FALSE(safe_entry_name("a\\..\\b"));
  CHECK_FALSE(safe_entry_name("a//b"));
  CHECK_FALSE(safe_entry_name("./a"));
  CHECK_FALSE(safe_entry_name(""));

  aidrl_test::TempDir dir("fmu-zip");
  aidrl_test::TempDir cache("fmu-cache");
  const std::string archive = dir.file("slip.fmu");
  write_zip(archive, {{"modelDescription.xml", "<fmiModelDescription/>"}, {"../outside.txt", "gotcha"}});
  CHECK_THAT(error_of([&] { unpack_fmu(archive, cache.path()); }),
             Contains("has an entry named '../outside.txt'") && Contains("refused"));
  CHECK_FALSE(fs::exists(fs::path(cache.path()).parent_path() / "outside.txt"));
  // Nothing half unpacked stays in the cache.
  CHECK(fs::is_empty(cache.path()));
}

TEST_CASE("a file that is not a zip archive is refused", "[fmu][cache]") {
  aidrl_test::TempDir dir("fmu-zip");
  aidrl_test::TempDir cache("fmu-cache");
  { std::ofstream(dir.file("text.fmu")) << "not a zip"; }
  CHECK_THAT(error_of([&] { unpack_fmu(dir.file("text.fmu"), cache.path()); }),
             Contains("cannot open the FMU") && Contains("as a zip archive"));
}
