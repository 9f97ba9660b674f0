// ABI compatibility: the current host against what was compiled for ABI 1.0.
// The frozen header's layout must survive in the current plugin.h member by
// member, and a plugin built against the frozen header must load and run in
// today's host (PluginLibrary, Session) exactly as it computes.
#include "layout_fields.h"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/plugin_library.hpp>
#include <aidrl/core/session.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <mutex>
#include <string>
#include <vector>

namespace {

std::string frozen_plugin() { return std::string(AIDRL_TEST_FROZEN_PLUGIN_DIR) + "/aidrl_frozen_lag.so"; }

class KeepLogger : public aidrl::Logger {
 public:
  void log(int, const std::string &source, const std::string &message) override {
    std::lock_guard<std::mutex> lock(mutex_);
    lines_.push_back(source + ": " + message);
  }
  std::vector<std::string> lines() {
    std::lock_guard<std::mutex> lock(mutex_);
    return lines_;
  }

 private:
  std::mutex mutex_;
  std::vector<std::string> lines_;
};

}  // namespace

TEST_CASE("the current plugin.h keeps every v1.0 member where it was", "[abi_compat]") {
  size_t nf = 0, nc = 0;
  const aidrl_layout_row *frozen = aidrl_frozen_layout(&nf);
  const aidrl_layout_row *current = aidrl_current_layout(&nc);
  REQUIRE(nf == nc);
  REQUIRE(nf > 80);
  for (size_t i = 0; i < nf; ++i) {
    INFO(frozen[i].type << "::" << frozen[i].member);
    REQUIRE(std::strcmp(frozen[i].member, current[i].member) == 0);
    CHECK(current[i].offset == frozen[i].offset);
    CHECK(current[i].member_size == frozen[i].member_size);
    CHECK(current[i].type_size >= frozen[i].type_size);  // structs only grow
    // struct_size first, so a reader can always tell how much there is.
    if (std::strcmp(frozen[i].member, "struct_size") == 0) CHECK(current[i].offset == 0);
  }
}

TEST_CASE("the current plugin.h keeps every v1.0 constant and the entry symbol", "[abi_compat]") {
  size_t nf = 0, nc = 0;
  const aidrl_constant_row *frozen = aidrl_frozen_constants(&nf);
  const aidrl_constant_row *current = aidrl_current_constants(&nc);
  REQUIRE(nf == nc);
  for (size_t i = 0; i < nf; ++i) {
    INFO(frozen[i].name);
    CHECK(current[i].value == frozen[i].value);
  }
  CHECK(std::string(aidrl_current_entry_symbol()) == aidrl_frozen_entry_symbol());
  CHECK(AIDRL_ABI_MINOR >= 0);
}

TEST_CASE("a plugin built against the frozen v1.0 header loads in the current host", "[abi_compat]") {
  auto lib = aidrl::PluginLibrary::open(frozen_plugin());
  CHECK(lib->name() == "frozen_lag");
  CHECK(lib->kind() == AIDRL_KIND_PLANT);
  CHECK(lib->descriptor().abi_major == 1);
  CHECK(lib->descriptor().abi_minor == 0);
  CHECK(lib->abi_minor() == 0);  // the lower of plugin (0) and host
  REQUIRE(lib->schema().params.size() == 3);
  CHECK(std::string(lib->schema().params[0]->name) == "tau");
}

TEST_CASE("a session runs the frozen plugin's plant exactly as it computes", "[abi_compat]") {
  const std::string text =
      "[plant]\nplugin = \"frozen_lag\"\ntau = 8.0\ngain = 1.5\nsample_time = 0.5\n\n"
      "[prior]\nplugin = \"p_controller\"\nkp = 0.8\nu0 = 1.0\n\n"
      "[task]\nepisode_steps = 60\n\n"
      "[evaluation]\nepisodes = \"" AIDRL_TEST_SOURCE_DIR "/tests/abi_compat/eval_episodes.csv\"\n";
  KeepLogger logger;
  aidrl::SessionOptions options;
  options.logger = &logger;
  options.plugin_dirs = {AIDRL_TEST_FROZEN_PLUGIN_DIR};
  aidrl::Session session(aidrl::Manifest::parse(text, "<abi_compat>", AIDRL_TEST_SOURCE_DIR), options);
  CHECK(session.plant().info().n_state == 1);
  CHECK(session.plant().info().sample_time_s == 0.5);
  CHECK(session.plant().info().simulator);

  const aidrl::EvalResult r = session.evaluate();
  REQUIRE(r.returns.size() == 5);
  // The same law and plant by hand: u = 0.8 (r - y) + 1, saturated to
  // [0, 10] V; x+ = a x + (1 - a) 1.5 u with a = exp(-0.5 / 8).
  const double setpoints[5] = {2.0, 5.0, 8.0, 1.0, 6.5}, initial[5] = {0.0, 9.0, 3.0, 6.0, 6.5};
  const double a = std::exp(-0.5 / 8.0);
  for (int e = 0; e < 5; ++e) {
    double x = initial[e], ret = 0.0;
    for (int t = 0; t < 60; ++t) {
      const double u = std::fmin(std::fmax(0.8 * (setpoints[e] - x) + 1.0, 0.0), 10.0);
      x = a * x + (1.0 - a) * 1.5 * u;
      ret -= std::fabs(setpoints[e] - x);
    }
    INFO("episode " << e);
    CHECK(r.returns[static_cast<size_t>(e)] == Approx(ret).epsilon(1e-12));
  }

  // The frozen host struct still carries the log callback and parameters.
  bool created = false;
  for (const std::string &l : logger.lines()) created |= l.find("frozen_lag: created") != std::string::npos;
  CHECK(created);
  // Optional functions are NULL in this plugin: the host says so, no crash.
  CHECK_FALSE(session.plant().can_vary("tau"));
  CHECK_THROWS_AS(session.plant().set_param("tau", 3.0), aidrl::Error);
}
