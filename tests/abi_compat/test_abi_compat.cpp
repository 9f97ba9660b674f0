// ABI compatibility: the current host against what was compiled for ABI 1.0.
// The frozen header's layout must survive in the current plugin.h member by
// member, with no tail padding in any struct; a plugin built against the
// frozen header must load and run in today's host (PluginLibrary, Session)
// exactly as it computes, with the host supplying what 1.1 added (the
// start state: the middle of each state range); and plugins built against
// a future 1.3 header must run in today's 1.2 host, which hands them the
// structs of its own size. The other direction, today's plugins in a 1.0
// host, is frozen_host.c (a ctest).
#include "layout_fields.h"

#include <aidrl/core/controller_model.hpp>
#include <aidrl/core/errors.hpp>
#include <aidrl/core/plugin_library.hpp>
#include <aidrl/core/session.hpp>
#include <aidrl/core/tuning.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <iterator>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace {

std::string frozen_plugin() { return std::string(AIDRL_TEST_FROZEN_PLUGIN_DIR) + "/aidrl_frozen_lag.so"; }
const std::string kFutureDir = AIDRL_TEST_FUTURE_PLUGIN_DIR;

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
}

TEST_CASE("every struct of the current plugin.h ends without tail padding", "[abi_compat]") {
  // Tail padding would let a 4-byte member appended in a minor leave sizeof
  // (and so struct_size) unchanged: a reader could not tell old from new.
  size_t n = 0, nf = 0;
  const aidrl_struct_end_row *ends = aidrl_current_struct_ends(&n);
  const aidrl_layout_row *frozen = aidrl_frozen_layout(&nf);
  std::set<std::string> frozen_types, listed;
  for (size_t i = 0; i < nf; ++i) frozen_types.insert(frozen[i].type);
  for (size_t i = 0; i < n; ++i) {
    INFO(ends[i].type << " ends with " << ends[i].last_member);
    listed.insert(ends[i].type);
    CHECK(ends[i].type_size == ends[i].last_member_end);
  }
  // Every boundary struct is checked: the 1.0 ones and those added since.
  std::set<std::string> added;
  std::set_difference(listed.begin(), listed.end(), frozen_types.begin(), frozen_types.end(),
                      std::inserter(added, added.end()));
  CHECK(std::includes(listed.begin(), listed.end(), frozen_types.begin(), frozen_types.end()));
  CHECK(added == std::set<std::string>{"aidrl_dense_layer", "aidrl_policy_network", "aidrl_prior_law"});
}

TEST_CASE("the AIDRL_<STRUCT>_SIZE_V1_0 constants are the ends of the frozen 1.0 structs", "[abi_compat]") {
  size_t n = 0, nf = 0;
  const aidrl_struct_end_row *ends = aidrl_current_struct_ends(&n);
  const aidrl_layout_row *frozen = aidrl_frozen_layout(&nf);
  for (size_t i = 0; i < n; ++i) {
    if (ends[i].size_v1_0 == 0) continue;  // added after 1.0 (ABI 1.2's description structs)
    size_t frozen_end = 0, frozen_size = 0;
    for (size_t j = 0; j < nf; ++j)
      if (std::strcmp(frozen[j].type, ends[i].type) == 0) {
        frozen_end = std::max(frozen_end, frozen[j].offset + frozen[j].member_size);
        frozen_size = frozen[j].type_size;
      }
    INFO(ends[i].type);
    // A 1.0 writer's struct_size (its sizeof) covers every 1.0 member, and
    // the constant asks for no byte more: a 1.0 struct is always accepted.
    CHECK(ends[i].size_v1_0 == frozen_end);
    CHECK(ends[i].size_v1_0 <= frozen_size);
    CHECK(ends[i].size_v1_0 <= ends[i].type_size);
  }
  // Spelled out for the two structs that had tail padding in 1.0.
  CHECK(AIDRL_PARAM_INFO_SIZE_V1_0 == offsetof(aidrl_param_info, flags) + sizeof(uint32_t));
  CHECK(AIDRL_LEARNER_CONFIG_SIZE_V1_0 ==
        offsetof(aidrl_learner_config, steps_per_update) + sizeof(uint32_t));
}

