// The checks every learner plugin's C table passes, shared by tests/ppo,
// tests/sac and tests/td3: the learner configuration they create with, the
// descriptor and each parameter's schema, the state blob's round trip and
// its refusals, and the host refusing an out-of-schema value.
#ifndef AIDRL_TESTS_SUPPORT_LEARNER_TABLE_CHECKS_HPP
#define AIDRL_TESTS_SUPPORT_LEARNER_TABLE_CHECKS_HPP

#include <aidrl/core/errors.hpp>
#include <aidrl/core/plugin_host.hpp>
#include <aidrl/plugin.h>

#include <catch2/catch.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace aidrl_test {

/** Three observations, one action, 200 samples an update. */
inline aidrl_learner_config learner_config(uint64_t seed = 3, int32_t residual = 1) {
  aidrl_learner_config c{};
  c.struct_size = sizeof c;
  c.n_obs = 3;
  c.n_action = 1;
  c.residual = residual;
  c.seed = seed;
  c.steps_per_update = 200;
  return c;
}

/** The numbers of a comma-separated list default ("128, 128"). */
inline std::vector<double> parse_list(const std::string &text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(std::stod(item));
  return v;
}

/** One parameter's schema: documented, a snake_case name, a unit, and a
 *  default inside its own range or among its own choices. */
inline void check_param_schema(const aidrl_param_info &p) {
  INFO("parameter " << p.name);
  CHECK(p.struct_size == sizeof(aidrl_param_info));
  CHECK(std::string(p.doc).size() > 20);
  CHECK(p.unit != nullptr);
  for (const char *c = p.name; *c; ++c) CHECK(((*c >= 'a' && *c <= 'z') || *c == '_'));
  if (p.type == AIDRL_PARAM_REAL || p.type == AIDRL_PARAM_INT || p.type == AIDRL_PARAM_BOOL) {
    CHECK(p.default_text == nullptr);
    CHECK(p.min_value <= p.default_value);
    CHECK(p.default_value <= p.max_value);
  } else if (p.type == AIDRL_PARAM_INT_LIST) {
    for (const double v : parse_list(p.default_text)) {
      CHECK(p.min_value <= v);
      CHECK(v <= p.max_value);
    }
  } else {
    REQUIRE(p.type == AIDRL_PARAM_STRING);
    REQUIRE(p.choices != nullptr);
    CHECK(("|" + std::string(p.choices) + "|").find("|" + std::string(p.default_text) + "|") !=
          std::string::npos);
  }
}

/** A learner's descriptor named `name` whose parameters are exactly
 *  `expected`, each passing check_param_schema() once. */
inline void check_learner_descriptor(const aidrl_plugin_descriptor &d, const std::string &name,
                                     const std::set<std::string> &expected) {
  CHECK(d.struct_size == sizeof(aidrl_plugin_descriptor));
  CHECK(d.abi_major == 1);
  CHECK(d.kind == AIDRL_KIND_LEARNER);
  CHECK(std::string(d.name) == name);
  CHECK(std::string(d.description).size() > 10);
  std::set<std::string> seen;
  for (uint32_t i = 0; i < d.n_params; ++i) {
    check_param_schema(*d.params[i]);
    CHECK(seen.insert(d.params[i]->name).second);
  }
  CHECK(seen == expected);
}

/** A learner's saved state, and its deterministic action at the
 *  observation it was checked at. */
struct SavedState {
  std::vector<uint8_t> blob;
  double action = 0;
};

/** l's state: refused into a buffer one byte short (the message names the
 *  capacity), saved whole (clearing the error), and refused when one bit is flipped (a checksum
 *  error that leaves l acting as before). */
inline SavedState check_state_blob(const aidrl_learner_api &a, aidrl_learner *l, const double obs[3]) {
  uint64_t size = 0, written = 0;
  REQUIRE(a.state_size(l, &size) == AIDRL_OK);
  std::vector<uint8_t> blob(size);
  CHECK(a.save_state(l, blob.data(), size - 1, &written) == AIDRL_E_INVALID_ARG);
  CHECK(std::string(a.last_error(l)).find("capacity") != std::string::npos);
  REQUIRE(a.save_state(l, blob.data(), size, &written) == AIDRL_OK);
  CHECK(written == size);
  CHECK(std::string(a.last_error(l)).empty());  // the last call's error, and it succeeded
  double before = 0, after = 0;
  a.act(l, obs, 3, 0, &before, 1);
  std::vector<uint8_t> bad = blob;
  bad[bad.size() / 3] ^= 1;
  CHECK(a.load_state(l, bad.data(), bad.size()) == AIDRL_E_FORMAT);
  CHECK(std::string(a.last_error(l)).find("checksum") != std::string::npos);
  a.act(l, obs, 3, 0, &after, 1);
  CHECK(after == before);
  return {blob, before};
}

/** A second learner of host (another seed) loads the state and then acts
 *  as the learner that saved it, which training moved off a zero action. */
inline void check_state_transfers(aidrl::PluginHost &host, const SavedState &saved, const double obs[3]) {
  const aidrl_learner_api &a = host.learner_api();
  const aidrl::LearnerInstance second = host.create_learner(learner_config(77));
  REQUIRE(second.status() == AIDRL_OK);
  REQUIRE(a.load_state(second.get(), saved.blob.data(), saved.blob.size()) == AIDRL_OK);
  double other = 0;
  a.act(second.get(), obs, 3, 0, &other, 1);
  CHECK(other == saved.action);
  CHECK(other != 0.0);
}

/** The host refuses `name = text` as a manifest's value, naming the key. */
inline void check_refused(aidrl::PluginHost &host, const char *name, const char *text) {
  INFO(name << " = " << text);
  CHECK_THROWS_AS(host.set(name, text), aidrl::ManifestError);
  CHECK_THROWS_WITH(host.set(name, text), Catch::Contains(name));
}

}  // namespace aidrl_test

#endif
