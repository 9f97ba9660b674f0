// The pi_controller descriptor and parameter schema, and the manifest
// values create() refuses, with the message it gives.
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
#include <utility>
#include <vector>

using aidrl::PluginHost;
using pi_test::FakePlantInfo;
using pi_test::PriorInstance;

namespace {

const aidrl_param_info *find_param(const aidrl_plugin_descriptor &d, const char *name) {
  for (uint32_t i = 0; i < d.n_params; ++i)
    if (std::strcmp(d.params[i]->name, name) == 0) return d.params[i];
  return nullptr;
}

std::vector<std::string> split_choices(const char *choices, char separator = '|') {
  std::vector<std::string> out;
  std::stringstream in(choices);
  std::string item;
  while (std::getline(in, item, separator)) out.push_back(item);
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
  const PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  const aidrl_plugin_descriptor &d = host.descriptor();
  CHECK(d.struct_size == sizeof(aidrl_plugin_descriptor));
  CHECK(d.abi_major == AIDRL_ABI_MAJOR);
  CHECK(d.abi_minor == AIDRL_ABI_MINOR);
  CHECK(d.kind == AIDRL_KIND_PRIOR);
  CHECK(std::string(d.name) == "pi_controller");
  CHECK(std::strlen(d.version) >= 5);
  CHECK(std::strlen(d.description) > 10);
  const aidrl_prior_api &api = host.prior_api();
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
  const PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  const aidrl_plugin_descriptor &d = host.descriptor();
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
    } else if (p.type == AIDRL_PARAM_REAL_LIST || p.type == AIDRL_PARAM_INT_LIST) {
      REQUIRE(p.default_text != nullptr);  // one value for every loop ("" for the identity pairing)
      for (const std::string &item : split_choices(p.default_text, ',')) {
        const double v = std::stod(item);
        CHECK(p.min_value <= v);
        CHECK(v <= p.max_value);
      }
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
                           "pairing",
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
  // Units of any plant (V/cm, V/(cm*s), V on the double tank).
  CHECK(std::string(kp->unit) == "input unit per output unit");
  CHECK(std::string(ki->unit) == "input unit per (output unit*s)");
  CHECK(std::string(u0->unit) == "input unit");
  // One value per loop; the defaults of the tuning run the schema's comment
  // describes, for every loop.
  for (const aidrl_param_info *gain : {kp, ki, u0}) CHECK(gain->type == AIDRL_PARAM_REAL_LIST);
  CHECK(std::string(kp->default_text) == "1.7");
  CHECK(std::string(ki->default_text) == "0.012");
  CHECK(std::string(u0->default_text) == "0.85");
  const aidrl_param_info *pairing = find_param(d, "pairing");
  REQUIRE(pairing != nullptr);
  CHECK(pairing->type == AIDRL_PARAM_INT_LIST);
  CHECK(std::string(pairing->default_text).empty());
  CHECK(std::string(aw->choices) == "conditional|back_calculation|none");
  CHECK(std::string(aw->default_text) == "conditional");
  CHECK((start->flags & AIDRL_PARAM_FLAG_OPTIONAL) != 0);
}

TEST_CASE("pi_controller: every listed choice is accepted by create()", "[pi_controller][schema]") {
  const PluginHost plugin(AIDRL_PI_CONTROLLER_PLUGIN);
  const aidrl_plugin_descriptor &d = plugin.descriptor();
  const FakePlantInfo plant;
  for (const char *key : {"anti_windup", "tune_algorithm", "tune_polish_algorithm"}) {
    const aidrl_param_info *p = find_param(d, key);
    REQUIRE(p != nullptr);
    for (const std::string &choice : split_choices(p->choices)) {
      INFO(key << " = " << choice);
      PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
      host.set(key, choice);
      PriorInstance prior(host, plant.info);
      CHECK(prior.create_status() == AIDRL_OK);
      CHECK(prior.create_error().empty());
    }
  }
}

TEST_CASE("pi_controller: the schema bounds every value, so the host refuses what the law cannot use",
          "[pi_controller][schema]") {
  // The plugin reads these values without checking them again: the host's
  // range and choice checks must refuse +-inf, negative weights and gains
  // of the back-calculation, a polish fraction above 1, an empty budget and
  // a global algorithm as the polish.
  const PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  const aidrl_plugin_descriptor &d = host.descriptor();
  for (uint32_t i = 0; i < d.n_params; ++i) {
    const aidrl_param_info &p = *d.params[i];
    if (p.type == AIDRL_PARAM_STRING) continue;
    INFO("parameter " << p.name);
    CHECK(std::isfinite(p.min_value));
    CHECK(std::isfinite(p.max_value));
  }
  const auto range_of = [&](const char *name) {
    const aidrl_param_info *p = find_param(d, name);
    REQUIRE(p != nullptr);
    return std::make_pair(p->min_value, p->max_value);
  };
  CHECK(range_of("tracking_gain").first == 0.0);
  CHECK(range_of("tune_tv_weight").first == 0.0);
  CHECK(range_of("tune_overshoot_weight").first == 0.0);
  CHECK(range_of("tune_polish_fraction") == std::make_pair(0.0, 1.0));
  CHECK(range_of("tune_xtol_rel") == std::make_pair(0.0, 1.0));
  CHECK(range_of("tune_ftol_rel") == std::make_pair(0.0, 1.0));
  CHECK(range_of("tune_max_evaluations").first == 1.0);
  CHECK(range_of("tune_log_every").first == 0.0);
  CHECK(find_param(d, "tune_max_evaluations")->type == AIDRL_PARAM_INT);
  CHECK(find_param(d, "tune_log_every")->type == AIDRL_PARAM_INT);
  CHECK(std::string(find_param(d, "tune_polish_algorithm")->choices) ==
        "sbplx|neldermead|bobyqa|cobyla|none");
}

TEST_CASE("pi_controller: the host refuses, before create(), the values the plugin does not check",
          "[pi_controller][schema]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  const auto refused = [&](const char *name, const char *text, const std::string &why) {
    INFO(name << " = " << text);
    CHECK_THROWS_WITH(host.set(name, text), Catch::Contains(std::string("[prior] ") + name + ": " + why));
  };
  refused("kp_max", "inf", "value inf is out of range [-1e+12, 1e+12] input unit per output unit");
  refused("ki", "[0.1, -inf]", "value -inf is out of range [-1e+12, 1e+12] input unit per (output unit*s)");
  refused("pairing", "[0, -1]", "value -1 is out of range [0, 1e+06]");
  refused("pairing", "[0.5]", "wrong type: expected an integer");
  refused("kp", "[\"fast\"]", "wrong type: expected a number, got a string");
  refused("u0", "nan", "value is NaN");
  refused("tracking_gain", "-1.0", "value -1.0 is out of range [0, 1e+12] 1/s");
  refused("tune_tv_weight", "-0.5", "value -0.5 is out of range");
  refused("tune_polish_fraction", "1.5", "value 1.5 is out of range [0, 1]");
  refused("tune_max_evaluations", "0", "value 0 is out of range [1, 1e+07]");
  refused("tune_max_evaluations", "2.5", "wrong type: expected an integer");
  refused("tune_u0", "0.5", "wrong type: expected true or false");
  refused("anti_windup", "clamping", "'clamping' is not one of conditional|back_calculation|none");
  refused("tune_algorithm", "lbfgs", "'lbfgs' is not one of sbplx|");
  refused("tune_polish_algorithm", "direct", "'direct' is not one of sbplx|neldermead|bobyqa|cobyla|none");
}

