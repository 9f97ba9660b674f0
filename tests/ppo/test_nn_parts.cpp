// The optimiser, the initialisation, the gradient clip and the generator
// against hand computations and closed forms.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>

#include "nn/adam.hpp"
#include "nn/grad_clip.hpp"
#include "nn/init.hpp"
#include "nn/random.hpp"

namespace {
using aidrl::nn::Index;
using aidrl::nn::Matrix;
using aidrl::nn::Vector;
}  // namespace

TEST_CASE("Adam: two steps against PyTorch's formulas by hand", "[adam]") {
  aidrl::nn::AdamConfig c;
  c.learning_rate = 0.1;
  c.eps = 1e-5;
  aidrl::nn::Adam<double> adam(c, 3, {{0, 3, 0}});
  Vector<double> p(3), g1(3), g2(3);
  p << 1.0, -2.0, 0.5;
  g1 << 0.1, -0.2, 0.3;
  g2 << -0.4, 0.05, 0.3;
  const Vector<double> p0 = p;
  adam.step(0, p.data(), g1.data());
  // Step 1: m = 0.1 g, v = 0.001 g^2; m/(1-0.9) = g and sqrt(v/(1-0.999)) = |g|.
  for (Index i = 0; i < 3; ++i)
    CHECK(p[i] == Approx(p0[i] - 0.1 * g1[i] / (std::abs(g1[i]) + 1e-5)).epsilon(1e-13));
  const Vector<double> p1 = p;
  adam.step(0, p.data(), g2.data());
  for (Index i = 0; i < 3; ++i) {
    const double m = 0.9 * (0.1 * g1[i]) + 0.1 * g2[i];
    const double v = 0.999 * (0.001 * g1[i] * g1[i]) + 0.001 * g2[i] * g2[i];
    const double bc1 = 1 - 0.81, bc2 = 1 - 0.999 * 0.999;
    const double want = p1[i] - (0.1 / bc1) * m / (std::sqrt(v) / std::sqrt(bc2) + 1e-5);
    CHECK(p[i] == Approx(want).epsilon(1e-13));
    CHECK(adam.m()[i] == Approx(m).epsilon(1e-14));
    CHECK(adam.v()[i] == Approx(v).epsilon(1e-14));
  }
  CHECK(adam.groups()[0].step == 2);
}

TEST_CASE("Adam: groups keep their own step counts", "[adam]") {
  aidrl::nn::Adam<float> adam(aidrl::nn::AdamConfig{}, 4, {{0, 2, 0}, {2, 4, 0}});
  Vector<float> p = Vector<float>::Zero(4), g = Vector<float>::Ones(4);
  adam.step(1, p.data(), g.data());
  adam.step(1, p.data(), g.data());
  CHECK(p[0] == 0.0f);  // group 0 untouched
  CHECK(p[1] == 0.0f);
  adam.step(0, p.data(), g.data());
  // A first, bias-corrected step of group 0: exactly -lr * g / (|g| + eps).
  CHECK(p[0] == Approx(-3e-4 / (1 + 1e-8)).epsilon(1e-6));
  CHECK(adam.groups()[0].step == 1);
  CHECK(adam.groups()[1].step == 2);
}

TEST_CASE("orthogonal init: W W^T or W^T W is gain^2 I", "[init]") {
  aidrl::nn::Rng rng(9);
  const double g = std::sqrt(2.0);
  const Matrix<double> tall = aidrl::nn::orthogonal(rng, 128, 3, g);  // first layer
  CHECK((tall.transpose() * tall - 2.0 * Matrix<double>::Identity(3, 3)).norm() < 1e-12);
  const Matrix<double> sq = aidrl::nn::orthogonal(rng, 128, 128, g);
  CHECK((sq * sq.transpose() - 2.0 * Matrix<double>::Identity(128, 128)).norm() < 1e-11);
  CHECK((sq.transpose() * sq - 2.0 * Matrix<double>::Identity(128, 128)).norm() < 1e-11);
  const Matrix<double> head = aidrl::nn::orthogonal(rng, 1, 128, 0.01);  // policy head
  CHECK((head * head.transpose())(0, 0) == Approx(1e-4).epsilon(1e-12));
  // Not a fixed matrix: two draws differ.
  CHECK((aidrl::nn::orthogonal(rng, 4, 4, 1.0) - aidrl::nn::orthogonal(rng, 4, 4, 1.0)).norm() > 0.1);
}

