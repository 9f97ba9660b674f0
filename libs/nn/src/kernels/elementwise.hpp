/**
 * @file elementwise.hpp
 * The passes around the products that the profile shows next: the bias
 * gradient (row sums of dZ) and the Adam step. Included, like
 * register_tile.hpp, once per instruction set inside its namespace, with the
 * same vector traits (plus sqrt and div). Each follows the Eigen
 * expression it replaces; the results differ from the generic path only in
 * rounding (tests/ppo/test_kernel_paths.cpp: 2e-7 relative in float).
 */
// No include guard on purpose: included once per ISA, inside its namespace.

namespace {

inline float sqrt_scalar(float x) { return __builtin_sqrtf(x); }
inline double sqrt_scalar(double x) { return __builtin_sqrt(x); }

/** out[i] = sum over j of A(i, j), columns added in order. */
template <class V>
void row_sums(const typename V::Scalar *a, Index m, Index n, Index lda, typename V::Scalar *out) {
  using S = typename V::Scalar;
  constexpr int P = V::kSize;
  Index i = 0;
  for (; i + 4 * P <= m; i += 4 * P) {
    typename V::Packet acc[4] = {V::zero(), V::zero(), V::zero(), V::zero()};
    for (Index j = 0; j < n; ++j)
#pragma GCC unroll 4
      for (int q = 0; q < 4; ++q) acc[q] = V::add(acc[q], V::load(a + j * lda + i + q * P));
#pragma GCC unroll 4
    for (int q = 0; q < 4; ++q) V::store(out + i + q * P, acc[q]);
  }
  for (; i + P <= m; i += P) {
    typename V::Packet acc = V::zero();
    for (Index j = 0; j < n; ++j) acc = V::add(acc, V::load(a + j * lda + i));
    V::store(out + i, acc);
  }
  for (; i < m; ++i) {
    S acc = 0;
    for (Index j = 0; j < n; ++j) acc += a[j * lda + i];
    out[i] = acc;
  }
}

/** One Adam step over n parameters, as libs/nn/src/adam.cpp's Eigen code:
 *  m = b1 m + c1 g; v = b2 v + c2 g^2; p -= step m / (sqrt(v) s + eps). */
template <class V>
void adam_step(const AdamArgs<typename V::Scalar> &x) {
  using S = typename V::Scalar;
  constexpr int P = V::kSize;
  const auto b1 = V::set1(x.b1), c1 = V::set1(x.c1), b2 = V::set1(x.b2), c2 = V::set1(x.c2);
  const auto step = V::set1(x.step_size), scale = V::set1(x.inv_sqrt_bias2), eps = V::set1(x.eps);
  Index i = 0;
  for (; i + P <= x.n; i += P) {
    const auto g = V::load(x.g + i);
    const auto m = V::add(V::mul(b1, V::load(x.m + i)), V::mul(c1, g));
    const auto v = V::add(V::mul(b2, V::load(x.v + i)), V::mul(c2, V::mul(g, g)));
    V::store(x.m + i, m);
    V::store(x.v + i, v);
    const auto denom = V::add(V::mul(V::sqrt(v), scale), eps);
    V::store(x.p + i, V::sub(V::load(x.p + i), V::div(V::mul(step, m), denom)));
  }
  for (; i < x.n; ++i) {
    const S g = x.g[i];
    x.m[i] = x.b1 * x.m[i] + x.c1 * g;
    x.v[i] = x.b2 * x.v[i] + x.c2 * (g * g);
    x.p[i] -= (x.step_size * x.m[i]) / (sqrt_scalar(x.v[i]) * x.inv_sqrt_bias2 + x.eps);
  }
}

}  // namespace
