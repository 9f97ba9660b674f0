// Hand-written backpropagation against central finite differences, in
// double precision: a dense layer, the activations, a whole MLP (hidden
// widths that take the kernel's 32- and 16-row paths and Eigen's path) and
// the whole PPO loss with respect to every parameter, log std included.
#include <catch2/catch.hpp>
#include <functional>

#include "actor_critic.hpp"
#include "gaussian.hpp"
#include "nn/activation.hpp"
#include "nn/dense.hpp"
#include "nn/mlp.hpp"
#include "nn/random.hpp"

namespace {

using aidrl::nn::Index;
using aidrl::nn::Matrix;
using aidrl::nn::Vector;

/** Central differences of f at x, one coordinate at a time. */
Vector<double> numeric_gradient(Vector<double> &x, const std::function<double()> &f, double h = 1e-6) {
  Vector<double> g(x.size());
  for (Index i = 0; i < x.size(); ++i) {
    const double keep = x[i];
    x[i] = keep + h;
    const double up = f();
    x[i] = keep - h;
    const double down = f();
    x[i] = keep;
    g[i] = (up - down) / (2 * h);
  }
  return g;
}

/** max |analytic - numeric| / max |numeric|. */
double rel_error(const Vector<double> &analytic, const Vector<double> &numeric) {
  return (analytic - numeric).cwiseAbs().maxCoeff() / numeric.cwiseAbs().maxCoeff();
}

Matrix<double> random_matrix(aidrl::nn::Rng &rng, Index r, Index c) {
  Matrix<double> m(r, c);
  for (Index i = 0; i < m.size(); ++i) m.data()[i] = rng.normal();
  return m;
}

}  // namespace

TEST_CASE("dense layer: weight, bias and input gradients", "[gradcheck]") {
  aidrl::nn::Rng rng(1);
  const Index in = 5, out = 32, batch = 9;  // out = 4 packets of doubles: the kernel path
  aidrl::nn::DenseLayout l{in, out, 0, out * in};
  Vector<double> params = random_matrix(rng, out * in + out, 1);
  Matrix<double> x = random_matrix(rng, in, batch), weight = random_matrix(rng, out, batch);
  Matrix<double> z(out, batch);
  const auto loss = [&] {
    aidrl::nn::dense_forward<double>(l, params.data(), x, z);
    return (weight.array() * z.array()).sum();  // dLoss/dZ = weight
  };
  Vector<double> grads(params.size());
  aidrl::nn::dense_backward_params<double>(l, weight, x, grads.data());
  CHECK(rel_error(grads, numeric_gradient(params, loss)) < 1e-8);

  Matrix<double> dx(in, batch), wt(in, out);
  aidrl::nn::dense_backward_input<double>(l, params.data(), weight, dx, wt);
  Vector<double> xv = Eigen::Map<Vector<double>>(x.data(), x.size());
  const auto loss_x = [&] {
    x = Eigen::Map<Matrix<double>>(xv.data(), in, batch);
    return loss();
  };
  CHECK(rel_error(Eigen::Map<Vector<double>>(dx.data(), dx.size()), numeric_gradient(xv, loss_x)) < 1e-8);
}

TEST_CASE("activations: backward from the stored output", "[gradcheck]") {
  aidrl::nn::Rng rng(2);
  for (const auto act : {aidrl::nn::Activation::kTanh, aidrl::nn::Activation::kRelu}) {
    Matrix<double> z = random_matrix(rng, 6, 4), weight = random_matrix(rng, 6, 4);
    // Keep ReLU inputs away from its kink, where differences are meaningless.
    z = (z.array().abs() < 0.05).select(0.5, z);
    Vector<double> zv = Eigen::Map<Vector<double>>(z.data(), z.size());
    const auto loss = [&] {
      Matrix<double> h = Eigen::Map<Matrix<double>>(zv.data(), 6, 4);
      aidrl::nn::activate_in_place<double>(h, act);
      return (weight.array() * h.array()).sum();
    };
    Matrix<double> h = z;
    aidrl::nn::activate_in_place<double>(h, act);
    Matrix<double> d = weight;
    aidrl::nn::backprop_activation_in_place<double>(d, h, act);
    INFO(aidrl::nn::activation_name(act));
    CHECK(rel_error(Eigen::Map<Vector<double>>(d.data(), d.size()), numeric_gradient(zv, loss)) < 1e-8);
  }
}

