// The rows of a plant: its info, every call of its table with valid and
// invalid arguments and out of order, determinism, the nominal start, the
// time a step takes and the bounds of what it returns.
#include "instances.hpp"
#include "kind_checks.hpp"

#include <aidrl/core/errors.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace aidrl::check {

namespace {

// Steps of the bounds check: fewer on a real-time plant, whose steps take
// a sample time each, so that they fit well inside the check's time out.
uint32_t steps_within(const CheckedPlant &plant, const Subject &subject, uint32_t wanted) {
  if (!plant.realtime()) return wanted;
  const double fit = 0.4 * subject.timeout_s / std::max(plant.info().sample_time_s, 1e-3);
  return static_cast<uint32_t>(std::clamp(fit, 3.0, static_cast<double>(wanted)));
}

// A wall time for people: "25.4 us", "4.41 ms", "2 s".
std::string duration(double seconds) {
  if (seconds < 1e-3) return rounded(seconds * 1e6) + " us";
  if (seconds < 1.0) return rounded(seconds * 1e3) + " ms";
  return rounded(seconds) + " s";
}

std::vector<double> safe_input(const aidrl_plant_info &info) {
  return std::vector<double>(info.input_safe, info.input_safe + info.n_input);
}

void check_range(const char *what, const double *lo, const double *hi, uint32_t n,
                 std::vector<std::string> &problems) {
  for (uint32_t i = 0; i < n; ++i)
    if (!std::isfinite(lo[i]) || !std::isfinite(hi[i]) || lo[i] > hi[i])
      problems.push_back(std::string(what) + "[" + std::to_string(i) + "] = [" + number(lo[i]) + ", " +
                         number(hi[i]) + "] is not a finite range");
}

void check_names(const char *what, const char *const *names, const char *const *units, uint32_t n,
                 std::vector<std::string> &problems) {
  if (names == nullptr || units == nullptr) {
    problems.push_back(std::string(what) + " names or units are NULL");
    return;
  }
  for (uint32_t i = 0; i < n; ++i)
    if (names[i] == nullptr || *names[i] == '\0' || units[i] == nullptr)
      problems.push_back(std::string(what) + " " + std::to_string(i) + " has no name or a NULL unit");
}

std::vector<std::string> info_problems(const aidrl_plant_info &i) {
  std::vector<std::string> problems;
  const uint32_t kinds = i.flags & (AIDRL_PLANT_FLAG_SIMULATOR | AIDRL_PLANT_FLAG_REALTIME);
  if (kinds == 0 || kinds == (AIDRL_PLANT_FLAG_SIMULATOR | AIDRL_PLANT_FLAG_REALTIME))
    problems.push_back(
        "flags must hold exactly one of AIDRL_PLANT_FLAG_SIMULATOR and AIDRL_PLANT_FLAG_REALTIME");
  if (!(std::isfinite(i.sample_time_s) && i.sample_time_s > 0))
    problems.push_back("sample_time_s " + number(i.sample_time_s) + " is not a positive time");
  check_range("input", i.input_min, i.input_max, i.n_input, problems);
  check_range("state", i.state_min, i.state_max, i.n_state, problems);
  check_range("output", i.output_min, i.output_max, i.n_output, problems);
  for (uint32_t k = 0; k < i.n_input; ++k)
    if (!(i.input_safe[k] >= i.input_min[k] && i.input_safe[k] <= i.input_max[k]))
      problems.push_back("input_safe[" + std::to_string(k) + "] = " + number(i.input_safe[k]) +
                         " is outside the input range");
  check_names("state", i.state_names, i.state_units, i.n_state, problems);
  check_names("output", i.output_names, i.output_units, i.n_output, problems);
  check_names("input", i.input_names, i.input_units, i.n_input, problems);
  return problems;
}

}  // namespace

