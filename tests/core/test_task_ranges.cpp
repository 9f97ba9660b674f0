// The per-entry [task] values (docs/canonical-task.md, docs/observation.md):
// set-point ranges per output, initial ranges per state, action scale and
// offset per input, error weights per output. Each takes one number for
// every entry or a list of one per entry, defaults to the plant's declared
// ranges, and is refused with file, line and key when it does not fit the
// plant. The plant is the mixer fixture, whose every range and unit differs:
// states temp [20, 80] degC, conc [0, 2] g/l, flow [1, 3] l/s; outputs temp,
// conc; inputs heat [0, 100] %, feed [1, 3] l/s; sample time 0.5 s.
#include "test_support.hpp"

#include <aidrl/core/closed_loop.hpp>
#include <aidrl/core/errors.hpp>
#include <aidrl/core/session.hpp>
#include <aidrl/core/task.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>

using namespace aidrl;
using namespace aidrl_test;
using Catch::Contains;
using Vec = std::vector<double>;

namespace {

const std::string kMixer = "[plant]\nplugin = \"mixer\"\n\n[task]\n";  // [task] is line 4

struct MixerSession {
  explicit MixerSession(const std::string &task_lines)
      : session(parse_manifest(kMixer + task_lines, dir.path()), fixture_options(&log)) {}
  TempDir dir;
  CapturingLogger log;
  Session session;
};

// The message of the ManifestError that opening the mixer with these [task]
// lines throws (any other outcome fails the test).
std::string task_error(const std::string &task_lines) {
  try {
    MixerSession s(task_lines);
  } catch (const ManifestError &e) {
    return e.what();
  }
  FAIL("no ManifestError for [task] " << task_lines);
  return {};
}

// A plant of two outputs on one range and one input, built by hand.
PlantInfo two_output_info() {
  PlantInfo p;
  p.n_state = 2;
  p.n_output = 2;
  p.n_input = 1;
  p.sample_time_s = 1.0;
  p.state_min = p.output_min = {0.0, 0.0};
  p.state_max = p.output_max = {10.0, 10.0};
  p.input_min = {0.0};
  p.input_max = {4.0};
  p.output_names = {"a", "b"};
  return p;
}

ParamValue list_value(Vec v) {
  ParamValue p;
  p.type = AIDRL_PARAM_REAL_LIST;
  p.list = std::move(v);
  return p;
}

}  // namespace

TEST_CASE("without [task] every range and action map comes from the plant's declared ranges", "[task]") {
  MixerSession s("");
  const Task &t = s.session.task();
  CHECK(t.setpoint_min == Vec{20.0, 0.0});
  CHECK(t.setpoint_max == Vec{80.0, 2.0});
  CHECK(t.initial_min == Vec{20.0, 0.0, 1.0});
  CHECK(t.initial_max == Vec{80.0, 2.0, 3.0});
  CHECK(t.action_offset == Vec{50.0, 2.0});  // the middle of [0, 100] % and [1, 3] l/s
  CHECK(t.action_scale == Vec{50.0, 1.0});   // half their widths
  CHECK(t.error_weights == Vec{1.0, 1.0});
  CHECK(t.obs_state_min == Vec{20.0, 0.0, 1.0});
  CHECK(t.obs_state_max == Vec{80.0, 2.0, 3.0});
}

