// The pi_controller descriptor and parameter schema, and the manifest
// values create() refuses, with the message it gives.
#include "pi_test_host.hpp"
#include "prior_instance.hpp"

#include <aidrl/plugin.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using pi_test::FakePlantInfo;
using pi_test::PluginLibrary;
using pi_test::PriorInstance;
using pi_test::TestHost;

namespace {

const aidrl_param_info *find_param(const aidrl_plugin_descriptor &d, const char *name) {
  for (uint32_t i = 0; i < d.n_params; ++i)
    if (std::strcmp(d.params[i]->name, name) == 0) return d.params[i];
  return nullptr;
}

std::vector<std::string> split_choices(const char *choices) {
  std::vector<std::string> out;
  std::stringstream in(choices);
  std::string item;
  while (std::getline(in, item, '|')) out.push_back(item);
  return out;
}

bool is_manifest_key(const char *s) {
  if (s == nullptr || *s == '\0') return false;
  for (; *s != '\0'; ++s)
    if (!((*s >= 'a' && *s <= 'z') || (*s >= '0' && *s <= '9') || *s == '_')) return false;
  return true;
}

}  // namespace

TEST_CASE("pi_controller: descriptor and C table", "[pi_controller][schema]") {
  PluginLibrary lib(AIDRL_PI_CONTROLLER_PLUGIN);
  const aidrl_plugin_descriptor &d = lib.descriptor();
  CHECK(d.struct_size == sizeof(aidrl_plugin_descriptor));
  CHECK(d.abi_major == AIDRL_ABI_MAJOR);
  CHECK(d.abi_minor == AIDRL_ABI_MINOR);
  CHECK(d.kind == AIDRL_KIND_PRIOR);
  CHECK(std::string(d.name) == "pi_controller");
  CHECK(std::strlen(d.version) >= 5);
  CHECK(std::strlen(d.description) > 10);
  const aidrl_prior_api &api = lib.prior_api();
  CHECK(api.struct_size == sizeof(aidrl_prior_api));
  CHECK(api.create != nullptr);
  CHECK(api.destroy != nullptr);
  CHECK(api.last_error != nullptr);
  CHECK(api.reset != nullptr);
  CHECK(api.compute != nullptr);
  CHECK(api.tune != nullptr);  // this prior can be tuned
  CHECK(api.get_param != nullptr);
}

TEST_CASE("pi_controller: every parameter is documented, with unit and a default in range",
          "[pi_controller][schema]") {
  PluginLibrary lib(AIDRL_PI_CONTROLLER_PLUGIN);
  const aidrl_plugin_descriptor &d = lib.descriptor();
  REQUIRE(d.n_params > 0);
  std::set<std::string> names;
  for (uint32_t i = 0; i < d.n_params; ++i) {
    const aidrl_param_info &p = *d.params[i];
    INFO("parameter " << p.name);
    CHECK(p.struct_size == sizeof(aidrl_param_info));
    CHECK(is_manifest_key(p.name));
    CHECK(names.insert(p.name).second);
    REQUIRE(p.unit != nullptr);
    REQUIRE(p.doc != nullptr);
    CHECK(std::strlen(p.doc) > 20);
    if (p.type == AIDRL_PARAM_STRING) {
      REQUIRE(p.default_text != nullptr);
      REQUIRE(p.choices != nullptr);
      const std::vector<std::string> choices = split_choices(p.choices);
      CHECK(std::find(choices.begin(), choices.end(), p.default_text) != choices.end());
    } else {
      CHECK(p.default_text == nullptr);
      CHECK(p.min_value <= p.default_value);
      CHECK(p.default_value <= p.max_value);
    }
  }
  // The names the brief and the docs use.
  for (const char *name : {"kp",
                           "ki",
                           "u0",
                           "anti_windup",
                           "tracking_gain",
                           "clamp",
                           "start_input",
                           "kp_min",
                           "kp_max",
                           "ki_min",
                           "ki_max",
                           "tune_u0",
                           "u0_min",
                           "u0_max",
                           "tune_algorithm",
                           "tune_polish_algorithm",
                           "tune_max_evaluations",
                           "tune_xtol_rel",
                           "tune_ftol_rel",
                           "tune_tv_weight",
                           "tune_overshoot_weight",
                           "tune_log_every"})
    CHECK(names.count(name) == 1);

  const aidrl_param_info *kp = find_param(d, "kp");
  const aidrl_param_info *ki = find_param(d, "ki");
  const aidrl_param_info *u0 = find_param(d, "u0");
  const aidrl_param_info *aw = find_param(d, "anti_windup");
  const aidrl_param_info *start = find_param(d, "start_input");
  REQUIRE((kp && ki && u0 && aw && start));
  CHECK(std::string(kp->unit) == "V/cm");
  CHECK(std::string(ki->unit) == "V/(cm*s)");
  CHECK(std::string(u0->unit) == "V");
  // The defaults of the tuning run the schema's comment describes.
  CHECK(kp->default_value == 1.7);
  CHECK(ki->default_value == 0.012);
  CHECK(u0->default_value == 0.85);
  CHECK(std::string(aw->choices) == "conditional|back_calculation|none");
  CHECK(std::string(aw->default_text) == "conditional");
  CHECK((start->flags & AIDRL_PARAM_FLAG_OPTIONAL) != 0);
}

TEST_CASE("pi_controller: every listed choice is accepted by create()", "[pi_controller][schema]") {
  PluginLibrary lib(AIDRL_PI_CONTROLLER_PLUGIN);
  const aidrl_plugin_descriptor &d = lib.descriptor();
  const FakePlantInfo plant;
  for (const char *key : {"anti_windup", "tune_algorithm", "tune_polish_algorithm"}) {
    const aidrl_param_info *p = find_param(d, key);
    REQUIRE(p != nullptr);
    for (const std::string &choice : split_choices(p->choices)) {
      INFO(key << " = " << choice);
      TestHost host(d);
      host.set_text(key, choice);
      PriorInstance prior(lib, host, plant.info);
      CHECK(prior.create_status() == AIDRL_OK);
      CHECK(prior.create_error().empty());
    }
  }
}

