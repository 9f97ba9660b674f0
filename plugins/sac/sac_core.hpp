/**
 * @file sac_core.hpp
 * The networks of SAC and the three losses of one gradient step, over
 * whole minibatches, generic in the scalar (float for training, double for
 * the gradient checks). Stable-Baselines3 2.2.1's SAC.train():
 *
 *   entropy loss  -log_alpha * mean(log_pi(a~|s) + target_entropy)
 *   TD target     y = r + not_done * gamma * (min_i Q'_i(s', a') - alpha log_pi(a'|s'))
 *   critic loss   0.5 * sum_i mean((Q_i(s, a) - y)^2)
 *   actor loss    mean(alpha * log_pi(a~|s) - min_i Q_i(s, a~))
 *
 * with a~ ~ pi(.|s), a' ~ pi(.|s') (reparameterised by given normal draws),
 * Q'_i the target critics and alpha = exp(log_alpha) taken before the
 * entropy step. The optimiser steps and the Polyak update are the caller's
 * (sac.cpp); this class forms losses and gradients only.
 *
 * Layout: the actor is one MLP whose linear output stacks the mean head
 * over the log-std head (two nn.Linear on the last hidden layer in SB3: the
 * same function and the same default initialisation). The two critics sit
 * one after the other in one flat array, and the target critics in a
 * second array of the same layout.
 */
#ifndef AIDRL_SAC_CORE_HPP
#define AIDRL_SAC_CORE_HPP

#include <vector>

#include "nn/mlp.hpp"
#include "nn/random.hpp"
#include "squashed_gaussian.hpp"

namespace aidrl::sac {

/** Sizes of the networks. */
struct SacSpec {
  Index n_obs = 0;                                    ///< observation size
  Index n_action = 0;                                 ///< action size
  std::vector<Index> hidden{256, 256};                ///< hidden widths (actor and each critic)
  nn::Activation activation = nn::Activation::kRelu;  ///< hidden nonlinearity
};

/** How to initialise the networks. */
struct SacInit {
  bool zero_mean_head = false;  ///< mean head weights and bias exactly zero
  bool fixed_log_std = false;   ///< log-std head weights zero, bias log_std
  double log_std = 0.0;         ///< the bias with fixed_log_std
};

/** Actor, twin critics, target critics and the losses of a gradient step. */
template <class S>
class SacCore {
 public:
  /** Networks and workspaces for minibatches of `batch` (and single
   *  observations); parameters zero until initialize(). */
  SacCore(const SacSpec &spec, Index batch);

  /** PyTorch's default nn.Linear initialisation of the actor, then of the
   *  critics (SB3's construction order); the targets copy the critics. */
  void initialize(nn::Rng &rng, const SacInit &init);

  /** Samples a~ ~ pi(.|obs) with the draws eps (n_action x B) and keeps the
   *  pass for actor_loss(). Results: policy().action(), .log_prob(). */
  void sample_policy(const nn::ConstMatrixRef<S> &obs, const nn::ConstMatrixRef<S> &eps);

  /** y = r + not_done * gamma * (min_i Q'_i(s', a') - alpha log_pi(a'|s')),
   *  a' ~ pi(.|next_obs) with eps_next; returns y (1 x B). */
  nn::ConstMatrixRef<S> td_target(const nn::ConstMatrixRef<S> &next_obs, const nn::ConstMatrixRef<S> &reward,
                                  const nn::ConstMatrixRef<S> &not_done,
                                  const nn::ConstMatrixRef<S> &eps_next, S alpha, S gamma);

  /** 0.5 * sum_i mean((Q_i(obs, action) - y)^2), its gradient written into
   *  critic_grad(). q_mean (if not NULL) receives mean Q_1. */
  S critic_loss(const nn::ConstMatrixRef<S> &obs, const nn::ConstMatrixRef<S> &action,
                const nn::ConstMatrixRef<S> &y, double *q_mean = nullptr);

  /** mean(alpha * log_pi - min_i Q_i(obs, a~)) for the last sample_policy()
   *  (same obs), with the current critics; its gradient with respect to the
   *  actor's parameters is written into actor_grad(). */
  S actor_loss(const nn::ConstMatrixRef<S> &obs, S alpha);

  /** The deterministic action tanh(mean) of one observation. */
  void mean_action(const S *obs, S *action);
  /** The mean and clamped log std of one observation (n_action each). */
  void head_of(const S *obs, S *mean, S *log_std);

  // Sizes, networks (layouts and workspaces), the last policy sample, and
  // the flat parameter and gradient arrays (tests, the learner's optimiser
  // steps and Polyak update, the state blob).
  const SacSpec &spec() const { return spec_; }
  Index batch() const { return batch_; }
  const nn::Mlp<S> &actor() const { return actor_; }
  const nn::Mlp<S> &q1() const { return q1_; }
  const nn::Mlp<S> &q2() const { return q2_; }
  const SquashedGaussian<S> &policy() const { return pi_; }
  nn::Vector<S> &actor_params() { return actor_params_; }
  nn::Vector<S> &critic_params() { return critic_params_; }
  nn::Vector<S> &target_params() { return target_params_; }
  const nn::Vector<S> &actor_params() const { return actor_params_; }
  const nn::Vector<S> &critic_params() const { return critic_params_; }
  const nn::Vector<S> &target_params() const { return target_params_; }
  const nn::Vector<S> &actor_grad() const { return actor_grad_; }
  const nn::Vector<S> &critic_grad() const { return critic_grad_; }

 private:
  void stack_input(const nn::ConstMatrixRef<S> &obs, const nn::ConstMatrixRef<S> &action);

  SacSpec spec_;
  Index batch_;
  nn::Mlp<S> actor_, actor_next_;  // one layout; separate workspaces for s and s'
  nn::Mlp<S> q1_, q2_;             // in critic_params_ (and target_params_)
  SquashedGaussian<S> pi_, pi_next_;
  nn::Vector<S> actor_params_, critic_params_, target_params_, actor_grad_, critic_grad_;
  nn::Matrix<S> x_;                        // critic input [obs; action], n_obs + n_action x B
  nn::Matrix<S> qa_, qb_, dqa_, dqb_, y_;  // 1 x B
  nn::Matrix<S> dxa_, dxb_, d_head_;       // critic input gradients; actor output gradient
  nn::Matrix<S> one_obs_;                  // n_obs x 1
};

extern template class SacCore<float>;
extern template class SacCore<double>;

}  // namespace aidrl::sac

#endif  // AIDRL_SAC_CORE_HPP
