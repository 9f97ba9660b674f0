// gemm() and transpose_into(): the generic path (Eigen, compiled for
// baseline x86-64 like the rest of the library) and the hand-off to the
// instruction-set kernels of the path kernel_path.cpp chose.
#include "nn/gemm.hpp"

#include <type_traits>

#include "kernel_dispatch.hpp"

namespace aidrl::nn {
namespace {

/** The epilogue as a separate pass over C (the generic path, and tanh for
 *  double, which the kernels leave to Eigen). */
template <class S>
void epilogue_pass(MatrixRef<S> &c, const GemmOptions<S> &o) {
  const auto h = [&] {
    return Eigen::Map<const Matrix<S>, 0, Eigen::OuterStride<>>(o.h, c.rows(), c.cols(),
                                                                Eigen::OuterStride<>(o.h_stride));
  };
  switch (o.epilogue) {
    case Epilogue::kNone: break;
    case Epilogue::kTanh: c.array() = c.array().tanh(); break;
    case Epilogue::kRelu: c.array() = c.array().max(S(0)); break;
    case Epilogue::kTanhGrad: c.array() *= S(1) - h().array().square(); break;
    case Epilogue::kReluGrad: c.array() = (h().array() > S(0)).select(c.array(), S(0)); break;
  }
}

template <class S>
void eigen_gemm(MatrixRef<S> &c, const ConstMatrixRef<S> &a, const ConstMatrixRef<S> &b, Op op_b,
                const GemmOptions<S> &o) {
  if (op_b == Op::kNormal) {
    if (o.accumulate)
      c.noalias() += a * b;
    else
      c.noalias() = a * b;
  } else {
    if (o.accumulate)
      c.noalias() += a * b.transpose();
    else
      c.noalias() = a * b.transpose();
  }
  if (o.row_bias != nullptr) c.colwise() += ConstVectorMap<S>(o.row_bias, c.rows());
  epilogue_pass(c, o);
}

template <class S>
int packet_of(const kernels::KernelTable &t) {
  return std::is_same_v<S, float> ? t.float_packet : t.double_packet;
}

template <class S>
void run_kernel(const kernels::KernelTable &t, MatrixRef<S> &c, const ConstMatrixRef<S> &a,
                const ConstMatrixRef<S> &b, Op op_b, const GemmOptions<S> &o) {
  // Element (kk, j) of op(B): B(kk, j) or B(j, kk).
  const Index bk = op_b == Op::kNormal ? 1 : b.outerStride();
  const Index bj = op_b == Op::kNormal ? b.outerStride() : 1;
  const kernels::GemmArgs<S> args{a.data(),        a.outerStride(), b.data(),  bk,       bj,         c.data(),
                                  c.outerStride(), c.rows(),        c.cols(),  a.cols(), o.row_bias, o.h,
                                  o.h_stride,      o.accumulate,    o.epilogue};
  if constexpr (std::is_same_v<S, float>)
    t.gemm_f32(args);
  else
    t.gemm_f64(args);
}

}  // namespace

template <class S>
bool gemm_uses_kernel(Index m) {
  const kernels::KernelTable *t = kernels_in_use();
  return t != nullptr && m % packet_of<S>(*t) == 0;
}

template <class S>
void gemm(MatrixRef<S> c, const ConstMatrixRef<S> &a, const ConstMatrixRef<S> &b, Op op_b,
          const GemmOptions<S> &options) {
  eigen_assert(a.rows() == c.rows());
  eigen_assert(op_b == Op::kNormal ? (b.rows() == a.cols() && b.cols() == c.cols())
                                   : (b.cols() == a.cols() && b.rows() == c.cols()));
  eigen_assert((options.epilogue != Epilogue::kTanhGrad && options.epilogue != Epilogue::kReluGrad) ||
               options.h != nullptr);
  if (c.size() == 0) return;
  const kernels::KernelTable *t = kernels_in_use();
  if (t != nullptr && c.rows() % packet_of<S>(*t) == 0 && a.cols() > 0) {
    run_kernel(*t, c, a, b, op_b, options);
    if (!std::is_same_v<S, float> && options.epilogue == Epilogue::kTanh) c.array() = c.array().tanh();
    return;
  }
  eigen_gemm(c, a, b, op_b, options);
}

template <class S>
void transpose_into(MatrixRef<S> dst, const ConstMatrixRef<S> &src) {
  eigen_assert(dst.rows() == src.cols() && dst.cols() == src.rows());
  const kernels::KernelTable *t = kernels_in_use();
  if (t != nullptr) {
    const int block = std::is_same_v<S, float> ? t->float_block : t->double_block;
    if (src.rows() % block == 0 && src.cols() % block == 0) {
      if constexpr (std::is_same_v<S, float>)
        t->transpose_f32(src.data(), src.rows(), src.cols(), src.outerStride(), dst.data(),
                         dst.outerStride());
      else
        t->transpose_f64(src.data(), src.rows(), src.cols(), src.outerStride(), dst.data(),
                         dst.outerStride());
      return;
    }
  }
  dst.noalias() = src.transpose();
}

template <class S>
void row_sums_into(S *out, const ConstMatrixRef<S> &a) {
  if (const kernels::KernelTable *t = kernels_in_use()) {
    if constexpr (std::is_same_v<S, float>)
      t->row_sums_f32(a.data(), a.rows(), a.cols(), a.outerStride(), out);
    else
      t->row_sums_f64(a.data(), a.rows(), a.cols(), a.outerStride(), out);
    return;
  }
  VectorMap<S>(out, a.rows()).noalias() = a.rowwise().sum();
}

template void gemm<float>(MatrixRef<float>, const ConstMatrixRef<float> &, const ConstMatrixRef<float> &, Op,
                          const GemmOptions<float> &);
template void gemm<double>(MatrixRef<double>, const ConstMatrixRef<double> &, const ConstMatrixRef<double> &,
                           Op, const GemmOptions<double> &);
template void transpose_into<float>(MatrixRef<float>, const ConstMatrixRef<float> &);
template void transpose_into<double>(MatrixRef<double>, const ConstMatrixRef<double> &);
template void row_sums_into<float>(float *, const ConstMatrixRef<float> &);
template void row_sums_into<double>(double *, const ConstMatrixRef<double> &);
template bool gemm_uses_kernel<float>(Index);
template bool gemm_uses_kernel<double>(Index);

}  // namespace aidrl::nn
