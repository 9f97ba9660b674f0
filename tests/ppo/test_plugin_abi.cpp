// The plugin through its C table only: dlopen the built aidrl_ppo.so, check
// its descriptor and schema, and drive one learner with a tiny host whose
// parameters come from the schema's defaults (plus overrides).
#include <aidrl/plugin.h>
#include <dlfcn.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

/** The loaded plugin, once per test process. */
const aidrl_plugin_descriptor* descriptor() {
  static const aidrl_plugin_descriptor* d = [] {
    void* so = dlopen(AIDRL_PPO_PLUGIN_PATH, RTLD_NOW | RTLD_LOCAL);
    INFO("dlopen: " << (so ? "" : dlerror()));
    REQUIRE(so != nullptr);
    auto entry = reinterpret_cast<aidrl_plugin_entry_fn>(dlsym(so, AIDRL_PLUGIN_ENTRY_SYMBOL));
    REQUIRE(entry != nullptr);
    return entry(AIDRL_ABI_MINOR);
  }();
  return d;
}

const aidrl_learner_api& api() { return *static_cast<const aidrl_learner_api*>(descriptor()->api); }

std::vector<double> parse_list(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(std::stod(item));
  return v;
}

/** A test host: resolved parameter values in maps, filled from the
 *  schema's defaults; tests override single entries. */
struct TestHost {
  std::map<std::string, double> reals;
  std::map<std::string, std::string> texts;
  std::map<std::string, std::vector<double>> lists;
  std::vector<std::string> log;
  aidrl_host host{};

  TestHost() {
    const aidrl_plugin_descriptor* d = descriptor();
    for (uint32_t i = 0; i < d->n_params; ++i) {
      const aidrl_param_info& p = *d->params[i];
      if (p.type == AIDRL_PARAM_STRING)
        texts[p.name] = p.default_text;
      else if (p.type == AIDRL_PARAM_INT_LIST || p.type == AIDRL_PARAM_REAL_LIST)
        lists[p.name] = parse_list(p.default_text);
      else
        reals[p.name] = p.default_value;
    }
    host.struct_size = sizeof host;
    host.abi_minor = AIDRL_ABI_MINOR;
    host.ctx = this;
    host.log = [](void* ctx, int32_t, const char* m) {
      static_cast<TestHost*>(ctx)->log.push_back(m);
    };
    host.param_real = [](void* ctx, const char* name, double* v) -> aidrl_status {
      const auto& m = static_cast<TestHost*>(ctx)->reals;
      const auto it = m.find(name);
      if (it == m.end()) return AIDRL_E_INVALID_ARG;
      *v = it->second;
      return AIDRL_OK;
    };
    host.param_text = [](void* ctx, const char* name, char* buf, uint32_t cap,
                         uint32_t* needed) -> aidrl_status {
      const auto& m = static_cast<TestHost*>(ctx)->texts;
      const auto it = m.find(name);
      if (it == m.end()) return AIDRL_E_INVALID_ARG;
      const auto n = static_cast<uint32_t>(it->second.size());
      if (needed) *needed = n;
      if (cap < n + 1) return AIDRL_INCOMPLETE;
      std::memcpy(buf, it->second.c_str(), n + 1);
      return AIDRL_OK;
    };
    host.param_list = [](void* ctx, const char* name, double* values, uint32_t cap,
                         uint32_t* count) -> aidrl_status {
      const auto& m = static_cast<TestHost*>(ctx)->lists;
      const auto it = m.find(name);
      if (it == m.end()) return AIDRL_E_INVALID_ARG;
      *count = static_cast<uint32_t>(it->second.size());
      if (cap < *count) return AIDRL_INCOMPLETE;
      std::copy(it->second.begin(), it->second.end(), values);
      return AIDRL_OK;
    };
    host.monotonic_ns = [](void*) -> int64_t { return 0; };
    host.stop_requested = [](void*) -> int32_t { return 0; };
  }
};

aidrl_learner_config config(uint64_t seed = 3, int32_t residual = 1) {
  aidrl_learner_config c{};
  c.struct_size = sizeof c;
  c.n_obs = 3;
  c.n_action = 1;
  c.residual = residual;
  c.seed = seed;
  c.steps_per_update = 200;
  return c;
}

struct Learner {
  aidrl_learner* p = nullptr;
  ~Learner() { api().destroy(p); }
};

}  // namespace