TEST_CASE("MLP: every parameter of a 3-hidden-layer network", "[gradcheck]") {
  aidrl::nn::Rng rng(3);
  for (const auto act : {aidrl::nn::Activation::kTanh, aidrl::nn::Activation::kRelu}) {
    aidrl::nn::MlpSpec spec{3, {32, 16, 7}, 2, act};
    aidrl::nn::Mlp<double> net(spec, 5, 11);  // offset 5: the layout must align it
    Vector<double> params = Vector<double>::Zero(net.param_end());
    aidrl::nn::MlpInit init;
    init.hidden_gain = 1.3;
    init.output_gain = 0.7;
    aidrl::nn::init_mlp(net, params.data(), rng, init);
    // Nonzero biases, so their gradients are exercised away from zero.
    for (const auto &l : net.layers())
      for (Index i = 0; i < l.out; ++i) params[l.b_offset + i] = 0.1 * rng.normal();
    const Matrix<double> x = random_matrix(rng, 3, 11), weight = random_matrix(rng, 2, 11);
    const auto loss = [&] { return (weight.array() * net.forward(params.data(), x).array()).sum(); };
    loss();
    Vector<double> grads = Vector<double>::Zero(params.size());
    net.backward(params.data(), weight, grads.data());
    INFO(aidrl::nn::activation_name(act));
    CHECK(rel_error(grads, numeric_gradient(params, loss)) < 1e-6);
    CHECK(net.n_params() == 3 * 32 + 32 + 32 * 16 + 16 + 16 * 7 + 7 + 7 * 2 + 2);
  }
}

TEST_CASE("MLP: the input gradient, with and without the parameter gradients", "[gradcheck]") {
  aidrl::nn::Rng rng(4);
  for (const auto act : {aidrl::nn::Activation::kTanh, aidrl::nn::Activation::kRelu}) {
    aidrl::nn::MlpSpec spec{5, {32, 16}, 1, act};
    aidrl::nn::Mlp<double> net(spec, 0, 9);
    Vector<double> params = Vector<double>::Zero(net.param_end());
    aidrl::nn::init_mlp(net, params.data(), rng, aidrl::nn::MlpInit{});
    Matrix<double> x = random_matrix(rng, 5, 9);
    const Matrix<double> weight = random_matrix(rng, 1, 9);
    const auto loss = [&] { return (weight.array() * net.forward(params.data(), x).array()).sum(); };
    Vector<double> x_flat = Eigen::Map<Vector<double>>(x.data(), x.size());
    const auto loss_of_input = [&] {
      x = Eigen::Map<Matrix<double>>(x_flat.data(), 5, 9);
      return loss();
    };
    const Vector<double> numeric = numeric_gradient(x_flat, loss_of_input);
    loss_of_input();  // the forward pass at the unperturbed input
    Vector<double> d_input = Vector<double>::Constant(x.size(), 99.0), grads_only = params * 0;
    net.backward(params.data(), weight, nullptr, d_input.data());  // input only
    INFO(aidrl::nn::activation_name(act));
    CHECK(rel_error(d_input, numeric) < 1e-6);
    // Both at once: the same input gradient and the parameter gradients of
    // the three-argument pass.
    Vector<double> d_input2 = d_input * 0, grads = params * 0;
    net.backward(params.data(), weight, grads.data(), d_input2.data());
    net.backward(params.data(), weight, grads_only.data());
    CHECK(d_input2 == d_input);
    CHECK(grads == grads_only);
  }
}

