// The boundary itself: versions, status text, handles that are zero, stale
// or closed, and how errors reach the caller (errmsg with a capacity).
#include "support.hpp"

#include <aidrl/aidrl.h>

#include <catch2/catch.hpp>

#include <cstring>
#include <string>

using capi_test::errmsg;
using capi_test::example;

TEST_CASE("versions: the library, the C API and the plugin ABI", "[capi]") {
  uint32_t major = 99, minor = 99, patch = 99;
  REQUIRE(aidrl_version(&major, &minor, &patch) == AIDRL_OK);
  CHECK(major == AIDRL_TEST_VERSION_MAJOR);
  CHECK(minor == AIDRL_TEST_VERSION_MINOR);
  CHECK(patch == AIDRL_TEST_VERSION_PATCH);
  uint32_t api_major = 0, api_minor = 99, abi_major = 0, abi_minor = 99;
  REQUIRE(aidrl_api_version(&api_major, &api_minor, &abi_major, &abi_minor) == AIDRL_OK);
  CHECK(api_major == AIDRL_C_API_MAJOR);
  CHECK(api_minor == AIDRL_C_API_MINOR);
  CHECK(api_major == 1);
  CHECK(api_minor == 2);  // 1.1: signal names, units and ranges; per-output figures. 1.2: the env
  CHECK(abi_major == 1);
  CHECK(abi_minor == 2);  // 1.2: describe_law, describe_policy
  CHECK(aidrl_version(nullptr, nullptr, nullptr) == AIDRL_OK);
}

TEST_CASE("status text names every code and never returns NULL", "[capi]") {
  const struct {
    int32_t code;
    const char *name;
  } codes[] = {{AIDRL_OK, "AIDRL_OK"},
               {AIDRL_INCOMPLETE, "AIDRL_INCOMPLETE"},
               {AIDRL_E_DISCARD, "AIDRL_E_DISCARD"},
               {AIDRL_E_INVALID_ARG, "AIDRL_E_INVALID_ARG"},
               {AIDRL_E_BAD_STATE, "AIDRL_E_BAD_STATE"},
               {AIDRL_E_UNSUPPORTED, "AIDRL_E_UNSUPPORTED"},
               {AIDRL_E_VERSION, "AIDRL_E_VERSION"},
               {AIDRL_E_IO, "AIDRL_E_IO"},
               {AIDRL_E_TIMEOUT, "AIDRL_E_TIMEOUT"},
               {AIDRL_E_NOMEM, "AIDRL_E_NOMEM"},
               {AIDRL_E_FORMAT, "AIDRL_E_FORMAT"},
               {AIDRL_E_INTERNAL, "AIDRL_E_INTERNAL"},
               {AIDRL_E_FATAL, "AIDRL_E_FATAL"},
               {AIDRL_E_INVALID_HANDLE, "AIDRL_E_INVALID_HANDLE"},
               {AIDRL_DONE, "AIDRL_DONE"},
               {AIDRL_STOPPED, "AIDRL_STOPPED"},
               {AIDRL_EMPTY, "AIDRL_EMPTY"}};
  for (const auto &c : codes) {
    INFO(c.name);
    REQUIRE(aidrl_status_text(c.code) != nullptr);
    CHECK(std::string(aidrl_status_text(c.code)).rfind(c.name, 0) == 0);
  }
  CHECK(std::string(aidrl_status_text(-77)).find("unknown") != std::string::npos);
  CHECK(std::string(aidrl_status_text(77)).find("unknown") != std::string::npos);
}