TEST_CASE("a per-entry [task] key takes one number for every entry or a list of one per entry", "[task]") {
  SECTION("lists") {
    MixerSession s(
        "setpoint_min = [30, 0.5]\nsetpoint_max = [70, 1.5]\ninitial_state_min = [25, 0, 1.5]\n"
        "initial_state_max = [75, 2, 2.5]\naction_scale = [10, 0.25]\naction_offset = [40, 1.5]\n"
        "error_weights = [2, 0.5]\n");
    const Task &t = s.session.task();
    CHECK(t.setpoint_min == Vec{30.0, 0.5});
    CHECK(t.setpoint_max == Vec{70.0, 1.5});
    CHECK(t.initial_min == Vec{25.0, 0.0, 1.5});
    CHECK(t.initial_max == Vec{75.0, 2.0, 2.5});
    CHECK(t.action_scale == Vec{10.0, 0.25});
    CHECK(t.action_offset == Vec{40.0, 1.5});
    CHECK(t.error_weights == Vec{2.0, 0.5});
  }
  SECTION("one number broadcasts") {
    MixerSession s("action_scale = 0.5\naction_offset = 1.5\nerror_weights = 3\n");
    const Task &t = s.session.task();
    CHECK(t.action_scale == Vec{0.5, 0.5});
    CHECK(t.action_offset == Vec{1.5, 1.5});
    CHECK(t.error_weights == Vec{3.0, 3.0});
    CHECK(t.setpoint_min == Vec{20.0, 0.0});  // the keys left out keep the plant's ranges
  }
  SECTION("one number broadcasts to outputs that share a range") {
    ParamSet p = ParamSet::defaults(task_schema());
    p.set("setpoint_min", list_value({2.0}));
    p.set("initial_state_max", list_value({8.0}));
    const Task t = Task::from_params(p, two_output_info());
    CHECK(t.setpoint_min == Vec{2.0, 2.0});
    CHECK(t.setpoint_max == Vec{10.0, 10.0});
    CHECK(t.initial_min == Vec{0.0, 0.0});
    CHECK(t.initial_max == Vec{8.0, 8.0});
    CHECK(t.action_offset == Vec{2.0});
    CHECK(t.action_scale == Vec{2.0});
  }
}

TEST_CASE("a per-entry [task] list of the wrong length names file, line, key and the entries", "[task]") {
  CHECK_THAT(task_error("setpoint_min = [30, 0.5, 1]\n"),
             Contains("test.toml:5: [task] setpoint_min: 3 values for 2 outputs; give one number for every "
                      "output or a list of 2, one per output (temp, conc)"));
  CHECK_THAT(task_error("episode_steps = 10\ninitial_state_max = [70, 1]\n"),
             Contains("test.toml:6: [task] initial_state_max: 2 values for 3 states") &&
                 Contains("a list of 3, one per state (temp, conc, flow)"));
  CHECK_THAT(task_error("action_scale = [1, 2, 3]\n"),
             Contains("test.toml:5: [task] action_scale: 3 values for 2 inputs") && Contains("(heat, feed)"));
  CHECK_THAT(task_error("action_offset = [1]\naction_scale = [1, 1]\nerror_weights = []\n"),
             Contains("test.toml:7: [task] error_weights: 0 values for 2 outputs"));
}

TEST_CASE("a set-point or initial limit outside the plant's nominal range is refused, entry by entry",
          "[task]") {
  CHECK_THAT(
      task_error("setpoint_max = [90, 1]\n"),
      Contains("test.toml:5: [task] setpoint_max: 90 degC for output temp is outside the plant's nominal "
               "range [20, 80] degC; give a value inside it, or leave setpoint_max out to use that range"));
  CHECK_THAT(
      task_error("setpoint_min = [30, -1]\n"),
      Contains("test.toml:5: [task] setpoint_min: -1 g/l for output conc is outside the plant's nominal "
               "range [0, 2] g/l"));
  CHECK_THAT(task_error("initial_state_min = [20, 0, 0.5]\n"),
             Contains("test.toml:5: [task] initial_state_min: 0.5 l/s for state flow is outside the plant's "
                      "nominal range [1, 3] l/s"));
  // One number for every entry must fit every entry's range.
  CHECK_THAT(task_error("initial_state_max = 2.5\n"),
             Contains("test.toml:5: [task] initial_state_max: 2.5 degC for state temp is outside"));
  CHECK_THAT(task_error("setpoint_max = [inf, 1]\n"),
             Contains("test.toml:5: [task] setpoint_max: inf for output temp is not a finite number"));
}

