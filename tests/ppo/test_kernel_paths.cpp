// The instruction-set paths of the kernels: every path this CPU supports
// gives the generic path's products (within float rounding: the kernels
// fuse multiply-adds, Eigen's baseline build does not) and the same PPO
// update; the path can be chosen and refused. A path the CPU lacks is
// reported with WARN and not run (the AVX-512 path on an AVX2 machine).
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "nn/activation.hpp"
#include "nn/adam.hpp"
#include "nn/gemm.hpp"
#include "nn/kernel_path.hpp"
#include "ppo.hpp"

namespace {

using aidrl::nn::Index;
using aidrl::nn::KernelPath;
using aidrl::nn::Matrix;
using aidrl::nn::Op;

/** Restores the path the test started with. */
struct PathGuard {
  KernelPath saved = aidrl::nn::kernel_path();
  ~PathGuard() { aidrl::nn::use_kernel_path(saved); }
};

/** The non-generic paths this CPU can run; WARNs about the others. */
std::vector<KernelPath> kernel_paths() {
  std::vector<KernelPath> out;
  for (const KernelPath p : {KernelPath::kAvx2, KernelPath::kAvx512}) {
    if (aidrl::nn::cpu_supports(p))
      out.push_back(p);
    else
      WARN("this CPU lacks the " << aidrl::nn::kernel_path_name(p) << " path: not compared");
  }
  return out;
}

template <class S>
double rel_error(const Matrix<S> &got, const Matrix<S> &want) {
  return static_cast<double>((got - want).norm() / std::max(want.norm(), S(1e-30)));
}

/** C for every epilogue, with bias and accumulation, on the current path. */
template <class S>
std::vector<Matrix<S>> products(Index m, Index k, Index n, Op op) {
  std::srand(7);
  const Matrix<S> a = Matrix<S>::Random(m, k);
  const Matrix<S> b = op == Op::kNormal ? Matrix<S>::Random(k, n) : Matrix<S>::Random(n, k);
  const Matrix<S> h = Matrix<S>::Random(m, n), c0 = Matrix<S>::Random(m, n);
  const aidrl::nn::Vector<S> bias = aidrl::nn::Vector<S>::Random(m);
  std::vector<Matrix<S>> out;
  using aidrl::nn::Epilogue;
  for (const Epilogue e :
       {Epilogue::kNone, Epilogue::kTanh, Epilogue::kRelu, Epilogue::kTanhGrad, Epilogue::kReluGrad}) {
    aidrl::nn::GemmOptions<S> o;
    o.epilogue = e;
    o.h = h.data();
    o.h_stride = h.outerStride();
    o.row_bias = bias.data();
    o.accumulate = e == Epilogue::kRelu;
    Matrix<S> c = c0;
    aidrl::nn::gemm<S>(c, a, b, op, o);
    out.push_back(c);
  }
  Matrix<S> t(k, m);
  aidrl::nn::transpose_into<S>(t, a);
  out.push_back(t);
  return out;
}

template <class S>
void compare_with_generic(KernelPath path, double tol) {
  for (const Index m : {256, 128, 80, 48, 16, 7})
    for (const Index n : {2, 5, 6, 13, 256})
      for (const Op op : {Op::kNormal, Op::kTransposed}) {
        REQUIRE(aidrl::nn::use_kernel_path(KernelPath::kGeneric));
        const auto want = products<S>(m, 40, n, op);
        REQUIRE(aidrl::nn::use_kernel_path(path));
        const auto got = products<S>(m, 40, n, op);
        INFO(aidrl::nn::kernel_path_name(path)
             << " m " << m << " n " << n << " transposed " << (op == Op::kTransposed));
        for (std::size_t i = 0; i + 1 < got.size(); ++i) CHECK(rel_error(got[i], want[i]) < tol);
        CHECK(got.back() == want.back());  // the transpose is exact
      }
}

/** Parameters after two PPO updates (the paper's configuration: 3 x 128
 *  tanh, 1000 samples, 16 epochs) on a toy plant, on the current path.
 *  Acting uses batches of one, which go to Eigen on every path, so both
 *  paths see the same data until the first update. */
aidrl::nn::Vector<float> params_after_updates() {
  aidrl::ppo::LearnerSetup s;
  s.n_obs = 2;
  s.n_action = 1;
  s.residual = true;
  s.seed = 11;
  s.steps_per_update = 1000;
  aidrl::ppo::PpoLearner learner(aidrl::ppo::PpoConfig{}, s);
  double obs[2] = {0.5, -0.2};
  for (int step = 1; step <= 2000; ++step) {
    double a = 0;
    learner.act(obs, true, &a);
    const double next[2] = {0.9 * obs[0] + 0.1 * std::tanh(a), obs[1]};
    learner.observe(-std::fabs(next[0] - obs[1]), next, false, step % 100 == 0);
    obs[0] = step % 100 == 0 ? 0.5 : next[0];
    if (step % 1000 == 0) learner.update();
  }
  return learner.net().params();
}

}  // namespace

