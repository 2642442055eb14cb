#include "manifold_uv/atlas/blend.h"

#include "manifold_uv/error.h"
#include "second_order.h"
#include "square_chart.h"

namespace manifold_uv {

using detail::Jet2;

namespace {

Jet2<2> to_jet(const ChartJet<1>& f) {
  Jet2<2> r;
  r.v = f.value(0);
  r.g = f.d.row(0).transpose();
  r.h << f.dd[0](0), f.dd[1](0), f.dd[1](0), f.dd[2](0);
  return r;
}

ChartJet<1> to_chart_jet(const Jet2<2>& f) {
  ChartJet<1> r;
  r.value(0) = f.v;
  r.d = f.g.transpose();
  r.dd[0](0) = f.h(0, 0);
  r.dd[1](0) = f.h(0, 1);
  r.dd[2](0) = f.h(1, 1);
  return r;
}

// p ∘ ψ by the chain rule: (p∘ψ)_ab = ψ_aᵀ p'' ψ_b + p' ψ_ab.
Jet2<2> compose(const ChartJet<1>& p, const ChartJet<2>& psi) {
  const Jet2<2> q = to_jet(p);
  Jet2<2> r;
  r.v = q.v;
  r.g = psi.d.transpose() * q.g;
  r.h = psi.d.transpose() * q.h * psi.d;
  constexpr int pairs[3][2] = {{0, 0}, {0, 1}, {1, 1}};
  for (int m = 0; m < 3; ++m) {
    const double extra = q.g.dot(psi.dd[m]);
    r.h(pairs[m][0], pairs[m][1]) += extra;
    if (pairs[m][0] != pairs[m][1]) r.h(pairs[m][1], pairs[m][0]) += extra;
  }
  return r;
}

}  // namespace

std::vector<double> blend(const Atlas& atlas, const Eigen::Vector3d& P) {
  std::vector<double> weights(atlas.chart_count(), 0.0);
  double sum = 0.0;
  for (int k = 0; k < atlas.chart_count(); ++k) {
    if (const auto st = atlas.canonical_to_chart(k, P)) {
      weights[k] = atlas.proto_blend(k, st->value).value(0);
      sum += weights[k];
    }
  }
  if (!(sum > 0.0)) {
    throw InputError("the point " + detail::describe(P) + " is inside no chart of the " +
                     to_string(atlas.kind()) + " atlas: it is off the canonical surface");
  }
  for (double& w : weights) w /= sum;
  return weights;
}

std::vector<ChartJet<1>> blend_in_chart(const Atlas& atlas, int c, const Eigen::Vector2d& st) {
  detail::require_in_chart(atlas, c, st);
  const int n = atlas.chart_count();
  std::vector<Jet2<2>> proto(n);  // zero jets where chart k does not hold the point
  Jet2<2> sum;
  for (int k = 0; k < n; ++k) {
    if (const auto psi = atlas.transition(c, k, st)) {
      proto[k] = compose(atlas.proto_blend(k, psi->value), *psi);
      sum = sum + proto[k];
    }
  }
  if (!(sum.v > 0.0)) {
    throw InputError("the point " + detail::describe(st) + " of chart " + std::to_string(c) +
                     " is inside no chart's support: the proto-blends sum to 0");
  }
  std::vector<ChartJet<1>> out(n);
  for (int k = 0; k < n; ++k) out[k] = to_chart_jet(proto[k] / sum);
  return out;
}

}  // namespace manifold_uv