TEST_CASE("ABI 1.1 appends state_start to aidrl_plant_info and nothing else", "[abi_compat]") {
  CHECK(AIDRL_ABI_MAJOR == 1);
  CHECK(AIDRL_ABI_MINOR >= 1);
  CHECK(offsetof(aidrl_plant_info, state_start) == AIDRL_PLANT_INFO_SIZE_V1_0);
  CHECK(AIDRL_PLANT_INFO_SIZE_V1_1 == AIDRL_PLANT_INFO_SIZE_V1_0 + sizeof(const double *));
  CHECK(sizeof(aidrl_plant_info) == AIDRL_PLANT_INFO_SIZE_V1_1);
  // A 1.0 plugin's info (struct_size = the 1.0 end) does not cover it.
  aidrl_plant_info info{};
  info.struct_size = AIDRL_PLANT_INFO_SIZE_V1_0;
  CHECK_FALSE(AIDRL_STRUCT_HAS(&info, aidrl_plant_info, state_start));
  info.struct_size = AIDRL_PLANT_INFO_SIZE_V1_1;
  CHECK(AIDRL_STRUCT_HAS(&info, aidrl_plant_info, state_start));
}

TEST_CASE("AIDRL_STRUCT_HAS covers exactly the members inside struct_size", "[abi_compat]") {
  aidrl_learner_config config{};
  config.struct_size = static_cast<uint32_t>(offsetof(aidrl_learner_config, seed));
  CHECK(AIDRL_STRUCT_HAS(&config, aidrl_learner_config, residual));
  CHECK_FALSE(AIDRL_STRUCT_HAS(&config, aidrl_learner_config, seed));
  config.struct_size += 7;  // one byte short of seed's end
  CHECK_FALSE(AIDRL_STRUCT_HAS(&config, aidrl_learner_config, seed));
  config.struct_size += 1;
  CHECK(AIDRL_STRUCT_HAS(&config, aidrl_learner_config, seed));
  CHECK_FALSE(AIDRL_STRUCT_HAS(&config, aidrl_learner_config, reserved0));
}