TEST_CASE("zero and stale handles give AIDRL_E_INVALID_HANDLE, never a crash", "[capi]") {
  CHECK(aidrl_close(0) == AIDRL_OK);  // like free(NULL)
  for (uint64_t h : {uint64_t{0}, uint64_t{123456789}, ~uint64_t{0}}) {
    INFO("handle " << h);
    double d = 0.0, x[2] = {0, 0}, y = 0, r = 1, u = 0;
    uint32_t n = 0;
    uint64_t s = 0;
    int32_t level = 0;
    char buf[16];
    CHECK(aidrl_train(h, 1000, &s) == AIDRL_E_INVALID_HANDLE);
    CHECK(aidrl_request_stop(h) == AIDRL_E_INVALID_HANDLE);
    CHECK(aidrl_progress(h, &s, &s, &s, &level, &d, &d) == AIDRL_E_INVALID_HANDLE);
    CHECK(aidrl_evaluate(h, &d, &d, &d, &d) == AIDRL_E_INVALID_HANDLE);
    CHECK(aidrl_evaluation_episodes(h, &d, &d, 1, &n) == AIDRL_E_INVALID_HANDLE);
    CHECK(aidrl_reset(h) == AIDRL_E_INVALID_HANDLE);
    CHECK(aidrl_control_step(h, x, 2, &y, 1, &r, 1, &u, 1) == AIDRL_E_INVALID_HANDLE);
    CHECK(aidrl_save(h, "/tmp/never.ckpt") == AIDRL_E_INVALID_HANDLE);
    CHECK(aidrl_load(h, "/tmp/never.ckpt") == AIDRL_E_INVALID_HANDLE);
    CHECK(aidrl_sizes(h, &n, &n, &n) == AIDRL_E_INVALID_HANDLE);
    CHECK(aidrl_sample_time(h, &d) == AIDRL_E_INVALID_HANDLE);
    CHECK(aidrl_input_bounds(h, 0, &d, &d) == AIDRL_E_INVALID_HANDLE);
    CHECK(aidrl_log_pop(h, &level, buf, sizeof buf, &n) == AIDRL_E_INVALID_HANDLE);
    CHECK(aidrl_set_log_level(h, AIDRL_LOG_DEBUG) == AIDRL_E_INVALID_HANDLE);
    CHECK(errmsg(h).find("aidrl_set_log_level: handle") == 0);
    int32_t code = 0;
    REQUIRE(aidrl_errcode(h, &code) == AIDRL_OK);
    CHECK(code == AIDRL_E_INVALID_HANDLE);
    CHECK(u == 0.0);
  }
  CHECK(aidrl_close(123456789) == AIDRL_E_INVALID_HANDLE);
  CHECK(errmsg(123456789).find("handle 123456789 is not open") != std::string::npos);
}

TEST_CASE("a closed handle stays invalid and is never reused", "[capi]") {
  uint64_t a = 0, b = 0;
  REQUIRE(aidrl_open_file(example("p_prior.toml").c_str(), &a) == AIDRL_OK);
  REQUIRE(a != 0);
  REQUIRE(aidrl_close(a) == AIDRL_OK);
  CHECK(aidrl_close(a) == AIDRL_E_INVALID_HANDLE);
  uint32_t n = 0;
  CHECK(aidrl_sizes(a, &n, &n, &n) == AIDRL_E_INVALID_HANDLE);
  REQUIRE(aidrl_open_file(example("p_prior.toml").c_str(), &b) == AIDRL_OK);
  CHECK(b != a);
  CHECK(aidrl_sizes(a, &n, &n, &n) == AIDRL_E_INVALID_HANDLE);
  CHECK(aidrl_close(b) == AIDRL_OK);
}

