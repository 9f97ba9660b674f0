/**
 * @file ppo.hpp
 * The PPO learner: act, observe, update, and its complete state, with
 * Stable-Baselines3's PPO semantics (see docs/canonical-task.md and the files this
 * one uses: gae.hpp, ppo_loss.hpp, actor_critic.hpp).
 *
 * Numerics are float32 (observations arrive as double and are converted);
 * the GAE recursion and the statistics are double. Every random draw
 * (initial weights, exploration noise, minibatch order) comes from one
 * generator seeded by the host, so a seed and the same inputs give
 * bit-identical parameters on the same build.
 */
#ifndef AIDRL_PPO_PPO_HPP
#define AIDRL_PPO_PPO_HPP

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "actor_critic.hpp"
#include "gae.hpp"
#include "nn/adam.hpp"
#include "nn/random.hpp"
#include "ppo_config.hpp"
#include "ppo_loss.hpp"
#include "rollout_buffer.hpp"

namespace aidrl::learner_state {
class BlobWriter;
}  // namespace aidrl::learner_state

namespace aidrl::ppo {

/** What the host says about the learner besides its hyperparameters. */
struct LearnerSetup {
  Index n_obs = 0;                ///< observation size
  Index n_action = 0;             ///< action size
  bool residual = false;          ///< the action is added to a prior controller's
  uint64_t seed = 0;              ///< seed of every random draw
  Index steps_per_update = 1000;  ///< transitions expected per update (buffer size)
};

/** Statistics of one update, in the fixed order of kStatNames. */
struct UpdateStats {
  /** Number of statistics. */
  static constexpr std::size_t kCount = 10;
  /** Their names: policy_loss, value_loss, entropy, approx_kl, clip_fraction,
   *  explained_variance, std, grad_norm, n_samples, update_ms. */
  static const std::array<const char *, kCount> kNames;
  /** Their values, in kNames order. */
  std::array<double, kCount> values{};
};

/** A PPO learner instance. Not thread-safe; one thread at a time. */
class PpoLearner {
 public:
  /** Draws the initial parameters from the seed. config holds values
   *  inside the ranges of the plugin's schema (the host checked them);
   *  setup's sizes are checked here (sdk::Error, AIDRL_E_INVALID_ARG). */
  PpoLearner(const PpoConfig &config, const LearnerSetup &setup);

  /**
   * The action for obs (n_obs values, all finite). explore: a sample
   * mean + std * N(0, 1), and the transition is begun (obs, action and its
   * log-probability remembered); else the mean, nothing remembered.
   * Throws sdk::Error(AIDRL_E_INVALID_ARG) for a non-finite obs.
   */
  void act(const double *obs, bool explore, double *action);

  /** Completes the begun transition. Throws sdk::Error: INVALID_ARG for
   *  a non-finite reward or next_obs, BAD_STATE if no act(explore) began one
   *  (the plugin's table refuses that call before; direct users get the
   *  same answer). */
  void observe(double reward, const double *next_obs, bool terminated, bool truncated);

  /** One PPO update over the collected transitions, which are then
   *  forgotten. Throws sdk::Error(AIDRL_E_BAD_STATE) if there are none. */
  UpdateStats update();

  /** Exact size of the blob save_state() writes now. */
  std::size_t state_size() const;
  /** Writes the complete state into out (state_size() bytes). */
  void save_state(uint8_t *out) const;
  /** Replaces the complete state with a blob from save_state(). On any
   *  error (sdk::Error: FORMAT, VERSION, INVALID_ARG) nothing changes. */
  void load_state(const void *blob, std::size_t len);

  /** The networks and parameters (tests, benchmark). */
  const ActorCritic<float> &net() const { return net_; }
  /** The optimiser (tests). */
  const nn::Adam<float> &optimizer() const { return adam_; }
  /** Completed updates. */
  uint64_t update_count() const { return update_count_; }
  /** Transitions collected since the last update. */
  Index buffered() const { return buffer_.size(); }
  /** The hyperparameters. */
  const PpoConfig &config() const { return config_; }
  /** Whether the mean head was initialised to zero. */
  bool zero_mean_head() const { return zero_mean_head_; }

 private:
  /** Sums over the gradient steps of one update, for its statistics. */
  struct StepSums {
    double policy = 0, value = 0, entropy = 0, clip = 0, grad_norm = 0;
    double last_epoch_kl = 0;  ///< approx_kl summed over the last epoch only
    long steps = 0, last_epoch_steps = 0;
  };

  void to_float(const double *in, float *out, const char *what) const;
  void compute_values(const nn::Matrix<float> &obs, Index n, double *out);
  // The steps of update(), in order.
  void compute_advantages(Index n);
  void bootstrap_next_values(Index n);
  StepSums run_epochs(Index n, Index batch);
  void gather_minibatch(Index start, Index b);
  void gradient_step(Index b, bool train_policy, StepSums &sums);
  UpdateStats make_stats(const StepSums &sums, Index n, double explained_var, double ms) const;
  void write_body(learner_state::BlobWriter &w) const;
  void reserve_batch(Index max_batch);

  PpoConfig config_;
  LearnerSetup setup_;
  bool zero_mean_head_;
  Index max_batch_;
  ActorCritic<float> net_;
  nn::Adam<float> adam_;
  PpoLoss<float> loss_;
  nn::Rng rng_;
  RolloutBuffer buffer_;
  uint64_t update_count_ = 0;

  // Workspaces of act() and update(), sized once.
  nn::Vector<float> obs_f_, action_f_, noise_f_;
  nn::Matrix<float> diff1_, log_prob1_;
  std::vector<double> values_, next_values_, advantages_, returns_;
  std::vector<int> perm_;
  nn::Matrix<float> adv_f_, ret_f_, boot_obs_;
  nn::Matrix<float> mb_obs_, mb_actions_, mb_log_prob_, mb_adv_, mb_ret_;
};

}  // namespace aidrl::ppo

#endif  // AIDRL_PPO_PPO_HPP
