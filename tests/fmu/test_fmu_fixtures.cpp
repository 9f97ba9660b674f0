/**
 * @file test_fmu_fixtures.cpp
 * The archives: each .fmu is a zip holding exactly what it should; and the
 * broken fixtures are broken the intended way (and only that way).
 */
#include "fmi_driver.hpp"
#include "test_fmus.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <string>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zip.h>

using namespace aidrl::test_fmus;

namespace {

/** The files (not folders) of a zip archive; throws if it is not one. */
std::set<std::string> entries(const std::string &path) {
  int error = 0;
  zip_t *z = zip_open(path.c_str(), ZIP_RDONLY, &error);
  if (z == nullptr)
    throw std::runtime_error(path + " is not a zip archive (libzip error " + std::to_string(error) + ")");
  std::set<std::string> names;
  for (zip_int64_t i = 0; i < zip_get_num_entries(z, 0); ++i) {
    const std::string name = zip_get_name(z, static_cast<zip_uint64_t>(i), 0);
    if (name.back() != '/') names.insert(name);
  }
  zip_close(z);
  return names;
}

/** One file of a zip archive as text. */
std::string read_entry(const std::string &path, const char *entry) {
  int error = 0;
  zip_t *z = zip_open(path.c_str(), ZIP_RDONLY, &error);
  REQUIRE(z != nullptr);
  zip_stat_t st;
  REQUIRE(zip_stat(z, entry, 0, &st) == 0);
  std::string text(static_cast<size_t>(st.size), '\0');
  zip_file_t *f = zip_fopen(z, entry, 0);
  REQUIRE(f != nullptr);
  CHECK(zip_fread(f, text.data(), st.size) == static_cast<zip_int64_t>(st.size));
  zip_fclose(f);
  zip_close(z);
  return text;
}

std::set<std::string> fmi2_fmu(const std::string &name) {
  return {"modelDescription.xml", "binaries/linux64/" + name + ".so"};
}

/** A co-simulation instance of a CS2 fixture, initialised; nullptr if instantiation failed. */
fmi2Component start_cs2(const Fmi2Api &f, const std::string &name, fmi2CallbackFunctions *cb) {
  fmi2Component c =
      f.instantiate("tank", fmi2CoSimulation, guid_of(name).c_str(), "", cb, fmi2False, fmi2False);
  if (c == nullptr) return nullptr;
  if (f.enter_initialization_mode(c) != fmi2OK || f.exit_initialization_mode(c) != fmi2OK) return nullptr;
  return c;
}

}  // namespace

TEST_CASE("each test FMU is a zip archive with exactly its files", "[fmu][archive]") {
  for (const char *name : {kDoubleTankCs2, kDoubleTankMe2, kOverflowTankMe2, "instantiate_fails",
                           "guid_mismatch", "dostep_error", "dostep_crash", "missing_symbol", "bad_xml"}) {
    INFO(name);
    CHECK(entries(fmu_path(name)) == fmi2_fmu(name));
  }
  CHECK(entries(fmu_path(kDoubleTankCs3)) ==
        std::set<std::string>{"modelDescription.xml", "binaries/x86_64-linux/double_tank_cs3.so"});
  CHECK(entries(fmu_path("version_mismatch")) ==
        std::set<std::string>{"modelDescription.xml", "binaries/x86_64-linux/version_mismatch.so"});
  CHECK(entries(fmu_path("no_model_description")) ==
        std::set<std::string>{"binaries/linux64/no_model_description.so"});
  CHECK(entries(fmu_path("no_linux_binary")) ==
        std::set<std::string>{"modelDescription.xml", "binaries/win64/no_linux_binary.dll"});
  CHECK(entries(fmu_path("no_binaries")) == std::set<std::string>{"modelDescription.xml"});
  CHECK(std::size(kBrokenFixtures) >= 8);
}

TEST_CASE("the model descriptions carry the fixture's identifier and GUID", "[fmu][archive]") {
  const std::string cs2 = read_entry(fmu_path(kDoubleTankCs2), "modelDescription.xml");
  CHECK(cs2.find("guid=\"{aidrl-test-fmu-double_tank_cs2}\"") != std::string::npos);
  CHECK(cs2.find("<CoSimulation modelIdentifier=\"double_tank_cs2\"") != std::string::npos);
  CHECK(cs2.find("stepSize=\"2\"") != std::string::npos);
  CHECK(cs2.find("@FMU_") == std::string::npos);
  const std::string me2 = read_entry(fmu_path(kDoubleTankMe2), "modelDescription.xml");
  CHECK(me2.find("<ModelExchange modelIdentifier=\"double_tank_me2\"/>") != std::string::npos);
  CHECK(me2.find("<CoSimulation") == std::string::npos);
  const std::string cs3 = read_entry(fmu_path(kDoubleTankCs3), "modelDescription.xml");
  CHECK(cs3.find("instantiationToken=\"{aidrl-test-fmu-double_tank_cs3}\"") != std::string::npos);
  const std::string bad = read_entry(fmu_path("bad_xml"), "modelDescription.xml");
  CHECK(bad.rfind("<?xml", 0) == 0);
  CHECK(bad.find("</fmiModelDescription>") == std::string::npos);  // truncated
  const std::string mismatch = read_entry(fmu_path("guid_mismatch"), "modelDescription.xml");
  CHECK(mismatch.find("guid=\"{not-the-guid-of-this-binary}\"") != std::string::npos);
}