TEST_CASE("an empty range is refused at the key the manifest gave", "[task]") {
  CHECK_THAT(task_error("setpoint_min = [50, 1]\nsetpoint_max = [40, 1.5]\n"),
             Contains("test.toml:5: [task] setpoint_min: the range [50, 40] degC of output temp is empty: "
                      "setpoint_min must be below setpoint_max"));
  // Only the upper end given: the message points at it.
  CHECK_THAT(task_error("\nsetpoint_max = [20, 1]\n"),
             Contains("test.toml:6: [task] setpoint_max: the range [20, 20] degC of output temp is empty"));
  // An initial range must not be empty either.
  CHECK_THAT(task_error("initial_state_min = [30, 1, 2]\ninitial_state_max = [70, 1, 2.5]\n"),
             Contains("test.toml:5: [task] initial_state_min: the range [1, 1] g/l of state conc is empty: "
                      "initial_state_min must be below initial_state_max"));
  // A plant that declares a range that cannot scale an observation is at fault, whatever the manifest says.
  PlantInfo flat = two_output_info();
  flat.output_max[1] = 0.0;
  CHECK_THROWS_MATCHES(
      Task::from_params(ParamSet::defaults(task_schema()), flat), PluginError,
      Catch::Matchers::Message("the plant declares the nominal range [0, 0] for output b, which "
                               "cannot scale an observation: it must be finite and its lower "
                               "end below its upper end"));
  PlantInfo unbounded = two_output_info();
  unbounded.state_max[0] = HUGE_VAL;
  ParamSet given = ParamSet::defaults(task_schema());
  given.set("initial_state_max", list_value({5.0}));
  CHECK_THROWS_WITH(
      Task::from_params(given, unbounded),
      Contains("the plant declares the nominal range [0, inf] for state 1, which cannot scale"));
}

TEST_CASE("a per-entry [task] value that is not a number is a type error on its line", "[task]") {
  CHECK_THAT(task_error("setpoint_min = \"low\"\n"),
             Contains("test.toml:5: [task] setpoint_min: wrong type: expected a number or a list"));
  CHECK_THAT(task_error("setpoint_min = [30, \"x\"]\n"),
             Contains("test.toml:5: [task] setpoint_min: wrong type: expected a number, got a string"));
  CHECK_THAT(task_error("action_scale = [1, -2]\n"),
             Contains("test.toml:5: [task] action_scale: value -2.0 is out of range [0, inf]"));
  CHECK_THAT(task_error("error_weights = [true, 1]\n"),
             Contains("test.toml:5: [task] error_weights: wrong type"));
}

TEST_CASE("error weights must not all be 0, and an input without a finite range needs its action keys",
          "[task]") {
  CHECK_THAT(task_error("error_weights = 0\n"),
             Contains("test.toml:5: [task] error_weights: every weight is 0, so the reward would be 0"));
  CHECK_NOTHROW(MixerSession("error_weights = [0, 1]\n"));

  PlantInfo open = two_output_info();
  open.input_min = {-HUGE_VAL};
  const ParamSet defaults = ParamSet::defaults(task_schema());
  CHECK_THROWS_MATCHES(
      Task::from_params(defaults, open, "open.toml"), ManifestError,
      Catch::Matchers::Message("open.toml: [task] action_scale: the plant declares the range "
                               "[-inf, 4] for input 1, which gives no default; give "
                               "action_scale in [task]"));
  ParamSet given = defaults;
  given.set("action_scale", list_value({1.0}));
  given.set("action_offset", list_value({0.0}));
  const Task t = Task::from_params(given, open, "open.toml");
  CHECK(t.action_scale == Vec{1.0});
  CHECK(t.action_offset == Vec{0.0});
}

