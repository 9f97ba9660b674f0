// The numerics of one SAC gradient step against hand-computed values (tiny
// networks with hand-set weights, values worked out independently) and
// their gradients against central finite differences in double precision.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "nn/random.hpp"
#include "sac_core.hpp"
#include "squashed_gaussian.hpp"

namespace {

using aidrl::nn::Index;
using aidrl::nn::Matrix;
using aidrl::sac::SacCore;
using aidrl::sac::SacSpec;
using aidrl::sac::SquashedGaussian;

/** Sets a dense layer's W (row-major list) and b in a flat array. */
void set_layer(const aidrl::nn::DenseLayout &l, double *params, std::initializer_list<double> w,
               std::initializer_list<double> b) {
  REQUIRE(static_cast<Index>(w.size()) == l.out * l.in);
  REQUIRE(static_cast<Index>(b.size()) == l.out);
  auto it = w.begin();
  for (Index i = 0; i < l.out; ++i)
    for (Index j = 0; j < l.in; ++j) params[l.w_offset + j * l.out + i] = *it++;
  it = b.begin();
  for (Index i = 0; i < l.out; ++i) params[l.b_offset + i] = *it++;
}

/** The tiny networks of the hand computations: one hidden ReLU unit each.
 *  Actor: h = relu(s), mean = 0.5 h, log std = log 0.5. Q1 = 2 relu(0.5 s -
 *  a + 0.1) + 0.3; Q2 = -relu(s + a) + 0.5. Targets equal to the critics. */
SacCore<double> hand_core() {
  SacSpec spec;
  spec.n_obs = 1;
  spec.n_action = 1;
  spec.hidden = {1};
  SacCore<double> core(spec, 2);
  const auto &a = core.actor().layers();
  set_layer(a[0], core.actor_params().data(), {1.0}, {0.0});
  set_layer(a[1], core.actor_params().data(), {0.5, 0.0}, {0.0, std::log(0.5)});
  const auto &q1 = core.q1().layers(), &q2 = core.q2().layers();
  set_layer(q1[0], core.critic_params().data(), {0.5, -1.0}, {0.1});
  set_layer(q1[1], core.critic_params().data(), {2.0}, {0.3});
  set_layer(q2[0], core.critic_params().data(), {1.0, 1.0}, {0.0});
  set_layer(q2[1], core.critic_params().data(), {-1.0}, {0.5});
  core.target_params() = core.critic_params();
  return core;
}

/** Max relative error between analytic gradient g and central differences
 *  of f over the parameter ranges of the layers (padding excluded). */
double grad_error(const std::vector<aidrl::nn::DenseLayout> &layers, double *params, const double *g,
                  const std::function<double()> &f) {
  double worst = 0;
  const double h = 1e-6;
  for (const auto &l : layers)
    for (const auto &range : {std::make_pair(l.w_offset, l.out * l.in), std::make_pair(l.b_offset, l.out)})
      for (Index i = range.first; i < range.first + range.second; ++i) {
        const double saved = params[i];
        params[i] = saved + h;
        const double up = f();
        params[i] = saved - h;
        const double down = f();
        params[i] = saved;
        const double fd = (up - down) / (2 * h);
        worst = std::max(worst, std::fabs(fd - g[i]) / std::max(1e-3, std::fabs(fd) + std::fabs(g[i])));
      }
  return worst;
}

}  // namespace

TEST_CASE("squashed Gaussian: sample and log-probability by hand, clamp of log std", "[sac][math]") {
  SquashedGaussian<double> pi(1, 2);
  Matrix<double> head(2, 2), eps(1, 2);
  head << 0.5, -0.2, -1.0, 3.0;  // column 1: log std 3 is clamped to 2
  eps << 0.3, -1.5;
  pi.forward(head, eps);
  CHECK(pi.action()(0, 0) == Approx(0.5443831590925282).epsilon(1e-14));
  CHECK(pi.log_prob()(0, 0) == Approx(0.3875385486320119).epsilon(1e-12));
  CHECK(pi.action()(0, 1) == Approx(-0.9999999996836023).epsilon(1e-14));
  CHECK(pi.log_prob()(0, 1) == Approx(9.770939429518512).epsilon(1e-9));  // the 1e-6 dominates
  CHECK(pi.stddev()(0, 1) == Approx(std::exp(2.0)).epsilon(1e-15));
  // Clamped: no gradient reaches the raw log std.
  Matrix<double> d_action = Matrix<double>::Ones(1, 2), d_head(2, 2);
  pi.backward(d_action, 0.7, d_head);
  CHECK(d_head(1, 1) == 0.0);
  CHECK(d_head(1, 0) != 0.0);
  head(1, 1) = -25.0;  // below -20
  pi.forward(head, eps);
  CHECK(pi.stddev()(0, 1) == Approx(std::exp(-20.0)).epsilon(1e-15));
}

TEST_CASE("squashed Gaussian: backward matches finite differences", "[sac][math][gradcheck]") {
  aidrl::nn::Rng rng(5);
  const Index n = 3, b = 4;
  Matrix<double> head(2 * n, b), eps(n, b), c(n, b);
  for (Index j = 0; j < b; ++j)
    for (Index i = 0; i < n; ++i) {
      head(i, j) = rng.uniform(-1.5, 1.5);
      head(n + i, j) = rng.uniform(-2.0, 0.5);
      eps(i, j) = rng.normal();
      c(i, j) = rng.uniform(-1, 1);
    }
  SquashedGaussian<double> pi(n, b);
  const double k = 0.37;  // weight of the log-probabilities in the loss
  const auto loss = [&] {
    pi.forward(head, eps);
    return (c.array() * pi.action().array()).sum() + k * pi.log_prob().sum();
  };
  loss();
  Matrix<double> d_head(2 * n, b);
  pi.backward(c, k, d_head);
  for (Index j = 0; j < b; ++j)
    for (Index i = 0; i < 2 * n; ++i) {
      const double saved = head(i, j);
      head(i, j) = saved + 1e-6;
      const double up = loss();
      head(i, j) = saved - 1e-6;
      const double down = loss();
      head(i, j) = saved;
      CHECK(d_head(i, j) == Approx((up - down) / 2e-6).epsilon(1e-6).margin(1e-8));
    }
}