std::string plant_info(const Subject &subject, Probe &probe) {
  auto host = open_host(subject, probe);
  PlantInstance plant = make_plant(*host, probe);
  probe.phase("info");
  const aidrl_plant_info *info = plant.api().info(plant.get());
  if (info == nullptr) fail("info() returned NULL; it must return the instance's sizes and ranges");
  if (info->struct_size < AIDRL_PLANT_INFO_SIZE_V1_0)
    fail("info struct_size " + std::to_string(info->struct_size) + " is smaller than ABI 1.0's " +
         std::to_string(AIDRL_PLANT_INFO_SIZE_V1_0) + ": set it to sizeof(aidrl_plant_info)");
  if (info->n_state == 0 || info->n_output == 0 || info->n_input == 0)
    fail("n_state, n_output and n_input must each be at least 1");
  if (!(info->input_min && info->input_max && info->input_safe && info->state_min && info->state_max &&
        info->output_min && info->output_max))
    fail("a range array (input_min ... output_max) is NULL");
  const std::vector<std::string> problems = info_problems(*info);
  std::string detail;
  for (const std::string &p : problems) detail += (detail.empty() ? "" : "; ") + p;
  if (!detail.empty()) fail(detail);
  return std::string(info->flags & AIDRL_PLANT_FLAG_REALTIME ? "real-time" : "simulator") + ", " +
         counted(info->n_state, "state") + ", " + counted(info->n_output, "output") + ", " +
         counted(info->n_input, "input") + ", sample time " + number(info->sample_time_s) +
         " s; ranges, safe input, names and units";
}

std::string plant_create(const Subject &subject, Probe &probe) {
  auto host = open_host(subject, probe);
  PlantInstance plant = make_plant(*host, probe);
  probe.phase("last_error");
  if (plant.api().last_error(plant.get()) == nullptr) fail("last_error() returned NULL; return \"\" instead");
  probe.phase("destroy");
  plant.destroy();
  probe.phase("destroy(NULL)");
  plant.api().destroy(nullptr);
  return "created with the schema's defaults" +
         (subject.overrides.empty() ? std::string()
                                    : " and " + std::to_string(subject.overrides.size()) + " --set") +
         ", destroyed; destroy(NULL) is a no-op";
}

// ---------------------------------------------------------------- arguments

namespace {

void reset_arguments(CheckedPlant &p, uint64_t seed) {
  const aidrl_plant_api &api = p.api();
  const std::vector<double> x0 = p.nominal_start();
  const double *start = p.realtime() ? nullptr : x0.data();
  const uint32_t nx = p.realtime() ? 0 : p.info().n_state;
  expect_status("reset with x = NULL", api.reset(p.get(), seed, start, nx, nullptr, p.y.data()),
                AIDRL_E_INVALID_ARG, p);
  expect_status("reset with y = NULL", api.reset(p.get(), seed, start, nx, p.x.data(), nullptr),
                AIDRL_E_INVALID_ARG, p);
  if (p.realtime()) {
    expect_status("reset of a real-time plant with a given x0",
                  api.reset(p.get(), seed, x0.data(), p.info().n_state, p.x.data(), p.y.data()),
                  AIDRL_E_INVALID_ARG, p);
  } else {
    std::vector<double> longer = x0;
    longer.push_back(0.0);
    expect_status("reset with x0 of length n_state + 1",
                  api.reset(p.get(), seed, longer.data(), nx + 1, p.x.data(), p.y.data()),
                  AIDRL_E_INVALID_ARG, p);
  }
  p.must_reset(seed, start);
}

void step_arguments(CheckedPlant &p) {
  const aidrl_plant_api &api = p.api();
  std::vector<double> u = safe_input(p.info());
  const uint32_t nu = p.info().n_input;
  double *x = p.x.data(), *y = p.y.data(), *ua = p.u_applied.data();
  expect_status("step with u = NULL", api.step(p.get(), nullptr, nu, x, y, ua), AIDRL_E_INVALID_ARG, p);
  u.push_back(0.0);
  expect_status("step with u of length n_input + 1", api.step(p.get(), u.data(), nu + 1, x, y, ua),
                AIDRL_E_INVALID_ARG, p);
  u.pop_back();
  expect_status("step with u of length n_input - 1", api.step(p.get(), u.data(), nu - 1, x, y, ua),
                AIDRL_E_INVALID_ARG, p);
  expect_status("step with x = NULL", api.step(p.get(), u.data(), nu, nullptr, y, ua), AIDRL_E_INVALID_ARG,
                p);
  expect_status("step with y = NULL", api.step(p.get(), u.data(), nu, x, nullptr, ua), AIDRL_E_INVALID_ARG,
                p);
  expect_status("step with u_applied = NULL", api.step(p.get(), u.data(), nu, x, y, nullptr),
                AIDRL_E_INVALID_ARG, p);
  p.must_step(u);  // the refused calls left the instance as it was
}

// safe_stop and set_param, when the plugin has them.
void optional_arguments(CheckedPlant &p, Probe &probe) {
  const aidrl_plant_api &api = p.api();
  if (api.safe_stop != nullptr) {
    probe.phase("safe_stop");
    expect_ok("safe_stop", api.safe_stop(p.get()), p);
    expect_ok("safe_stop a second time", api.safe_stop(p.get()), p);
  }
  if (api.set_param != nullptr) {
    probe.phase("set_param");
    expect_status("set_param with name = NULL", api.set_param(p.get(), nullptr, 1.0), AIDRL_E_INVALID_ARG, p);
    expect_error("set_param of an unknown name", api.set_param(p.get(), "no_such_parameter", 1.0), p);
  }
}

}  // namespace

