// An environment over the session's plant (C API 1.2): episodes started as
// training starts them and stepped with an action the caller chooses, for a
// learner outside the toolkit (the Python package's Gymnasium-style class).
#include "guard.hpp"

#include <aidrl/core/random.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace aidrl::capi {

namespace {

void check_length(const char *name, const void *v, uint32_t got, std::size_t want, const char *size_name) {
  if (v == nullptr) throw ApiError(AIDRL_E_INVALID_ARG, std::string(name) + " is NULL");
  if (got != want)
    throw ApiError(AIDRL_E_INVALID_ARG, std::string(name) + " has length " + std::to_string(got) + ", the " +
                                            size_name + " is " + std::to_string(want));
}

// A NULL array skips the signal; one given must fit it exactly.
void copy_signal(const char *name, const std::vector<double> &v, double *out, uint32_t n,
                 const char *size_name) {
  if (out == nullptr) return;
  check_length(name, out, n, v.size(), size_name);
  for (uint32_t i = 0; i < n; ++i) out[i] = v[i];
}

std::size_t n_obs_of(Session &s) { return s.task().n_obs(s.plant().info()); }

const char *const kRestart = "call aidrl_env_reset to start an episode";

// The draws of Trainer::collect_rollout, in its order, from the caller's seed.
void start_episode(Session &s, uint64_t seed) {
  const Task &task = s.task();
  const PlantInfo &info = s.plant().info();
  Random rng(seed);
  std::vector<double> r(info.n_output), x0(info.n_state);
  for (uint32_t j = 0; j < info.n_output; ++j) r[j] = rng.uniform(task.setpoint_min[j], task.setpoint_max[j]);
  for (uint32_t i = 0; i < info.n_state; ++i) x0[i] = rng.uniform(task.initial_min[i], task.initial_max[i]);
  const uint64_t plant_seed = rng.bits();
  for (const EnsembleRange &e : task.ensemble) s.plant().set_param(e.name, rng.uniform(e.lo, e.hi));
  s.loop().start(plant_seed, info.simulator ? x0.data() : nullptr, r.data());
}

}  // namespace

}  // namespace aidrl::capi

using namespace aidrl::capi;

extern "C" {

int32_t aidrl_env_sizes(uint64_t handle, uint32_t *n_obs, uint32_t *n_action, uint32_t *episode_steps) {
  return with_handle("aidrl_env_sizes", handle, [&](Handle &h) {
    if (n_obs != nullptr) *n_obs = static_cast<uint32_t>(n_obs_of(*h.session));
    if (n_action != nullptr) *n_action = h.session->plant().info().n_input;
    if (episode_steps != nullptr) *episode_steps = static_cast<uint32_t>(h.session->task().episode_steps);
    return AIDRL_OK;
  });
}

int32_t aidrl_env_reset(uint64_t handle, uint64_t seed, double *obs, uint32_t n_obs) {
  return with_handle("aidrl_env_reset", handle, [&](Handle &h) {
    check_length("obs", obs, n_obs, n_obs_of(*h.session), "task's n_obs");
    h.env_step = -1;  // a failed start leaves no episode to step
    start_episode(*h.session, seed);
    h.env_step = 0;
    copy_signal("obs", h.session->loop().observation(), obs, n_obs, "task's n_obs");
    return AIDRL_OK;
  });
}

int32_t aidrl_env_step(uint64_t handle, const double *action, uint32_t n_action, double *obs, uint32_t n_obs,
                       double *reward, int32_t *terminated, int32_t *truncated) {
  return with_handle("aidrl_env_step", handle, [&](Handle &h) {
    aidrl::Session &s = *h.session;
    check_length("action", action, n_action, s.plant().info().n_input, "plant's n_input");
    check_length("obs", obs, n_obs, n_obs_of(s), "task's n_obs");
    if (reward == nullptr) throw ApiError(AIDRL_E_INVALID_ARG, "reward is NULL");
    for (uint32_t i = 0; i < n_action; ++i)
      if (!std::isfinite(action[i]))
        throw ApiError(AIDRL_E_INVALID_ARG, "action[" + std::to_string(i) + "] is not finite");
    const int64_t episode_steps = s.task().episode_steps;
    if (h.env_step < 0)
      throw ApiError(AIDRL_E_BAD_STATE, std::string("no episode is running (none was started, or training, "
                                                    "evaluation or aidrl_reset/aidrl_control_step used the "
                                                    "loop since); ") +
                                            kRestart);
    if (h.env_step >= episode_steps)
      throw ApiError(AIDRL_E_BAD_STATE, "the episode ended after " + std::to_string(episode_steps) +
                                            " samples ([task] episode_steps); " + kRestart);
    const int64_t step = h.env_step + 1;
    h.env_step = -1;  // a plant that fails mid-step leaves no episode to continue
    *reward = s.loop().step_with_action(action);
    h.env_step = step;
    copy_signal("obs", s.loop().observation(), obs, n_obs, "task's n_obs");
    if (terminated != nullptr) *terminated = 0;
    if (truncated != nullptr) *truncated = step >= episode_steps ? 1 : 0;
    return AIDRL_OK;
  });
}

int32_t aidrl_env_signals(uint64_t handle, double *x, uint32_t nx, double *y, uint32_t ny, double *r,
                          uint32_t nr, double *u, uint32_t nu, uint32_t *step) {
  return with_handle("aidrl_env_signals", handle, [&](Handle &h) {
    if (h.env_step < 0)
      throw ApiError(AIDRL_E_BAD_STATE, std::string("no episode to read (none was started, or another call "
                                                    "used the loop since); ") +
                                            kRestart);
    const aidrl::ClosedLoop &loop = h.session->loop();
    // Checked before anything is written, so a wrong length leaves every array unchanged.
    const std::size_t nx_want = loop.x().size(), ny_want = loop.y().size(), nu_want = loop.u_applied().size();
    if (x != nullptr) check_length("x", x, nx, nx_want, "plant's n_state");
    if (y != nullptr) check_length("y", y, ny, ny_want, "plant's n_output");
    if (r != nullptr) check_length("r", r, nr, ny_want, "plant's n_output");
    if (u != nullptr) check_length("u", u, nu, nu_want, "plant's n_input");
    copy_signal("x", loop.x(), x, nx, "plant's n_state");
    copy_signal("y", loop.y(), y, ny, "plant's n_output");
    copy_signal("r", loop.r(), r, nr, "plant's n_output");
    copy_signal("u", loop.u_applied(), u, nu, "plant's n_input");
    if (step != nullptr) *step = static_cast<uint32_t>(h.env_step);
    return AIDRL_OK;
  });
}

}  // extern "C"