TEST_CASE("plugin: descriptor and parameter schema", "[plugin]") {
  const aidrl_plugin_descriptor* d = descriptor();
  REQUIRE(d != nullptr);
  CHECK(d->struct_size == sizeof(aidrl_plugin_descriptor));
  CHECK(d->abi_major == 1);
  CHECK(d->kind == AIDRL_KIND_LEARNER);
  CHECK(std::string(d->name) == "ppo");
  CHECK(std::string(d->description).size() > 10);
  const std::set<std::string> expected = {"learning_rate",
                                          "adam_eps",
                                          "hidden_sizes",
                                          "activation",
                                          "gamma",
                                          "gae_lambda",
                                          "clip_range",
                                          "value_coef",
                                          "entropy_coef",
                                          "max_grad_norm",
                                          "epochs",
                                          "minibatch_size",
                                          "log_std_init",
                                          "normalize_advantage",
                                          "ortho_init",
                                          "hidden_gain",
                                          "policy_head_gain",
                                          "value_head_gain",
                                          "zero_init_mean_head",
                                          "critic_warmup_updates"};
  std::set<std::string> seen;
  for (uint32_t i = 0; i < d->n_params; ++i) {
    const aidrl_param_info& p = *d->params[i];
    INFO("parameter " << p.name);
    CHECK(p.struct_size == sizeof(aidrl_param_info));
    CHECK(seen.insert(p.name).second);
    CHECK(std::string(p.doc).size() > 20);
    CHECK(p.unit != nullptr);
    for (const char* c = p.name; *c; ++c) CHECK(((*c >= 'a' && *c <= 'z') || *c == '_'));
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
  CHECK(seen == expected);
  // The paper's values.
  TestHost h;
  CHECK(h.reals["learning_rate"] == 3e-4);
  CHECK(h.reals["gae_lambda"] == 0.97);
  CHECK(h.reals["entropy_coef"] == 0.02);
  CHECK(h.reals["epochs"] == 16);
  CHECK(h.reals["minibatch_size"] == 256);
  CHECK(h.reals["hidden_gain"] == Approx(std::sqrt(2.0)).epsilon(1e-15));
  CHECK(h.lists["hidden_sizes"] == std::vector<double>{128, 128, 128});
  CHECK(h.texts["zero_init_mean_head"] == "auto");
}

TEST_CASE("plugin: create, act, observe, update, save and load through the table", "[plugin]") {
  const aidrl_learner_api& a = api();
  REQUIRE(a.struct_size == sizeof(aidrl_learner_api));
  TestHost h;
  h.lists["hidden_sizes"] = {32, 32};  // keep the test fast
  h.reals["epochs"] = 2;
  const aidrl_learner_config cfg = config();
  Learner l;
  char err[256] = "";
  REQUIRE(a.create(&h.host, &cfg, &l.p, err, sizeof err) == AIDRL_OK);
  REQUIRE(l.p != nullptr);
  CHECK(std::string(a.last_error(l.p)).empty());

  double obs[3] = {0.2, -0.1, 0.5}, action = 1.0;
  CHECK(a.act(l.p, obs, 3, 0, &action, 1) == AIDRL_OK);
  CHECK(action == 0.0);  // residual: zero mean head
  for (int t = 0; t < 200; ++t) {
    REQUIRE(a.act(l.p, obs, 3, 1, &action, 1) == AIDRL_OK);
    obs[0] = 0.9 * obs[0] + 0.1 * action;
    REQUIRE(a.observe(l.p, -std::fabs(obs[0] - obs[2]), obs, 3, 0, (t + 1) % 50 == 0) == AIDRL_OK);
  }
  aidrl_learner_stats stats{};
  stats.struct_size = sizeof stats;  // the host's size, which the plugin never writes
  REQUIRE(a.update(l.p, &stats) == AIDRL_OK);
  CHECK(stats.struct_size == sizeof(aidrl_learner_stats));
  REQUIRE(stats.count == 10);
  CHECK(std::string(stats.names[0]) == "policy_loss");
  CHECK(std::string(stats.names[8]) == "n_samples");
  CHECK(stats.values[8] == 200.0);
  CHECK(std::string(stats.names[9]) == "update_ms");

  uint64_t size = 0, written = 0;
  REQUIRE(a.state_size(l.p, &size) == AIDRL_OK);
  std::vector<uint8_t> blob(size);
  CHECK(a.save_state(l.p, blob.data(), size - 1, &written) == AIDRL_E_INVALID_ARG);
  CHECK(std::string(a.last_error(l.p)).find("capacity") != std::string::npos);
  REQUIRE(a.save_state(l.p, blob.data(), size, &written) == AIDRL_OK);
  CHECK(written == size);
  CHECK(std::string(a.last_error(l.p)).empty());

  double before = 0, after = 0;
  a.act(l.p, obs, 3, 0, &before, 1);
  std::vector<uint8_t> bad = blob;
  bad[bad.size() / 3] ^= 1;
  CHECK(a.load_state(l.p, bad.data(), bad.size()) == AIDRL_E_FORMAT);
  CHECK(std::string(a.last_error(l.p)).find("checksum") != std::string::npos);
  bad = blob;
  bad[8] = 7;
  CHECK(a.load_state(l.p, bad.data(), bad.size()) == AIDRL_E_VERSION);
  a.act(l.p, obs, 3, 0, &after, 1);
  CHECK(after == before);

  // A second instance (another seed) loads the state and acts the same.
  Learner m;
  const aidrl_learner_config cfg2 = config(77);
  REQUIRE(a.create(&h.host, &cfg2, &m.p, err, sizeof err) == AIDRL_OK);
  REQUIRE(a.load_state(m.p, blob.data(), blob.size()) == AIDRL_OK);
  double other = 0;
  a.act(m.p, obs, 3, 0, &other, 1);
  CHECK(other == before);
  CHECK(other != 0.0);  // one update moved the mean head off zero
}

TEST_CASE("plugin: wrong lengths and non-finite inputs are rejected with a message", "[plugin]") {
  const aidrl_learner_api& a = api();
  TestHost h;
  h.lists["hidden_sizes"] = {16};
  const aidrl_learner_config cfg = config();
  Learner l;
  char err[256];
  REQUIRE(a.create(&h.host, &cfg, &l.p, err, sizeof err) == AIDRL_OK);
  double obs[3] = {0, 0, 0}, action[2];
  CHECK(a.act(l.p, obs, 2, 0, action, 1) == AIDRL_E_INVALID_ARG);
  CHECK(std::string(a.last_error(l.p)).find("act: obs: length 2, expected 3") != std::string::npos);
  CHECK(a.act(l.p, obs, 3, 0, action, 2) == AIDRL_E_INVALID_ARG);
  obs[2] = NAN;
  CHECK(a.act(l.p, obs, 3, 1, action, 1) == AIDRL_E_INVALID_ARG);
  CHECK(std::string(a.last_error(l.p)).find("not finite") != std::string::npos);
  obs[2] = 0;
  CHECK(a.act(l.p, obs, 3, 1, action, 1) == AIDRL_OK);
  CHECK(a.observe(l.p, 0.0, obs, 4, 0, 0) == AIDRL_E_INVALID_ARG);
  CHECK(a.observe(l.p, NAN, obs, 3, 0, 0) == AIDRL_E_INVALID_ARG);
  CHECK(a.observe(l.p, 0.0, obs, 3, 0, 0) == AIDRL_OK);
  CHECK(std::string(a.last_error(l.p)).empty());
  uint64_t size = 0;
  CHECK(a.state_size(l.p, nullptr) == AIDRL_E_INVALID_ARG);
  CHECK(a.state_size(l.p, &size) == AIDRL_OK);
}

TEST_CASE("plugin: a bad parameter fails create with its code and a message", "[plugin]") {
  const aidrl_learner_api& a = api();
  const aidrl_learner_config cfg = config();
  const auto create_error = [&](TestHost& h, std::string* message) {
    aidrl_learner* p = reinterpret_cast<aidrl_learner*>(&h);  // must be reset to NULL
    char err[256] = "";
    const aidrl_status s = a.create(&h.host, &cfg, &p, err, sizeof err);
    CHECK(p == nullptr);
    *message = err;
    return s;
  };
  std::string msg;
  {
    TestHost h;
    h.texts["activation"] = "sigmoid";
    CHECK(create_error(h, &msg) == AIDRL_E_INVALID_ARG);
    CHECK(msg.find("sigmoid") != std::string::npos);
  }
  {
    TestHost h;
    h.lists["hidden_sizes"] = {128, 0};
    CHECK(create_error(h, &msg) == AIDRL_E_INVALID_ARG);
    CHECK(msg.find("hidden_sizes") != std::string::npos);
  }
  {
    TestHost h;
    h.reals["gamma"] = 1.5;
    CHECK(create_error(h, &msg) == AIDRL_E_INVALID_ARG);
    CHECK(msg.find("gamma") != std::string::npos);
  }
  {
    TestHost h;
    h.reals["epochs"] = 2.5;
    CHECK(create_error(h, &msg) == AIDRL_E_INVALID_ARG);
    CHECK(msg.find("epochs") != std::string::npos);
  }
  {
    TestHost h;
    h.reals.erase("clip_range");  // the host cannot resolve it
    CHECK(create_error(h, &msg) == AIDRL_E_INVALID_ARG);
    CHECK(msg.find("clip_range") != std::string::npos);
  }
  {
    TestHost h;
    aidrl_learner_config zero = cfg;
    zero.n_action = 0;
    aidrl_learner* p = nullptr;
    char err[256] = "";
    CHECK(a.create(&h.host, &zero, &p, err, sizeof err) == AIDRL_E_INVALID_ARG);
    CHECK(std::string(err).find("action size") != std::string::npos);
    char tiny[8];
    CHECK(a.create(&h.host, nullptr, &p, tiny, sizeof tiny) == AIDRL_E_INVALID_ARG);
    CHECK(std::strlen(tiny) == 7);  // truncated into the caller's buffer
  }
}