TEST_CASE("PPO loss: gradient w.r.t. every parameter including log std", "[gradcheck]") {
  using namespace aidrl::ppo;
  aidrl::nn::Rng rng(4);
  ActorCriticSpec spec;
  spec.n_obs = 3;
  spec.n_action = 2;
  spec.hidden = {16, 8};
  const Index batch = 13;
  ActorCritic<double> net(spec, batch);
  ActorCriticInit init;
  init.policy_head_gain = 1.0;  // a visible policy, so the clip is reached
  init.log_std_init = 0.0;
  net.initialize(rng, init);
  Vector<double> &params = net.params();
  params[net.log_std_offset()] = 0.3;
  params[net.log_std_offset() + 1] = -0.4;

  const Matrix<double> obs = random_matrix(rng, 3, batch), actions = random_matrix(rng, 2, batch);
  Matrix<double> adv = random_matrix(rng, 1, batch), ret = random_matrix(rng, 1, batch);
  // Old log-probs offset from the current ones so that ratios fall inside
  // and on both sides outside [0.8, 1.2], away from the kinks.
  Matrix<double> diff(2, batch), log_prob(1, batch);
  aidrl::ppo::gaussian_log_prob<double>(actions, net.actor().forward(params.data(), obs), net.log_std(), diff,
                                        log_prob);
  const double offsets[] = {-0.6, -0.1, 0.0, 0.1, 0.6};
  Matrix<double> old_log_prob(1, batch);
  for (Index j = 0; j < batch; ++j) old_log_prob(0, j) = log_prob(0, j) - offsets[j % 5];

  PpoLoss<double> loss(2, batch);
  const PpoLossConfig config{0.2, 0.7, 0.05};
  const Minibatch<double> mb{obs, actions, old_log_prob, adv, ret};
  const auto total = [&] { return net.loss_and_gradient(mb, loss, config, true).total; };
  const PpoLossTerms t = net.loss_and_gradient(mb, loss, config, true);
  CHECK(t.clip_fraction > 0.2);  // the clipped branches are really taken
  CHECK(t.clip_fraction < 0.8);
  const Vector<double> analytic = net.grads();
  const Vector<double> numeric = numeric_gradient(params, total);
  CHECK(rel_error(analytic, numeric) < 1e-6);
  // And separately for the log std, whose gradient mixes policy and entropy.
  const Index ls = net.log_std_offset();
  CHECK(std::abs(analytic[ls] - numeric[ls]) < 1e-6 * std::abs(numeric[ls]) + 1e-9);
  CHECK(std::abs(analytic[ls + 1] - numeric[ls + 1]) < 1e-6 * std::abs(numeric[ls + 1]) + 1e-9);
}

TEST_CASE("PPO loss: a frozen policy leaves its gradient entries alone", "[gradcheck]") {
  using namespace aidrl::ppo;
  aidrl::nn::Rng rng(5);
  ActorCriticSpec spec;
  spec.n_obs = 2;
  spec.n_action = 1;
  spec.hidden = {8};
  ActorCritic<double> net(spec, 4);
  net.initialize(rng, ActorCriticInit{});
  net.grads().setConstant(42.0);
  const Matrix<double> obs = random_matrix(rng, 2, 4), act = random_matrix(rng, 1, 4);
  const Matrix<double> z = Matrix<double>::Zero(1, 4), r = random_matrix(rng, 1, 4);
  PpoLoss<double> loss(1, 4);
  net.loss_and_gradient(Minibatch<double>{obs, act, z, r, r}, loss, PpoLossConfig{}, false);
  const auto policy = net.policy_segment(), value = net.value_segment();
  CHECK((net.grads().segment(policy.first, policy.second - policy.first).array() == 42.0).all());
  CHECK((net.grads().segment(value.first, value.second - value.first).array() != 42.0).any());
}