TEST_CASE("pi_controller: an empty or reversed search range is refused, naming both ends",
          "[pi_controller][schema]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  const FakePlantInfo plant;
  const auto refused = [&]() {
    PriorInstance prior(host, plant.info);
    CHECK(prior.create_status() == AIDRL_E_INVALID_ARG);
    CHECK(prior.get() == nullptr);
    return prior.create_error();
  };

  SECTION("kp_min > kp_max") {
    host.set("kp_min", 5.0);
    host.set("kp_max", 1.0);
    // No "pi_controller:" in front: the host names the plugin once.
    CHECK(refused() == "kp_min (5) must be below kp_max (1): the tuner searches in [kp_min, kp_max]");
  }
  SECTION("an empty search range for ki") {
    host.set("ki_min", 0.1);
    host.set("ki_max", 0.1);
    CHECK(refused() == "ki_min (0.1) must be below ki_max (0.1): the tuner searches in [ki_min, ki_max]");
  }
  SECTION("u0_min > u0_max") {
    host.set("u0_min", 3.0);
    host.set("u0_max", 2.5);
    CHECK(refused() == "u0_min (3) must be below u0_max (2.5): the tuner searches in [u0_min, u0_max]");
  }
}

TEST_CASE("pi_controller: a value the host cannot give fails create() with the host's status",
          "[pi_controller][schema]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);
  const FakePlantInfo plant;
  host.erase("kp");
  PriorInstance prior(host, plant.info);
  CHECK(prior.create_status() == AIDRL_E_DISCARD);
  CHECK(prior.get() == nullptr);
  CHECK(prior.create_error() == "parameter 'kp' could not be read");
}

