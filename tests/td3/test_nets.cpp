// TD3's target, critic loss and actor loss against hand computations on
// networks of one hidden unit with hand-set weights, and their gradients
// against central finite differences in double precision.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "nn/random.hpp"
#include "td3_nets.hpp"

namespace {

using aidrl::nn::Activation;
using aidrl::nn::DenseLayout;
using aidrl::nn::Matrix;
using aidrl::nn::Vector;
using aidrl::td3::Td3Batch;
using aidrl::td3::Td3Nets;
using aidrl::td3::Td3NetsSpec;

/** Sets one dense layer's weights (row-major list) and biases. */
void set_layer(double *p, const DenseLayout &l, std::vector<double> w, std::vector<double> b) {
  for (long i = 0; i < l.out; ++i)
    for (long j = 0; j < l.in; ++j) p[l.w_offset + j * l.out + i] = w[static_cast<std::size_t>(i * l.in + j)];
  for (long i = 0; i < l.out; ++i) p[l.b_offset + i] = b[static_cast<std::size_t>(i)];
}

/** One observation, one action, one ReLU hidden unit:
 *    actor     pi(s)  = tanh(0.5 relu(2 s))
 *    critic 1  Q1     = 2 relu(s + a) + 0.1
 *    critic 2  Q2     = relu(s - a + 1)          */
struct HandNets {
  Td3Nets<double> nets{Td3NetsSpec{1, 1, {1}, Activation::kRelu}, 3};
  Vector<double> p = Vector<double>::Zero(nets.n_params());
  HandNets() {
    const auto &a = nets.actor().layers();
    set_layer(p.data(), a[0], {2.0}, {0.0});
    set_layer(p.data(), a[1], {0.5}, {0.0});
    const auto &c1 = nets.critic(0).layers();
    set_layer(p.data(), c1[0], {1.0, 1.0}, {0.0});
    set_layer(p.data(), c1[1], {2.0}, {0.1});
    const auto &c2 = nets.critic(1).layers();
    set_layer(p.data(), c2[0], {1.0, -1.0}, {1.0});
    set_layer(p.data(), c2[1], {1.0}, {0.0});
  }
};

Matrix<double> row(std::vector<double> v) {
  Matrix<double> m(1, static_cast<long>(v.size()));
  for (long j = 0; j < m.cols(); ++j) m(0, j) = v[static_cast<std::size_t>(j)];
  return m;
}

}  // namespace

TEST_CASE("target: smoothed, clipped target action and the min of the twin target critics", "[td3][loss]") {
  HandNets h;
  // s' = 0.5: pi' = tanh(0.5) = 0.46211716, + noise 0.3 -> a' = 0.76211716;
  //   Q1 = 2 (0.5 + a') + 0.1 = 2.62423432, Q2 = 0.5 - a' + 1 = 0.73788284;
  //   y = 1 + 0.99 * 0.73788284 = 1.73050401.
  // s' = -1: pi' = 0, noise 0.9 clipped to 0.5 -> a' = 0.5; terminated: y = r = -0.5.
  // s' = 2: pi' = tanh(2) = 0.96402758, + 0.4 clipped to 1 -> a' = 1;
  //   Q1 = 6.1, Q2 = 2; y = 0 + 0.99 * 2 = 1.98.
  const Matrix<double> next = row({0.5, -1.0, 2.0}), obs = row({0, 0, 0}), act = row({0, 0, 0});
  const Matrix<double> eps = row({0.3, 0.9, 0.4});
  const double reward[3] = {1.0, -0.5, 0.0}, not_done[3] = {1.0, 0.0, 1.0};
  const Td3Batch<double> b{obs, act, reward, next, not_done};
  double y[3];
  h.nets.target_values(h.p.data(), b, eps, 0.5, 0.99, y);
  CHECK(y[0] == Approx(1.0 + 0.99 * (0.5 - (std::tanh(0.5) + 0.3) + 1.0)).epsilon(1e-14));
  CHECK(y[0] == Approx(1.73050401).epsilon(1e-8));
  CHECK(y[1] == -0.5);
  CHECK(y[2] == Approx(1.98).epsilon(1e-14));
  // Negative noise is clipped at -c as well: s' = 0.5, noise -0.8 -> a' = tanh(0.5) - 0.5.
  const Matrix<double> eps_neg = row({-0.8, 0.0, 0.0});
  h.nets.target_values(h.p.data(), b, eps_neg, 0.5, 0.99, y);
  const double a_neg = std::tanh(0.5) - 0.5;
  CHECK(y[0] == Approx(1.0 + 0.99 * std::min(2.0 * (0.5 + a_neg) + 0.1, 0.5 - a_neg + 1.0)).epsilon(1e-14));
}