std::string plant_invalid_arguments(const Subject &subject, Probe &probe) {
  auto host = open_host(subject, probe);
  CheckedPlant p(*host, probe);
  reset_arguments(p, subject.seed);
  step_arguments(p);
  optional_arguments(p, probe);
  p.destroy();
  return std::string("NULL pointers and wrong lengths refused with AIDRL_E_INVALID_ARG and a message") +
         (p.api().safe_stop ? "; safe_stop repeatable" : "") +
         (p.api().set_param ? "; set_param checks names" : "");
}

std::string plant_call_order(const Subject &subject, Probe &probe) {
  auto host = open_host(subject, probe);
  CheckedPlant p(*host, probe);
  const std::vector<double> u = safe_input(p.info());
  if (p.api().safe_stop != nullptr) {
    probe.phase("safe_stop");
    expect_ok("safe_stop before the first reset", p.api().safe_stop(p.get()), p);
  }
  expect_status("step before the first reset", p.step(u), AIDRL_E_BAD_STATE, p);
  const std::vector<double> x0 = p.nominal_start();
  const double *start = p.realtime() ? nullptr : x0.data();
  p.must_reset(subject.seed, start);
  p.must_step(u);
  p.must_reset(subject.seed + 1, start);  // reset may come again at any time
  p.must_step(u);
  if (p.api().safe_stop != nullptr) {
    probe.phase("safe_stop");
    expect_ok("safe_stop during an episode", p.api().safe_stop(p.get()), p);
    p.must_reset(subject.seed, start);
    p.must_step(u);
  }
  p.destroy();
  return "step before reset refused with AIDRL_E_BAD_STATE and a message; reset again, safe_stop at any time";
}

// ---------------------------------------------------------------- behaviour

namespace {

constexpr uint32_t kTrajectorySteps = 50;

// x, y and u_applied of every step of one episode, one after the other.
std::vector<double> trajectory(CheckedPlant &p, uint64_t seed, const double *x0,
                               const std::vector<std::vector<double>> &inputs) {
  p.must_reset(seed, x0);
  std::vector<double> out(p.x.begin(), p.x.end());
  out.insert(out.end(), p.y.begin(), p.y.end());
  for (const std::vector<double> &u : inputs) {
    p.must_step(u);
    out.insert(out.end(), p.x.begin(), p.x.end());
    out.insert(out.end(), p.y.begin(), p.y.end());
    out.insert(out.end(), p.u_applied.begin(), p.u_applied.end());
  }
  return out;
}

// Throws Finding at the first value where b differs from a.
void expect_same(const std::vector<double> &a, const std::vector<double> &b, const std::string &what) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const bool same = (std::isnan(a[i]) && std::isnan(b[i])) || a[i] == b[i];
    if (!same)
      fail(what + " differs at value " + std::to_string(i) + " of the trajectory: " + number(a[i]) +
           " then " + number(b[i]) +
           "; every random draw must come from the reset's seed (no clock, no global state)");
  }
}

}  // namespace

