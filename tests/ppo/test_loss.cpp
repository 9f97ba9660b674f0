// The clipped surrogate on hand cases (ratio inside and outside the clip,
// both signs of advantage), the value and entropy terms, the Gaussian's
// log-probability and entropy against closed forms, and advantage
// normalisation against torch.std's definition.
#include <catch2/catch.hpp>
#include <cmath>

#include "gaussian.hpp"
#include "ppo_loss.hpp"

namespace {
using aidrl::nn::Index;
using aidrl::nn::Matrix;
using aidrl::nn::Vector;
constexpr double kPi = 3.14159265358979323846;
}  // namespace

TEST_CASE("Gaussian log-probability and entropy match the closed forms", "[loss]") {
  Vector<double> log_std(2);
  log_std << 0.3, -0.7;
  Matrix<double> mean(2, 3), act(2, 3);
  mean << 0.1, -0.5, 2.0, 1.0, 0.0, -1.0;
  act << 0.4, -0.5, 0.0, 0.2, 1.5, -1.2;
  Matrix<double> diff(2, 3), lp(1, 3);
  aidrl::ppo::gaussian_log_prob<double>(act, mean, log_std, diff, lp);
  for (Index j = 0; j < 3; ++j) {
    double want = 0;
    for (Index d = 0; d < 2; ++d) {
      const double s = std::exp(log_std[d]), x = act(d, j) - mean(d, j);
      want += std::log(std::exp(-x * x / (2 * s * s)) / (s * std::sqrt(2 * kPi)));
    }
    CHECK(lp(0, j) == Approx(want).epsilon(1e-14));
  }
  double want_h = 0;
  for (Index d = 0; d < 2; ++d) want_h += 0.5 * std::log(2 * kPi * std::exp(1.0) * std::exp(2 * log_std[d]));
  CHECK(aidrl::ppo::gaussian_entropy<double>(log_std) == Approx(want_h).epsilon(1e-14));
}

TEST_CASE("clipped surrogate: each case of ratio and advantage sign by hand", "[loss]") {
  // Six samples, std 1, mean 0. Ratios and advantages:
  //   1.5, A=+1 : above the clip, clipped term 1.2 is the min  -> no gradient
  //   0.5, A=+1 : below the clip, unclipped 0.5 is the min     -> gradient
  //   1.5, A=-1 : unclipped -1.5 is the min                    -> gradient
  //   0.5, A=-1 : clipped -0.8 is the min                      -> no gradient
  //   1.1, A=+2 : inside, both terms equal                     -> gradient
  //   0.95, A=-2: inside                                       -> gradient
  // (mean(ratio - 1) != 0, so approx_kl's (ratio - 1) term is visible.)
  const double ratio[] = {1.5, 0.5, 1.5, 0.5, 1.1, 0.95};
  const double adv_v[] = {1, 1, -1, -1, 2, -2};
  const double delta[] = {0.3, -0.2, 0.5, 1.0, -0.7, 0.1};  // a - mu
  const bool flows[] = {false, true, true, false, true, true};
  const double chosen[] = {1.2, 0.5, -1.5, -0.8, 2.2, -1.9};
  const Index b = 6;
  Vector<double> log_std = Vector<double>::Zero(1);
  Matrix<double> mean = Matrix<double>::Zero(1, b), act(1, b), old_lp(1, b), adv(1, b);
  Matrix<double> value(1, b), ret(1, b);
  for (Index j = 0; j < b; ++j) {
    act(0, j) = delta[j];
    const double lp = -0.5 * delta[j] * delta[j] - aidrl::ppo::kLogSqrt2Pi;
    old_lp(0, j) = lp - std::log(ratio[j]);
    adv(0, j) = adv_v[j];
    value(0, j) = 0.1 * static_cast<double>(j);
    ret(0, j) = 1.0 - 0.2 * static_cast<double>(j);
  }
  aidrl::ppo::PpoLoss<double> loss(1, b);
  const aidrl::ppo::PpoLossConfig cfg{0.2, 0.5, 0.02};
  const auto t = loss.evaluate(mean, log_std, value, act, old_lp, adv, ret, cfg, true);

  double pl = 0, kl = 0, vl = 0;
  for (Index j = 0; j < b; ++j) {
    pl -= chosen[j] / b;
    kl += ((ratio[j] - 1) - std::log(ratio[j])) / b;
    vl += (ret(0, j) - value(0, j)) * (ret(0, j) - value(0, j)) / b;
  }
  const double entropy = 0.5 + aidrl::ppo::kLogSqrt2Pi;
  CHECK(t.policy_loss == Approx(pl).epsilon(1e-13));
  CHECK(t.clip_fraction == Approx(4.0 / 6.0).epsilon(1e-15));
  CHECK(t.approx_kl == Approx(kl).epsilon(1e-12));
  CHECK(t.value_loss == Approx(vl).epsilon(1e-14));
  CHECK(t.entropy == Approx(entropy).epsilon(1e-15));
  CHECK(t.total == Approx(pl + 0.5 * vl - 0.02 * entropy).epsilon(1e-13));

  // dLoss/dlog_prob = -A ratio / B where the gradient flows; dlog_prob/dmu =
  // (a - mu) / var; dlog_prob/dlog_std = (a - mu)^2 / var - 1.
  double d_log_std = -0.02;
  for (Index j = 0; j < b; ++j) {
    const double w = flows[j] ? -adv_v[j] * ratio[j] / b : 0.0;
    INFO("sample " << j);
    CHECK(loss.d_mean()(0, j) == Approx(w * delta[j]).epsilon(1e-12).margin(1e-15));
    CHECK(loss.d_value()(0, j) == Approx(2 * 0.5 * (value(0, j) - ret(0, j)) / b).epsilon(1e-14));
    d_log_std += w * (delta[j] * delta[j] - 1);
  }
  CHECK(loss.d_log_std()[0] == Approx(d_log_std).epsilon(1e-12));
}

TEST_CASE("advantage normalisation uses the ddof-1 standard deviation", "[loss]") {
  Matrix<double> a(1, 4);
  a << 1, 2, 3, 4;
  aidrl::ppo::normalize_advantages<double>(a);
  const double s = std::sqrt(5.0 / 3.0) + 1e-8;
  CHECK(a(0, 0) == Approx(-1.5 / s).epsilon(1e-14));
  CHECK(a(0, 3) == Approx(1.5 / s).epsilon(1e-14));
  Matrix<double> one(1, 1);
  one << 7.0;
  aidrl::ppo::normalize_advantages<double>(one);  // a single sample is left alone (SB3)
  CHECK(one(0, 0) == 7.0);
}