TEST_CASE("a failed open returns handle 0 and its message on the thread", "[capi]") {
  uint64_t h = 77;
  SECTION("missing file") {
    CHECK(aidrl_open_file("/nonexistent/manifest.toml", &h) < 0);
    CHECK(h == 0);
    CHECK(errmsg(0).find("/nonexistent/manifest.toml") != std::string::npos);
    CHECK(errmsg(0).rfind("aidrl_open_file: ", 0) == 0);
  }
  SECTION("a typo in a key names the line and the key") {
    const std::string text =
        "[plant]\nplugin = \"double_tank\"\n\n[prior]\nplugin = \"p_controller\"\nkpp = 2.0\n";
    CHECK(aidrl_open_text(text.c_str(), example("").c_str(), &h) == AIDRL_E_INVALID_ARG);
    CHECK(h == 0);
    const std::string m = errmsg(0);
    CHECK(m.find("kpp") != std::string::npos);
    CHECK(m.find(":6") != std::string::npos);
    CHECK(m.find("kp") != std::string::npos);  // the suggestion
  }
  SECTION("a plugin's own refusal is prefixed once: the call, then the plugin and its failed call") {
    // u_min > u_max passes the schema (each is in range); the plugin refuses it.
    const std::string text = "[plant]\nplugin = \"double_tank\"\nu_min = 5.0\nu_max = 1.0\n";
    CHECK(aidrl_open_text(text.c_str(), example("").c_str(), &h) == AIDRL_E_INVALID_ARG);
    CHECK(h == 0);
    const std::string m = errmsg(0);
    CHECK(m.rfind("aidrl_open_text: plant 'double_tank': create failed with AIDRL_E_INVALID_ARG", 0) == 0);
    CHECK(m.find("u_min") != std::string::npos);
    CHECK(m.find("u_max") != std::string::npos);
    auto count = [&m](const std::string &word) {
      std::size_t n = 0;
      for (std::size_t at = m.find(word); at != std::string::npos; at = m.find(word, at + 1)) ++n;
      return n;
    };
    CHECK(count("double_tank") == 1);  // no "double_tank: " of the plugin's own
    CHECK(count("create") == 1);
    CHECK(count("aidrl_open_text") == 1);
  }
  SECTION("an unknown plugin is an I/O failure that lists the search path") {
    const std::string text = "[plant]\nplugin = \"no_such_plant\"\n";
    CHECK(aidrl_open_text(text.c_str(), nullptr, &h) == AIDRL_E_IO);
    CHECK(errmsg(0).find("no_such_plant") != std::string::npos);
  }
  SECTION("NULL arguments") {
    CHECK(aidrl_open_file(nullptr, &h) == AIDRL_E_INVALID_ARG);
    CHECK(h == 0);
    CHECK(aidrl_open_file(example("p_prior.toml").c_str(), nullptr) == AIDRL_E_INVALID_ARG);
    CHECK(aidrl_open_text(nullptr, nullptr, &h) == AIDRL_E_INVALID_ARG);
    CHECK(errmsg(0).find("manifest_text is NULL") != std::string::npos);
  }
  SECTION("a success clears the thread's message") {
    REQUIRE(aidrl_open_file("/nonexistent.toml", &h) < 0);
    REQUIRE(aidrl_open_file(example("p_prior.toml").c_str(), &h) == AIDRL_OK);
    CHECK(errmsg(0).empty());
    int32_t code = -1;
    aidrl_errcode(0, &code);
    CHECK(code == AIDRL_OK);
    aidrl_close(h);
  }
}

TEST_CASE("errmsg copies into a caller buffer with capacity and needed length", "[capi]") {
  uint64_t h = 0;
  REQUIRE(aidrl_open_file(example("p_prior.toml").c_str(), &h) == AIDRL_OK);
  double x[2] = {1, 2}, y = 2, r = 3, u = -1;
  REQUIRE(aidrl_control_step(h, x, 3, &y, 1, &r, 1, &u, 1) == AIDRL_E_INVALID_ARG);
  CHECK(u == -1);  // unchanged on error
  const std::string full = errmsg(h);
  CHECK(full == "aidrl_control_step: x has length 3, the plant's n_state is 2");

  uint32_t needed = 0;
  CHECK(aidrl_errmsg(h, nullptr, 0, &needed) == AIDRL_INCOMPLETE);
  CHECK(needed == full.size());
  char small[8];
  std::memset(small, 'x', sizeof small);
  CHECK(aidrl_errmsg(h, small, sizeof small, &needed) == AIDRL_INCOMPLETE);
  CHECK(std::string(small) == full.substr(0, 7));
  std::string exact(full.size() + 1, '\0');
  CHECK(aidrl_errmsg(h, &exact[0], static_cast<uint32_t>(exact.size()), nullptr) == AIDRL_OK);
  CHECK(exact.c_str() == full);

  // Reading the error does not change it; the next success clears it.
  CHECK(errmsg(h) == full);
  REQUIRE(aidrl_control_step(h, x, 2, &y, 1, &r, 1, &u, 1) == AIDRL_OK);
  CHECK(errmsg(h).empty());
  int32_t code = -1;
  CHECK(aidrl_errcode(h, &code) == AIDRL_OK);
  CHECK(code == AIDRL_OK);
  CHECK(aidrl_errcode(h, nullptr) == AIDRL_E_INVALID_ARG);
  aidrl_close(h);
}