TEST_CASE("init_mlp: gains per layer, zero biases, optional zero head", "[init]") {
  aidrl::nn::Rng rng(10);
  aidrl::nn::Mlp<float> net({3, {128, 128}, 1, aidrl::nn::Activation::kTanh}, 0, 4);
  Vector<float> params = Vector<float>::Constant(net.param_end(), 5.0f);
  aidrl::nn::MlpInit init;
  init.hidden_gain = std::sqrt(2.0);
  init.output_gain = 0.01;
  aidrl::nn::init_mlp(net, params.data(), rng, init);
  const auto &l = net.layers();
  const auto w = [&](std::size_t i) {
    return aidrl::nn::dense_weights(l[i], params.data()).cast<double>().eval();
  };
  CHECK((w(1) * w(1).transpose() - 2.0 * Matrix<double>::Identity(128, 128)).norm() < 1e-4);
  CHECK((w(2) * w(2).transpose())(0, 0) == Approx(1e-4).epsilon(1e-5));
  for (const auto &layer : l)
    CHECK(aidrl::nn::ConstVectorMap<float>(params.data() + layer.b_offset, layer.out).isZero(0));
  init.zero_output = true;
  aidrl::nn::init_mlp(net, params.data(), rng, init);
  CHECK(w(2).isZero(0));
}

TEST_CASE("gradient clip: scales to max norm as clip_grad_norm_", "[clip]") {
  Vector<double> g(6);
  g << 3, 4, 0, 0, 0, 0;  // norm 5 over [0, 2), untouched tail
  g[4] = 9.0;             // outside the segments: neither counted nor scaled
  const double norm = aidrl::nn::clip_global_norm(g.data(), {{0, 2}, {2, 4}}, 0.5);
  CHECK(norm == 5.0);
  const double after = g.head(4).norm();
  CHECK(after == Approx(0.5 * 5.0 / (5.0 + 1e-6)).epsilon(1e-14));
  CHECK(after == Approx(0.5).epsilon(1e-6));
  CHECK(g[4] == 9.0);
  // Below the limit nothing changes, bit for bit.
  Vector<float> small(3);
  small << 0.1f, -0.2f, 0.05f;
  const Vector<float> keep = small;
  aidrl::nn::clip_global_norm(small.data(), {{0, 3}}, 0.5);
  CHECK(small == keep);
}

TEST_CASE("Rng: the standard engine, portable transforms, state round trip", "[rng]") {
  // The C++ standard fixes the 10000th output of a default-seeded mt19937_64.
  aidrl::nn::Rng ref(5489u);
  for (int i = 0; i < 9999; ++i) ref.bits();
  CHECK(ref.bits() == 9981545732273789042ull);

  aidrl::nn::Rng rng(123);
  double sum = 0, sum_sq = 0, lo = 1, hi = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    const double z = rng.normal();
    sum += z;
    sum_sq += z * z;
  }
  CHECK(lo >= 0.0);
  CHECK(hi < 1.0);
  CHECK(std::abs(sum / n) < 0.01);            // 4.5 standard errors
  CHECK(std::abs(sum_sq / n - 1.0) < 0.015);  // 4.7 standard errors

  std::vector<int> perm;
  rng.permutation(perm, 1000);
  std::vector<int> sorted = perm;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> iota(1000);
  std::iota(iota.begin(), iota.end(), 0);
  CHECK(sorted == iota);
  CHECK(perm != iota);

  const auto state = rng.state();
  std::vector<uint64_t> first;
  for (int i = 0; i < 5; ++i) first.push_back(rng.bits());
  aidrl::nn::Rng other(1);
  REQUIRE(other.set_state(state));
  for (int i = 0; i < 5; ++i) CHECK(other.bits() == first[static_cast<std::size_t>(i)]);
  auto bad = state;
  bad.pop_back();
  CHECK_FALSE(other.set_state(bad));
  bad = state;
  bad.back() = 100000;  // position past the state
  CHECK_FALSE(other.set_state(bad));
}