std::string plant_determinism(const Subject &subject, Probe &probe) {
  auto host = open_host(subject, probe);
  CheckedPlant first(*host, probe);
  if (first.realtime()) throw NotApplicable("a real-time plant measures its trajectory; nothing to seed");
  Draws draws(subject.seed);
  std::vector<std::vector<double>> inputs;
  for (uint32_t k = 0; k < kTrajectorySteps; ++k)
    inputs.push_back(draws.uniform(first.info().input_min, first.info().input_max, first.info().n_input));
  const std::vector<double> x0 = first.nominal_start();
  const std::vector<double> a = trajectory(first, subject.seed, x0.data(), inputs);
  expect_same(a, trajectory(first, subject.seed, x0.data(), inputs), "a second episode with the same seed");
  const std::vector<double> random_start = trajectory(first, subject.seed, nullptr, inputs);
  CheckedPlant second(*host, probe);
  expect_same(a, trajectory(second, subject.seed, x0.data(), inputs), "a second instance with the same seed");
  expect_same(random_start, trajectory(second, subject.seed, nullptr, inputs),
              "a random start (x0 = NULL) with the same seed");
  return "the same seed gives the same " + std::to_string(kTrajectorySteps) +
         "-step trajectory twice, in one instance and in another, from x0 and from a random start";
}

std::string plant_nominal_start(const Subject &subject, Probe &probe) {
  auto host = open_host(subject, probe);
  CheckedPlant p(*host, probe);
  const aidrl_plant_info &info = p.info();
  if (p.realtime()) {
    p.must_reset(subject.seed, nullptr);
  } else {
    const std::vector<double> x0 = p.nominal_start();
    p.must_reset(subject.seed, x0.data());
    for (uint32_t i = 0; i < info.n_state; ++i)
      if (!(std::abs(p.x[i] - x0[i]) <= 1e-9 * (1.0 + std::abs(x0[i]))))
        fail("reset from x0 = " + numbers(x0) + " (the middle of the state ranges) started from x = " +
             numbers(p.x) + "; a simulator starts from the x0 it is given");
  }
  for (double v : p.x)
    if (!std::isfinite(v)) fail("reset wrote a state that is not finite: x = " + numbers(p.x));
  for (double v : p.y)
    if (!std::isfinite(v)) fail("reset wrote an output that is not finite: y = " + numbers(p.y));
  p.must_step(safe_input(info));
  const bool realtime = p.realtime();  // read before destroy(): the info belongs to the instance
  p.destroy();
  return realtime ? "reset (measured start) and a step at the safe input"
                  : "reset from x0 = the middle of the state ranges starts there; a step at the safe input";
}

std::string plant_step_budget(const Subject &subject, Probe &probe) {
  auto host = open_host(subject, probe);
  CheckedPlant p(*host, probe);
  if (p.realtime()) throw NotApplicable("a real-time plant paces its steps by the wall clock");
  const aidrl_plant_info &info = p.info();
  const std::vector<double> x0 = p.nominal_start();
  p.must_reset(subject.seed, x0.data());
  Draws draws(subject.seed);
  double longest = 0.0, total = 0.0;
  const uint32_t steps = 200;
  for (uint32_t k = 0; k < steps; ++k) {
    const std::vector<double> u = draws.uniform(info.input_min, info.input_max, info.n_input);
    const auto start = std::chrono::steady_clock::now();
    p.must_step(u);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    longest = std::max(longest, s);
    total += s;
  }
  const double mean = total / steps;
  const std::string measured = "mean " + duration(mean) + ", longest " + duration(longest) +
                               " per step against a sample time of " + duration(info.sample_time_s);
  // A simulator must run far faster than real time for training to be
  // practical: a tenth of the sample time on average, never a whole one.
  if (mean > 0.1 * info.sample_time_s || longest > info.sample_time_s)
    fail(measured + "; a simulator step must take well under a sample time (a tenth on average)");
  return measured;
}