TEST_CASE("a plugin built against the frozen v1.0 header loads in the current host", "[abi_compat]") {
  auto lib = aidrl::PluginLibrary::open(frozen_plugin());
  CHECK(lib->name() == "frozen_lag");
  CHECK(lib->kind() == AIDRL_KIND_PLANT);
  CHECK(lib->descriptor().abi_major == 1);
  CHECK(lib->descriptor().abi_minor == 0);
  CHECK(lib->abi_minor() == 0);  // the lower of plugin (0) and host (2)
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
  // Its 1.0 info ends before state_start: the host starts it in the middle
  // of its state range [0, 10] cm, never reading past the struct.
  CHECK(session.plant().info().raw->struct_size < AIDRL_PLANT_INFO_SIZE_V1_1);
  CHECK(session.plant().info().state_start == std::vector<double>{5.0});
  CHECK_FALSE(session.plant().info().state_start_declared);
  CHECK(session.tracking().start_state == std::vector<double>{5.0});
  CHECK(session.tracking().start_description ==
        "the middle of each state's nominal range (the plant declares no start state) (x = 5 cm)");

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

TEST_CASE("ABI 1.2 appends describe_law and describe_policy to the tables and nothing else", "[abi_compat]") {
  CHECK(AIDRL_ABI_MINOR == 2);
  CHECK(offsetof(aidrl_prior_api, describe_law) == AIDRL_PRIOR_API_SIZE_V1_0);
  CHECK(sizeof(aidrl_prior_api) == AIDRL_PRIOR_API_SIZE_V1_2);
  CHECK(offsetof(aidrl_learner_api, describe_policy) == AIDRL_LEARNER_API_SIZE_V1_0);
  CHECK(sizeof(aidrl_learner_api) == AIDRL_LEARNER_API_SIZE_V1_2);
  aidrl_prior_api old_table{};
  old_table.struct_size = AIDRL_PRIOR_API_SIZE_V1_0;
  CHECK_FALSE(AIDRL_STRUCT_HAS(&old_table, aidrl_prior_api, describe_law));
}

// A 1.0 prior next to today's: both run, only today's can be exported, and
// the old one's refusal says which ABI it lacks.
TEST_CASE("a prior built against the frozen v1.0 header runs but is refused by export", "[abi_compat]") {
  const std::string plant =
      "[plant]\nplugin = \"frozen_lag\"\ntau = 8.0\ngain = 1.5\nsample_time = 0.5\n\n"
      "[task]\nepisode_steps = 60\n\n"
      "[evaluation]\nepisodes = \"" AIDRL_TEST_SOURCE_DIR "/tests/abi_compat/eval_episodes.csv\"\n";
  aidrl::SessionOptions options;
  options.plugin_dirs = {AIDRL_TEST_FROZEN_PLUGIN_DIR};
  const auto session_with = [&](const std::string &prior) {
    return std::make_unique<aidrl::Session>(
        aidrl::Manifest::parse(plant + "\n[prior]\nplugin = \"" + prior + "\"\nkp = 0.8\nu0 = 1.0\n",
                               "<abi_compat>", AIDRL_TEST_SOURCE_DIR),
        options);
  };
  auto old_prior = session_with("frozen_gain");
  auto new_prior = session_with("p_controller");
  CHECK(old_prior->prior()->library().descriptor().abi_minor == 0);
  CHECK(old_prior->evaluate().return_spread.mean ==
        Approx(new_prior->evaluate().return_spread.mean).epsilon(1e-12));

  CHECK_FALSE(old_prior->prior()->can_describe_law());
  try {
    aidrl::describe_controller(old_prior->plant(), old_prior->prior(), nullptr, old_prior->task(), {});
    FAIL("describe_controller accepted a 1.0 prior");
  } catch (const aidrl::PluginCallError &e) {
    CHECK(e.status() == AIDRL_E_UNSUPPORTED);
    CHECK_THAT(e.what(), Catch::Contains("prior 'frozen_gain' cannot describe its law for export") &&
                             Catch::Contains("came with plugin ABI 1.2; its plugin implements ABI 1.0"));
  }
  REQUIRE(new_prior->prior()->can_describe_law());
  const aidrl::ControllerModel m =
      aidrl::describe_controller(new_prior->plant(), new_prior->prior(), nullptr, new_prior->task(), {});
  REQUIRE(m.prior.has_value());
  CHECK(m.prior->kp == std::vector<double>{0.8});
  CHECK(m.prior->u0 == std::vector<double>{1.0});
  CHECK(m.prior->ki == std::vector<double>{0.0});
}

// ---------------------------------------------------------------------------
// A plugin built against a future 1.3 header (tests/abi_compat/future: the
// current plugin.h with uint64_t future_member appended to aidrl_host,
// aidrl_learner_config, aidrl_tuning_plant and aidrl_plant_info, a function
// appended to aidrl_plant_api, and minor 3) in today's 1.2 host, whose
// structs are smaller. Before the fix, ppo and pi_controller compared
// struct_size with their own (now larger) sizeof and refused.

namespace {

bool in_future_dir(const aidrl::PluginLibrary &lib) { return lib.path().rfind(kFutureDir + "/", 0) == 0; }

aidrl::SessionOptions future_first(aidrl::Logger *logger) {
  aidrl::SessionOptions options;
  options.logger = logger;
  options.plugin_dirs = {kFutureDir};
  return options;
}

const char *const kTankWithP =
    "[plant]\nplugin = \"double_tank\"\n\n"
    "[prior]\nplugin = \"p_controller\"\nkp = 2.0\nu0 = 5.0\n\n"
    "[task]\nepisode_steps = 200\n\n"
    "[evaluation]\nepisodes = \"" AIDRL_TEST_SOURCE_DIR "/examples/data/double_tank_eval_episodes.csv\"\n";

}  // namespace

TEST_CASE("a plant built against a future 1.3 header runs in today's host and finds no future_member",
          "[abi_compat][future]") {
  // Both directions of growth at once: the probe reads a 1.0 aidrl_host,
  // and hands today's host (and today's p_controller, which reads the
  // plant's info) an info struct and a table larger than their sizeof here.
  const std::string text =
      "[plant]\nplugin = \"future_probe\"\nsample_time = 0.5\n\n"
      "[prior]\nplugin = \"p_controller\"\nkp = 0.8\nu0 = 1.0\n\n"
      "[task]\nepisode_steps = 60\n\n"
      "[evaluation]\nepisodes = \"" AIDRL_TEST_SOURCE_DIR "/tests/abi_compat/eval_episodes.csv\"\n";
  KeepLogger logger;
  aidrl::Session session(aidrl::Manifest::parse(text, "<abi_compat>", AIDRL_TEST_SOURCE_DIR),
                         future_first(&logger));
  CHECK(session.plant().library().descriptor().abi_minor == 3);
  CHECK(session.plant().library().abi_minor() == 2);  // the lower: today's host is 1.2
  const auto *table = static_cast<const aidrl_plant_api *>(session.plant().library().descriptor().api);
  CHECK(table->struct_size == sizeof(aidrl_plant_api) + sizeof(void *));
  REQUIRE(session.plant().info().raw != nullptr);
  CHECK(session.plant().info().raw->struct_size == sizeof(aidrl_plant_info) + sizeof(uint64_t));
  // The 1.1 member inside the larger struct is read: the probe declares x = 3 cm.
  CHECK(session.plant().info().state_start == std::vector<double>{3.0});
  CHECK(session.plant().info().state_start_declared);
  CHECK(session.tracking().start_description == "the plant's nominal start state (x = 3 cm)");

  const aidrl::EvalResult r = session.evaluate();
  REQUIRE(r.returns.size() == 5);
  const double setpoints[5] = {2.0, 5.0, 8.0, 1.0, 6.5}, initial[5] = {0.0, 9.0, 3.0, 6.0, 6.5};
  for (int e = 0; e < 5; ++e) {
    double x = initial[e], ret = 0.0;
    for (int t = 0; t < 60; ++t) {
      const double u = std::fmin(std::fmax(0.8 * (setpoints[e] - x) + 1.0, 0.0), 10.0);
      x = 0.5 * x + 0.5 * u;
      ret -= std::fabs(setpoints[e] - x);
    }
    INFO("episode " << e);
    CHECK(r.returns[static_cast<size_t>(e)] == Approx(ret).epsilon(1e-12));
  }
  // The probe read aidrl_host::future_member only under AIDRL_STRUCT_HAS:
  // today's host declares its own size (aidrl_host has not grown since
  // 1.0) and minor 2, so the member is absent.
  const std::string expected = "future_probe: host struct_size " + std::to_string(AIDRL_HOST_SIZE_V1_0) +
                               ", abi_minor 2: future_member absent (0)";
  bool seen = false;
  for (const std::string &l : logger.lines()) seen |= l.find(expected) != std::string::npos;
  CHECK(seen);
}

TEST_CASE("ppo rebuilt against a future 1.3 header is created and learns in today's host",
          "[abi_compat][future]") {
  KeepLogger logger;
  const std::string text = std::string(kTankWithP) +
                           "\n[learner]\nplugin = \"ppo\"\nhidden_sizes = [16, 16]\n\n"
                           "[training]\nepisodes_per_update = 1\n";
  // Before the fix: PluginCallError "aidrl_learner_config is too small
  // (struct_size 32)", as the rebuilt plugin's sizeof is 40.
  aidrl::Session session(aidrl::Manifest::parse(text, "<abi_compat>", AIDRL_TEST_SOURCE_DIR),
                         future_first(&logger));
  REQUIRE(session.learner() != nullptr);
  CHECK(in_future_dir(session.learner()->library()));
  CHECK(session.learner()->library().descriptor().abi_minor == 3);
  CHECK(session.learner()->library().abi_minor() == 2);

  // A residual learner starts from a zero mean action: the evaluation is
  // the P prior's own, the reference figure of examples/p_prior.toml.
  CHECK(session.evaluate().return_spread.mean == Approx(-371.6515).margin(5e-5));

  aidrl::Learner &learner = *session.learner();
  std::vector<double> obs(learner.n_obs(), 0.1), action(learner.n_action());
  for (int t = 0; t < 200; ++t) {
    learner.act(obs.data(), true, action.data());
    obs[0] = 0.9 * obs[0] + 0.01 * action[0];
    learner.observe(-std::fabs(obs[0]), obs.data(), false, (t + 1) % 100 == 0);
  }
  const aidrl::LearnerStats stats = learner.update();
  REQUIRE(stats.names.size() == 10);
  CHECK(stats.names[0] == "policy_loss");
  CHECK(stats.names[8] == "n_samples");
  CHECK(stats.values[8] == 200.0);
}

TEST_CASE("pi_controller rebuilt against a future 1.3 header tunes in today's host", "[abi_compat][future]") {
  KeepLogger logger;
  const std::string text =
      "[plant]\nplugin = \"double_tank\"\n\n"
      "[prior]\nplugin = \"pi_controller\"\nkp = 2.0\nki = 0.0\nu0 = 5.0\ntune_max_evaluations = 15\n\n"
      "[task]\nepisode_steps = 100\n\n"
      "[tuning]\nseed = 1\nepisodes = 2\n\n"
      "[evaluation]\nepisodes = \"" AIDRL_TEST_SOURCE_DIR "/examples/data/double_tank_eval_episodes.csv\"\n";
  aidrl::Session session(aidrl::Manifest::parse(text, "<abi_compat>", AIDRL_TEST_SOURCE_DIR),
                         future_first(&logger));
  REQUIRE(session.prior() != nullptr);
  CHECK(in_future_dir(session.prior()->library()));
  // Before the fix: "the tuning plant's struct_size 72 is below 80".
  const aidrl::TuneReport report = aidrl::tune_prior(session);
  REQUIRE(report.after.count("kp") == 1);
  REQUIRE(report.after.at("kp").size() == 1);  // one loop
  CHECK(std::isfinite(report.after.at("kp").front()));
  CHECK(report.cost_after <= report.cost_before);
}