TEST_CASE("the reward is minus the weighted sum over outputs, as computed by hand", "[task]") {
  ParamSet p = ParamSet::defaults(task_schema());
  p.set("error_weights", list_value({2.0, 0.5}));
  const Task abs_task = Task::from_params(p, two_output_info());
  const double y[2] = {3.0, 1.0}, r[2] = {5.0, -0.5};
  CHECK(abs_task.reward_of(y, r, 2) == -(2.0 * 2.0 + 0.5 * 1.5));
  ParamValue sq;
  sq.type = AIDRL_PARAM_STRING;
  sq.text = "squared_error";
  p.set("reward", sq);
  const Task sq_task = Task::from_params(p, two_output_info());
  CHECK(sq_task.reward_of(y, r, 2) == -(2.0 * 4.0 + 0.5 * 2.25));

  // Through the loop on the mixer, no prior, no learner: u = the offsets (50 %, 2 l/s).
  // From temp = 30, conc = 1: temp' = 30 + (20 + 30 - 30) / 4 = 35, conc' = 1 + (2 - 1 - 1) / 2 = 1.
  MixerSession s("error_weights = [2, 0.5]\n");
  ClosedLoop loop(s.session.plant(), nullptr, nullptr, s.session.task());
  const double x0[3] = {30.0, 1.0, 2.0}, r0[2] = {40.0, 0.5};
  loop.start(0, x0, r0);
  const double reward = loop.step(false, false, false);
  CHECK(loop.u()[0] == 50.0);
  CHECK(loop.u()[1] == 2.0);
  CHECK(loop.y()[0] == 35.0);
  CHECK(loop.y()[1] == 1.0);
  CHECK(reward == -(2.0 * 5.0 + 0.5 * 0.5));
}

TEST_CASE("the observation layout says what observe() writes, entry by entry", "[task]") {
  MixerSession s("setpoint_min = [30, 0.5]\nsetpoint_max = [70, 1.5]\nintegral_error = true\n");
  const Task &t = s.session.task();
  const PlantInfo &info = s.session.plant().info();
  const std::vector<ObservationEntry> layout = t.observation_layout(info);
  REQUIRE(layout.size() == t.n_obs(info));
  REQUIRE(layout.size() == 7);  // 3 states, 2 set points, 2 integrated errors
  using Kind = ObservationEntry::Kind;
  CHECK((layout[0].kind == Kind::State && layout[0].of == 0 && layout[0].lo == 20.0 && layout[0].hi == 80.0));
  CHECK((layout[2].kind == Kind::State && layout[2].of == 2 && layout[2].lo == 1.0 && layout[2].hi == 3.0));
  CHECK(
      (layout[4].kind == Kind::Setpoint && layout[4].of == 1 && layout[4].lo == 0.5 && layout[4].hi == 1.5));
  CHECK((layout[6].kind == Kind::IntegralError && layout[6].of == 1 && layout[6].scale == 100.0 &&
         layout[6].clip == 3.0));
  const double x[3] = {35.0, 1.5, 2.5}, r[2] = {60.0, 1.0}, z[2] = {-50.0, 400.0};
  double obs[7];
  t.observe(x, r, z, 3, 2, obs);
  for (std::size_t i = 0; i < layout.size(); ++i) {
    const ObservationEntry &e = layout[i];
    double want = 0.0;
    if (e.kind == Kind::IntegralError)
      want = std::fmax(-e.clip, std::fmin(e.clip, z[e.of] / e.scale));
    else
      want = 2.0 * ((e.kind == Kind::State ? x[e.of] : r[e.of]) - e.lo) / (e.hi - e.lo) - 1.0;
    CHECK(obs[i] == Approx(want).margin(1e-15));
  }
}

namespace {

// A mixer manifest with a learner, written to dir; returns its path.
std::string write_mixer_manifest(const TempDir &dir) {
  const std::string path = dir.file("mixer.toml");
  write_text(path, kMixer +
                       "setpoint_min = [30, 0.5]\nsetpoint_max = [70, 1.5]\nerror_weights = [2, 0.5]\n"
                       "integral_error = true\naction_offset = [40, 1.5]\n\n"
                       "[learner]\nplugin = \"test_learner\"\n");
  return path;
}

CommandResult describe(const std::string &manifest, const std::string &extra = "") {
  return run_command(shell_quote(cli_path()) + " describe " + shell_quote(manifest) + " --plugin-path " +
                         shell_quote(fixture_dir()) + extra,
                     true);
}

}  // namespace