TEST_CASE("pi_controller: plants it cannot control are refused", "[pi_controller][schema]") {
  PluginHost host(AIDRL_PI_CONTROLLER_PLUGIN);

  SECTION("n_output != n_input") {
    FakePlantInfo plant(2, 1);
    plant.info.n_input = 2;
    PriorInstance prior(host, plant.info);
    CHECK(prior.create_status() == AIDRL_E_INVALID_ARG);
    CHECK(prior.create_error() ==
          "the plant has n_output = 1 and n_input = 2; this prior needs as many outputs as "
          "inputs, at least one (one PI loop per input)");
  }
  SECTION("no sample time") {
    FakePlantInfo plant;
    plant.info.sample_time_s = 0.0;
    PriorInstance prior(host, plant.info);
    CHECK(prior.create_status() == AIDRL_E_INVALID_ARG);
    CHECK(prior.create_error() == "the plant's sample_time_s must be finite and > 0, got 0");
  }
  SECTION("anti-windup without input bounds") {
    FakePlantInfo plant;
    plant.info.input_min = nullptr;
    PriorInstance prior(host, plant.info);
    CHECK(prior.create_status() == AIDRL_E_INVALID_ARG);
    CHECK(prior.create_error() ==
          "the plant gives no input bounds, and these settings need them: anti_windup = "
          "\"conditional\"; set anti_windup = \"none\" and clamp = false for such a plant");
    // A plain PI needs no bounds.
    host.set("anti_windup", "none");
    PriorInstance plain(host, plant.info);
    CHECK(plain.create_status() == AIDRL_OK);
    // Clamping does.
    host.set("clamp", 1.0);
    PriorInstance clamped(host, plant.info);
    CHECK(clamped.create_status() == AIDRL_E_INVALID_ARG);
    CHECK(clamped.create_error() ==
          "the plant gives no input bounds, and these settings need them: clamp = true; set "
          "anti_windup = \"none\" and clamp = false for such a plant");
  }
  SECTION("bounds the wrong way round") {
    FakePlantInfo plant;
    plant.u_min[0] = 10.0;
    plant.u_max[0] = 0.0;
    PriorInstance prior(host, plant.info);
    CHECK(prior.create_status() == AIDRL_E_INVALID_ARG);
    CHECK(prior.create_error() == "the plant's input 0 has bounds [10, 0]; need input_min < input_max");
  }
  SECTION("no plant info") {
    const FakePlantInfo plant;
    const PriorInstance lender(host, plant.info);  // lends its host services to a raw create()
    REQUIRE(lender.create_status() == AIDRL_OK);
    char err[256] = "";
    aidrl_prior *p = nullptr;
    CHECK(host.prior_api().create(lender.host(), nullptr, &p, err, sizeof err) == AIDRL_E_INVALID_ARG);
    CHECK(p == nullptr);
    CHECK(std::string(err) == "plant info is NULL");
  }
}
