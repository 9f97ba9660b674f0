/**
 * @file td3_nets.hpp
 * TD3's networks and the two losses of a gradient step, over whole
 * minibatches (one column per transition), generic in the scalar so the
 * gradient tests run the same code in double.
 *
 * One flat parameter array holds the actor, then critic 1, then critic 2
 * (each aligned, see nn/mlp.hpp); the target networks are a second array of
 * the same layout, so the same Mlp objects run both (their workspaces hold
 * the last pass only, and every pass here is consumed before the next one
 * on the same network). Gradients go into a third array of that layout.
 *
 *   actor      pi(s)    = tanh(MLP(s))                       in [-1, 1]^n_action
 *   critic i   Q_i(s,a) = MLP_i([s; a])                      (observation first, as SB3 concatenates)
 *   target     y        = r + not_done * gamma * min_i Q'_i(s', a'),
 *              a'       = clip(pi'(s') + clip(eps, -c, c), -1, 1)
 *   critic loss          sum_i mean_j (Q_i(s_j, a_j) - y_j)^2  (SB3: sum of F.mse_loss)
 *   actor loss           -mean_j Q_1(s_j, pi(s_j))
 */
#ifndef AIDRL_TD3_NETS_HPP
#define AIDRL_TD3_NETS_HPP

#include <vector>

#include "nn/grad_clip.hpp"
#include "nn/mlp.hpp"
#include "nn/random.hpp"
#include "nn/tensor.hpp"

namespace aidrl::td3 {

using nn::Index;

/** Sizes of TD3's networks (the actor and both critics share the hidden widths). */
struct Td3NetsSpec {
  Index n_obs = 0;                                    ///< observation size
  Index n_action = 0;                                 ///< action size
  std::vector<Index> hidden;                          ///< hidden widths
  nn::Activation activation = nn::Activation::kRelu;  ///< hidden nonlinearity
};

/** A minibatch as the losses read it (views, no copies). */
template <class S>
struct Td3Batch {
  nn::ConstMatrixRef<S> obs;       ///< n_obs x B
  nn::ConstMatrixRef<S> action;    ///< n_action x B, in [-1, 1]
  const S *reward;                 ///< B values
  nn::ConstMatrixRef<S> next_obs;  ///< n_obs x B
  const S *not_done;               ///< B values: 0 after a termination
};

/** The actor, the twin critics and the workspaces of their losses. */
template <class S>
class Td3Nets {
 public:
  /** Lays the three networks out in one array; workspaces for max_batch. */
  Td3Nets(const Td3NetsSpec &spec, Index max_batch);

  /** The sizes. */
  const Td3NetsSpec &spec() const { return spec_; }
  /** Length of the flat parameter (and target, and gradient) array. */
  Index n_params() const { return critic2_.param_end(); }
  /** Trainable parameters, without alignment padding. */
  Index n_trainable() const { return actor_.n_params() + critic1_.n_params() + critic2_.n_params(); }
  /** The actor's range of the flat array. */
  nn::Segment actor_segment() const { return {actor_.param_offset(), actor_.param_end()}; }
  /** Both critics' range of the flat array. */
  nn::Segment critic_segment() const { return {critic1_.param_offset(), critic2_.param_end()}; }
  /** The networks (tests, benchmark). */
  nn::Mlp<S> &actor() { return actor_; }
  nn::Mlp<S> &critic(int i) { return i == 0 ? critic1_ : critic2_; }

  /** PyTorch's default nn.Linear initialisation (SB3's off-policy policies
   *  use no orthogonal init), actor first, then critic 1 and 2; with
   *  zero_actor_output the actor's output layer is exactly zero, so
   *  pi(s) = tanh(0) = 0 for every s. */
  void initialize(S *params, nn::Rng &rng, bool zero_actor_output) const;

  /** out (n_action x B) = pi(obs) for the columns of obs. */
  void act(const S *params, const nn::ConstMatrixRef<S> &obs, nn::MatrixRef<S> out);

  /** The critics' regression target y (1 x B), from the target parameters
   *  and the smoothing noise eps (n_action x B, already scaled by its std). */
  void target_values(const S *target, const Td3Batch<S> &b, const nn::ConstMatrixRef<S> &eps, S noise_clip,
                     S gamma, S *y);

  /** The critic loss for targets y; writes its gradient into grads at the
   *  critics' offsets (the actor's part is not touched) and returns the
   *  loss. q1_mean (may be NULL) receives mean_j Q_1(s_j, a_j). */
  S critic_loss(const S *params, const Td3Batch<S> &b, const S *y, S *grads, S *q1_mean);

  /** The actor loss -mean Q_1(s, pi(s)); writes its gradient into grads at
   *  the actor's offsets (the critics' part is not touched: their own
   *  gradients are never formed) and returns the loss. */
  S actor_loss(const S *params, const nn::ConstMatrixRef<S> &obs, S *grads);

 private:
  /** sa_ (first B columns) = [obs; action]. */
  void stack_input(const nn::ConstMatrixRef<S> &obs, const nn::ConstMatrixRef<S> &action);

  Td3NetsSpec spec_;
  nn::Mlp<S> actor_, critic1_, critic2_;
  nn::Matrix<S> sa_;      // (n_obs + n_action) x max_batch: a critic's input
  nn::Matrix<S> action_;  // n_action x max_batch: pi(s) or the target action
  nn::Matrix<S> d_q_;     // 1 x max_batch: dLoss/dQ
  nn::Matrix<S> d_sa_;    // (n_obs + n_action) x max_batch: dLoss/d[s; a]
  nn::Matrix<S> d_z_;     // n_action x max_batch: dLoss/d(actor pre-tanh output)
};

extern template class Td3Nets<float>;
extern template class Td3Nets<double>;

}  // namespace aidrl::td3

#endif  // AIDRL_TD3_NETS_HPP
