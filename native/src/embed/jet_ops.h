#pragma once
// Private: the chain, product and quotient rules on chart jets, for eq. 52 evaluated in one
// chart. Second derivatives are stored as dd[0] = ∂ss, dd[1] = ∂st, dd[2] = ∂tt.
#include "manifold_uv/atlas/atlas.h"

namespace manifold_uv::detail {

constexpr int kPairs[3][2] = {{0, 0}, {0, 1}, {1, 1}};

/// f ∘ ψ: (f∘ψ)_ab = ψ_aᵀ f'' ψ_b + f' ψ_ab.
template <int N>
ChartJet<N> compose(const ChartJet<N>& f, const ChartJet<2>& psi) {
  ChartJet<N> r;
  r.value = f.value;
  r.d = f.d * psi.d;
  for (int m = 0; m < 3; ++m) {
    const Eigen::Vector2d a = psi.d.col(kPairs[m][0]), b = psi.d.col(kPairs[m][1]);
    r.dd[m] = f.dd[0] * (a(0) * b(0)) + f.dd[1] * (a(0) * b(1) + a(1) * b(0)) +
              f.dd[2] * (a(1) * b(1)) + f.d * psi.dd[m];
  }
  return r;
}

/// acc += b · e. x and y go through SSE2 operations two at a time, z alone; per coordinate the
/// sums are those of (b e)_ab = b e_ab + b_ab e + b_a e_b + b_b e_a, in that order.
inline void add_product(const ChartJet<1>& b, const ChartJet<3>& e, ChartJet<3>& acc) {
  const double bv = b.value(0);
  const Eigen::Vector2d exy = e.value.head<2>();
  const double ez = e.value(2);
  acc.value.head<2>() += bv * exy;
  acc.value(2) += bv * ez;
  for (int a = 0; a < 2; ++a) {
    acc.d.col(a).head<2>() += bv * e.d.col(a).head<2>() + exy * b.d(0, a);
    acc.d(2, a) += bv * e.d(2, a) + ez * b.d(0, a);
  }
  for (int m = 0; m < 3; ++m) {
    const int i = kPairs[m][0], j = kPairs[m][1];
    const double bm = b.dd[m](0), bi = b.d(0, i), bj = b.d(0, j);
    acc.dd[m].head<2>() +=
        bv * e.dd[m].head<2>() + bm * exy + bi * e.d.col(j).head<2>() + bj * e.d.col(i).head<2>();
    acc.dd[m](2) += bv * e.dd[m](2) + bm * ez + bi * e.d(2, j) + bj * e.d(2, i);
  }
}

/// q / s.
template <int N>
ChartJet<N> divide(const ChartJet<N>& q, const ChartJet<1>& s) {
  const double sv = s.value(0);
  ChartJet<N> f;
  f.value = q.value / sv;
  for (int a = 0; a < 2; ++a) f.d.col(a) = (q.d.col(a) - f.value * s.d(0, a)) / sv;
  for (int m = 0; m < 3; ++m) {
    const int i = kPairs[m][0], j = kPairs[m][1];
    f.dd[m] =
        (q.dd[m] - f.d.col(i) * s.d(0, j) - f.d.col(j) * s.d(0, i) - f.value * s.dd[m](0)) / sv;
  }
  return f;
}

template <int N>
ChartJet<N> zero_jet() {
  ChartJet<N> r;
  r.value.setZero();
  r.d.setZero();
  for (auto& x : r.dd) x.setZero();
  return r;
}

}  // namespace manifold_uv::detail