TEST_CASE("critic loss: sum over the twins of the mean squared error, and its gradient", "[td3][loss]") {
  HandNets h;
  // (s, a) = (0.5, 0.2): Q1 = 2 * 0.7 + 0.1 = 1.5, Q2 = 1.3;   y = 1.0
  // (s, a) = (-1, 0.5):  Q1 = 0.1,                 Q2 = 0;     y = 0.6
  // loss = ((0.5^2 + 0.5^2) + (0.3^2 + 0.6^2)) / 2 = (0.5 + 0.45) / 2 = 0.475
  const Matrix<double> obs = row({0.5, -1.0}), act = row({0.2, 0.5});
  const double reward[2] = {0, 0}, not_done[2] = {1, 1}, y[2] = {1.0, 0.6};
  const Td3Batch<double> b{obs, act, reward, obs, not_done};
  Vector<double> g = Vector<double>::Constant(h.nets.n_params(), 7.0);
  double q1_mean = 0;
  CHECK(h.nets.critic_loss(h.p.data(), b, y, g.data(), &q1_mean) == Approx(0.475).epsilon(1e-14));
  CHECK(q1_mean == Approx(0.8).epsilon(1e-14));
  // dL/d(output bias) = 2 mean(Q - y): critic 1 2 (0.5 - 0.5) / 2 = 0, critic 2 2 (0.3 - 0.6) / 2 = -0.3.
  CHECK(g[h.nets.critic(0).layers()[1].b_offset] == Approx(0.0).margin(1e-14));
  CHECK(g[h.nets.critic(1).layers()[1].b_offset] == Approx(-0.3).epsilon(1e-14));
  // dL/dv of critic 1 = 2/B sum (Q1 - y) h = (0.5 * 0.7 + (-0.5) * 0) = 0.35.
  CHECK(g[h.nets.critic(0).layers()[1].w_offset] == Approx(0.35).epsilon(1e-14));
  // The actor's part of the gradient array is not touched.
  const auto actor = h.nets.actor_segment();
  for (long i = actor.first; i < actor.second; ++i) CHECK(g[i] == 7.0);
}

TEST_CASE("actor loss: minus the mean of critic 1 at the actor's action, and its gradient", "[td3][loss]") {
  HandNets h;
  // s = 0.5: a = tanh(0.5) = 0.46211716, Q1 = 2 (0.5 + a) + 0.1 = 2.02423432; loss = -Q1.
  // dL/dz = -dQ1/da (1 - a^2) = -2 (1 - tanh(0.5)^2) = -1.57289546 = dL/d(output bias);
  // dL/d(output weight) = dL/dz * relu(2 s) = the same times 1.
  const Matrix<double> obs = row({0.5});
  Vector<double> g = Vector<double>::Constant(h.nets.n_params(), 7.0);
  const double a = std::tanh(0.5);
  CHECK(h.nets.actor_loss(h.p.data(), obs, g.data()) == Approx(-(2.0 * (0.5 + a) + 0.1)).epsilon(1e-14));
  const auto &out = h.nets.actor().layers()[1];
  CHECK(g[out.b_offset] == Approx(-2.0 * (1.0 - a * a)).epsilon(1e-14));
  CHECK(g[out.b_offset] == Approx(-1.57289546).epsilon(1e-8));
  CHECK(g[out.w_offset] == Approx(-2.0 * (1.0 - a * a)).epsilon(1e-14));
  // dL/dw1 = dL/dz * 0.5 * s (the hidden unit is active): -0.39322387.
  CHECK(g[h.nets.actor().layers()[0].w_offset] == Approx(-2.0 * (1.0 - a * a) * 0.5 * 0.5).epsilon(1e-14));
  const auto critics = h.nets.critic_segment();
  for (long i = critics.first; i < critics.second; ++i) CHECK(g[i] == 7.0);
}

