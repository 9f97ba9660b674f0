// The GEMM kernel and the tile transpose against Eigen's products, over the
// shapes the kernel handles in different code paths (full 64-row strips,
// 32- and 16-row strips, column remainders 1..5, k = 1) and the shapes it
// hands to Eigen (row counts that are not a multiple of the packet).
#include <catch2/catch.hpp>

#include "nn/activation.hpp"
#include "nn/gemm.hpp"

namespace {

using aidrl::nn::Index;
using aidrl::nn::Matrix;
using aidrl::nn::Op;

template <class S>
double rel_error(const Matrix<S> &got, const Matrix<S> &want) {
  return static_cast<double>((got - want).norm() / std::max(want.norm(), S(1e-30)));
}

template <class S>
void check_shape(Index m, Index k, Index n, Op op, bool accumulate, bool bias, double tol) {
  Matrix<S> a = Matrix<S>::Random(m, k);
  Matrix<S> b = op == Op::kNormal ? Matrix<S>::Random(k, n) : Matrix<S>::Random(n, k);
  Matrix<S> c0 = Matrix<S>::Random(m, n);
  aidrl::nn::Vector<S> row_bias = aidrl::nn::Vector<S>::Random(m);
  Matrix<S> want = accumulate ? c0 : Matrix<S>::Zero(m, n);
  if (op == Op::kNormal)
    want += a * b;
  else
    want += a * b.transpose();
  if (bias) want.colwise() += row_bias;
  Matrix<S> got = c0;
  aidrl::nn::GemmOptions<S> o;
  o.accumulate = accumulate;
  o.row_bias = bias ? row_bias.data() : nullptr;
  aidrl::nn::gemm<S>(got, a, b, op, o);
  INFO("m " << m << " k " << k << " n " << n << " transposed " << (op == Op::kTransposed) << " accumulate "
            << accumulate << " bias " << bias);
  CHECK(rel_error(got, want) < tol);
}

}  // namespace

TEST_CASE("gemm matches Eigen's product on every tile path (float)", "[gemm]") {
  for (const Index m : {128, 80, 48, 16, 7, 1})
    for (const Index n : {1, 2, 3, 4, 5, 6, 13, 232, 256})
      for (const Index k : {1, 3, 128})
        for (const Op op : {Op::kNormal, Op::kTransposed})
          check_shape<float>(m, k, n, op, false, false, 1e-6);
  check_shape<float>(128, 256, 128, Op::kTransposed, false, false, 1e-6);  // dW = dZ X^T
  check_shape<float>(128, 128, 232, Op::kNormal, true, false, 1e-6);
  check_shape<float>(128, 128, 232, Op::kNormal, false, true, 1e-6);
  check_shape<float>(48, 3, 7, Op::kTransposed, true, true, 1e-6);
}

TEST_CASE("gemm matches Eigen's product (double)", "[gemm]") {
  for (const Index m : {64, 32, 24, 8, 5})
    for (const Index n : {1, 5, 6, 7, 19})
      for (const Index k : {1, 4, 33})
        for (const Op op : {Op::kNormal, Op::kTransposed})
          for (const bool acc : {false, true}) check_shape<double>(m, k, n, op, acc, acc, 1e-14);
}

template <class S>
void check_epilogues(Index m, Index n, double tol) {
  using aidrl::nn::Activation;
  using aidrl::nn::Epilogue;
  const Matrix<S> a = Matrix<S>::Random(m, 9), b = Matrix<S>::Random(9, n);
  Matrix<S> h = Matrix<S>::Random(m + 3, n);  // H with a column stride != m
  const Matrix<S> plain = a * b;
  for (const Activation act : {Activation::kTanh, Activation::kRelu}) {
    aidrl::nn::GemmOptions<S> o;
    o.epilogue = aidrl::nn::forward_epilogue(act);
    Matrix<S> got(m, n), want = plain;
    aidrl::nn::gemm<S>(got, a, b, aidrl::nn::Op::kNormal, o);
    aidrl::nn::activate_in_place<S>(want, act);
    INFO("m " << m << " n " << n << " " << aidrl::nn::activation_name(act));
    CHECK(rel_error(got, want) < tol);

    o.epilogue = aidrl::nn::backward_epilogue(act);
    o.h = h.data();
    o.h_stride = h.outerStride();
    aidrl::nn::gemm<S>(got, a, b, aidrl::nn::Op::kNormal, o);
    want = plain;
    aidrl::nn::backprop_activation_in_place<S>(want, h.topRows(m), act);
    CHECK(rel_error(got, want) < tol);
  }
}

TEST_CASE("gemm epilogues equal the separate activation passes", "[gemm]") {
  for (const Index m : {128, 48, 16, 5}) check_epilogues<float>(m, 13, 1e-6);
  for (const Index m : {32, 8, 3}) check_epilogues<double>(m, 7, 1e-14);
}

TEST_CASE("gemm writes only its output block", "[gemm]") {
  // C is a block of a larger matrix: the columns around it must survive.
  Matrix<float> big = Matrix<float>::Constant(128, 10, 7.0f);
  const Matrix<float> a = Matrix<float>::Random(128, 16), b = Matrix<float>::Random(16, 5);
  aidrl::nn::gemm<float>(big.middleCols(2, 5), a, b, Op::kNormal);
  CHECK((big.leftCols(2).array() == 7.0f).all());
  CHECK((big.rightCols(3).array() == 7.0f).all());
  CHECK(rel_error<float>(big.middleCols(2, 5), a * b) < 1e-6);
}

TEST_CASE("transpose_into is an exact transpose", "[gemm]") {
  for (const auto &[r, c] : {std::pair<Index, Index>{128, 128}, {128, 3}, {32, 48}, {7, 5}}) {
    const Matrix<float> src = Matrix<float>::Random(r, c);
    Matrix<float> dst(c, r);
    aidrl::nn::transpose_into<float>(dst, src);
    CHECK(dst == src.transpose());
  }
  const Matrix<double> src = Matrix<double>::Random(16, 24);
  Matrix<double> dst(24, 16);
  aidrl::nn::transpose_into<double>(dst, src);
  CHECK(dst == src.transpose());
}

#if defined(__AVX512F__) && !defined(AIDRL_NN_EIGEN_GEMM)
TEST_CASE("the kernel serves the paper's 128-wide layers on AVX-512", "[gemm]") {
  CHECK(aidrl::nn::gemm_uses_kernel<float>(128));
  CHECK(aidrl::nn::gemm_uses_kernel<double>(32));
  CHECK_FALSE(aidrl::nn::gemm_uses_kernel<float>(1));  // the output heads go to Eigen
}
#endif
