/**
 * @file actor_critic.hpp
 * The policy and value networks of PPO over one flat parameter array:
 * separate actor and critic MLPs (no shared layers, as in the paper) and
 * the state-independent log standard deviation of the Gaussian policy.
 *
 * Layout of the array: [ actor | log_std | critic ], each part aligned.
 * The first two form the policy segment and the critic the value segment;
 * the optimiser keeps one step count per segment (see nn/adam.hpp), so the
 * policy can be frozen while the critic warms up.
 */
#ifndef AIDRL_PPO_ACTOR_CRITIC_HPP
#define AIDRL_PPO_ACTOR_CRITIC_HPP

#include <vector>

#include "nn/grad_clip.hpp"
#include "nn/init.hpp"
#include "nn/mlp.hpp"
#include "nn/random.hpp"
#include "ppo_loss.hpp"

namespace aidrl::ppo {

/** Architecture of the two networks. */
struct ActorCriticSpec {
  Index n_obs = 0;                                    ///< observation size
  Index n_action = 0;                                 ///< action size
  std::vector<Index> hidden{128, 128, 128};           ///< hidden widths of each network
  nn::Activation activation = nn::Activation::kTanh;  ///< hidden nonlinearity
};

/** How to initialise the networks (SB3's ActorCriticPolicy defaults). */
struct ActorCriticInit {
  bool orthogonal = true;                   ///< orthogonal weights, zero biases
  double hidden_gain = 1.4142135623730951;  ///< gain of hidden layers, sqrt(2)
  double policy_head_gain = 0.01;           ///< gain of the mean head
  double value_head_gain = 1.0;             ///< gain of the value head
  bool zero_mean_head = false;              ///< mean head weights and bias exactly zero
  double log_std_init = 0.0;                ///< initial log standard deviation
};

/** One minibatch, one column per sample. */
template <class S>
struct Minibatch {
  nn::ConstMatrixRef<S> obs;           ///< n_obs x B
  nn::ConstMatrixRef<S> actions;       ///< n_action x B (the unsaturated samples)
  nn::ConstMatrixRef<S> old_log_prob;  ///< 1 x B, at collection time
  nn::ConstMatrixRef<S> advantages;    ///< 1 x B, already normalised if wanted
  nn::ConstMatrixRef<S> returns;       ///< 1 x B, value targets
};

/** Actor, critic and log std with their parameter and gradient arrays. */
template <class S>
class ActorCritic {
 public:
  /** Zero parameters; workspaces for minibatches of up to max_batch. */
  ActorCritic(const ActorCriticSpec &spec, Index max_batch);

  /** Grows both networks' workspaces to batches of max_batch. */
  void reserve_batch(Index max_batch) {
    actor_.reserve_batch(max_batch);
    critic_.reserve_batch(max_batch);
  }

  /** Draws the initial parameters from rng: actor layers, then critic. */
  void initialize(nn::Rng &rng, const ActorCriticInit &init);

  /** The architecture. */
  const ActorCriticSpec &spec() const { return spec_; }
  /** All parameters. */
  nn::Vector<S> &params() { return params_; }
  /** All parameters (read-only). */
  const nn::Vector<S> &params() const { return params_; }
  /** Gradients, same layout as params(). */
  nn::Vector<S> &grads() { return grads_; }
  /** The policy mean network. */
  nn::Mlp<S> &actor() { return actor_; }
  /** The value network. */
  nn::Mlp<S> &critic() { return critic_; }
  /** The policy mean network (read-only). */
  const nn::Mlp<S> &actor() const { return actor_; }
  /** The value network (read-only). */
  const nn::Mlp<S> &critic() const { return critic_; }
  /** The log standard deviation (n_action) inside params(). */
  nn::ConstVectorMap<S> log_std() const {
    return nn::ConstVectorMap<S>(params_.data() + log_std_offset_, spec_.n_action);
  }
  /** Where the log std starts in params(). */
  Index log_std_offset() const { return log_std_offset_; }
  /** [begin, end) of actor and log std. */
  nn::Segment policy_segment() const { return {0, critic_.param_offset()}; }
  /** [begin, end) of the critic. */
  nn::Segment value_segment() const { return {critic_.param_offset(), params_.size()}; }
  /** Number of trainable parameters (without alignment padding). */
  Index n_trainable() const { return actor_.n_params() + spec_.n_action + critic_.n_params(); }

  /**
   * Loss of a minibatch and its gradient into grads(): the critic's part
   * always, the actor's and log std's only with train_policy (the frozen
   * policy of critic warm-up; its gradient entries are then left as they
   * were). The policy is still evaluated, for the statistics.
   */
  PpoLossTerms loss_and_gradient(const Minibatch<S> &mb, PpoLoss<S> &loss, const PpoLossConfig &config,
                                 bool train_policy);

 private:
  ActorCriticSpec spec_;
  nn::Mlp<S> actor_;
  Index log_std_offset_;
  nn::Mlp<S> critic_;
  nn::Vector<S> params_, grads_;
};

extern template class ActorCritic<float>;
extern template class ActorCritic<double>;

}  // namespace aidrl::ppo

#endif  // AIDRL_PPO_ACTOR_CRITIC_HPP
