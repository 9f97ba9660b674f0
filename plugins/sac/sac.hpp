/**
 * @file sac.hpp
 * The SAC learner: act, observe, gradient steps, update statistics and its
 * complete state, with Stable-Baselines3 2.2.1's SAC semantics (sac_core.hpp
 * has the losses) and the toolkit's residual mode (docs/sac.md).
 *
 * Numerics are float32 (observations arrive as double and are converted).
 * Every random draw (initial weights, warm-up and exploration actions,
 * minibatch indices, the policy's reparameterisation noise) comes from one
 * generator seeded by the host, so a seed and the same inputs give
 * bit-identical parameters on the same build.
 */
#ifndef AIDRL_SAC_SAC_HPP
#define AIDRL_SAC_SAC_HPP

#include <array>
#include <cstdint>
#include <string>

#include "nn/adam.hpp"
#include "nn/random.hpp"
#include "offpolicy/learner_setup.hpp"
#include "offpolicy/replay_buffer.hpp"
#include "sac_config.hpp"
#include "sac_core.hpp"

namespace aidrl::learner_state {
class BlobWriter;
}  // namespace aidrl::learner_state

namespace aidrl::sac {

/** What the host says besides the hyperparameters (shared with the other
 *  off-policy learner). */
using LearnerSetup = offpolicy::LearnerSetup;

/** Statistics since the previous update(), in the fixed order of kNames. */
struct UpdateStats {
  /** Number of statistics. */
  static constexpr std::size_t kCount = 10;
  /** actor_loss, critic_loss, ent_coef_loss, log_pi, std and q_mean are
   *  means over the gradient steps since the previous update() (0 when
   *  there were none); ent_coef is the current coefficient; buffer_size the
   *  transitions held; update_ms the time spent in gradient steps. */
  static const std::array<const char *, kCount> kNames;
  /** Their values, in kNames order. */
  std::array<double, kCount> values{};
};

/** A SAC learner instance. Not thread-safe; one thread at a time. */
class SacLearner {
 public:
  /** Draws the initial parameters from the seed. config holds values
   *  inside the schema's ranges (the host checked them); setup's sizes are
   *  checked here (sdk::Error, AIDRL_E_INVALID_ARG). */
  SacLearner(const SacConfig &config, const LearnerSetup &setup);

  /** The action for obs (n_obs finite values), in [-1, 1]. explore: the
   *  exploring action (uniform before learning_starts unless residual, else
   *  a policy sample) and the transition is begun; else tanh(mean), nothing
   *  remembered. Throws sdk::Error(AIDRL_E_INVALID_ARG) for a non-finite obs. */
  void act(const double *obs, bool explore, double *action);

  /** Completes the begun transition, stores it and (train_freq "step")
   *  trains. truncated transitions bootstrap, terminated ones do not.
   *  Throws sdk::Error: INVALID_ARG for a non-finite reward or next_obs,
   *  BAD_STATE if no act(explore) began a transition. */
  void observe(double reward, const double *next_obs, bool terminated, bool truncated);

  /** Trains (train_freq "update") and returns the statistics since the
   *  previous update(); never fails for lack of data. */
  UpdateStats update();

  /** One gradient step on a sampled minibatch (needs a non-empty buffer). */
  void gradient_step();

  /** Exact size of the blob save_state() writes now. */
  std::size_t state_size() const;
  /** Writes the complete state into out (state_size() bytes). */
  void save_state(uint8_t *out) const;
  /** Replaces the complete state with a blob from save_state(). On any
   *  error (sdk::Error: FORMAT, VERSION, INVALID_ARG) nothing changes. */
  void load_state(const void *blob, std::size_t len);

  /** The networks and parameters (tests, benchmark, plugin log). */
  const SacCore<float> &core() const { return core_; }
  /** The hyperparameters. */
  const SacConfig &config() const { return config_; }
  /** The replay buffer (tests). */
  const offpolicy::ReplayBuffer &buffer() const { return buffer_; }
  /** Whether the residual initialisation and warm-up are on. */
  bool residual() const { return residual_; }
  /** Gradient steps taken. */
  uint64_t gradient_steps() const { return gradient_steps_; }
  /** The current entropy coefficient exp(log_alpha). */
  double ent_coef() const;
  /** The target entropy (target_entropy_per_action * n_action). */
  double target_entropy() const;

 private:
  /** Sums over the gradient steps since the last update(). */
  struct StepSums {
    double actor = 0, critic = 0, ent = 0, log_pi = 0, std = 0, q = 0, ms = 0;
    uint64_t steps = 0;
  };
  void to_float(const double *in, float *out, const char *what) const;
  void explore_action(float *action);
  void train(uint64_t n_steps);
  void write_body(learner_state::BlobWriter &w) const;

  SacConfig config_;
  LearnerSetup setup_;
  bool residual_;
  SacCore<float> core_;
  nn::Adam<float> actor_adam_, critic_adam_, alpha_adam_;
  nn::Vector<float> log_alpha_, log_alpha_grad_;
  nn::Rng rng_;
  offpolicy::ReplayBuffer buffer_;
  offpolicy::Batch batch_;
  nn::Matrix<float> eps_, eps_next_;
  uint64_t gradient_steps_ = 0, since_train_ = 0;
  bool pending_ = false;
  nn::Vector<float> pending_obs_, pending_action_, next_f_, mean_f_, log_std_f_;
  StepSums sums_;
};

}  // namespace aidrl::sac

#endif  // AIDRL_SAC_SAC_HPP