namespace {

/** Random networks (3 observations, 2 actions, hidden 5 and 4) and batch. */
struct RandomCase {
  explicit RandomCase(Activation act) : nets(Td3NetsSpec{3, 2, {5, 4}, act}, 6) {
    aidrl::nn::Rng rng(11);
    p = Vector<double>::Zero(nets.n_params());
    nets.initialize(p.data(), rng, false);
    obs = Matrix<double>(3, 6);
    action = Matrix<double>(2, 6);
    for (long j = 0; j < 6; ++j) {
      for (long i = 0; i < 3; ++i) obs(i, j) = rng.uniform(-2, 2);
      for (long i = 0; i < 2; ++i) action(i, j) = rng.uniform(-1, 1);
      y[j] = rng.uniform(-1, 1);
    }
  }
  Td3Nets<double> nets;
  Vector<double> p;
  Matrix<double> obs, action;
  double y[6], reward[6] = {}, not_done[6] = {1, 1, 1, 1, 1, 1};
};

/** Central differences of f over the parameters [begin, end) against g. */
template <class F>
void check_gradient(Vector<double> &p, long begin, long end, const Vector<double> &g, F &&f) {
  for (long i = begin; i < end; ++i) {
    const double keep = p[i], step = 1e-6;
    p[i] = keep + step;
    const double up = f();
    p[i] = keep - step;
    const double down = f();
    p[i] = keep;
    INFO("parameter " << i);
    CHECK(g[i] == Approx((up - down) / (2 * step)).epsilon(1e-6).margin(1e-9));
  }
}

}  // namespace

TEST_CASE("gradient check: critic loss over both critics' parameters", "[td3][gradcheck]") {
  for (const Activation act : {Activation::kTanh, Activation::kRelu}) {
    RandomCase c(act);
    const Td3Batch<double> b{c.obs, c.action, c.reward, c.obs, c.not_done};
    Vector<double> g = Vector<double>::Zero(c.nets.n_params()), scratch = g;
    c.nets.critic_loss(c.p.data(), b, c.y, g.data(), nullptr);
    const auto seg = c.nets.critic_segment();
    check_gradient(c.p, seg.first, seg.second, g,
                   [&] { return c.nets.critic_loss(c.p.data(), b, c.y, scratch.data(), nullptr); });
  }
}

TEST_CASE("gradient check: actor loss through critic 1 and the tanh squashing", "[td3][gradcheck]") {
  for (const Activation act : {Activation::kTanh, Activation::kRelu}) {
    RandomCase c(act);
    Vector<double> g = Vector<double>::Zero(c.nets.n_params()), scratch = g;
    c.nets.actor_loss(c.p.data(), c.obs, g.data());
    const auto seg = c.nets.actor_segment();
    check_gradient(c.p, seg.first, seg.second, g,
                   [&] { return c.nets.actor_loss(c.p.data(), c.obs, scratch.data()); });
  }
}

TEST_CASE("initialisation: PyTorch's uniform layers, the residual actor output exactly zero", "[td3]") {
  Td3Nets<double> nets(Td3NetsSpec{3, 1, {8, 8}, Activation::kRelu}, 4);
  Vector<double> p = Vector<double>::Zero(nets.n_params());
  aidrl::nn::Rng rng(3);
  nets.initialize(p.data(), rng, true);
  const auto &out = nets.actor().layers().back();
  for (long i = 0; i < out.in; ++i) CHECK(p[out.w_offset + i] == 0.0);
  CHECK(p[out.b_offset] == 0.0);
  const auto &first = nets.critic(0).layers()[0];  // fan-in 4: bound 0.5
  double largest = 0;
  for (long i = 0; i < first.in * first.out; ++i)
    largest = std::max(largest, std::fabs(p[first.w_offset + i]));
  CHECK(largest <= 0.5);
  CHECK(largest > 0.3);
  Matrix<double> obs = Matrix<double>::Random(3, 4), a(1, 4);
  nets.act(p.data(), obs, a);
  CHECK(a.cwiseAbs().maxCoeff() == 0.0);
}
