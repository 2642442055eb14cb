// First and second derivatives of the chart maps, their inverses, the transitions, the
// proto-blends and the blends against central finite differences: step h = 2e-6, tolerance
// 1e-6 · max(1, |derivative|). First derivatives are differenced from values, second ones
// from the analytic first derivatives, so each level is checked against the one below.
#include <gtest/gtest.h>

#include "atlas_fixture.h"
#include "manifold_uv/atlas/blend.h"
#include "manifold_uv/atlas/spline_bump.h"

namespace manifold_uv::test {
namespace {

constexpr double kStep = 2e-6;
constexpr double kTolerance = 1e-6;
constexpr int kPairs[3][2] = {{0, 0}, {0, 1}, {1, 1}};

// Relative error of an analytic derivative against its difference quotient.
template <typename A, typename B>
double mismatch(const A& analytic, const B& difference) {
  return (analytic - difference).norm() / std::max(1.0, analytic.norm());
}

// Checks a chart jet (value, d, dd) of a map f: (s, t) -> R^N against differences of f.
template <int N, typename F>
double chart_jet_error(const F& f, const Eigen::Vector2d& st) {
  const ChartJet<N> centre = f(st);
  double worst = 0.0;
  ChartJet<N> plus[2], minus[2];
  for (int a = 0; a < 2; ++a) {
    Eigen::Vector2d e = Eigen::Vector2d::Zero();
    e(a) = kStep;
    plus[a] = f(st + e);
    minus[a] = f(st - e);
    worst =
        std::max(worst, mismatch(centre.d.col(a), (plus[a].value - minus[a].value) / (2 * kStep)));
  }
  for (int m = 0; m < 3; ++m) {
    const int a = kPairs[m][0], b = kPairs[m][1];
    // ∂/∂b of ∂f/∂a; for the mixed one also ∂/∂a of ∂f/∂b (the Hessian is symmetric).
    worst = std::max(worst,
                     mismatch(centre.dd[m], (plus[b].d.col(a) - minus[b].d.col(a)) / (2 * kStep)));
    worst = std::max(worst,
                     mismatch(centre.dd[m], (plus[a].d.col(b) - minus[a].d.col(b)) / (2 * kStep)));
  }
  return worst;
}

TEST(AtlasDerivatives, ChartToCanonical) {
  for (const auto& atlas : all_atlases()) {
    SCOPED_TRACE(name(*atlas));
    std::mt19937_64 rng(kSeed + 40);
    double worst = 0.0;
    for (int n = 0; n < kSamples; ++n) {
      const int c = static_cast<int>(rng() % atlas->chart_count());
      worst = std::max(
          worst, chart_jet_error<3>(
                     [&](const Eigen::Vector2d& st) { return atlas->chart_to_canonical(c, st); },
                     random_st(rng, 2 * kStep)));
    }
    report("chart_to_canonical: max relative derivative error", *atlas, worst);
    EXPECT_LE(worst, kTolerance);
  }
}

TEST(AtlasDerivatives, CanonicalToChartInAmbientCoordinates) {
  for (const auto& atlas : all_atlases()) {
    SCOPED_TRACE(name(*atlas));
    std::mt19937_64 rng(kSeed + 41);
    double worst = 0.0;
    long long checked = 0;
    for (int n = 0; n < kSamples; ++n) {
      const Eigen::Vector3d P = uniform_point(atlas->kind(), rng);
      const ManifoldPoint point = atlas->manifold_point(P);
      const int c = point[rng() % point.size()].chart;
      const CanonicalJet centre = *atlas->canonical_to_chart(c, P);
      std::optional<CanonicalJet> plus[3], minus[3];
      bool inside = true;
      for (int a = 0; a < 3; ++a) {
        const Eigen::Vector3d e = kStep * Eigen::Vector3d::Unit(a);
        plus[a] = atlas->canonical_to_chart(c, P + e);
        minus[a] = atlas->canonical_to_chart(c, P - e);
        inside = inside && plus[a] && minus[a];
      }
      if (!inside) continue;  // the stencil leaves the chart
      ++checked;
      for (int a = 0; a < 3; ++a) {
        worst = std::max(worst, mismatch(Eigen::Vector2d(centre.d.col(a)),
                                         (plus[a]->value - minus[a]->value) / (2 * kStep)));
        for (int k = 0; k < 2; ++k) {
          const Eigen::Vector3d fd =
              (plus[a]->d.row(k) - minus[a]->d.row(k)).transpose() / (2 * kStep);
          worst = std::max(worst, mismatch(Eigen::Vector3d(centre.dd[k].col(a)), fd));
        }
      }
    }
    report("canonical_to_chart: max relative derivative error", *atlas, worst);
    report("canonical_to_chart: points checked", *atlas, static_cast<double>(checked));
    EXPECT_LE(worst, kTolerance);
    EXPECT_GT(checked, kSamples * 9 / 10);
  }
}

TEST(AtlasDerivatives, Transitions) {
  for (const auto& atlas : all_atlases()) {
    SCOPED_TRACE(name(*atlas));
    std::mt19937_64 rng(kSeed + 42);
    double worst = 0.0;
    long long checked = 0;
    for (int n = 0; n < kSamples; ++n) {
      const ManifoldPoint point = atlas->manifold_point(uniform_point(atlas->kind(), rng));
      const ChartPoint a = point[rng() % point.size()], b = point[rng() % point.size()];
      bool inside = true;
      auto psi = [&](const Eigen::Vector2d& st) {
        const auto jet =
            atlas->in_chart(a.chart, st) ? atlas->transition(a.chart, b.chart, st) : std::nullopt;
        inside = inside && jet.has_value();
        return jet ? *jet : ChartJet<2>{};
      };
      const double error = chart_jet_error<2>(psi, a.st);
      if (!inside) continue;
      worst = std::max(worst, error);
      ++checked;
    }
    report("transition: max relative derivative error", *atlas, worst);
    EXPECT_LE(worst, kTolerance);
    EXPECT_GT(checked, kSamples * 9 / 10);
  }
}

TEST(AtlasDerivatives, ProtoBlendsAndBlends) {
  for (const auto& atlas : all_atlases()) {
    SCOPED_TRACE(name(*atlas));
    std::mt19937_64 rng(kSeed + 43);
    double proto = 0.0, blends = 0.0;
    for (int n = 0; n < kSamples; ++n) {
      const int c = static_cast<int>(rng() % atlas->chart_count());
      const Eigen::Vector2d st = random_st(rng, 2 * kStep);
      proto = std::max(proto,
                       chart_jet_error<1>(
                           [&](const Eigen::Vector2d& x) { return atlas->proto_blend(c, x); }, st));
      const int k = static_cast<int>(rng() % atlas->chart_count());
      blends = std::max(
          blends,
          chart_jet_error<1>(
              [&](const Eigen::Vector2d& x) { return blend_in_chart(*atlas, c, x)[k]; }, st));
    }
    report("proto_blend: max relative derivative error", *atlas, proto);
    report("blend_in_chart: max relative derivative error", *atlas, blends);
    EXPECT_LE(proto, kTolerance);
    EXPECT_LE(blends, kTolerance);
  }
}

// The bump is C³ on the line: value and first three derivatives vanish at 0 and 1 and are
// continuous at the middle knot; b(x) + b(x + ½) = 1.
TEST(AtlasDerivatives, SplineBump) {
  for (double x : {0.0, 1.0, -0.5, 1.5}) {
    const BumpJet b = spline_bump(x);
    EXPECT_EQ(b.value, 0.0);
    EXPECT_EQ(b.d, 0.0);
    EXPECT_EQ(b.dd, 0.0);
  }
  // Third derivative from the second: it falls linearly to 0 at the knots 0, ½ and 1 from
  // both sides (|b'''(x)| = 8 |S'''(2x)|, and |S'''(y)| <= 840 y near 0), so |b'''| <= 13440 δ at
  // distance δ: C³.
  auto third = [](double x, double h) {
    return (spline_bump(x + h).dd - spline_bump(x - h).dd) / (2 * h);
  };
  for (double knot : {0.0, 0.5, 1.0}) {
    for (double delta : {1e-3, 1e-4}) {
      if (knot > 0.0) EXPECT_LE(std::abs(third(knot - delta, delta / 10)), 2e4 * delta);
      if (knot < 1.0) EXPECT_LE(std::abs(third(knot + delta, delta / 10)), 2e4 * delta);
    }
  }
  EXPECT_LE(std::abs(spline_bump(0.5 - 1e-9).dd - spline_bump(0.5 + 1e-9).dd), 1e-6);
  EXPECT_EQ(spline_bump(0.5).value, 1.0);
  std::mt19937_64 rng(kSeed + 44);
  double worst = 0.0;
  for (int n = 0; n < kSamples; ++n) {
    const double x = 0.5 * uniform(rng);
    worst = std::max(worst, std::abs(spline_bump(x).value + spline_bump(x + 0.5).value - 1.0));
    EXPECT_GT(spline_bump(2.0 * x).value, 0.0);
  }
  EXPECT_LE(worst, 4e-14);
}

}  // namespace
}  // namespace manifold_uv::test
