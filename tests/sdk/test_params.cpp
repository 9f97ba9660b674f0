// Params: reading resolved values through the host services, and the
// errors that name the parameter.
#include "fake_host.hpp"

#include <aidrl/sdk/params.hpp>

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using aidrl::sdk::Error;
using aidrl::sdk::Params;
using Catch::Contains;
using sdk_test::FakeHost;

namespace {

/** The status and message of the Error body throws (AIDRL_OK, "" if none). */
template <class Body>
std::pair<aidrl_status, std::string> error_of(Body &&body) {
  try {
    body();
  } catch (const Error &e) {
    return {e.code(), e.what()};
  }
  return {AIDRL_OK, ""};
}

}  // namespace

TEST_CASE("Params reads each type through the host", "[sdk][params]") {
  FakeHost host;
  host.reals = {{"gain", 2.5}, {"n", 12.0}, {"on", 1.0}, {"off", 0.0}};
  host.texts = {{"method", "rk4"}, {"long", std::string(300, 'a')}};
  host.lists = {{"short", {1.0, 2.0}}, {"long", std::vector<double>(40, 0.5)}};
  const Params params(host.services());
  CHECK(params.real("gain") == 2.5);
  CHECK(params.integer("n") == 12);
  CHECK(params.boolean("on"));
  CHECK_FALSE(params.boolean("off"));
  CHECK(params.text("method") == "rk4");
  CHECK(host.text_calls == 1);
  CHECK(params.text("long") == std::string(300, 'a'));  // longer than the first buffer: a second call
  CHECK(host.text_calls == 3);
  CHECK(params.list("short") == std::vector<double>{1.0, 2.0});
  CHECK(params.list("long") == std::vector<double>(40, 0.5));
  params.log(AIDRL_LOG_INFO, "hello");
  CHECK(host.logged == std::vector<std::string>{"hello"});
}

TEST_CASE("Params errors name the parameter and keep the host's status", "[sdk][params]") {
  FakeHost host;
  host.reals = {{"half", 2.5}, {"huge", 1e300}};
  const Params params(host.services());
  const auto missing = error_of([&] { params.real("k"); });
  CHECK(missing.first == AIDRL_E_DISCARD);
  CHECK(missing.second == "parameter 'k' could not be read");
  const auto half = error_of([&] { params.integer("half"); });
  CHECK(half.first == AIDRL_E_INVALID_ARG);
  CHECK(half.second == "parameter 'half' must be an integer");
  CHECK(error_of([&] { params.integer("huge"); }).second == "parameter 'huge' must be an integer");
  CHECK(error_of([&] { params.text("none"); }).first == AIDRL_E_DISCARD);
  CHECK(error_of([&] { params.list("none"); }).first == AIDRL_E_DISCARD);
}

TEST_CASE("Params refuses missing or too old host services", "[sdk][params]") {
  const auto null_host = error_of([] { Params p(nullptr); });
  CHECK(null_host.first == AIDRL_E_INVALID_ARG);
  CHECK_THAT(null_host.second, Contains("host services are missing"));

  FakeHost old;
  old.raw().struct_size = 16;
  const auto small = error_of([&] { Params p(old.services()); });
  CHECK(small.first == AIDRL_E_INVALID_ARG);
  CHECK_THAT(small.second, Contains("aidrl_host has struct_size 16, below the") && Contains("ABI 1.0"));

  FakeHost no_reader;
  no_reader.raw().param_real = nullptr;
  CHECK_THAT(error_of([&] { Params p(no_reader.services()); }).second, Contains("param_real is NULL"));
}