TEST_CASE("pi_controller: bad manifest values are refused with a message naming the key",
          "[pi_controller][schema]") {
  PluginLibrary lib(AIDRL_PI_CONTROLLER_PLUGIN);
  const aidrl_plugin_descriptor &d = lib.descriptor();
  const FakePlantInfo plant;
  TestHost host(d);
  const auto refused = [&](const std::string &needle1, const std::string &needle2 = "") {
    PriorInstance prior(lib, host, plant.info);
    CHECK(prior.create_status() == AIDRL_E_INVALID_ARG);
    CHECK(prior.get() == nullptr);
    CHECK_THAT(prior.create_error(), Catch::StartsWith("pi_controller: "));
    CHECK_THAT(prior.create_error(), Catch::Contains(needle1) && Catch::Contains(needle2));
    return prior.create_error();
  };

  SECTION("kp_min > kp_max") {
    host.set("kp_min", 5.0);
    host.set("kp_max", 1.0);
    CHECK(refused("kp_min (5)", "kp_max (1)") ==
          "pi_controller: kp_min (5) must be below kp_max (1)");
  }
  SECTION("an empty search range for ki") {
    host.set("ki_min", 0.1);
    host.set("ki_max", 0.1);
    refused("ki_min", "ki_max");
  }
  SECTION("u0_min > u0_max") {
    host.set("u0_min", 3.0);
    host.set("u0_max", 2.0);
    refused("u0_min", "u0_max");
  }
  SECTION("an infinite bound") {
    host.set("kp_max", std::numeric_limits<double>::infinity());
    refused("'kp_max'", "finite");
  }
  SECTION("an unknown algorithm") {
    host.set_text("tune_algorithm", "lbfgs");
    refused("tune_algorithm", "unknown algorithm 'lbfgs' (one of sbplx|neldermead|");
  }
  SECTION("a global algorithm as polish") {
    host.set_text("tune_polish_algorithm", "direct");
    refused("tune_polish_algorithm", "unknown algorithm 'direct'");
  }
  SECTION("an unknown anti-windup scheme") {
    host.set_text("anti_windup", "clamping");
    refused("anti_windup", "conditional|back_calculation|none");
  }
  SECTION("a negative tracking gain") {
    host.set("tracking_gain", -1.0);
    refused("'tracking_gain'", ">= 0");
  }
  SECTION("a polish fraction above 1") {
    host.set("tune_polish_fraction", 1.5);
    refused("'tune_polish_fraction'", "<= 1");
  }
  SECTION("no evaluation budget") {
    host.set("tune_max_evaluations", 0.0);
    refused("'tune_max_evaluations'", ">= 1");
  }
  SECTION("a non-finite gain") {
    host.set("ki", std::nan(""));
    refused("'ki'", "finite");
  }
  SECTION("a boolean that is neither 0 nor 1") {
    host.set("tune_u0", 0.5);
    refused("'tune_u0'", "0 or 1");
  }
  SECTION("a missing parameter") {
    host.erase("kp");
    refused("'kp'");
  }
}

TEST_CASE("pi_controller: plants it cannot control are refused", "[pi_controller][schema]") {
  PluginLibrary lib(AIDRL_PI_CONTROLLER_PLUGIN);
  const aidrl_plugin_descriptor &d = lib.descriptor();
  TestHost host(d);

  SECTION("n_output != n_input") {
    FakePlantInfo plant(2, 1);
    plant.info.n_input = 2;
    PriorInstance prior(lib, host, plant.info);
    CHECK(prior.create_status() == AIDRL_E_INVALID_ARG);
    CHECK_THAT(prior.create_error(),
               Catch::Contains("n_output = 1") && Catch::Contains("n_input = 2"));
  }
  SECTION("no sample time") {
    FakePlantInfo plant;
    plant.info.sample_time_s = 0.0;
    PriorInstance prior(lib, host, plant.info);
    CHECK(prior.create_status() == AIDRL_E_INVALID_ARG);
    CHECK_THAT(prior.create_error(), Catch::Contains("sample_time_s"));
  }
  SECTION("anti-windup without input bounds") {
    FakePlantInfo plant;
    plant.info.input_min = nullptr;
    PriorInstance prior(lib, host, plant.info);
    CHECK(prior.create_status() == AIDRL_E_INVALID_ARG);
    CHECK_THAT(prior.create_error(),
               Catch::Contains("anti_windup = conditional") && Catch::Contains("input bounds"));
    // A plain PI needs no bounds.
    host.set_text("anti_windup", "none");
    PriorInstance plain(lib, host, plant.info);
    CHECK(plain.create_status() == AIDRL_OK);
  }
  SECTION("bounds the wrong way round") {
    FakePlantInfo plant;
    plant.u_min[0] = 10.0;
    plant.u_max[0] = 0.0;
    PriorInstance prior(lib, host, plant.info);
    CHECK(prior.create_status() == AIDRL_E_INVALID_ARG);
    CHECK_THAT(prior.create_error(), Catch::Contains("input_min < input_max"));
  }
  SECTION("no plant info") {
    char err[256] = "";
    aidrl_prior *p = nullptr;
    CHECK(lib.prior_api().create(host.services(), nullptr, &p, err, sizeof err) ==
          AIDRL_E_INVALID_ARG);
    CHECK(p == nullptr);
    CHECK_THAT(std::string(err), Catch::Contains("plant info is NULL"));
  }
}