TEST_CASE("aidrl describe MANIFEST prints the resolved task with the plant's names and units",
          "[task][cli]") {
  TempDir dir;
  const CommandResult r = describe(write_mixer_manifest(dir));
  REQUIRE(r.exit_status == 0);
  for (const char *line : {
           "plant 'mixer', learner 'test_learner'",
           "Observation (7 entries",
           "  [0] temp [degC] mapped from [20, 80] to [-1, 1]\n",
           "  [2] flow [l/s] mapped from [1, 3] to [-1, 1]\n",
           "  [3] r_temp [degC] mapped from [30, 70] to [-1, 1]\n",
           "  [4] r_conc [g/l] mapped from [0.5, 1.5] to [-1, 1]\n",
           "  [6] integral of (r_conc - conc) [g/l*s] divided by 100, clipped to [-3, 3]\n",
           "  [0] heat [%]: heat = 40 + 50 * a0, saturated to [0, 100] %\n",
           "  [1] feed [l/s]: feed = 1.5 + 1 * a1, saturated to [1, 3] l/s\n",
           "Reward after each step (abs_error): -(2 * |r_temp - temp| + 0.5 * |r_conc - conc|)\n",
           "  r_temp in [30, 70] degC\n",
           "  flow in [1, 3] l/s\n",
           "Episode: 200 samples = 100 s (sample time 0.5 s)\n",
       })
    CHECK_THAT(r.output, Contains(line));
  CHECK_THAT(r.output, !Contains("cm") && !Contains(" V"));

  // The double tank with its P prior: the prior's input, no learner term.
  const CommandResult tank = describe(source_dir() + "/examples/p_prior.toml");
  REQUIRE(tank.exit_status == 0);
  CHECK_THAT(tank.output, Contains("  [0] x1 [cm] mapped from [0, 10] to [-1, 1]\n") &&
                              Contains("  [0] u [V]: u = u_prior, saturated to [0, 10] V\n") &&
                              Contains("Episode: 200 samples = 400 s (sample time 2 s)"));
}

TEST_CASE("aidrl describe MANIFEST --json holds the same description as an object", "[task][cli]") {
  TempDir dir;
  const CommandResult r =
      describe(write_mixer_manifest(dir), " --json --set task.reward='\"squared_error\"'");
  REQUIRE(r.exit_status == 0);
  const nlohmann::json j = nlohmann::json::parse(r.output);
  CHECK(j.at("plant") == "mixer");
  CHECK(j.at("prior").is_null());
  const nlohmann::json &obs = j.at("observation");
  REQUIRE(obs.size() == 7);
  CHECK(obs[3].at("kind") == "setpoint");
  CHECK(obs[3].at("signal") == "r_temp");
  CHECK(obs[3].at("unit") == "degC");
  CHECK(obs[3].at("from") == nlohmann::json({30.0, 70.0}));
  CHECK(obs[6].at("kind") == "integral_error");
  CHECK(obs[6].at("unit") == "g/l*s");
  CHECK(obs[6].at("scale") == 100.0);
  const nlohmann::json &feed = j.at("actions").at(1);
  CHECK(feed.at("input") == "feed");
  CHECK(feed.at("scale") == 1.0);
  CHECK(feed.at("offset") == 1.5);
  CHECK(feed.at("law") == "feed = 1.5 + 1 * a1");
  CHECK(j.at("reward").at("kind") == "squared_error");
  CHECK(j.at("reward").at("formula") == "-(2 * (r_temp - temp)^2 + 0.5 * (r_conc - conc)^2)");
  CHECK(j.at("reward").at("weights")[1] == nlohmann::json({{"output", "conc"}, {"weight", 0.5}}));
  CHECK(j.at("initial_state_ranges")[2] ==
        nlohmann::json({{"state", "flow"}, {"unit", "l/s"}, {"min", 1.0}, {"max", 3.0}}));
  CHECK(j.at("episode") == nlohmann::json({{"samples", 200}, {"sample_time_s", 0.5}, {"seconds", 100.0}}));
}

TEST_CASE("aidrl describe MANIFEST reports a [task] error with file, line and key", "[task][cli]") {
  TempDir dir;
  const std::string path = dir.file("bad.toml");
  write_text(path, kMixer + "setpoint_max = [90, 1]\n");
  const CommandResult r = describe(path);
  CHECK(r.exit_status == 1);
  CHECK_THAT(r.output, Contains("bad.toml:5: [task] setpoint_max: 90 degC for output temp is outside"));
}