TEST_CASE("kernel paths: names, support and the switch", "[kernel_path]") {
  PathGuard guard;
  CHECK(std::string(aidrl::nn::kernel_path_name(KernelPath::kGeneric)) == "generic");
  CHECK(std::string(aidrl::nn::kernel_path_name(KernelPath::kAvx2)) == "avx2");
  CHECK(std::string(aidrl::nn::kernel_path_name(KernelPath::kAvx512)) == "avx512");
  CHECK(aidrl::nn::cpu_supports(KernelPath::kGeneric));
  CHECK(aidrl::nn::cpu_supports(aidrl::nn::best_kernel_path()));
  CHECK_FALSE(aidrl::nn::kernel_path_reason().empty());
  REQUIRE(aidrl::nn::use_kernel_path(KernelPath::kGeneric));
  CHECK(aidrl::nn::kernel_path() == KernelPath::kGeneric);
  CHECK_FALSE(aidrl::nn::gemm_uses_kernel<float>(128));
  CHECK(aidrl::nn::kernel_path_reason() == "generic: set by the program");
  for (const KernelPath p : {KernelPath::kAvx2, KernelPath::kAvx512}) {
    if (aidrl::nn::cpu_supports(p)) {
      CHECK(aidrl::nn::use_kernel_path(p));
      CHECK(aidrl::nn::gemm_uses_kernel<float>(128));  // the paper's 128-wide layers
      CHECK(aidrl::nn::gemm_uses_kernel<double>(32));
      CHECK_FALSE(aidrl::nn::gemm_uses_kernel<float>(1));  // the output heads go to Eigen
    } else {
      CHECK_FALSE(aidrl::nn::use_kernel_path(p));  // refused, and nothing changes
      CHECK(aidrl::nn::kernel_path() != p);
    }
  }
}

TEST_CASE("kernel paths: each path's products equal the generic path's", "[kernel_path]") {
  PathGuard guard;
  for (const KernelPath p : kernel_paths()) {
    compare_with_generic<float>(p, 2e-6);
    compare_with_generic<double>(p, 1e-14);
  }
}

TEST_CASE("kernel paths: each path's PPO update equals the generic path's", "[kernel_path]") {
  PathGuard guard;
  REQUIRE(aidrl::nn::use_kernel_path(KernelPath::kGeneric));
  const aidrl::nn::Vector<float> want = params_after_updates();
  for (const KernelPath p : kernel_paths()) {
    REQUIRE(aidrl::nn::use_kernel_path(p));
    const aidrl::nn::Vector<float> got = params_after_updates();
    const double moved = (got - want).cwiseAbs().maxCoeff();
    INFO(aidrl::nn::kernel_path_name(p) << ": largest parameter difference " << moved);
    CHECK(moved < 1e-5);
    CHECK(moved > 0);  // the paths really differ (fused multiply-adds)
  }
}

namespace {

/** Row sums of a 131 x 37 block and three Adam steps over 1,003
 *  parameters (odd sizes: every packet width leaves a scalar tail). */
template <class S>
std::pair<aidrl::nn::Vector<S>, aidrl::nn::Vector<S>> bias_grad_and_adam() {
  std::srand(3);
  const Matrix<S> dz = Matrix<S>::Random(140, 37);
  aidrl::nn::Vector<S> sums(131);
  aidrl::nn::row_sums_into<S>(sums.data(), dz.topRows(131));
  aidrl::nn::Vector<S> p = aidrl::nn::Vector<S>::Random(1003);
  aidrl::nn::Adam<S> adam(aidrl::nn::AdamConfig{}, p.size(), {aidrl::nn::AdamGroup{0, p.size(), 0}});
  for (int step = 0; step < 3; ++step) {
    const aidrl::nn::Vector<S> g = aidrl::nn::Vector<S>::Random(p.size());
    adam.step(0, p.data(), g.data());
  }
  return {sums, p};
}

}  // namespace

TEST_CASE("kernel paths: bias gradients and Adam steps equal the generic path's", "[kernel_path]") {
  PathGuard guard;
  REQUIRE(aidrl::nn::use_kernel_path(KernelPath::kGeneric));
  const auto want_f = bias_grad_and_adam<float>();
  const auto want_d = bias_grad_and_adam<double>();
  for (const KernelPath p : kernel_paths()) {
    REQUIRE(aidrl::nn::use_kernel_path(p));
    INFO(aidrl::nn::kernel_path_name(p));
    const auto got_f = bias_grad_and_adam<float>();
    const auto got_d = bias_grad_and_adam<double>();
    // Rounding only: sums in another order, and the compiler may contract
    // the kernels' multiply-adds.
    const auto close = [](const auto &got, const auto &want, double tol) {
      const double err = static_cast<double>((got - want).cwiseAbs().maxCoeff() / want.cwiseAbs().maxCoeff());
      INFO("largest relative difference " << err);
      CHECK(err < tol);
      CHECK(got.size() == want.size());
    };
    close(got_f.first, want_f.first, 1e-6);
    close(got_f.second, want_f.second, 1e-6);
    close(got_d.first, want_d.first, 1e-14);
    close(got_d.second, want_d.second, 1e-14);
  }
}