namespace {

// Throws Finding unless every v[i] is in [lo[i] - widen * w, hi[i] + widen * w]
// with w = hi[i] - lo[i].
void expect_within(const std::string &what, const std::vector<double> &v, const double *lo, const double *hi,
                   double widen, const std::string &when) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double w = widen * (hi[i] - lo[i]);
    if (!(std::isfinite(v[i]) && v[i] >= lo[i] - w && v[i] <= hi[i] + w))
      fail(when + ": " + what + "[" + std::to_string(i) + "] = " + number(v[i]) + " is outside [" +
           number(lo[i] - w) + ", " + number(hi[i] + w) + "]" +
           (widen > 0 ? " (its nominal range widened by its width on each side)" : ""));
  }
}

}  // namespace

namespace {

// Random starts lie in the nominal state range, and at the safe input the
// plant stays within its nominal ranges widened by their width.
uint32_t check_safe_episodes(CheckedPlant &p, const Subject &subject, uint32_t steps) {
  const aidrl_plant_info &info = p.info();
  const uint32_t episodes = p.realtime() ? 1 : 3;
  for (uint32_t e = 0; e < episodes; ++e) {
    p.must_reset(subject.seed + e, nullptr);
    const std::string start = "episode " + std::to_string(e + 1) + ", reset without a state";
    if (!p.realtime()) expect_within("x", p.x, info.state_min, info.state_max, 0.0, start);
    expect_within("y", p.y, info.output_min, info.output_max, 1.0, start);
    for (uint32_t k = 0; k < steps; ++k) {
      p.must_step(safe_input(info));
      const std::string when =
          "episode " + std::to_string(e + 1) + ", step " + std::to_string(k + 1) + " at the safe input";
      expect_within("x", p.x, info.state_min, info.state_max, 1.0, when);
      expect_within("y", p.y, info.output_min, info.output_max, 1.0, when);
    }
  }
  return episodes;
}

// Inputs up to a range width outside [input_min, input_max] are saturated
// into it, and the plant's state and output stay finite.
void check_random_inputs(CheckedPlant &p, const Subject &subject, uint32_t steps) {
  const aidrl_plant_info &info = p.info();
  std::vector<double> wide_min(info.n_input), wide_max(info.n_input);
  for (uint32_t i = 0; i < info.n_input; ++i) {
    const double w = info.input_max[i] - info.input_min[i];
    wide_min[i] = info.input_min[i] - w;
    wide_max[i] = info.input_max[i] + w;
  }
  Draws draws(subject.seed);
  const auto expect_finite = [](const char *what, const std::vector<double> &v, const std::string &when) {
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!std::isfinite(v[i])) fail(when + ": " + what + "[" + std::to_string(i) + "] = " + number(v[i]));
  };
  p.must_reset(subject.seed, nullptr);
  for (uint32_t k = 0; k < steps; ++k) {
    const std::vector<double> u = draws.uniform(wide_min.data(), wide_max.data(), info.n_input);
    p.must_step(u);
    const std::string when = "step " + std::to_string(k + 1) + " with u = " + numbers(u);
    expect_within("u_applied", p.u_applied, info.input_min, info.input_max, 0.0, when);
    expect_finite("x", p.x, when);
    expect_finite("y", p.y, when);
  }
}

}  // namespace

// Under arbitrary inputs a plant may leave its nominal ranges by far and
// rightly so (the double tank at full pump settles at twenty times its
// nominal level), so the ranges are checked where they must hold: at the
// start and at the safe input; arbitrary inputs must be saturated and keep
// everything finite.
std::string plant_bounds(const Subject &subject, Probe &probe) {
  auto host = open_host(subject, probe);
  CheckedPlant p(*host, probe);
  const uint32_t steps = steps_within(p, subject, 100);
  const uint32_t episodes = check_safe_episodes(p, subject, steps / 2);
  check_random_inputs(p, subject, steps);
  const std::string starts = p.realtime() ? counted(episodes, "measured start")
                                          : counted(episodes, "random start") + " inside the state range";
  p.destroy();  // after the last read of its info, which belongs to the instance
  return starts + " and " + counted(steps / 2, "step") +
         " at the safe input inside the ranges widened by their width; " + counted(steps, "step") +
         " with inputs up to a range width outside [input_min, input_max]: " + "saturated, all finite";
}

}  // namespace aidrl::check