TEST_CASE("instantiate_fails and guid_mismatch log an error and return NULL", "[fmu][fixture]") {
  for (const char *name : {"instantiate_fails", "guid_mismatch"}) {
    Binary binary(staged_binary(name, "linux64"));
    Fmi2Api f(binary);
    Environment env;
    fmi2CallbackFunctions cb = env.fmi2_callbacks();
    const std::string guid =
        std::string(name) == "guid_mismatch" ? "{not-the-guid-of-this-binary}" : guid_of(name);
    CHECK(f.instantiate("tank", fmi2CoSimulation, guid.c_str(), "", &cb, fmi2False, fmi2False) == nullptr);
    REQUIRE(env.log.size() == 1);
    CHECK(env.log[0].status == fmi2Error);
    CHECK(env.log[0].category == "logStatusError");
    CHECK(env.log[0].message.find(std::string(name) == "guid_mismatch"
                                      ? "GUID does not match"
                                      : "always fails") != std::string::npos);
  }
}

TEST_CASE("dostep_error fails its 4th step with a logStatusError message, and again after a reset",
          "[fmu][fixture]") {
  Binary binary(staged_binary("dostep_error", "linux64"));
  Fmi2Api f(binary);
  Environment env;
  fmi2CallbackFunctions cb = env.fmi2_callbacks();
  fmi2Component c = start_cs2(f, "dostep_error", &cb);
  REQUIRE(c != nullptr);
  for (int round = 0; round < 2; ++round) {
    for (int i = 0; i < 3; ++i) REQUIRE(f.do_step(c, 2.0 * i, 2.0, fmi2True) == fmi2OK);
    CHECK(f.do_step(c, 6.0, 2.0, fmi2True) == fmi2Error);
    REQUIRE(!env.log.empty());
    CHECK(env.log.back().category == "logStatusError");
    CHECK(env.log.back().message ==
          "fmi2DoStep: the solver failed at t = 6 (dostep_error.fmu fails after 3 steps)");
    REQUIRE(f.reset(c) == fmi2OK);
    REQUIRE((f.enter_initialization_mode(c) == fmi2OK && f.exit_initialization_mode(c) == fmi2OK));
  }
  f.free_instance(c);
}

TEST_CASE("dostep_crash dies of SIGSEGV in fmi2DoStep", "[fmu][fixture]") {
  Binary binary(staged_binary("dostep_crash", "linux64"));
  Fmi2Api f(binary);
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {  // the child only calls the FMU: no Catch2 in here
    // Dies of the signal itself, not in Catch2's or AddressSanitizer's
    // handler (which would exit with a status instead).
    signal(SIGSEGV, SIG_DFL);
    Environment env;
    fmi2CallbackFunctions cb = env.fmi2_callbacks();
    fmi2Component c = start_cs2(f, "dostep_crash", &cb);
    if (c == nullptr) _exit(3);
    f.do_step(c, 0.0, 2.0, fmi2True);
    _exit(0);  // survived: the fixture is not broken as it should be
  }
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  INFO("exit status " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1));
  REQUIRE(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGSEGV);
}

TEST_CASE(
    "missing_symbol and version_mismatch have the wrong exports, and only the fmi functions are exported",
    "[fmu][fixture]") {
  Binary missing(staged_binary("missing_symbol", "linux64"));
  CHECK(missing.find("fmi2DoStep") == nullptr);
  CHECK(missing.find("fmi2Instantiate") != nullptr);
  Binary mismatch(staged_binary("version_mismatch", "x86_64-linux"));
  CHECK(mismatch.find("fmi3InstantiateCoSimulation") == nullptr);
  CHECK(mismatch.find("fmi3GetVersion") == nullptr);
  CHECK(std::string(mismatch.get<fmi2GetVersionTYPE>("fmi2GetVersion")()) == "2.0");
  CHECK(read_entry(fmu_path("version_mismatch"), "modelDescription.xml").find("fmiVersion=\"3.0\"") !=
        std::string::npos);
  Binary cs2(staged_binary(kDoubleTankCs2, "linux64"));
  CHECK(cs2.find("fmi2DoStep") != nullptr);
  CHECK(cs2.find("fmu_model_compute") == nullptr);  // the model's hooks stay hidden
  CHECK(cs2.find("dt_integrate") == nullptr);
}