TEST_CASE("critic loss, its gradient and q_mean by hand", "[sac][math]") {
  SacCore<double> core = hand_core();
  Matrix<double> obs(1, 2), action(1, 2), y(1, 2);
  obs << 1.0, -2.0;
  action << 0.5, 0.25;
  y << 1.0, -1.0;
  double q_mean = 0;
  // Q1 = (0.5, 0.3), Q2 = (-1, 0.5): 0.5 * ((0.25 + 1.69) / 2 + (4 + 2.25) / 2).
  CHECK(core.critic_loss(obs, action, y, &q_mean) == Approx(2.0475).epsilon(1e-14));
  CHECK(q_mean == Approx(0.4).epsilon(1e-14));
  const auto &q1 = core.q1().layers(), &q2 = core.q2().layers();
  const double *g = core.critic_grad().data();
  CHECK(g[q1[1].b_offset] == Approx(0.4).epsilon(1e-14));                 // mean(Q1 - y)
  CHECK(g[q2[1].b_offset] == Approx(-0.25).epsilon(1e-14));               // mean(Q2 - y)
  CHECK(g[q1[1].w_offset] == Approx(-0.025).epsilon(1e-14));              // mean((Q1 - y) h1)
  CHECK(g[q1[0].w_offset] == Approx(-0.5 * 2 * 1.0 / 2).epsilon(1e-14));  // only sample 0 active
}

TEST_CASE("TD target by hand: min of the target critics, entropy term, no bootstrap after termination",
          "[sac][math]") {
  SacCore<double> core = hand_core();
  Matrix<double> next(1, 2), reward(1, 2), not_done(1, 2), eps(1, 2);
  next << 1.0, -2.0;
  reward << 1.0, 0.5;
  not_done << 1.0, 0.0;
  eps << 0.2, -1.0;
  const auto y = core.td_target(next, reward, not_done, eps, 0.2, 0.99);
  // Sample 0: a' = tanh(0.5 + 0.1), min(Q1', Q2') = Q2' = -1.03705, log pi = 0.0944778.
  CHECK(y(0, 0) == Approx(-0.04538567881381517).epsilon(1e-12));
  CHECK(y(0, 1) == 0.5);  // terminated: the reward alone
  // The targets, not the critics, are used.
  core.target_params().setZero();
  const auto y0 = core.td_target(next, reward, not_done, eps, 0.2, 0.99);
  CHECK(y0(0, 0) == Approx(1.0 - 0.99 * 0.2 * 0.09447781558464807).epsilon(1e-12));
}

TEST_CASE("actor loss by hand", "[sac][math]") {
  SacCore<double> core = hand_core();
  Matrix<double> obs(1, 2), eps(1, 2);
  obs << 1.0, -2.0;
  eps << 0.2, -1.0;
  core.sample_policy(obs, eps);
  CHECK(core.policy().action()(0, 0) == Approx(0.5370495669980353).epsilon(1e-14));
  CHECK(core.policy().log_prob()(0, 1) == Approx(-0.48556361026768136).epsilon(1e-12));
  CHECK(core.actor_loss(obs, 0.2) == Approx(0.32941620403071437).epsilon(1e-12));
}

TEST_CASE("actor and critic gradients match finite differences", "[sac][math][gradcheck]") {
  for (const auto act : {aidrl::nn::Activation::kTanh, aidrl::nn::Activation::kRelu}) {
    SacSpec spec;
    spec.n_obs = 3;
    spec.n_action = 2;
    spec.hidden = {5, 4};
    spec.activation = act;
    const Index b = 6;
    SacCore<double> core(spec, b);
    aidrl::nn::Rng rng(11);
    core.initialize(rng, {});
    Matrix<double> obs(3, b), action(2, b), eps(2, b), y(1, b);
    for (Index j = 0; j < b; ++j) {
      for (Index i = 0; i < 3; ++i) obs(i, j) = rng.uniform(-1, 1);
      for (Index i = 0; i < 2; ++i) action(i, j) = rng.uniform(-1, 1), eps(i, j) = rng.normal();
      y(0, j) = rng.normal();
    }
    const double alpha = 0.3;
    const auto actor_loss = [&] {
      core.sample_policy(obs, eps);
      return core.actor_loss(obs, alpha);
    };
    actor_loss();
    const Eigen::VectorXd g_actor = core.actor_grad();
    CHECK(grad_error(core.actor().layers(), core.actor_params().data(), g_actor.data(), actor_loss) < 1e-6);
    const auto critic_loss = [&] { return core.critic_loss(obs, action, y); };
    critic_loss();
    const Eigen::VectorXd g_critic = core.critic_grad();
    std::vector<aidrl::nn::DenseLayout> layers = core.q1().layers();
    for (const auto &l : core.q2().layers()) layers.push_back(l);
    CHECK(grad_error(layers, core.critic_params().data(), g_critic.data(), critic_loss) < 1e-6);
  }
}
