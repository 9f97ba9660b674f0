/**
 * @file td3.hpp
 * The TD3 learner (twin delayed deep deterministic policy gradient): act,
 * observe, update and its complete state, with Stable-Baselines3 2.2.1's
 * TD3 semantics (docs/td3.md; the networks and losses are td3_nets.hpp).
 *
 * Numerics are float32 (observations arrive as double and are converted).
 * Every random draw (initial weights, warm-up actions, exploration noise,
 * minibatch indices, target smoothing noise) comes from one generator seeded
 * by the host, so a seed and the same inputs give bit-identical parameters
 * on the same build. Once constructed, nothing of act(), update() or a
 * gradient step allocates (but Eigen's GEMM, which libs/nn uses for the
 * products its kernel does not take, may for large layers: docs/td3.md);
 * observe() allocates only while the replay buffer grows.
 */
#ifndef AIDRL_TD3_TD3_HPP
#define AIDRL_TD3_TD3_HPP

#include <array>
#include <cstdint>
#include <string>

#include "nn/adam.hpp"
#include "nn/random.hpp"
#include "offpolicy/learner_setup.hpp"
#include "offpolicy/replay_buffer.hpp"
#include "td3_config.hpp"
#include "td3_nets.hpp"

namespace aidrl::learner_state {
class BlobWriter;
}  // namespace aidrl::learner_state

namespace aidrl::td3 {

/** What the host says besides the hyperparameters (shared with the other
 *  off-policy learner). */
using LearnerSetup = offpolicy::LearnerSetup;

/** Statistics of the gradient steps since the previous update(), in the
 *  fixed order of kNames. */
struct UpdateStats {
  /** Number of statistics. */
  static constexpr std::size_t kCount = 7;
  /** Their names: critic_loss, actor_loss, q_mean (means over the steps;
   *  0 without any), n_gradient_steps, n_actor_updates, buffer_size,
   *  update_ms (time in gradient steps). */
  static const std::array<const char *, kCount> kNames;
  /** Their values, in kNames order. */
  std::array<double, kCount> values{};
};

/** A TD3 learner instance. Not thread-safe; one thread at a time. */
class Td3Learner {
 public:
  /** Draws the initial parameters from the seed; the targets start as
   *  copies. config holds values inside the schema's ranges (the host
   *  checked them); setup's sizes are checked here (sdk::Error,
   *  AIDRL_E_INVALID_ARG). */
  Td3Learner(const Td3Config &config, const LearnerSetup &setup);

  /**
   * The action for obs (n_obs finite values), in [-1, 1]. explore: the
   * behaviour action (a uniform draw during a non-residual warm-up, else
   * pi(obs); plus the exploration noise, clipped), and the transition is
   * begun; else pi(obs), nothing remembered. Throws sdk::Error(INVALID_ARG)
   * for a non-finite obs.
   */
  void act(const double *obs, bool explore, double *action);

  /** Stores the begun transition (terminated: no bootstrap; a truncation
   *  bootstraps) and, with train_freq "step", trains. Throws sdk::Error:
   *  INVALID_ARG for a non-finite reward or next_obs, BAD_STATE if no
   *  act(explore) began a transition. */
  void observe(double reward, const double *next_obs, bool terminated, bool truncated);

  /** With train_freq "update", trains; returns the statistics of the
   *  gradient steps since the previous update() (none is not an error).
   *  Drops a transition left open, as the plugin table does. */
  UpdateStats update();

  /** One gradient step (public for the tests and the benchmark): needs a
   *  non-empty buffer. */
  void gradient_step();

  /** Exact size of the blob save_state() writes now. */
  std::size_t state_size() const;
  /** Writes the complete state into out (state_size() bytes). */
  void save_state(uint8_t *out) const;
  /** Replaces the complete state with a blob from save_state(). On any
   *  error (sdk::Error: FORMAT, VERSION, INVALID_ARG) nothing changes. */
  void load_state(const void *blob, std::size_t len);

  /** The networks (tests, benchmark). */
  Td3Nets<float> &nets() { return nets_; }
  /** The parameters and the target parameters (same layout). */
  const nn::Vector<float> &params() const { return params_; }
  const nn::Vector<float> &target() const { return target_; }
  /** The optimiser: group 0 the actor, group 1 the critics. */
  const nn::Adam<float> &optimizer() const { return adam_; }
  /** The replay buffer. */
  const offpolicy::ReplayBuffer &buffer() const { return buffer_; }
  /** Gradient steps taken (SB3's _n_updates). */
  uint64_t gradient_steps_done() const { return n_updates_; }
  /** The hyperparameters. */
  const Td3Config &config() const { return config_; }
  /** Whether the residual initialisation and warm-up are on. */
  bool residual_init() const { return residual_init_; }

 private:
  /** Sums over the gradient steps since the last update(). */
  struct StepSums {
    double critic_loss = 0, actor_loss = 0, q = 0, ms = 0;
    uint64_t steps = 0, actor_steps = 0;
  };

  void to_float(const double *in, float *out, const char *what) const;
  void train_if_due();
  void write_body(learner_state::BlobWriter &w) const;

  Td3Config config_;
  LearnerSetup setup_;
  bool residual_init_;
  Index batch_size_;
  Td3Nets<float> nets_;
  nn::Vector<float> params_, target_, grads_;
  nn::Adam<float> adam_;
  nn::Rng rng_;
  offpolicy::ReplayBuffer buffer_;
  uint64_t n_updates_ = 0;    // gradient steps over the learner's life
  uint64_t since_train_ = 0;  // transitions since the last training opportunity
  StepSums sums_;

  // The transition begun by act(explore) and the workspaces, sized once.
  bool has_pending_ = false;
  nn::Vector<float> obs_f_, pending_obs_, pending_action_, next_obs_f_;
  nn::Matrix<float> action1_;
  offpolicy::Batch batch_;
  nn::Matrix<float> eps_;
  nn::Vector<float> y_;
};

}  // namespace aidrl::td3

#endif  // AIDRL_TD3_TD3_HPP
